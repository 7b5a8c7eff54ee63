// Parameters: typed getters, defaults as the validator fills them, rendering.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/kernel/param.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

using gopla::Params;
using gopla::ParamSpec;
using gopla::ParamType;
using gopla::Value;
using gopla::ValueList;

Params sample() {
  return Params({{"flag", true},
                 {"count", 7},
                 {"ratio", 0.25},
                 {"label", "mug"},
                 {"model", "/models/a.bin"},
                 {"doubles", ValueList{1.5, 2}},
                 {"ints", ValueList{1, std::int64_t{2}}},
                 {"names", ValueList{"a", "b"}}});
}

TEST(Params, TypedGetters) {
  const Params p = sample();
  EXPECT_TRUE(p.get<bool>("flag"));
  EXPECT_EQ(p.get<int>("count"), 7);
  EXPECT_EQ(p.get<std::int64_t>("count"), 7);
  EXPECT_DOUBLE_EQ(p.get<double>("ratio"), 0.25);
  EXPECT_FLOAT_EQ(p.get<float>("ratio"), 0.25f);
  EXPECT_DOUBLE_EQ(p.get<double>("count"), 7.0);  // an int widens to double
  EXPECT_EQ(p.get<std::string>("label"), "mug");
  EXPECT_EQ(p.get<std::filesystem::path>("model"), std::filesystem::path("/models/a.bin"));
  EXPECT_EQ(p.get<std::vector<double>>("doubles"), (std::vector<double>{1.5, 2.0}));
  EXPECT_EQ(p.get<std::vector<std::int64_t>>("ints"), (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(p.get<std::vector<std::string>>("names"), (std::vector<std::string>{"a", "b"}));
}

TEST(Params, WrongTypeThrowsNamingTheParameter) {
  const Params p = sample();
  try {
    (void)p.get<int>("label");
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(),
                 "parameter 'label' is read as an int but holds a string (value mug): the plugin's get<T>() "
                 "and its declaration disagree");
  }
  EXPECT_THROW((void)p.get<bool>("count"), gopla::Error);
  EXPECT_THROW((void)p.get<double>("label"), gopla::Error);
  EXPECT_THROW((void)p.get<std::string>("count"), gopla::Error);
  EXPECT_THROW((void)p.get<std::vector<double>>("names"), gopla::Error);
  EXPECT_THROW((void)p.get<std::vector<std::int64_t>>("doubles"), gopla::Error);
  EXPECT_THROW((void)p.get<std::vector<std::string>>("label"), gopla::Error);
}

TEST(Params, UnsetParameter) {
  const Params p = sample();
  EXPECT_FALSE(p.has("absent"));
  EXPECT_TRUE(p.has("flag"));
  try {
    (void)p.get<int>("absent");
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'absent' has no value"), std::string::npos) << e.what();
  }
  EXPECT_EQ(p.get_or<int>("absent", 5), 5);
  EXPECT_EQ(p.get_or<int>("count", 5), 7);
  EXPECT_EQ(p.get_or<std::string>("absent", "x"), "x");
}

TEST(Params, SetReplaces) {
  Params p;
  p.set("n", 1);
  p.set("n", 2);
  EXPECT_EQ(p.get<int>("n"), 2);
  EXPECT_EQ(p.all().size(), 1u);
}

TEST(Params, ValueRendering) {
  EXPECT_EQ(Value(true).str(), "true");
  EXPECT_EQ(Value(3).str(), "3");
  EXPECT_EQ(Value(500.0).str(), "500.0");  // stays recognisable as a double
  EXPECT_EQ(Value(0.5).str(), "0.5");
  EXPECT_EQ(Value("abc").str(), "abc");
  EXPECT_EQ(Value(ValueList{1, 2.5, "x"}).str(), "[1, 2.5, x]");
  EXPECT_EQ(Value(ValueList{}).str(), "[]");
  EXPECT_EQ(Value(1), Value(std::int64_t{1}));
  EXPECT_NE(Value(1), Value(1.0));
}

TEST(Params, TypeText) {
  EXPECT_EQ(ParamSpec::integer("n").range(1, 10).type_text(), "int in [1, 10]");
  EXPECT_EQ(ParamSpec::real("x").range(0, 1).type_text(), "double in [0.0, 1.0]");
  EXPECT_EQ(ParamSpec::real("w").at_least(0).type_text(), "double >= 0.0");
  EXPECT_EQ(ParamSpec::boolean("b").type_text(), "bool");
  EXPECT_EQ(ParamSpec::path("p").type_text(), "path");
  EXPECT_EQ(ParamSpec::enumeration("e", {"a", "b"}).type_text(), "one of {a, b}");
  EXPECT_EQ(ParamSpec::list("l", ParamType::Int).range(0, 5).type_text(), "list of int in [0, 5]");
  EXPECT_EQ(ParamSpec::list("s", ParamType::String).type_text(), "list of string");
  ParamSpec upper = ParamSpec::integer("u");
  upper.max = 9;
  EXPECT_EQ(upper.type_text(), "int <= 9");
}

TEST(Params, ParamTypeNames) {
  EXPECT_STREQ(gopla::to_string(ParamType::Bool), "bool");
  EXPECT_STREQ(gopla::to_string(ParamType::Int), "int");
  EXPECT_STREQ(gopla::to_string(ParamType::Double), "double");
  EXPECT_STREQ(gopla::to_string(ParamType::String), "string");
  EXPECT_STREQ(gopla::to_string(ParamType::Path), "path");
  EXPECT_STREQ(gopla::to_string(ParamType::Enum), "enum");
  EXPECT_STREQ(gopla::to_string(ParamType::List), "list");
}

TEST(Params, SpecBuilders) {
  const ParamSpec s = ParamSpec::integer("hypotheses").def(80).range(1, 10000).describe("poses");
  EXPECT_EQ(s.name, "hypotheses");
  EXPECT_EQ(s.type, ParamType::Int);
  EXPECT_EQ(*s.default_value, Value(80));
  EXPECT_EQ(*s.min, 1);
  EXPECT_EQ(*s.max, 10000);
  EXPECT_EQ(s.doc, "poses");
  EXPECT_FALSE(s.required);
  EXPECT_TRUE(ParamSpec::string("x").mandatory().required);
  EXPECT_EQ(ParamSpec::list("l", ParamType::Double).element, ParamType::Double);
}

// What a stage receives: YAML values typed, defaults filled, optional ones absent.
TEST(Params, ValidatorFillsDefaultsAndTypes) {
  const gopla::Registry registry = fixture_registry();
  const auto stages = gopla::Pipeline::load_string(registry, yaml(R"(
gopla: 1
stages:
  - id: t
    kind: detector
    plugin: typed
    params:
      seed: 4
      flag: TRUE
      ratio: 1
      weights: [0, 2.5, 10]
      names: [a, "2"]
      mode: accurate
      model: /abs/model.bin
)"))
                          .stages();
  const gopla::Params& p = stages.at(0).params;
  EXPECT_EQ(p.get<int>("seed"), 4);
  EXPECT_TRUE(p.get<bool>("flag"));
  EXPECT_DOUBLE_EQ(p.get<double>("ratio"), 1.0);
  EXPECT_TRUE(std::holds_alternative<double>(p.value("ratio").data));  // an int written for a double
  EXPECT_EQ(p.get<std::vector<double>>("weights"), (std::vector<double>{0, 2.5, 10}));
  EXPECT_EQ(p.get<std::vector<std::string>>("names"), (std::vector<std::string>{"a", "2"}));
  EXPECT_EQ(p.get<std::string>("mode"), "accurate");
  EXPECT_EQ(p.get<std::filesystem::path>("model"), std::filesystem::path("/abs/model.bin"));
  // Defaults.
  EXPECT_EQ(p.get<int>("count"), 3);
  EXPECT_EQ(p.get<std::string>("label"), "mug");
  EXPECT_EQ(p.get<std::vector<std::int64_t>>("sizes"), (std::vector<std::int64_t>{1, 2}));
  // Optional without a default: no value at all, not an empty one.
  const auto without = gopla::Pipeline::load_string(
      registry, "gopla: 1\nstages:\n  - { id: t, kind: detector, plugin: typed, params: { seed: 0 } }\n");
  EXPECT_FALSE(without.stages().at(0).params.has("model"));
  EXPECT_FALSE(without.stages().at(0).params.has("names"));
}

TEST(Params, RelativePathResolvesAgainstTheYamlFolder) {
  TempDir dir;
  const gopla::Registry registry = fixture_registry();
  const auto file =
      dir.write("nested/p.yaml",
                "gopla: 1\nstages:\n  - { id: t, kind: detector, plugin: typed, params: { seed: 0, model: "
                "../m/x.bin } }\n");
  const auto stages = gopla::Pipeline::load_file(registry, file).stages();
  EXPECT_EQ(stages.at(0).params.get<std::filesystem::path>("model"),
            (dir.path() / "m" / "x.bin").lexically_normal());
}

}  // namespace
}  // namespace gopla_test
