// ParamBindings: a plugin parameter declared once, bound to an options field
// -- the descriptor shows the declaration, the constructor reads through it.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>

#include "gopla/kernel/param_binding.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla/stages/detector.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

using gopla::ParamBindings;
using gopla::Params;
using gopla::ParamSpec;
using gopla::ParamType;
using gopla::Value;
using gopla::ValueList;

struct Options {
  bool flag = false;
  int count = 0;
  double ratio = 0;
  float scale = 0;
  std::string mode;
  std::filesystem::path model;
  std::optional<std::filesystem::path> extra;
  std::vector<int> sizes;
  std::vector<double> weights;
  std::vector<std::string> names;
};

const ParamBindings<Options>& bindings() {
  static const auto b =
      ParamBindings<Options>()
          .bind(&Options::flag, ParamSpec::boolean("flag").def(true).describe("a switch"))
          .bind(&Options::count, ParamSpec::integer("count").def(3).range(0, 100).describe("how many"))
          .bind(&Options::ratio, ParamSpec::real("ratio").def(0.5).range(0.0, 1.0).describe("a fraction"))
          .bind(&Options::scale, ParamSpec::real("scale").def(2.0).describe("a float"))
          .bind(&Options::mode,
                ParamSpec::enumeration("mode", {"fast", "accurate"}).def("fast").describe("speed"))
          .bind(&Options::model, ParamSpec::path("model").def("m.pt").describe("a file"))
          .bind(&Options::extra, ParamSpec::path("extra").describe("optional, no default"))
          .bind(&Options::sizes,
                ParamSpec::list("sizes", ParamType::Int).def(ValueList{1, 2}).describe("ints"))
          .bind(&Options::weights,
                ParamSpec::list("weights", ParamType::Double).def(ValueList{1.0}).describe("doubles"))
          .bind(&Options::names,
                ParamSpec::list("names", ParamType::String).def(ValueList{}).describe("strings"));
  return b;
}

TEST(ParamBindings, DeclaresEveryParameterInOrder) {
  const gopla::PluginDescriptor d =
      bindings().declare(gopla::describe_plugin("detector", "x", "1.0.0", "doc"));
  ASSERT_EQ(d.params.size(), 10u);
  EXPECT_EQ(d.params[0].name, "flag");
  EXPECT_EQ(d.params[4].name, "mode");
  EXPECT_EQ(d.params[4].choices, (std::vector<std::string>{"fast", "accurate"}));
  EXPECT_EQ(d.params[9].name, "names");
  EXPECT_EQ(d.params[1].max, 100.0);
}

TEST(ParamBindings, ReadsEveryFieldFromItsValue) {
  Params p;
  p.set("flag", false);
  p.set("count", 7);
  p.set("ratio", 0.25);
  p.set("scale", 1.5);
  p.set("mode", "accurate");
  p.set("model", "/models/m.pt");
  p.set("sizes", ValueList{4, 5, 6});
  p.set("weights", ValueList{0.5, 1.5});
  p.set("names", ValueList{"a", "b"});
  const Options o = bindings().read(p);
  EXPECT_FALSE(o.flag);
  EXPECT_EQ(o.count, 7);
  EXPECT_DOUBLE_EQ(o.ratio, 0.25);
  EXPECT_FLOAT_EQ(o.scale, 1.5F);
  EXPECT_EQ(o.mode, "accurate");
  EXPECT_EQ(o.model, "/models/m.pt");
  EXPECT_FALSE(o.extra.has_value());  // optional, unset
  EXPECT_EQ(o.sizes, (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(o.weights, (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(o.names, (std::vector<std::string>{"a", "b"}));
  p.set("extra", "/x");
  EXPECT_EQ(bindings().read(p).extra, std::filesystem::path("/x"));
}

TEST(ParamBindings, AFieldOfAnotherTypeIsRefusedNamingTheParameter) {
  try {
    (void)ParamBindings<Options>().bind(&Options::count, ParamSpec::real("count").def(1.0));
    FAIL() << "an int field took a double parameter";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'count'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)ParamBindings<Options>().bind(&Options::names, ParamSpec::list("names", ParamType::Int)),
               std::logic_error);
  EXPECT_THROW((void)ParamBindings<Options>().bind(&Options::mode, ParamSpec::boolean("mode")),
               std::logic_error);
}

TEST(ParamBindings, ANameBoundTwiceIsRefused) {
  EXPECT_THROW((void)ParamBindings<Options>()
                   .bind(&Options::count, ParamSpec::integer("count"))
                   .bind(&Options::ratio, ParamSpec::real("count")),
               std::logic_error);
}

// Through a pipeline: the YAML's values and the declared defaults reach the options.
class Bound final : public gopla::Detector {
 public:
  explicit Bound(const gopla::StageConfig& config) : options_(bindings().read(config.params)) {
    last = options_;
  }
  static gopla::PluginDescriptor describe() {
    return bindings().declare(Detector::describe_kind("bound", "1.0.0", "options through bindings"));
  }
  gopla::Detections detect(const gopla::DetectorInputs& /*in*/, gopla::RunContext& /*ctx*/) override {
    return {};
  }
  static inline Options last;

 private:
  Options options_;
};

TEST(ParamBindings, APipelineStageGetsItsYamlValuesAndTheDefaults) {
  gopla::Registry registry = fixture_registry();
  registry.add_type<Bound>();
  const std::string text =
      "gopla: 1\nstages:\n  - { id: d, kind: detector, plugin: bound, params: { count: 9, sizes: [3] } }\n";
  EXPECT_TRUE(Clean(gopla::Pipeline::validate_string(registry, text, "p.yaml")));
  (void)gopla::Pipeline::load_string(registry, text, "p.yaml");
  EXPECT_EQ(Bound::last.count, 9);
  EXPECT_EQ(Bound::last.sizes, (std::vector<int>{3}));
  EXPECT_TRUE(Bound::last.flag);  // the declared default
  EXPECT_EQ(Bound::last.mode, "fast");
  EXPECT_FALSE(Bound::last.extra.has_value());
}

}  // namespace
}  // namespace gopla_test

namespace gopla_test {
namespace {

struct Inner {
  int keep = 0;
  bool strict = false;
};
struct Outer {
  Inner check;
  std::uint64_t seed = 0;
};

TEST(ParamBindings, ConvertingSettersAndSharedGroups) {
  const auto group =
      ParamBindings<Inner>()
          .bind(&Inner::keep, ParamSpec::integer("keep").def(10))
          .bind_with<std::string>(ParamSpec::enumeration("mode", {"lax", "strict"}).def("lax"),
                                  [](Inner& o, const std::string& v) { o.strict = v == "strict"; });
  const auto outer = ParamBindings<Outer>()
                         .include(&Outer::check, group)
                         .bind_with<int>(ParamSpec::integer("seed").def(0),
                                         [](Outer& o, int v) { o.seed = static_cast<std::uint64_t>(v); });
  ASSERT_EQ(outer.specs().size(), 3u);
  EXPECT_EQ(outer.specs()[1].name, "mode");
  Params p;
  p.set("keep", 4);
  p.set("mode", "strict");
  p.set("seed", 12);
  const Outer o = outer.read(p);
  EXPECT_EQ(o.check.keep, 4);
  EXPECT_TRUE(o.check.strict);
  EXPECT_EQ(o.seed, 12u);
  EXPECT_THROW((void)ParamBindings<Outer>().include(&Outer::check, group).include(&Outer::check, group),
               std::logic_error);
  EXPECT_THROW(
      (void)ParamBindings<Outer>().bind_with<double>(ParamSpec::integer("seed"), [](Outer&, double) {}),
      std::logic_error);
}

}  // namespace
}  // namespace gopla_test
