// Collision refinement of generated scenes: per-object TSDF push-out with
// NLopt, an exact FCL check, and greedy dropping (refinement.hpp).
#include "gopla/datagen/refinement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include <nlopt.hpp>

#include "gopla/geometry/collision.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/geometry/tsdf.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::datagen {
namespace {

using geometry::Layout;
using geometry::LayoutObject;

struct Body {
  int id = 0;
  int on = 0;      // base id, 0 on the table
  double z = 0;    // height of its bottom (the base's top)
  double top = 0;  // height of its top
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  double yaw = 0;
  Mesh mesh;
  Eigen::AlignedBox3d local;  // mesh bounds, object frame
  std::optional<geometry::CollisionMesh> collision;
  std::shared_ptr<const geometry::TsdfVolume> field;  // object frame
  std::string mesh_key;                               // what the mesh is made from (field cache)
  Eigen::Matrix3Xf surface;
  std::uint64_t seed = 0;  // of its surface samples
  bool alive = true;

  [[nodiscard]] Eigen::Isometry3d pose() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() << pos.x(), pos.y(), z;
    return T;
  }
  [[nodiscard]] Eigen::AlignedBox3d world_box() const {
    const Eigen::Isometry3d T = pose();
    Eigen::AlignedBox3d box;
    for (int c = 0; c < 8; ++c) box.extend(T * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    return box;
  }
  // Footprint corners (x, y of the mesh bounds), object frame.
  [[nodiscard]] std::array<Eigen::Vector2d, 4> corners() const {
    const Eigen::Vector2d lo = local.min().head<2>(), hi = local.max().head<2>();
    return {Eigen::Vector2d(lo.x(), lo.y()), Eigen::Vector2d(hi.x(), lo.y()), Eigen::Vector2d(hi.x(), hi.y()),
            Eigen::Vector2d(lo.x(), hi.y())};
  }
};

// Objects' push-out fields by what their meshes are made of, shared by every
// refinement of the process: generated scenes reuse the same assets (a data
// set of 200 samples built each of them about ten times). Bounded: the
// oldest entries go first.
class FieldCache {
 public:
  std::shared_ptr<const geometry::TsdfVolume> find(const std::string& key) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = fields_.find(key);
    return it == fields_.end() ? nullptr : it->second;
  }
  std::shared_ptr<const geometry::TsdfVolume> insert(const std::string& key,
                                                     std::shared_ptr<const geometry::TsdfVolume> field) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = fields_.find(key); it != fields_.end()) return it->second;
    if (order_.size() >= kCapacity) {
      fields_.erase(order_.front());
      order_.pop_front();
    }
    order_.push_back(key);
    return fields_.emplace(key, std::move(field)).first->second;
  }

 private:
  static constexpr std::size_t kCapacity = 128;  // about 80 MB of 5 mm fields
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const geometry::TsdfVolume>> fields_;
  std::deque<std::string> order_;
};

FieldCache& field_cache() {
  static FieldCache cache;
  return cache;
}

Eigen::Matrix2d rot2(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

class Refiner {
 public:
  Refiner(const Layout& layout, const RefinementOptions& options) : layout_(layout), opt_(options) {
    std::map<int, std::size_t> index;
    for (std::size_t i = 0; i < layout.objects.size(); ++i) {
      const LayoutObject& o = layout.objects[i];
      if (!index.emplace(o.id, i).second)
        throw InputError(layout.source + ": object id " + std::to_string(o.id) + " is used twice");
    }
    bodies_.resize(layout.objects.size());
    for (std::size_t i = 0; i < layout.objects.size(); ++i) {
      const LayoutObject& o = layout.objects[i];
      Body& b = bodies_[i];
      b.id = o.id;
      b.on = o.on;
      b.pos = o.position;
      b.yaw = o.yaw;
      b.seed = o.seed;
      b.mesh = geometry::layout_object_mesh(o);
      b.mesh_key = geometry::layout_object_source(o);
      if (o.size)
        ((b.mesh_key += ':') +=
         std::to_string(o.size->x()) + "," + std::to_string(o.size->y()) + "," + std::to_string(o.size->z()));
      b.local = b.mesh.bounds().cast<double>();
      if (o.on != 0) {
        auto it = index.find(o.on);
        if (it == index.end())
          throw InputError(layout.source + ": object " + std::to_string(o.id) + " is 'on' " +
                           std::to_string(o.on) + ", which is not in the layout");
        if (layout.objects[it->second].on != 0)
          throw InputError(layout.source + ": object " + std::to_string(o.id) + " rests on " +
                           std::to_string(o.on) + ", which rests on another object");
      }
    }
    for (Body& b : bodies_) b.top = b.local.max().z();
    for (Body& b : bodies_) {
      if (b.on != 0) {
        b.z = bodies_[index.at(b.on)].top;
        b.top = b.z + b.local.max().z();
      }
    }
    // Units: one per object on the table, in id order; members = base, then its tops by id.
    std::vector<std::size_t> order(bodies_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return bodies_[a].id < bodies_[b].id; });
    for (std::size_t i : order) {
      if (bodies_[i].on == 0) {
        unit_of_.emplace(bodies_[i].id, units_.size());
        units_.push_back({i});
      }
    }
    for (std::size_t i : order) {
      if (bodies_[i].on != 0) units_[unit_of_.at(bodies_[i].on)].push_back(i);
    }
  }

  RefinementResult run() {
    RefinementResult out;
    RefinementReport& report = out.report;
    std::vector<std::pair<int, int>> pairs = pairs_among_alive();
    report.colliding_before = ids_in(pairs);
    for (const Body& b : bodies_) {
      if (off_support_amount(b) > opt_.support_tolerance) report.off_support_before.push_back(b.id);
    }
    std::sort(report.off_support_before.begin(), report.off_support_before.end());
    if (pairs.empty() && report.off_support_before.empty()) {
      out.layout = layout_;
      return out;
    }
    for (int pass = 0; pass < opt_.passes; ++pass) {
      bool any = false;
      for (std::size_t u = 0; u < units_.size(); ++u) {
        if (!unit_needs_work(u)) continue;
        any = true;
        optimise_unit(u, report);
      }
      if (!any) break;
      ++report.passes;
      if (pairs_among_alive().empty() && !any_off_support()) break;
    }
    pairs = pairs_among_alive();
    report.colliding_after = ids_in(pairs);
    drop_greedily(pairs, report);
    for (std::size_t u = 0; u < units_.size(); ++u) {
      const Body& base = bodies_[units_[u][0]];
      if (!base.alive) continue;
      bool off = false;
      for (std::size_t m : units_[u])
        off = off || (bodies_[m].alive && off_support_amount(bodies_[m]) > opt_.support_tolerance);
      if (off) drop_body(units_[u][0], report);
    }
    std::sort(report.dropped.begin(), report.dropped.end());

    out.layout = layout_;
    out.layout.objects.clear();
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const Body& b = bodies_[i];
      if (!b.alive) continue;
      LayoutObject o = layout_.objects[i];
      if ((b.pos - o.position).cwiseAbs().maxCoeff() > 1e-9 || std::abs(b.yaw - o.yaw) > 1e-9) {
        o.position = b.pos;
        o.yaw = b.yaw;
        report.moved.push_back(o.id);
      }
      out.layout.objects.push_back(std::move(o));
    }
    std::sort(report.moved.begin(), report.moved.end());
    return out;
  }

  std::vector<std::pair<int, int>> pairs_among_alive() {
    std::vector<std::pair<int, int>> out;
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      for (std::size_t j = i + 1; j < bodies_.size(); ++j) {
        if (bodies_[i].alive && bodies_[j].alive && collide(i, j)) {
          out.emplace_back(std::min(bodies_[i].id, bodies_[j].id), std::max(bodies_[i].id, bodies_[j].id));
        }
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  // The field of an object, object frame, built on first use: its mesh with z
  // stretched by z_stretch and its bottom extended below the table (so that
  // points near z = 0 read the object's sides, not its bottom, as the nearest
  // surface: the push is sideways), cut at field_height.
  const geometry::TsdfVolume& field_of(std::size_t i) {
    Body& b = bodies_[i];
    if (b.field) return *b.field;
    const std::string key = b.mesh_key + "|" + std::to_string(opt_.voxel_size) + "," +
                            std::to_string(opt_.truncation) + "," + std::to_string(opt_.z_stretch) + "," +
                            std::to_string(opt_.bottom_extension) + "," + std::to_string(opt_.field_height);
    b.field = field_cache().find(key);
    if (b.field) return *b.field;
    const float s = static_cast<float>(opt_.z_stretch);
    Mesh m = b.mesh;
    const float bottom = m.vertices.row(2).minCoeff();
    for (Eigen::Index v = 0; v < m.vertices.cols(); ++v) {
      if (m.vertices(2, v) <= bottom + 1e-4f) m.vertices(2, v) = -static_cast<float>(opt_.bottom_extension);
    }
    m.vertices.row(2) *= s;
    Eigen::AlignedBox3f box = m.bounds();
    box.max().z() = std::min(box.max().z(), s * static_cast<float>(opt_.field_height));
    box.min().z() = std::max(box.min().z(), -opt_.truncation - opt_.voxel_size);
    const geometry::TsdfGrid grid = geometry::TsdfGrid::covering(box, opt_.voxel_size, opt_.truncation,
                                                                 opt_.truncation + opt_.voxel_size);
    geometry::FromMeshesOptions fm;
    fm.allow_open_meshes = true;
    fm.threads = 1;
    b.field = field_cache().insert(
        key, std::make_shared<const geometry::TsdfVolume>(
                 geometry::TsdfVolume::from_meshes(grid, {m}, {Eigen::Isometry3f::Identity()}, fm)));
    return *b.field;
  }

  const Eigen::Matrix3Xf& surface_of(std::size_t i) {
    Body& b = bodies_[i];
    if (b.surface.cols() == 0)
      b.surface = geometry::sample_surface(b.mesh, opt_.surface_points, b.seed).points;
    return b.surface;
  }

  geometry::CollisionMesh& collision_mesh(std::size_t i) {
    if (!bodies_[i].collision) bodies_[i].collision.emplace(bodies_[i].mesh);
    return *bodies_[i].collision;
  }

  bool related(std::size_t i, std::size_t j) const {
    return bodies_[i].on == bodies_[j].id || bodies_[j].on == bodies_[i].id;
  }

  bool collide(std::size_t i, std::size_t j) {
    if (related(i, j)) return false;
    Eigen::AlignedBox3d a = bodies_[i].world_box();
    const Eigen::AlignedBox3d b = bodies_[j].world_box();
    a.min().array() -= opt_.clearance;
    a.max().array() += opt_.clearance;
    if (!a.intersects(b)) return false;
    geometry::CollisionWorld world;
    world.add_mesh(collision_mesh(j), bodies_[j].pose(), bodies_[j].id);
    return world.distances(collision_mesh(i), {bodies_[i].pose()})[0] < opt_.clearance;
  }

  std::vector<int> ids_in(const std::vector<std::pair<int, int>>& pairs) const {
    std::set<int> ids;
    for (const auto& [a, b] : pairs) {
      ids.insert(a);
      ids.insert(b);
    }
    return {ids.begin(), ids.end()};
  }

  // How far the footprint passes the table's edge (m), 0 when inside.
  double off_support_amount(const Body& b) const {
    const Eigen::Vector2d half = 0.5 * layout_.support_size;
    const Eigen::Matrix2d R = rot2(b.yaw);
    double worst = 0;
    for (const Eigen::Vector2d& c : b.corners()) {
      const Eigen::Vector2d w = R * c + b.pos;
      worst = std::max({worst, w.x() - half.x(), -half.x() - w.x(), w.y() - half.y(), -half.y() - w.y()});
    }
    return worst;
  }

  bool any_off_support() const {
    for (const Body& b : bodies_) {
      if (b.alive && off_support_amount(b) > opt_.support_tolerance) return true;
    }
    return false;
  }

  bool unit_needs_work(std::size_t u) {
    for (std::size_t m : units_[u]) {
      if (!bodies_[m].alive) continue;
      if (off_support_amount(bodies_[m]) > opt_.support_tolerance) return true;
      for (std::size_t j = 0; j < bodies_.size(); ++j) {
        if (j != m && bodies_[j].alive &&
            std::find(units_[u].begin(), units_[u].end(), j) == units_[u].end() && collide(m, j))
          return true;
      }
    }
    return false;
  }

  struct Problem {
    const geometry::TsdfVolume* field = nullptr;
    Eigen::Matrix3Xf points;                          // base frame (tops included, at their heights)
    std::vector<Eigen::Vector2d> corners;             // base frame footprint corners of every member
    Eigen::Vector3d start = Eigen::Vector3d::Zero();  // x, y, yaw at the pass's start
    const RefinementOptions* opt = nullptr;
    Eigen::Vector2d half = Eigen::Vector2d::Zero();  // table half sizes
    int evaluations = 0;
  };

  static double objective(const Problem& p, const Eigen::Vector3d& v, Eigen::Vector3d* grad) {
    PoseBatch batch;
    batch.poses.resize(1, 3);
    batch.poses << v.x(), v.y(), v.z();
    geometry::CollisionCostOptions co;
    co.margin = static_cast<float>(p.opt->margin);
    const geometry::CollisionCost cc = geometry::collision_cost(*p.field, batch, p.points, nullptr, co);
    const double n = std::max<double>(1, static_cast<double>(p.points.cols()));
    const RefinementOptions& o = *p.opt;
    double f = o.collision_weight * cc.cost(0) / n;
    Eigen::Vector3d g = o.collision_weight * cc.gradient.row(0).transpose() / n;
    const Eigen::Vector3d d = v - p.start;
    f += o.translation_weight * d.head<2>().squaredNorm() + o.yaw_weight * d.z() * d.z();
    g.head<2>() += 2 * o.translation_weight * d.head<2>();
    g.z() += 2 * o.yaw_weight * d.z();
    const Eigen::Matrix2d R = rot2(v.z());
    const Eigen::Matrix2d dR = rot2(v.z() + M_PI / 2);  // d R / d yaw
    for (const Eigen::Vector2d& c : p.corners) {
      const Eigen::Vector2d w = R * c + v.head<2>();
      const Eigen::Vector2d dw = dR * c;
      for (int axis = 0; axis < 2; ++axis) {
        const double over = w(axis) - p.half(axis), under = -p.half(axis) - w(axis);
        if (over > 0) {
          f += o.support_weight * over * over;
          g(axis) += 2 * o.support_weight * over;
          g.z() += 2 * o.support_weight * over * dw(axis);
        } else if (under > 0) {
          f += o.support_weight * under * under;
          g(axis) -= 2 * o.support_weight * under;
          g.z() -= 2 * o.support_weight * under * dw(axis);
        }
      }
    }
    if (grad) *grad = g;
    return f;
  }

  // One unit (a body and what rests on it) moved to where the others' field
  // is least, in four steps: its points and footprint in the base's frame,
  // the others' field around it, the NLopt search, the move (kept on the table).
  void optimise_unit(std::size_t u, RefinementReport& report) {
    const std::vector<std::size_t>& members = units_[u];
    const Eigen::Vector2d p0 = bodies_[members[0]].pos;
    const double yaw0 = bodies_[members[0]].yaw;
    UnitShape shape = unit_shape(members, p0, yaw0);
    Problem& p = shape.problem;
    p.opt = &opt_;
    p.half = 0.5 * layout_.support_size;
    p.start << p0.x(), p0.y(), yaw0;
    const geometry::TsdfVolume field = others_field(members, p0, shape.radius, shape.z_top);
    p.field = &field;
    std::vector<double> x;
    const bool better = search(p, p0, yaw0, x);
    ++report.optimisations;
    report.iterations += p.evaluations;
    if (!better) return;  // nothing better than where it stands
    move_unit(members, p, p0, yaw0, Eigen::Vector2d(x[0], x[1]), opt_.max_yaw > 0 ? x[2] : yaw0);
  }

  struct UnitShape {
    Problem problem;    // points and corners filled, in the base's frame
    double radius = 0;  // of the footprint corners around the base
    float z_top = 0;    // the stretched height the field must cover
  };

  // The members' surface points and footprint corners in the frame of the
  // base at (p0, yaw0), heights stretched by z_stretch.
  UnitShape unit_shape(const std::vector<std::size_t>& members, const Eigen::Vector2d& p0, double yaw0) {
    UnitShape out;
    Problem& p = out.problem;
    const Eigen::Matrix3f R0inv =
        Eigen::AngleAxisf(static_cast<float>(-yaw0), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    std::vector<Eigen::Matrix3Xf> parts;
    Eigen::Index count = 0;
    double height = 0;
    for (std::size_t m : members) {
      const Body& b = bodies_[m];
      if (!b.alive) continue;
      const Eigen::Matrix3f R =
          R0inv * Eigen::AngleAxisf(static_cast<float>(b.yaw), Eigen::Vector3f::UnitZ()).toRotationMatrix();
      Eigen::Vector3f t;
      t << (rot2(-yaw0) * (b.pos - p0)).cast<float>(), static_cast<float>(b.z);
      Eigen::Matrix3Xf pts = (R * surface_of(m)).colwise() + t;
      parts.push_back(pts);
      count += pts.cols();
      for (const Eigen::Vector2d& c : b.corners()) {
        const Eigen::Vector2d w = rot2(b.yaw - yaw0) * c + rot2(-yaw0) * (b.pos - p0);
        p.corners.push_back(w);
        out.radius = std::max(out.radius, w.norm());
      }
      height = std::max(height, b.top);
    }
    p.points.resize(3, count);
    Eigen::Index at = 0;
    for (const auto& part : parts) {
      p.points.middleCols(at, part.cols()) = part;
      at += part.cols();
    }
    const float stretch = static_cast<float>(opt_.z_stretch);
    p.points.row(2) *= stretch;
    out.z_top = stretch * static_cast<float>(std::min(height, opt_.field_height));
    return out;
  }

  // The field of every other live body over the region the unit can reach.
  geometry::TsdfVolume others_field(const std::vector<std::size_t>& members, const Eigen::Vector2d& p0,
                                    double radius, float z_top) {
    const float stretch = static_cast<float>(opt_.z_stretch);
    const double reach = radius + opt_.max_translation + opt_.truncation + opt_.voxel_size;
    Eigen::AlignedBox3f region(Eigen::Vector3f(static_cast<float>(p0.x() - reach),
                                               static_cast<float>(p0.y() - reach), -opt_.truncation),
                               Eigen::Vector3f(static_cast<float>(p0.x() + reach),
                                               static_cast<float>(p0.y() + reach), z_top + opt_.truncation));
    const geometry::TsdfGrid grid = geometry::TsdfGrid::covering(region, opt_.voxel_size, opt_.truncation);
    geometry::TsdfVolume field(grid);
    Eigen::AlignedBox3d region_d = region.cast<double>();
    for (std::size_t j = 0; j < bodies_.size(); ++j) {
      if (!bodies_[j].alive || std::find(members.begin(), members.end(), j) != members.end()) continue;
      Eigen::AlignedBox3d box = bodies_[j].world_box();
      box.min().z() *= opt_.z_stretch;
      box.max().z() *= opt_.z_stretch;
      box.min().array() -= opt_.truncation;
      box.max().array() += opt_.truncation;
      if (!box.intersects(region_d)) continue;
      Eigen::Isometry3f T = bodies_[j].pose().cast<float>();
      T.translation().z() *= stretch;
      field.add_volume(field_of(j), T);
    }
    return field;
  }

  // NLopt's MMA from (p0, yaw0) within max_translation (and max_yaw): `x` the
  // best point found; true when it is better than the start.
  bool search(Problem& p, const Eigen::Vector2d& p0, double yaw0, std::vector<double>& x) const {
    const bool with_yaw = opt_.max_yaw > 0;
    const unsigned dim = with_yaw ? 3 : 2;
    nlopt::opt solver(nlopt::LD_MMA, dim);
    std::vector<double> lb{p0.x() - opt_.max_translation, p0.y() - opt_.max_translation};
    std::vector<double> ub{p0.x() + opt_.max_translation, p0.y() + opt_.max_translation};
    if (with_yaw) {
      lb.push_back(yaw0 - opt_.max_yaw);
      ub.push_back(yaw0 + opt_.max_yaw);
    }
    solver.set_lower_bounds(lb);
    solver.set_upper_bounds(ub);
    solver.set_maxeval(std::max(1, opt_.steps));
    solver.set_xtol_abs(1e-5);
    struct Data {
      Problem* p;
      double yaw0;
      bool with_yaw;
    } data{&p, yaw0, with_yaw};
    solver.set_min_objective(
        [](unsigned n, const double* x, double* grad, void* raw) -> double {
          auto* d = static_cast<Data*>(raw);
          ++d->p->evaluations;
          const Eigen::Vector3d v(x[0], x[1], d->with_yaw ? x[2] : d->yaw0);
          Eigen::Vector3d g;
          const double f = objective(*d->p, v, grad ? &g : nullptr);
          if (grad)
            for (unsigned i = 0; i < n; ++i) grad[i] = g(i);
          return f;
        },
        &data);
    x = {p0.x(), p0.y()};
    if (with_yaw) x.push_back(yaw0);
    const double f0 = objective(p, p.start, nullptr);
    double best = f0;
    try {
      solver.optimize(x, best);
    } catch (const std::exception&) {
      // roundoff-limited or forced stop: NLopt leaves the best point found in x
    }
    return best < f0;
  }

  // Moves the unit from (p0, yaw0) to (p1, yaw1), first pushed back inside
  // the table when its footprint left it.
  void move_unit(const std::vector<std::size_t>& members, const Problem& p, const Eigen::Vector2d& p0,
                 double yaw0, Eigen::Vector2d p1, double yaw1) {
    const Eigen::Matrix2d R1 = rot2(yaw1);
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Eigen::Vector2d& c : p.corners) {
      const Eigen::Vector2d w = R1 * c + p1;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    for (int axis = 0; axis < 2; ++axis) {
      const double over = hi(axis) - p.half(axis), under = -p.half(axis) - lo(axis);
      if (over > 0 && under <= 0)
        p1(axis) -= std::min(over + 1e-6, -under);
      else if (under > 0 && over <= 0)
        p1(axis) += std::min(under + 1e-6, -over);
    }
    const double dyaw = yaw1 - yaw0;
    const Eigen::Matrix2d dR = rot2(dyaw);
    for (std::size_t m : members) {
      Body& b = bodies_[m];
      if (m == members[0]) continue;
      b.pos = p1 + dR * (b.pos - p0);
      b.yaw += dyaw;
    }
    Body& base = bodies_[members[0]];
    base.pos = p1;
    base.yaw = yaw1;
  }

  void drop_body(std::size_t i, RefinementReport& report) {
    if (!bodies_[i].alive) return;
    bodies_[i].alive = false;
    report.dropped.push_back(bodies_[i].id);
    for (std::size_t j = 0; j < bodies_.size(); ++j) {
      if (bodies_[j].alive && bodies_[j].on == bodies_[i].id) {
        bodies_[j].alive = false;
        report.dropped.push_back(bodies_[j].id);
      }
    }
  }

  void drop_greedily(std::vector<std::pair<int, int>> pairs, RefinementReport& report) {
    std::map<int, std::size_t> by_id;
    for (std::size_t i = 0; i < bodies_.size(); ++i) by_id.emplace(bodies_[i].id, i);
    while (!pairs.empty()) {
      std::map<int, int> count;
      for (const auto& [a, b] : pairs) {
        ++count[a];
        ++count[b];
      }
      int worst = 0, most = 0;
      for (const auto& [id, c] : count) {
        if (c >= most) {  // ties: the larger id (ascending map order)
          most = c;
          worst = id;
        }
      }
      drop_body(by_id.at(worst), report);
      std::vector<std::pair<int, int>> left;
      for (const auto& pr : pairs) {
        if (bodies_[by_id.at(pr.first)].alive && bodies_[by_id.at(pr.second)].alive) left.push_back(pr);
      }
      pairs = std::move(left);
    }
  }

  const Layout& layout_;
  RefinementOptions opt_;
  std::vector<Body> bodies_;
  std::vector<std::vector<std::size_t>> units_;
  std::map<int, std::size_t> unit_of_;
};

}  // namespace

RefinementResult refine_collisions(const Layout& layout, const RefinementOptions& options) {
  Refiner refiner(layout, options);
  return refiner.run();
}

std::vector<std::pair<int, int>> colliding_pairs(const Layout& layout, double clearance) {
  RefinementOptions options;
  options.clearance = clearance;
  Refiner refiner(layout, options);
  return refiner.pairs_among_alive();
}

}  // namespace gopla::datagen
