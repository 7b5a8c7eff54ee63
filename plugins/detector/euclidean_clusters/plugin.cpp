// Detector: the objects of an unlabelled RGB-D scene (real sensor frames) as
// segments of the points above the support plane: Euclidean clusters, or
// convex segments (supervoxels + LCCP, convexity.hpp) that split touching
// objects. Labels the scene may carry are ignored.
//
//   - id: detect
//     kind: detector
//     plugin: euclidean_clusters
//     params:
//       method: euclidean         # or lccp: supervoxels joined across convex edges only
//       distance_threshold: 0.01  # m: plane inliers (the support, instance 1)
//       min_height: 0.01          # m: object points lie at least this high above the plane
//       max_height: 1.0           # m: and at most this high
//       edge_margin: 0.02         # m: and within this of the support's convex extent
//       cluster_tolerance: 0.02   # m: neighbours closer than this join a cluster
//       voxel: 0.005              # m: cluster a voxel grid of this leaf (0: every point)
//       min_points: 100           # clusters with fewer / more scene points are dropped
//       max_points: 200000
//       hints: hints.yaml         # optional: class names by pixel or position (hints.hpp)
//       recogniser: models/recogniser.pt  # optional: name the segments (recognition.hpp)
//       min_score: 0.5            # a segment whose best guess scores lower stays "object"
//       top_k: 3                  # guesses kept per segment (the translator reads them all)
//
//       lccp_voxel: 0.0075        # lccp: supervoxel resolution, seed spacing (m) and
//       lccp_seed: 0.03           #   concavity tolerance (degrees), PCL's example values
//       lccp_concavity: 10
//
// Segments become instances 2, 3, ... by decreasing size, in the cloud and in
// the image mask; class "object" unless a hint or the recogniser names them.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "clustering.hpp"
#include "convexity.hpp"
#include "gopla/detectors/detections_from_scene.hpp"
#include "gopla/detectors/height_band.hpp"
#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"
#include "gopla/placement/learned_checkpoint.hpp"
#include "gopla/stages/detector.hpp"
#include "hints.hpp"
#include "recognition.hpp"

namespace gopla::plugins::euclidean_clusters {

namespace {

constexpr int kSupportId = 1;

// True when (x, y) lies in the convex polygon (counter-clockwise) or within `margin` of it.
bool near_polygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p, double margin) {
  if (hull.size() < 3) return false;
  bool inside = true;
  for (std::size_t i = 0; i < hull.size() && inside; ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - a;
    inside = e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) >= 0;
  }
  return inside || (margin > 0 && geometry::polygon_distance({p}, hull) <= margin);
}

std::string scene_name(const std::filesystem::path& scene) {
  const std::filesystem::path p = scene.has_filename() ? scene : scene.parent_path();
  return std::filesystem::is_directory(p) ? p.filename().string() : p.stem().string();
}

// The detector's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct EuclideanClustersOptions {
  detectors::HeightBand band;
  std::string method;
  double lccp_voxel = 0, lccp_seed = 0, lccp_concavity = 0;
  double edge_margin = 0;
  double cluster_tolerance = 0, voxel = 0;
  std::int64_t min_points = 0, max_points = 0;
  double below = 0;
  std::filesystem::path hints;        // empty: no hints
  std::string recogniser;             // empty: no recogniser
  std::vector<std::string> ensemble;  // more recogniser checkpoints, averaged
  double min_score = 0;
  int top_k = 0;
  double hint_radius = 0, hint_pixels = 0;
};

const ParamBindings<EuclideanClustersOptions>& euclidean_clusters_params() {
  using O = EuclideanClustersOptions;
  static const auto bindings =
      ParamBindings<O>()
          .include(&O::band, detectors::height_band_params())
          .bind(&O::method,
                ParamSpec::enumeration("method", {"euclidean", "lccp"})
                    .def(std::string("euclidean"))
                    .describe("euclidean: clusters of neighbours (pcl::EuclideanClusterExtraction); lccp: "
                              "supervoxels joined across convex edges only (pcl::LCCPSegmentation), which "
                              "splits touching objects"))
          .bind(&O::lccp_voxel, ParamSpec::real("lccp_voxel")
                                    .def(0.0075)
                                    .range(0.001, 0.1)
                                    .describe("m: lccp: supervoxel voxel resolution"))
          .bind(&O::lccp_seed, ParamSpec::real("lccp_seed")
                                   .def(0.03)
                                   .range(0.002, 0.5)
                                   .describe("m: lccp: supervoxel seed spacing"))
          .bind(&O::lccp_concavity,
                ParamSpec::real("lccp_concavity")
                    .def(10.0)
                    .range(0.0, 90.0)
                    .describe("degrees: lccp: a concave edge flatter than this still joins two supervoxels"))
          .bind(&O::edge_margin,
                ParamSpec::real("edge_margin")
                    .def(0.02)
                    .range(0.0, 0.5)
                    .describe("m: object points lie within this distance of the support's convex extent"))
          .bind(
              &O::cluster_tolerance,
              ParamSpec::real("cluster_tolerance")
                  .def(0.02)
                  .range(0.001, 0.5)
                  .describe("m: points closer than this join one cluster (pcl::EuclideanClusterExtraction)"))
          .bind(&O::voxel, ParamSpec::real("voxel").def(0.005).range(0.0, 0.05).describe(
                               "m: leaf of the voxel grid clustered for speed (every point takes its nearest "
                               "voxel's cluster); 0 = none"))
          .bind(&O::min_points, ParamSpec::integer("min_points")
                                    .def(100)
                                    .range(1, 1e7)
                                    .describe("clusters with fewer scene points are dropped"))
          .bind(&O::max_points, ParamSpec::integer("max_points")
                                    .def(200000)
                                    .range(1, 1e8)
                                    .describe("clusters with more scene points are dropped"))
          .bind(&O::below, ParamSpec::real("below").def(0.02).range(0.0, 1.0).describe(
                               "m: points further under the plane are left out of the footprints"))
          .bind(&O::hints,
                ParamSpec::path("hints").describe("YAML of class hints: [{class, pixel: [u, v]} | {class, "
                                                  "near: [x, y]}], or such lists by scene name"))
          .bind(&O::recogniser,
                ParamSpec::string("recogniser")
                    .def(std::string())
                    .describe("checkpoint of `gopla train recogniser` naming each segment (top-k categories "
                              "with scores); empty: every segment is \"object\""))
          .bind(&O::ensemble,
                ParamSpec::list("ensemble", ParamType::String)
                    .def(ValueList{})
                    .describe("more checkpoints of the same categories (the recipe trained with other seeds) "
                              "whose probabilities are averaged with `recogniser`'s"))
          .bind(&O::min_score,
                ParamSpec::real("min_score")
                    .def(0.5)
                    .range(0.0, 1.0)
                    .describe("a segment whose best guess scores less stays \"object\" (its guesses kept)"))
          .bind(&O::top_k,
                ParamSpec::integer("top_k").def(3).range(1, 100).describe("guesses kept per segment"))
          .bind(&O::hint_radius,
                ParamSpec::real("hint_radius")
                    .def(0.1)
                    .range(0.0, 10.0)
                    .describe("m: a `near` hint names the cluster whose centre is nearest, if within this"))
          .bind(&O::hint_pixels,
                ParamSpec::real("hint_pixels")
                    .def(10.0)
                    .range(0.0, 10000.0)
                    .describe(
                        "px: a `pixel` hint names the cluster with the nearest mask pixel, if within this"));
  return bindings;
}

class EuclideanClustersDetector final : public Detector {
 public:
  explicit EuclideanClustersDetector(const StageConfig& config)
      : EuclideanClustersDetector(euclidean_clusters_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return euclidean_clusters_params().declare(describe_kind(
        "euclidean_clusters", "1.0.0",
        "objects of an unlabelled RGB-D scene: Euclidean clusters above the support plane (PCL)"));
  }

  Detections detect(const DetectorInputs& in, RunContext& ctx) override {
    const std::filesystem::path& file = in.request.scene;
    if (file.empty() && !in.request.frame) throw InputError("euclidean_clusters: the request names no scene");
    // Hints first: a broken hints file should fail before the work.
    const std::vector<ClassHint> hints =
        hints_.empty() ? std::vector<ClassHint>{} : read_hints(hints_, scene_name(file));
    geometry::SceneReadOptions read;
    read.fit_support = false;
    Scene scene = geometry::read_request_scene(in.request, read);
    scene.frame.instances = {};
    scene.frame.classes.clear();
    scene.support_instance = kSupportId;
    geometry::PlaneFitOptions plane;
    plane.distance_threshold = band_.distance_threshold;
    try {
      scene.support = geometry::fit_support_plane(scene.cloud, plane);
    } catch (const InputError& e) {
      throw InputError(scene.source + ": " + e.what());
    }
    ctx.check();
    label(scene);
    ctx.check();
    apply_hints(hints, scene, matching_);
    Detections out = detectors::detections_from_scene(std::move(scene), options_);
    if (recogniser_) {
      ctx.check();
      recogniser_->name(out);
    }
    return out;
  }

 private:
  explicit EuclideanClustersDetector(const EuclideanClustersOptions& o)
      : band_(o.band), edge_margin_(o.edge_margin), hints_(o.hints), convex_(o.method == "lccp") {
    detectors::check_height_band(band_, "euclidean_clusters");
    clusters_.tolerance = o.cluster_tolerance;
    clusters_.voxel = o.voxel;
    clusters_.min_points = o.min_points;
    clusters_.max_points = o.max_points;
    convexity_.voxel = o.lccp_voxel;
    convexity_.seed = o.lccp_seed;
    convexity_.concavity_tolerance = o.lccp_concavity;
    convexity_.min_points = clusters_.min_points;
    convexity_.max_points = clusters_.max_points;
    if (convexity_.seed < convexity_.voxel)
      throw InputError("euclidean_clusters: lccp_seed must be at least lccp_voxel");
    matching_.radius = o.hint_radius;
    matching_.pixels = o.hint_pixels;
    options_.min_points = clusters_.min_points;
    options_.below = o.below;
    if (clusters_.max_points < clusters_.min_points)
      throw InputError("euclidean_clusters: max_points must be at least min_points");
    // The checkpoint is loaded with the pipeline: a missing or wrong one fails before any scene.
    if (o.recogniser.empty() && !o.ensemble.empty())
      throw InputError("euclidean_clusters: `ensemble` adds to `recogniser`, which is empty");
    if (!o.recogniser.empty()) {
      RecognitionOptions recognition;
      recognition.checkpoint =
          placement::resolve_checkpoint(o.recogniser, "euclidean_clusters: recogniser", "recogniser");
      for (const std::string& member : o.ensemble)
        recognition.ensemble.push_back(
            placement::resolve_checkpoint(member, "euclidean_clusters: ensemble", "recogniser"));
      recognition.min_score = o.min_score;
      recognition.top_k = o.top_k;
      recogniser_ = std::make_unique<SegmentRecogniser>(recognition);
    }
  }

  // Support inliers -> 1, clusters of the points above the support -> 2, 3, ...
  // in the cloud and in the image.
  void label(Scene& scene) const {
    PointCloud& cloud = scene.cloud;
    const Eigen::Matrix3Xd s = geometry::to_support_frame(scene.support, cloud.xyz);
    cloud.instance = Eigen::VectorXi::Zero(cloud.size());
    std::vector<Eigen::Vector2d> support_xy;
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      if (std::abs(s(2, i)) <= band_.distance_threshold) {
        cloud.instance(i) = kSupportId;
        support_xy.emplace_back(s(0, i), s(1, i));
      }
    }
    const std::vector<Eigen::Vector2d> hull = geometry::convex_hull(std::move(support_xy));
    std::vector<Eigen::Index> candidates;
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      const double h = s(2, i);
      if (h >= band_.min_height && h <= band_.max_height &&
          near_polygon(hull, s.col(i).head<2>(), edge_margin_))
        candidates.push_back(i);
    }
    Eigen::Matrix3Xf points(3, static_cast<Eigen::Index>(candidates.size()));
    for (std::size_t k = 0; k < candidates.size(); ++k)
      points.col(static_cast<Eigen::Index>(k)) = cloud.xyz.col(candidates[k]);
    Eigen::Matrix<std::uint8_t, 3, Eigen::Dynamic> colours;
    if (convex_ && cloud.has_rgb()) {
      colours.resize(3, static_cast<Eigen::Index>(candidates.size()));
      for (std::size_t k = 0; k < candidates.size(); ++k)
        colours.col(static_cast<Eigen::Index>(k)) = cloud.rgb.col(candidates[k]);
    }
    const std::vector<int> labels = convex_ ? convex_segment_labels(points, colours, convexity_)
                                            : euclidean_cluster_labels(points, clusters_);
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      if (labels[k] > 0) cloud.instance(candidates[k]) = kSupportId + labels[k];
    }

    // The image mask: every point back to its pixel (the cloud came from the depth image).
    const CameraIntrinsics& cam = scene.frame.camera;
    InstanceImage mask(cam.width, cam.height, 1, 0);
    for (Eigen::Index i = 0; i < cloud.size(); ++i) {
      if (cloud.instance(i) == 0) continue;
      const Eigen::Vector2d uv = cam.project(cloud.xyz.col(i).cast<double>());
      const long u = std::lround(uv.x()), v = std::lround(uv.y());
      if (u >= 0 && v >= 0 && u < cam.width && v < cam.height)
        mask.at(static_cast<int>(u), static_cast<int>(v)) = static_cast<std::uint16_t>(cloud.instance(i));
    }
    scene.frame.instances = std::move(mask);
  }

  detectors::HeightBand band_;
  double edge_margin_;
  std::filesystem::path hints_;
  ClusterOptions clusters_;
  bool convex_ = false;  // method: lccp
  ConvexityOptions convexity_;
  HintMatching matching_;
  detectors::DetectionOptions options_;
  std::unique_ptr<SegmentRecogniser> recogniser_;  // null: segments stay "object"
};

}  // namespace

}  // namespace gopla::plugins::euclidean_clusters

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::euclidean_clusters::EuclideanClustersDetector>();
}
