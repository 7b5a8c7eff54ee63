// Augmenter `density`: how many objects a scene holds and how closely they
// stand (the benchmark splits of pipelines/bench/: syn-easy sparse, syn-hard
// dense). Per job it draws a target object count in `objects` and a factor in
// `spread`, then
//   1. removes random objects that nothing rests on until the layout holds at
//      most the target (a support is never removed while something rests on
//      it, so stacks stay consistent);
//   2. scales every table object's position about the table centre by the
//      factor (< 1 packs them together, > 1 spreads them out), the objects
//      resting on it moving with it, shifted back where a footprint would
//      leave the table;
//   3. adds objects of the scene's categories (or of `categories`), with a
//      size drawn in the category's range, a random yaw and a new instance
//      seed, at random spots where the footprint lies on the table and keeps
//      `clearance` from every other footprint (negative: overlaps up to that
//      depth are allowed, for the refiner to push apart), `tries` spots per
//      object, until the layout holds the target; with `near` > 0 the spots
//      are drawn around a random table object of the scene (its box grown by
//      the new object's and `near`), so that additions crowd the anchors
//      rather than the empty edges of the table.
// A scene that cannot reach `objects`' minimum is rejected (InfeasibleError:
// the job is retried with its next attempt seed). What it did goes into the
// scene's history.
//
//   - id: density
//     kind: augmenter
//     plugin: density
//     inputs: { scene: augment }
//     params: { objects: [9, 13], spread: [0.5, 0.75], near: 0.05, clearance: 0.0 }
#include <algorithm>
#include <cmath>
#include <set>

#include "gopla/datagen/mutation.hpp"
#include "gopla/datagen/rectangles.hpp"
#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/stages.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"

namespace gopla::plugins::density {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The footprint rectangle of an object: its box's x and y sizes, turned by its yaw.
Eigen::Vector2d footprint_half(const geometry::LayoutObject& o) {
  if (o.size) return 0.5 * o.size->head<2>();
  const Eigen::AlignedBox3f box = geometry::layout_object_mesh(o).bounds();
  return 0.5 * box.sizes().head<2>().cast<double>();
}

// The half extents of a rectangle's axis-aligned bounding box.
Eigen::Vector2d aabb_half(const Eigen::Vector2d& half, double yaw) {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  return {c * half.x() + s * half.y(), s * half.x() + c * half.y()};
}

}  // namespace

// The stage's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct DensityOptions {
  std::vector<int> objects;
  std::vector<double> spread;
  std::vector<std::string> categories;
  double clearance = 0;
  double near = 0;
  int tries = 0;
};

const ParamBindings<DensityOptions>& density_params() {
  using O = DensityOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(&O::objects,
                ParamSpec::list("objects", ParamType::Int)
                    .def(ValueList{5, 12})
                    .range(1, 1000)
                    .describe("[min, max] objects in the layout (drawn uniformly per sample); a scene "
                              "that cannot reach min is rejected"))
          .bind(&O::spread,
                ParamSpec::list("spread", ParamType::Double)
                    .def(ValueList{1.0, 1.0})
                    .range(0.05, 4)
                    .describe("[min, max] factor on the table objects' positions about the table centre "
                              "(drawn per sample): < 1 packs them, > 1 spreads them"))
          .bind(&O::categories,
                ParamSpec::list("categories", ParamType::String)
                    .def(ValueList{})
                    .describe("categories of added objects; empty: the categories of the scene"))
          .bind(&O::clearance,
                ParamSpec::real("clearance")
                    .def(0.01)
                    .range(-0.05, 0.5)
                    .describe("least gap between an added object's footprint and the others (m); "
                              "negative: overlaps up to that depth, for the refiner to resolve"))
          .bind(&O::near, ParamSpec::real("near").def(0.0).range(0, 4).describe(
                              "added objects go within about this distance of a random table object (m); 0: "
                              "anywhere on the table"))
          .bind(&O::tries, ParamSpec::integer("tries").def(200).range(1, 100000).describe(
                               "random spots tried per added object"));
  return bindings;
}

class DensityAugmenter final : public datagen::SceneTransform {
 public:
  explicit DensityAugmenter(const StageConfig& config)
      : DensityAugmenter(config, density_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return density_params().declare(
        describe_kind(datagen::kinds::kAugmenter, "density", "1.0.0",
                      "object count and packing: removes or adds objects to a drawn count, scales "
                      "positions about the table centre"));
  }

  datagen::GeneratedScene transform(const datagen::GenerationJob& job, datagen::GeneratedScene scene,
                                    RunContext& ctx) override {
    Rng rng(job.stream(datagen::salt_of(id_)));
    geometry::Layout& layout = scene.layout;
    const int wanted =
        count_.first +
        static_cast<int>(rng.below(static_cast<std::uint64_t>(count_.second - count_.first + 1)));
    const double spread = rng.uniform(spread_.first, spread_.second);
    const int before = static_cast<int>(layout.objects.size());

    std::vector<std::string> pool = categories_;
    if (pool.empty()) {
      std::set<std::string> seen;
      for (const geometry::LayoutObject& o : layout.objects)
        if (geometry::is_procedural_category(o.category)) seen.insert(o.category);
      pool.assign(seen.begin(), seen.end());
    }

    // 1. Removal: random objects that nothing rests on.
    nlohmann::json removed = nlohmann::json::array();
    while (static_cast<int>(layout.objects.size()) > wanted) {
      std::set<int> supports;
      for (const geometry::LayoutObject& o : layout.objects)
        if (o.on != 0) supports.insert(o.on);
      std::vector<std::size_t> free;
      for (std::size_t k = 0; k < layout.objects.size(); ++k)
        if (supports.count(layout.objects[k].id) == 0) free.push_back(k);
      const std::size_t k = free[rng.below(free.size())];
      removed.push_back({{"id", layout.objects[k].id}, {"category", layout.objects[k].category}});
      layout.objects.erase(layout.objects.begin() + static_cast<std::ptrdiff_t>(k));
    }

    // Footprints, by object index.
    std::vector<Eigen::Vector2d> half(layout.objects.size());
    for (std::size_t k = 0; k < layout.objects.size(); ++k) half[k] = footprint_half(layout.objects[k]);
    const Eigen::Vector2d limit = 0.5 * layout.support_size;

    // 2. Spread: each table object with what rests on it, as one unit.
    int clamped = 0;
    for (std::size_t b = 0; b < layout.objects.size(); ++b) {
      geometry::LayoutObject& base = layout.objects[b];
      if (base.on != 0) continue;
      std::vector<std::size_t> unit{b};
      for (std::size_t k = 0; k < layout.objects.size(); ++k)
        if (layout.objects[k].on == base.id) unit.push_back(k);
      Eigen::Vector2d delta = (spread - 1.0) * base.position;
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
      for (std::size_t k : unit) {
        const Eigen::Vector2d h = aabb_half(half[k], layout.objects[k].yaw);
        const Eigen::Vector2d p = layout.objects[k].position + delta;
        lo = lo.cwiseMin(p - h);
        hi = hi.cwiseMax(p + h);
      }
      Eigen::Vector2d shift = Eigen::Vector2d::Zero();
      for (int a = 0; a < 2; ++a) {
        if (hi[a] - lo[a] > 2 * limit[a])
          shift[a] = -0.5 * (lo[a] + hi[a]);  // wider than the table: centred
        else if (lo[a] < -limit[a])
          shift[a] = -limit[a] - lo[a];
        else if (hi[a] > limit[a])
          shift[a] = limit[a] - hi[a];
      }
      if (shift.squaredNorm() > 0) ++clamped;
      delta += shift;
      for (std::size_t k : unit) layout.objects[k].position += delta;
    }

    // 3. Addition at random free spots.
    std::vector<datagen::RectCorners> placed;
    for (std::size_t k = 0; k < layout.objects.size(); ++k)
      placed.push_back(datagen::rect_corners(layout.objects[k].position, half[k], layout.objects[k].yaw));
    std::vector<std::size_t> bases;  // table objects of the scene before the additions
    for (std::size_t k = 0; k < layout.objects.size(); ++k)
      if (layout.objects[k].on == 0) bases.push_back(k);
    int next_id = layout.support_id;
    for (const geometry::LayoutObject& o : layout.objects) next_id = std::max(next_id, o.id);
    ++next_id;
    nlohmann::json added = nlohmann::json::array();
    bool full = false;
    while (static_cast<int>(layout.objects.size()) < wanted && !pool.empty() && next_id <= 65534) {
      ctx.check();
      bool done = false;
      for (int t = 0; t < tries_ && !done; ++t) {
        geometry::LayoutObject o;
        o.category = pool[rng.below(pool.size())];
        const geometry::SizeRange range = datagen::mutation_size_range(table_, o.category);
        Eigen::Vector3d size;
        for (int a = 0; a < 3; ++a) size[a] = rng.uniform(range.min[a], range.max[a]);
        o.yaw = rng.uniform(-kPi, kPi);
        const Eigen::Vector2d h = 0.5 * size.head<2>();
        const Eigen::Vector2d box = aabb_half(h, o.yaw);
        const double x = rng.uniform(-1.0, 1.0), y = rng.uniform(-1.0, 1.0);
        if (box.x() > limit.x() || box.y() > limit.y()) continue;
        if (near_ > 0 && !bases.empty()) {
          // Around a table object: its box grown by the new one's and `near`.
          const std::size_t k = bases[rng.below(bases.size())];
          const Eigen::Vector2d reach =
              aabb_half(half[k], layout.objects[k].yaw) + box + Eigen::Vector2d::Constant(near_);
          o.position = layout.objects[k].position + Eigen::Vector2d(x * reach.x(), y * reach.y());
          if (std::abs(o.position.x()) + box.x() > limit.x() ||
              std::abs(o.position.y()) + box.y() > limit.y())
            continue;
        } else {
          o.position = {x * (limit.x() - box.x()), y * (limit.y() - box.y())};
        }
        const datagen::RectCorners f = datagen::rect_corners(o.position, h, o.yaw);
        bool free = true;
        for (const datagen::RectCorners& other : placed)
          free = free && !datagen::rects_overlap(f, other, clearance_);
        if (!free) continue;
        o.id = next_id++;
        o.size = size;
        o.seed = rng.below(1000);
        placed.push_back(f);
        added.push_back({{"id", o.id}, {"category", o.category}});
        layout.objects.push_back(std::move(o));
        done = true;
      }
      if (!done) {
        full = true;  // no free spot in `tries` draws: later objects would mostly fail too
        break;
      }
    }
    scene.history.push_back({{"stage", id_},
                             {"plugin", "density"},
                             {"wanted", wanted},
                             {"spread", spread},
                             {"clamped", clamped},
                             {"removed", removed},
                             {"added", added},
                             {"table_full", full},
                             {"objects_before", before},
                             {"objects", layout.objects.size()}});
    if (static_cast<int>(layout.objects.size()) < count_.first)
      throw InfeasibleError("too_few_objects",
                            id_ + ": only " + std::to_string(layout.objects.size()) + " objects fit on the " +
                                std::to_string(layout.support_size.x()) + " x " +
                                std::to_string(layout.support_size.y()) + " m table (objects min " +
                                std::to_string(count_.first) + ", " + std::to_string(tries_) +
                                " tries per object, clearance " + std::to_string(clearance_) + " m)");
    return scene;
  }

 private:
  DensityAugmenter(const StageConfig& config, DensityOptions o)
      : id_(config.id),
        table_(geometry::CategoryTable::load(geometry::CategoryTable::default_file())),
        spread_(datagen::min_max(config, "spread", o.spread)),
        categories_(std::move(o.categories)),
        clearance_(o.clearance),
        near_(o.near),
        tries_(o.tries) {
    const std::string where = "stage '" + config.id + "' (" + config.plugin + "): ";
    if (o.objects.size() != 2 || o.objects[0] > o.objects[1] || o.objects[0] < 1)
      throw InputError(where + "'objects' must be [min, max] with 1 <= min <= max");
    count_ = {o.objects[0], o.objects[1]};
    if (!(spread_.first > 0)) throw InputError(where + "'spread' must be [min, max] with 0 < min <= max");
    for (const std::string& c : categories_) {
      if (table_.find(c) == nullptr)
        throw InputError(where + "'categories': unknown category '" + c + "' (not in " +
                         geometry::CategoryTable::default_file().filename().string() + ")");
      if (!geometry::is_procedural_category(c))
        throw InputError(where + "'categories': '" + c + "' has no procedural mesh");
    }
    std::sort(categories_.begin(), categories_.end());
    categories_.erase(std::unique(categories_.begin(), categories_.end()), categories_.end());
  }

  std::string id_;
  geometry::CategoryTable table_;
  std::pair<double, double> spread_;
  std::vector<std::string> categories_;
  std::pair<int, int> count_;
  double clearance_;
  double near_;
  int tries_;
};

}  // namespace gopla::plugins::density

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::density::DensityAugmenter>();
}
