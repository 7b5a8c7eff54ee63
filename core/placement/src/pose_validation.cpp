#include "gopla/placement/pose_validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/support.hpp"
#include "gopla/placement/occluded_space.hpp"
#include "gopla/placement/occupied_columns.hpp"
#include "gopla/placement/placement_geometry.hpp"
#include "gopla/placement/plan_judge.hpp"
#include "gopla/types/resting_height.hpp"

namespace gopla::placement {

// The columns bridge the gaps between neighbouring points of the cloud
// (about 2 mm apart at a metre), no more: nearness to the points themselves
// is the distance check's, with the tolerance; the columns add what lies
// under them.
constexpr double kColumnReach = 0.003, kColumnCell = 0.003;
constexpr Eigen::Index kOcclusionProbes = 2048;
// The occluded space starts 2 cm behind a surface and behind pixels 2 cm
// above the plane: the depth noise of a table top 1.5 m away reaches 1 cm,
// and with less the resting object's own base fell into the shadow of the
// noisy table pixels it stands on (development seed: refusals on easy
// scenes). What is nearer is the point distances' to judge.
constexpr double kOcclusionClearance = 0.02, kOcclusionSkin = 0.02;

constexpr double kSeenCell = 0.01;
constexpr Eigen::Index kFootprintProbes = 512;

namespace {

// Where the camera saw the plane: the cells (kSeenCell, coarser on a plane
// of more than about 4 million of them) that its observed points fall in.
class SeenSupport {
 public:
  SeenSupport() = default;
  explicit SeenSupport(const Eigen::Matrix3Xf& plane) {
    if (plane.cols() == 0) return;
    const Eigen::Vector2f lo = plane.topRows<2>().rowwise().minCoeff(),
                          hi = plane.topRows<2>().rowwise().maxCoeff();
    const Eigen::Vector2d extent = (hi - lo).cast<double>();
    origin_ = lo.cast<double>();
    cell_ = std::max(kSeenCell, std::sqrt(extent.x() * extent.y() / 4e6));
    width_ = static_cast<long>(std::floor(extent.x() / cell_)) + 2;
    height_ = static_cast<long>(std::floor(extent.y() / cell_)) + 2;
    seen_.assign(static_cast<std::size_t>(width_ * height_), 0);
    for (Eigen::Index i = 0; i < plane.cols(); ++i) {
      const long key = cell(plane(0, i), plane(1, i));
      if (key >= 0) seen_[static_cast<std::size_t>(key)] = 1;
    }
  }

  [[nodiscard]] bool empty() const { return seen_.empty(); }
  // A key per cell: its index inside the map, a negative key outside it.
  [[nodiscard]] long cell(double x, double y) const {
    const auto u = static_cast<long>(std::floor((x - origin_.x()) / cell_));
    const auto v = static_cast<long>(std::floor((y - origin_.y()) / cell_));
    if (u >= 0 && v >= 0 && u < width_ && v < height_) return v * width_ + u;
    return -1 - (((v & 0xffff) << 16) | (u & 0xffff));
  }
  [[nodiscard]] bool seen(long key) const { return key >= 0 && seen_[static_cast<std::size_t>(key)] != 0; }

 private:
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_ = kSeenCell;
  long width_ = 0, height_ = 0;
  std::vector<std::uint8_t> seen_;
};

}  // namespace

struct PoseValidator::Impl {
  ValidationOptions options;
  Eigen::Matrix3Xf obstacles;      // support frame; the search structure is built per check, cropped
  Eigen::Matrix3Xf object_points;  // object frame
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();
  Eigen::Vector2d support_min = Eigen::Vector2d::Zero(), support_max = Eigen::Vector2d::Zero();
  bool has_support_extent = false;
  const Detections* detections = nullptr;
  const Plans* plans = nullptr;
  OccupiedColumns columns;
  OccludedSpace occluded;
  Eigen::Matrix3Xd occlusion_probes;  // object frame: the points tested against the occluded space
  SeenSupport seen;
  Eigen::Matrix2Xd footprint_probes;  // object frame (x, y): where the footprint is sampled
};

PoseValidator::PoseValidator(const Scene& scene, const ObjectModel& object, const Detections& detections,
                             const Plans* plans, const ValidationOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = options;
  m.detections = &detections;
  m.plans = plans;
  // Obstacles: every finite scene point clear of the support surface, in the
  // support frame (so that "low above the plane" is a plain z test).
  const Eigen::Matrix3Xd p = geometry::to_support_frame(scene.support, scene.cloud.xyz);
  std::vector<Eigen::Index> keep;
  keep.reserve(static_cast<std::size_t>(p.cols()));
  // Low points are the support's, unless an instance id says they belong to
  // an object: a fork or a pen lying flat is a few millimetres high, under
  // the clearance that absorbs the plane's noise.
  const bool has_ids = scene.cloud.has_instance();
  const bool labelled = has_ids && scene.support_instance != 0;
  std::vector<Eigen::Index> plane;  // the support's own points, on the plane
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    if (!p.col(i).allFinite()) continue;
    const int id = has_ids ? scene.cloud.instance(i) : 0;
    const bool low = std::abs(p(2, i)) <= options.support_clearance;
    const bool support_id = id == 0 || id == scene.support_instance;
    if (low && (labelled ? id == scene.support_instance : support_id)) plane.push_back(i);
    if (labelled && id == scene.support_instance) continue;
    if (p(2, i) <= options.support_clearance && support_id) continue;
    keep.push_back(i);
  }
  const auto gather = [&p](const std::vector<Eigen::Index>& which) {
    Eigen::Matrix3Xf out(3, static_cast<Eigen::Index>(which.size()));
    for (std::size_t k = 0; k < which.size(); ++k)
      out.col(static_cast<Eigen::Index>(k)) = p.col(which[k]).cast<float>();
    return out;
  };
  m.obstacles = gather(keep);
  m.seen = SeenSupport(gather(plane));
  if (options.occupied_columns) m.columns = OccupiedColumns(m.obstacles, kColumnReach, kColumnCell);
  if (options.occluded_depth > 0)
    m.occluded = OccludedSpace(scene.frame, scene.support, options.occluded_depth,
                               std::max(options.support_clearance, kOcclusionClearance));
  // Dense enough that no scene point can slip between samples: about one per
  // (tolerance / 2)^2 of surface (a mug: ~2k, a book: ~4k), at least object_samples.
  const double spacing = std::max(0.5 * options.tolerance, 1e-3);
  const auto by_area =
      static_cast<Eigen::Index>(std::min(object.mesh.surface_area() / (spacing * spacing), 20000.0));
  m.object_points =
      geometry::sample_surface(object.mesh, std::max(options.object_samples, by_area), /*seed=*/7).points;
  const Eigen::Vector3f size = object.size();
  m.half_size = Eigen::Vector2d(size.x(), size.y()) / 2;
  // The occluded space is a volume centimetres deep, not a thin shell: one
  // probe per few samples finds an object entering it (the samples are in
  // random order, so the first ones are spread over the surface).
  if (m.occluded.active())
    m.occlusion_probes =
        m.object_points.leftCols(std::min<Eigen::Index>(m.object_points.cols(), kOcclusionProbes))
            .cast<double>();
  m.footprint_probes = m.object_points.topRows<2>()
                           .leftCols(std::min<Eigen::Index>(m.object_points.cols(), kFootprintProbes))
                           .cast<double>();
  m.support_min = detections.support_min;
  m.support_max = detections.support_max;
  m.has_support_extent = (m.support_max - m.support_min).minCoeff() > 0;
}

PoseValidator::~PoseValidator() = default;
PoseValidator::PoseValidator(PoseValidator&&) noexcept = default;
PoseValidator& PoseValidator::operator=(PoseValidator&&) noexcept = default;

std::vector<std::string> PoseValidator::check(const std::vector<Pose2>& poses,
                                              const std::vector<double>& z) const {
  const Impl& m = *impl_;
  std::vector<std::string> out(poses.size());
  std::vector<Eigen::Isometry3d> transforms;
  transforms.reserve(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    // Resting on an anchor, its top points are the support: lift the check by
    // the tolerance so that they do not count, as the plane's points do not.
    const bool on_top = on_anchor_at(*m.detections, m.plans, poses[i].x, poses[i].y) != nullptr;
    const double lift = on_top ? m.options.tolerance + 0.003 : 0.0;
    transforms.push_back(support_T_object(poses[i], z[i] + lift));
    if (m.options.require_on_support && m.has_support_extent && !on_top) {
      const double c = std::cos(poses[i].yaw), s = std::sin(poses[i].yaw);
      for (const double sx : {-1.0, 1.0}) {
        for (const double sy : {-1.0, 1.0}) {
          const double u = sx * m.half_size.x(), v = sy * m.half_size.y();
          const Eigen::Vector2d corner(poses[i].x + c * u - s * v, poses[i].y + s * u + c * v);
          if ((corner.array() < m.support_min.array()).any() ||
              (corner.array() > m.support_max.array()).any()) {
            out[i] = "off_support";
          }
        }
      }
    }
  }
  // Only obstacles that some pose can reach go into the k-d tree: building it
  // over the whole cloud cost more than the queries.
  const double reach = m.object_points.topRows<2>().colwise().norm().maxCoeff() + m.options.tolerance;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf), hi = Eigen::Vector2d::Constant(-kInf);
  for (const Pose2& p : poses) {
    lo = lo.cwiseMin(Eigen::Vector2d(p.x, p.y));
    hi = hi.cwiseMax(Eigen::Vector2d(p.x, p.y));
  }
  std::vector<Eigen::Index> near;
  for (Eigen::Index i = 0; i < m.obstacles.cols(); ++i) {
    const double x = m.obstacles(0, i), y = m.obstacles(1, i);
    if (x >= lo.x() - reach && x <= hi.x() + reach && y >= lo.y() - reach && y <= hi.y() + reach)
      near.push_back(i);
  }
  std::vector<bool> hits(poses.size(), false);
  if (!near.empty() && !poses.empty()) {
    PointCloud cropped;
    cropped.xyz.resize(3, static_cast<Eigen::Index>(near.size()));
    for (std::size_t k = 0; k < near.size(); ++k)
      cropped.xyz.col(static_cast<Eigen::Index>(k)) = m.obstacles.col(near[k]);
    geometry::CollisionWorld world;
    world.set_cloud(cropped);
    geometry::CloudQuery query;
    query.tolerance = m.options.tolerance;
    hits = world.cloud_collides(m.object_points, transforms, query);
  }
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!hits[i] && out[i].empty() && m.options.occupied_columns)
      hits[i] = m.columns.collides(transforms[i] * m.object_points.cast<double>(), 0.0);
    if (!hits[i] && out[i].empty() && m.occluded.active())
      hits[i] = m.occluded.collides(transforms[i] * m.occlusion_probes, kOcclusionSkin);
    if (hits[i] && out[i].empty()) out[i] = "collision";
  }
  return out;
}

double PoseValidator::seen_share(const Pose2& pose) const {
  const Impl& m = *impl_;
  if (m.footprint_probes.cols() == 0 || m.seen.empty()) return 1.0;  // nothing to compare with
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  std::vector<long> cells;
  cells.reserve(static_cast<std::size_t>(m.footprint_probes.cols()));
  for (Eigen::Index i = 0; i < m.footprint_probes.cols(); ++i) {
    const double u = m.footprint_probes(0, i), v = m.footprint_probes(1, i);
    cells.push_back(m.seen.cell(pose.x + c * u - s * v, pose.y + s * u + c * v));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  long seen = 0;
  for (const long k : cells) seen += m.seen.seen(k) ? 1 : 0;
  return static_cast<double>(seen) / static_cast<double>(cells.size());
}

int preference_rank(const Pose2& pose, double z, double seen_share, const PlanJudge* judge,
                    const ValidationOptions& options) {
  const int tier = judge == nullptr || !judge->active()                                                 ? 0
                   : judge->all_hold_with_margin(pose, z, options.gap_margin, options.angle_margin_deg) ? 0
                   : judge->all_hold(pose, z)                                                           ? 1
                                                                                                        : 2;
  const bool seen = options.seen_share <= 0 || seen_share < 0 || seen_share >= options.seen_share;
  return 2 * tier + (seen ? 0 : 1);
}

void choose_first_valid(Placement& placement, const Scene& scene, const ObjectModel& object,
                        const Detections& detections, const Plans* plans, const ValidationOptions& options,
                        const PlanJudge* judge) {
  Eigen::Matrix4d T_cs = scene.support.T_camera_support.matrix();
  placement.T_camera_support = T_cs;
  placement.chosen.reset();
  placement.feasible = false;
  if (placement.candidates.empty()) {
    placement.reason = "no_free_space";
    placement.note = "the planner produced no candidate";
    return;
  }
  const PoseValidator validator(scene, object, detections, plans, options);
  const std::size_t n =
      std::min<std::size_t>(placement.candidates.size(), static_cast<std::size_t>(options.max_checked));
  std::vector<Pose2> poses;
  PoseBatch batch;
  batch.poses.resize(static_cast<Eigen::Index>(n), 3);
  for (std::size_t i = 0; i < n; ++i) {
    const Pose2& p = placement.candidates[i].pose;
    poses.push_back(p);
    batch.poses.row(static_cast<Eigen::Index>(i)) << p.x, p.y, p.yaw;
  }
  const Eigen::VectorXd heights = resting_heights(batch, detections, plans);
  const std::vector<double> z(heights.data(), heights.data() + heights.size());
  const std::vector<std::string> verdicts = validator.check(poses, z);
  const auto choose = [&](std::size_t i, double seen_share) {
    placement.chosen = make_chosen_pose(poses[i], z[i], static_cast<int>(i), T_cs, object.T_model_file);
    placement.chosen->seen_support = seen_share;
    placement.feasible = true;
    placement.reason.clear();
    placement.note.clear();
  };
  std::optional<PlanJudge> own_judge;
  if (options.prefer_satisfying && judge == nullptr) judge = &own_judge.emplace(detections, plans, object);
  const bool judged = options.prefer_satisfying && judge->active();
  // Best-ranked first: free with every plan holding with room to spare, else
  // free with every plan just holding, else free; in each tier first a pose
  // over support the camera saw.
  std::optional<std::size_t> best;
  int best_rank = 0;
  double best_share = 0;
  int collisions = 0, off = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!verdicts[i].empty()) {
      (verdicts[i] == "collision" ? collisions : off) += 1;
      continue;
    }
    const double share = validator.seen_share(poses[i]);
    const int rank = preference_rank(poses[i], z[i], share, judged ? judge : nullptr, options);
    if (rank == 0) return choose(i, share);
    if (!best || rank < best_rank) {
      best = i;
      best_rank = rank;
      best_share = share;
    }
  }
  if (best) return choose(*best, best_share);
  placement.reason = "no_free_space";
  placement.note = "none of the " + std::to_string(n) +
                   " best candidates is free: " + std::to_string(collisions) +
                   " collide with the scene (1 cm tolerance), " + std::to_string(off) + " leave the support";
}

}  // namespace gopla::placement
