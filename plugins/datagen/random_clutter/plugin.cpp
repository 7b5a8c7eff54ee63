// Layout source `random_clutter` (the paper's ablation D2, ClutterGen-like):
// a table of random size with objects of random categories, sizes and yaws
// dropped at random places, each kept only when its footprint is on the
// table and `clearance` away from every other -- collision-free, but with
// none of the habits of a human arrangement. With `lying` > 0, boxes of the
// `lying_categories` rest on another face with that probability (a cereal
// box flat on the table, a book on its edge): their size's height is swapped
// with a side, which is all a box-shaped mesh needs. With `stack` > 0, an
// object rests on top of a box-shaped object already on the table
// (`stack_bases`: a book on a book, a tin on a cereal box lying flat) with
// that probability, its centre over the base's top, as objects are
// piled on real desks; one level, as the layout allows. `sizes: log_uniform`
// draws each side uniformly on a log scale between the category's bounds,
// so that a box is as likely 5-10 cm as 20-40 cm: real products get rarer
// as they get larger, and a uniform draw makes most boxes large.
//
//   - id: source
//     kind: layout_source
//     plugin: random_clutter
//     params: { objects: [5, 12], support_x: [0.8, 1.6], support_y: [0.5, 0.9] }
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "gopla/datagen/mutation.hpp"
#include "gopla/datagen/rectangles.hpp"
#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/stages.hpp"
#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/plugin.hpp"

namespace gopla::plugins::random_clutter {

// The stage's parameters, each declared once (gopla/kernel/param_binding.hpp).
struct RandomClutterOptions {
  std::vector<int> objects;
  std::vector<double> support_x, support_y;
  std::vector<std::string> categories;
  double clearance = 0;
  int tries = 0;
  double lying = 0;
  std::vector<std::string> lying_categories;
  double stack = 0;
  std::vector<std::string> stack_bases;
  std::string sizes;
};

const ParamBindings<RandomClutterOptions>& random_clutter_params() {
  using O = RandomClutterOptions;
  static const auto bindings =
      ParamBindings<O>()
          .bind(
              &O::objects,
              ParamSpec::list("objects", ParamType::Int).def(ValueList{5, 12}).describe("[min, max] objects"))
          .bind(&O::support_x, ParamSpec::list("support_x", ParamType::Double)
                                   .def(ValueList{0.8, 1.6})
                                   .describe("[min, max] table width (m)"))
          .bind(&O::support_y, ParamSpec::list("support_y", ParamType::Double)
                                   .def(ValueList{0.5, 0.9})
                                   .describe("[min, max] table depth (m)"))
          .bind(&O::categories, ParamSpec::list("categories", ParamType::String)
                                    .def(ValueList{})
                                    .describe("categories to draw from; empty: every procedural category"))
          .bind(&O::clearance, ParamSpec::real("clearance")
                                   .def(0.01)
                                   .range(0, 0.5)
                                   .describe("least gap between footprints (m)"))
          .bind(&O::tries,
                ParamSpec::integer("tries").def(50).range(1, 10000).describe("placement tries per object"))
          .bind(&O::lying, ParamSpec::real("lying").def(0.0).range(0, 1).describe(
                               "probability that an object of lying_categories rests on another face"))
          .bind(&O::lying_categories,
                ParamSpec::list("lying_categories", ParamType::String)
                    .def(ValueList{std::string("book"), std::string("box"), std::string("cereal box"),
                                   std::string("dvd box"), std::string("cd case"), std::string("tissue box")})
                    .describe("box-shaped categories that may lie on another face (`lying`)"))
          .bind(&O::stack,
                ParamSpec::real("stack").def(0.0).range(0, 1).describe(
                    "probability that an object rests on top of a stack_bases object instead of the table"))
          .bind(&O::stack_bases,
                ParamSpec::list("stack_bases", ParamType::String)
                    .def(ValueList{std::string("book"), std::string("box"), std::string("cereal box"),
                                   std::string("dvd box"), std::string("cd case"), std::string("tissue box"),
                                   std::string("notebook")})
                    .describe("box-shaped categories whose top may carry another object (`stack`)"))
          .bind(&O::sizes,
                ParamSpec::enumeration("sizes", {"uniform", "log_uniform"})
                    .def(std::string("uniform"))
                    .describe("how each side is drawn between the category's size_min and "
                              "size_max: uniformly, or uniformly on a log scale (small more often)"));
  return bindings;
}

class RandomClutterSource final : public datagen::LayoutSource {
 public:
  explicit RandomClutterSource(const StageConfig& config)
      : RandomClutterSource(config, random_clutter_params().read(config.params)) {}

  static PluginDescriptor describe() {
    return random_clutter_params().declare(describe_kind(
        "random_clutter", "1.0.0", "random collision-free clutter, no semantics (ablation D2)"));
  }

  datagen::GeneratedScene generate(const datagen::GenerationJob& job, RunContext& /*ctx*/) override {
    Rng rng(job.stream(datagen::salt_of(id_)));
    datagen::GeneratedScene scene;
    geometry::Layout& layout = scene.layout;
    layout.source = "random_clutter";
    layout.support_size = {rng.uniform(support_x_.first, support_x_.second),
                           rng.uniform(support_y_.first, support_y_.second)};
    const int wanted =
        count_.first +
        static_cast<int>(rng.below(static_cast<std::uint64_t>(count_.second - count_.first + 1)));
    std::vector<datagen::RectCorners> placed;
    for (int k = 0; k < wanted; ++k) {
      geometry::LayoutObject o;
      o.id = k + 2;  // 1 is the table
      o.category = categories_[rng.below(categories_.size())];
      const geometry::SizeRange range = datagen::mutation_size_range(table_, o.category);
      Eigen::Vector3d size;
      for (int a = 0; a < 3; ++a)
        size[a] = log_sizes_ && range.min[a] > 0
                      ? std::exp(rng.uniform(std::log(range.min[a]), std::log(range.max[a])))
                      : rng.uniform(range.min[a], range.max[a]);
      if (lying_ > 0 && std::find(lying_categories_.begin(), lying_categories_.end(), o.category) !=
                            lying_categories_.end()) {
        // Drawn for every such object, so that `lying` does not shift the other draws.
        const double draw = rng.uniform(0.0, 1.0);
        const int side = rng.uniform(0.0, 1.0) < 0.5 ? 0 : 1;
        if (draw < lying_) std::swap(size[side], size[2]);
      }
      o.size = size;
      o.seed = rng.below(1000);
      const Eigen::Vector2d half = 0.5 * size.head<2>();
      // Drawn only when stacking is asked for, so that layouts without it keep their draws.
      if (stack_ > 0 && rng.uniform(0.0, 1.0) < stack_ && place_on_a_base(layout, o, half, rng)) {
        layout.objects.push_back(o);
        continue;
      }
      for (int t = 0; t < tries_; ++t) {
        const double yaw = rng.uniform(-3.14159265358979323846, 3.14159265358979323846);
        const Eigen::Vector2d limit = 0.5 * layout.support_size;
        const Eigen::Vector2d c(rng.uniform(-limit.x(), limit.x()), rng.uniform(-limit.y(), limit.y()));
        const datagen::RectCorners f = datagen::rect_corners(c, half, yaw);
        bool ok = true;
        for (const auto& p : f) ok = ok && std::abs(p.x()) <= limit.x() && std::abs(p.y()) <= limit.y();
        for (const datagen::RectCorners& other : placed)
          ok = ok && !datagen::rects_overlap(f, other, clearance_);
        if (!ok) continue;
        o.position = c;
        o.yaw = yaw;
        placed.push_back(f);
        layout.objects.push_back(o);
        break;
      }
    }
    layout.support_id = 1;
    scene.history.push_back({{"stage", id_},
                             {"plugin", "random_clutter"},
                             {"support", {layout.support_size.x(), layout.support_size.y()}},
                             {"wanted", wanted},
                             {"objects", layout.objects.size()}});
    return scene;
  }

 private:
  RandomClutterSource(const StageConfig& config, RandomClutterOptions o)
      : id_(config.id),
        table_(geometry::CategoryTable::load(geometry::CategoryTable::default_file())),
        support_x_(datagen::min_max(config, "support_x", o.support_x)),
        support_y_(datagen::min_max(config, "support_y", o.support_y)),
        categories_(std::move(o.categories)),
        clearance_(o.clearance),
        tries_(o.tries),
        lying_(o.lying),
        lying_categories_(std::move(o.lying_categories)),
        stack_(o.stack),
        stack_bases_(std::move(o.stack_bases)),
        log_sizes_(o.sizes == "log_uniform") {
    if (o.objects.size() != 2 || o.objects[0] > o.objects[1] || o.objects[0] < 1)
      throw InputError("random_clutter: 'objects' must be [min, max] with 1 <= min <= max");
    count_ = {o.objects[0], o.objects[1]};
    if (categories_.empty()) categories_ = table_.names();
    for (const std::string& c : categories_)
      if (table_.find(c) == nullptr) throw InputError("random_clutter: unknown category '" + c + "'");
    std::erase_if(categories_, [](const std::string& c) { return !geometry::is_procedural_category(c); });
    if (categories_.empty()) throw InputError("random_clutter: none of the categories has a procedural mesh");
  }

  // Puts `o` on top of a random stack_bases object of the table, its centre
  // over the base's top (1 cm in, so it does not tip) and its footprint
  // `clearance` away from every other object. False when no base takes it in
  // `tries` draws.
  bool place_on_a_base(const geometry::Layout& layout, geometry::LayoutObject& o, const Eigen::Vector2d& half,
                       Rng& rng) const {
    std::vector<const geometry::LayoutObject*> bases;
    for (const geometry::LayoutObject& b : layout.objects)
      if (b.on == 0 && b.size &&
          std::find(stack_bases_.begin(), stack_bases_.end(), b.category) != stack_bases_.end())
        bases.push_back(&b);
    if (bases.empty()) return false;
    constexpr double kInset = 0.01;
    const double pi = 3.14159265358979323846;
    for (int t = 0; t < tries_; ++t) {
      const geometry::LayoutObject& base = *bases[rng.below(bases.size())];
      const Eigen::Vector2d top = 0.5 * base.size->head<2>() - Eigen::Vector2d::Constant(kInset);
      if (top.minCoeff() <= 0) continue;
      const double yaw = rng.uniform(-pi, pi);
      const Eigen::Vector2d local(rng.uniform(-top.x(), top.x()), rng.uniform(-top.y(), top.y()));
      const Eigen::Rotation2Dd to_world(base.yaw);
      const Eigen::Vector2d c = base.position + to_world * local;
      const datagen::RectCorners f = datagen::rect_corners(c, half, yaw);
      // It may overhang (a book on a smaller box), but not over a neighbour:
      // clear of every other object on the table and on this base.
      bool ok = true;
      for (const geometry::LayoutObject& other : layout.objects)
        if (ok && other.id != base.id && (other.on == 0 || other.on == base.id) && other.size)
          ok = !datagen::rects_overlap(
              f, datagen::rect_corners(other.position, 0.5 * other.size->head<2>(), other.yaw), clearance_);
      const Eigen::Vector2d limit = 0.5 * layout.support_size;
      for (const Eigen::Vector2d& p : f)
        ok = ok && std::abs(p.x()) <= limit.x() && std::abs(p.y()) <= limit.y();
      if (!ok) continue;
      o.position = c;
      o.yaw = yaw;
      o.on = base.id;
      return true;
    }
    return false;
  }

  std::string id_;
  geometry::CategoryTable table_;
  std::pair<double, double> support_x_, support_y_;
  std::vector<std::string> categories_;
  std::pair<int, int> count_;
  double clearance_;
  int tries_;
  double lying_;
  std::vector<std::string> lying_categories_;
  double stack_;
  std::vector<std::string> stack_bases_;
  bool log_sizes_ = false;
};

}  // namespace gopla::plugins::random_clutter

GOPLA_PLUGIN_LIBRARY(registrar) {
  registrar.add<gopla::plugins::random_clutter::RandomClutterSource>();
}
