// Camera sampler `orbit_camera`: a camera on a sphere around the objects, as
// a person or a robot head looks at a table from the side it is at. Distance,
// elevation (above the table) and azimuth (0: from the viewer's side, -y;
// positive: from the right) are drawn uniformly from their ranges; the target
// is the objects' centre, jittered. With `fit`, the distance grows (by 10 %
// steps, up to twice the drawn one) until every object's box is in the image.
// The intrinsics default to the real mOSD frames' (640 x 480, fx = fy = 525).
//
//   - id: camera
//     kind: camera_sampler
//     plugin: orbit_camera
//     params: { distance: [0.8, 1.1], elevation_deg: [35, 60], azimuth_deg: [-20, 20] }
#include <cmath>

#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/stages.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"

namespace gopla::plugins::orbit_camera {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

}  // namespace

// The stage's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct OrbitCameraOptions {
  std::vector<double> distance, elevation_deg, azimuth_deg;
  double target_jitter = 0;
  bool fit = true;
  int width = 0, height = 0;
  double fx = 0;
};

const ParamBindings<OrbitCameraOptions>& orbit_camera_params() {
  using O = OrbitCameraOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::distance, ParamSpec::list("distance", ParamType::Double)
                                  .def(ValueList{0.8, 1.1})
                                  .describe("[min, max] distance from the target (m)"))
          .bind(&O::elevation_deg, ParamSpec::list("elevation_deg", ParamType::Double)
                                       .def(ValueList{35.0, 60.0})
                                       .describe("[min, max] angle above the table (degrees)"))
          .bind(&O::azimuth_deg,
                ParamSpec::list("azimuth_deg", ParamType::Double)
                    .def(ValueList{-20.0, 20.0})
                    .describe("[min, max] angle around the table from the viewer's side (degrees)"))
          .bind(&O::target_jitter, ParamSpec::real("target_jitter")
                                       .def(0.05)
                                       .range(0, 1)
                                       .describe("target moved by up to this (m)"))
          .bind(&O::fit,
                ParamSpec::boolean("fit").def(true).describe("move back until every object is in view"))
          .bind(&O::width, ParamSpec::integer("width").def(640).range(16, 8192).describe("image width (px)"))
          .bind(&O::height,
                ParamSpec::integer("height").def(480).range(16, 8192).describe("image height (px)"))
          .bind(&O::fx,
                ParamSpec::real("fx").def(525.0).range(1, 1e5).describe("focal length, fx = fy (px)"));
  return bindings;
}

class OrbitCamera final : public datagen::SceneTransform {
 public:
  explicit OrbitCamera(const StageConfig& config)
      : OrbitCamera(config, orbit_camera_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return orbit_camera_params().declare(
        describe_kind(datagen::kinds::kCameraSampler, "orbit_camera", "1.0.0",
                      "camera on a sphere around the objects: distance, elevation, azimuth ranges"));
  }

  datagen::GeneratedScene transform(const datagen::GenerationJob& job, datagen::GeneratedScene scene,
                                    RunContext& /*ctx*/) override {
    Rng rng(job.stream(datagen::salt_of(id_)));
    const geometry::Layout& layout = scene.layout;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> corners;  // of the objects' boxes, table frame
    for (const geometry::LayoutObject& o : layout.objects) {
      centre.head<2>() += o.position;
      const Eigen::AlignedBox3f box = geometry::layout_object_mesh(o).bounds();
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d local =
            box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)).cast<double>();
        corners.push_back(Eigen::Vector3d(o.position.x(), o.position.y(), 0) +
                          Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) * local);
      }
    }
    if (!layout.objects.empty()) centre /= static_cast<double>(layout.objects.size());
    const double distance = rng.uniform(distance_.first, distance_.second);
    const double elevation = rng.uniform(elevation_.first, elevation_.second) * kDegree;
    const double azimuth = rng.uniform(azimuth_.first, azimuth_.second) * kDegree;
    const double jx = rng.uniform(-jitter_, jitter_), jy = rng.uniform(-jitter_, jitter_);
    const Eigen::Vector3d target = centre + Eigen::Vector3d(jx, jy, 0);
    const Eigen::Vector3d direction(std::sin(azimuth) * std::cos(elevation),
                                    -std::cos(azimuth) * std::cos(elevation), std::sin(elevation));
    geometry::LayoutCamera camera;
    camera.intrinsics = intrinsics_;
    camera.target = target;
    double d = distance;
    for (int step = 0; step <= (fit_ ? 8 : 0); ++step, d *= 1.1) {
      camera.eye = target + d * direction;
      if (!fit_ || all_in_view(camera, corners)) break;
    }
    scene.layout.camera = camera;
    scene.history.push_back({{"stage", id_},
                             {"plugin", "orbit_camera"},
                             {"distance", d},
                             {"elevation_deg", elevation / kDegree},
                             {"azimuth_deg", azimuth / kDegree},
                             {"eye", {camera.eye.x(), camera.eye.y(), camera.eye.z()}},
                             {"target", {target.x(), target.y(), target.z()}}});
    return scene;
  }

 private:
  OrbitCamera(const StageConfig& config, const OrbitCameraOptions& o)
      : id_(config.id),
        distance_(datagen::min_max(config, "distance", o.distance)),
        elevation_(datagen::min_max(config, "elevation_deg", o.elevation_deg)),
        azimuth_(datagen::min_max(config, "azimuth_deg", o.azimuth_deg)),
        jitter_(o.target_jitter),
        fit_(o.fit) {
    auto& k = intrinsics_;
    k.width = o.width;
    k.height = o.height;
    k.fx = k.fy = o.fx;
    k.cx = (k.width - 1) / 2.0;
    k.cy = (k.height - 1) / 2.0;
    if (distance_.first <= 0) throw InputError("orbit_camera: distances must be positive");
  }

  [[nodiscard]] static bool all_in_view(const geometry::LayoutCamera& camera,
                                        const std::vector<Eigen::Vector3d>& points) {
    const Eigen::Isometry3d T_camera_world = geometry::layout_camera_pose(camera).inverse();
    const auto& k = camera.intrinsics;
    const double margin = 0.04 * k.width;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d c = T_camera_world * p;
      if (c.z() <= 0.05) return false;
      const double u = k.fx * c.x() / c.z() + k.cx, v = k.fy * c.y() / c.z() + k.cy;
      if (u < margin || v < margin || u > k.width - margin || v > k.height - margin) return false;
    }
    return true;
  }

  std::string id_;
  std::pair<double, double> distance_, elevation_, azimuth_;
  double jitter_;
  bool fit_;
  CameraIntrinsics intrinsics_;
};

}  // namespace gopla::plugins::orbit_camera

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::orbit_camera::OrbitCamera>();
}
