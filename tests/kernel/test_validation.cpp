// Every validation error of pipeline YAML, from inline strings: the message
// and the exact FILE:LINE:COL it is reported at.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "gopla/kernel/pipeline.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/pipelines.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

using gopla::Diagnostics;
using gopla::Pipeline;

class Validation : public testing::Test {
 protected:
  Diagnostics validate(const std::string& text) {
    return Pipeline::validate_string(registry_, text, "p.yaml");
  }

  gopla::Registry registry_ = fixture_registry();
};

TEST_F(Validation, BasePipelineIsClean) {
  EXPECT_TRUE(Clean(validate(kBasePipeline)));
}

TEST_F(Validation, MalformedYaml) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: [detector
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:5:1", "invalid YAML: end of sequence flow not found"));
}

TEST_F(Validation, MalformedYamlBadIndentation) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
   plugin: boxes
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:5:4", "invalid YAML: end of sequence not found"));
}

TEST_F(Validation, NotAMap) {
  EXPECT_TRUE(OnlyError(validate("- just\n- a list\n"), "p.yaml:1:1", "a pipeline must be a YAML map"));
}

TEST_F(Validation, EmptyDocument) {
  const auto d = validate("");
  EXPECT_TRUE(HasError(d, "p.yaml:1:1", "a pipeline must be a YAML map"));
}

TEST_F(Validation, MissingVersion) {
  const auto d = validate(yaml(R"(
name: x
stages:
  - { id: detect, kind: detector, plugin: boxes }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:1:1", "missing 'gopla: 1'"));
}

TEST_F(Validation, UnsupportedVersion) {
  const auto d = validate(yaml(R"(
gopla: 2
stages:
  - { id: detect, kind: detector, plugin: boxes }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:1:8", "unsupported format version 2; this gopla reads version 1"));
}

TEST_F(Validation, VersionNotAnInteger) {
  const auto d = validate(yaml(R"(
gopla: one
stages:
  - { id: detect, kind: detector, plugin: boxes }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:1:8", "'gopla' must be the integer format version 1"));
}

TEST_F(Validation, UnknownTopLevelField) {
  const auto d = validate(yaml(R"(
gopla: 1
author: me
stages:
  - { id: detect, kind: detector, plugin: boxes }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:2:1",
                        "unknown field 'author' in a pipeline (expected one of: description, "
                        "extends, gopla, name, sources, stages)"));
}

// Issue 21, B12: a file that is not a pipeline at all (a password file) is
// one error that does not quote its content back.
TEST_F(Validation, AFileThatIsNoPipelineIsNotEchoed) {
  const auto d = validate("root:$y$j9T$secret:19000:0:99999:7:::\ndaemon:*:19000:0:99999:7:::\n");
  EXPECT_TRUE(OnlyError(d, "p.yaml:1:1",
                        "not a gopla pipeline: none of its 2 top-level fields is gopla, name, description, "
                        "sources, extends or stages"));
  EXPECT_EQ(d.str().find("secret"), std::string::npos) << d.str();
}

// An unknown field is quoted short and without control bytes.
TEST_F(Validation, UnknownFieldsAreQuotedShort) {
  const auto d = validate(yaml(R"(
gopla: 1
"a very long field name that goes on and on and on\u0007": 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:2:1",
                        "unknown field 'a very long field name that goes on and ...' in a pipeline (expected "
                        "one of: description, extends, gopla, name, sources, stages)"))
      << d.str();
}

TEST_F(Validation, APipelineLargerThanTheYamlLimitIsRefused) {
  ::setenv("GOPLA_MAX_YAML_BYTES", "64", 1);
  const auto d = validate(kBasePipeline);
  ::unsetenv("GOPLA_MAX_YAML_BYTES");
  ASSERT_EQ(d.error_count(), 1U) << d.str();
  EXPECT_NE(
      d.str().find("is more than the 64 bytes a YAML file may have (set GOPLA_MAX_YAML_BYTES to raise it)"),
      std::string::npos)
      << d.str();
}

TEST_F(Validation, MissingStages) {
  EXPECT_TRUE(OnlyError(validate("gopla: 1\nname: x\n"), "p.yaml:1:1", "needs a 'stages' list"));
}

TEST_F(Validation, StagesNotAList) {
  EXPECT_TRUE(
      HasError(validate("gopla: 1\nstages: {a: 1}\n"), "p.yaml:2:9", "'stages' must be a list of stages"));
}

TEST_F(Validation, EmptyStages) {
  EXPECT_TRUE(OnlyError(validate("gopla: 1\nstages: []\n"), "p.yaml:1:1", "the pipeline has no stages"));
}

TEST_F(Validation, DuplicateTopLevelKey) {
  const auto d = validate(yaml(R"(
gopla: 1
name: a
name: b
stages:
  - { id: detect, kind: detector, plugin: boxes }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:3:1", "'name' appears twice in a pipeline"));
}

TEST_F(Validation, UnknownStageField) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxes
    param: { count: 3 }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:6:5",
                        "unknown field 'param' in a stage (expected one of: costs, "
                        "id, inputs, kind, params, plugin, remove)"));
}

TEST_F(Validation, StageWithoutId) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - kind: detector
    plugin: boxes
)"));
  EXPECT_TRUE(HasError(d, "p.yaml:3:5", "a stage needs an 'id'"));
}

TEST_F(Validation, StageIdWithBadCharacters) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: "de tect", kind: detector, plugin: boxes }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:3:11", "stage id 'de tect' may use only letters, digits"));
}

TEST_F(Validation, StageIdRequestIsReserved) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: request, kind: detector, plugin: boxes }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:3:11", "stage id 'request' is reserved"));
}

TEST_F(Validation, MissingKind) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    plugin: boxes
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:3:5",
                        "stage 'detect': missing 'kind' (one of: detector, mapper, planner, translator)"));
}

TEST_F(Validation, UnknownKind) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detecter
    plugin: boxes
)"));
  EXPECT_TRUE(
      OnlyError(d, "p.yaml:4:11", "stage 'detect': unknown kind 'detecter'; did you mean 'detector'?"));
}

TEST_F(Validation, CostIsNotAStageKind) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: d
    kind: cost
    plugin: distance
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:4:11", "cost terms are not stages"));
}

TEST_F(Validation, MissingPlugin) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:3:5",
                        "stage 'detect': missing 'plugin' (registered detector plugins: boxes, "
                        "refine, spin, typed)"));
}

TEST_F(Validation, UnknownPluginListsRegisteredOnesAndSuggests) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxs
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:5:13",
                        "stage 'detect': unknown detector plugin 'boxs'; did you mean 'boxes'? "
                        "(registered detector plugins: boxes, refine, spin, typed)"));
}

TEST_F(Validation, UnknownPluginFarFromAnyHasNoSuggestion) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: plan
    kind: planner
    plugin: diffusion
)"));
  EXPECT_TRUE(
      OnlyError(d, "p.yaml:5:13", "unknown planner plugin 'diffusion' (registered planner plugins: grid)"));
  EXPECT_EQ(d.str().find("did you mean"), std::string::npos) << d.str();
}

TEST_F(Validation, PluginNameMustBeAString) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: [boxes]
)"));
  EXPECT_TRUE(HasError(d, "p.yaml:5:13", "'plugin' must be a non-empty string"));
}

TEST_F(Validation, UnknownParameterSuggestsAndLists) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxes
    params: { cuont: 3 }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:6:15",
                        "stage 'detect': plugin 'boxes' has no parameter 'cuont'; did you mean "
                        "'count'? (parameters: count, fail)"));
}

TEST_F(Validation, ParamsNotAMap) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxes
    params: [count, 3]
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:6:13", "'params' must be a map of parameter names to values"));
}

TEST_F(Validation, ParameterSetTwice) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxes
    params:
      count: 1
      count: 2
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:8:7", "parameter 'count' is set twice"));
}

TEST_F(Validation, MissingRequiredParameter) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: t
    kind: detector
    plugin: typed
    params: { flag: true }
)"));
  EXPECT_TRUE(
      OnlyError(d, "p.yaml:3:5", "stage 't': missing required parameter 'seed' (int >= 0: random seed)"));
}

// One `typed` stage with `seed` given and one more parameter line (line 7,
// value at column 9 + name length).
struct TypeCase {
  const char* name;
  const char* line;     // "NAME: VALUE"
  const char* where;    // expected LINE:COL
  const char* message;  // expected substring
};

void PrintTo(const TypeCase& c, std::ostream* out) {
  *out << c.line;
}

class ParamTypes : public testing::TestWithParam<TypeCase> {};

TEST_P(ParamTypes, WrongValueIsReportedAtTheValue) {
  const TypeCase& c = GetParam();
  const gopla::Registry registry = fixture_registry();
  const std::string text = yaml(R"(
gopla: 1
stages:
  - id: t
    kind: detector
    plugin: typed
    params:
      seed: 1
      )") + c.line + "\n";
  const auto d = Pipeline::validate_string(registry, text, "p.yaml");
  EXPECT_TRUE(OnlyError(d, std::string("p.yaml:") + c.where, c.message)) << text;
}

INSTANTIATE_TEST_SUITE_P(
    Validation, ParamTypes,
    testing::Values(
        TypeCase{"bool_number", "flag: 3", "8:13",
                 "stage 't': parameter 'flag' must be bool (expected true or false, got '3')"},
        TypeCase{"bool_quoted", "flag: \"true\"", "8:13", "parameter 'flag' must be bool"},
        TypeCase{"bool_yes", "flag: yes", "8:13", "parameter 'flag' must be bool"},
        TypeCase{"int_fraction", "count: 2.5", "8:14",
                 "parameter 'count' must be int in [0, 100] (expected an integer, got '2.5')"},
        TypeCase{"int_word", "count: ten", "8:14", "(expected an integer, got 'ten')"},
        TypeCase{"int_quoted", "count: '5'", "8:14", "(expected an integer, got '5')"},
        TypeCase{"int_empty", "count:", "8:7", "(expected an integer, got nothing)"},
        TypeCase{"double_word", "ratio: abc", "8:14",
                 "parameter 'ratio' must be double in [0.0, 1.0] (expected a number, got 'abc')"},
        TypeCase{"double_nan", "ratio: .nan", "8:14", "(expected a number, got '.nan')"},
        TypeCase{"string_list", "label: [a, b]", "8:14",
                 "parameter 'label' must be string (expected a string, got a list)"},
        TypeCase{"path_map", "model: { a: 1 }", "8:14",
                 "parameter 'model' must be path (expected a file path, got a map)"},
        TypeCase{"path_empty", "model: ''", "8:14", "(expected a file path, got '')"},
        TypeCase{"enum_unknown", "mode: slow", "8:13",
                 "parameter 'mode' must be one of {fast, accurate} (expected one of fast, "
                 "accurate, got 'slow')"},
        TypeCase{"list_scalar", "weights: 3", "8:16",
                 "parameter 'weights' must be list of double in [0.0, 10.0] (expected a list "
                 "like [a, b], got '3')"},
        TypeCase{"list_element_double", "weights: [1, x]", "8:20",
                 "element of 'weights' must be double (expected a number, got 'x')"},
        TypeCase{"list_element_int", "sizes: [1, 1.5]", "8:18",
                 "element of 'sizes' must be int (expected an integer, got '1.5')"},
        TypeCase{"list_element_string", "names: [a, [b]]", "8:18",
                 "element of 'names' must be string (expected a string, got a list)"},
        TypeCase{"int_above_range", "count: 101", "8:14",
                 "parameter 'count' = 101 is out of range: must be int in [0, 100]"},
        TypeCase{"double_below_range", "ratio: -0.1", "8:14",
                 "parameter 'ratio' = -0.1 is out of range: must be double in [0.0, 1.0]"},
        TypeCase{"double_infinite", "ratio: .inf", "8:14", "parameter 'ratio' = inf is out of range"},
        TypeCase{"list_element_range", "weights: [1, 11]", "8:20",
                 "element 11.0 of 'weights' is out of range: must be list of double in [0.0, 10.0]"}),
    [](const testing::TestParamInfo<TypeCase>& info) { return std::string(info.param.name); });

TEST_F(Validation, BelowAtLeast) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: t
    kind: detector
    plugin: typed
    params: { seed: -1 }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:6:21", "parameter 'seed' = -1 is out of range: must be int >= 0"));
}

// A key without a value has no position of its own: the error points at the key.
TEST_F(Validation, MissingValueIsReportedAtItsKey) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxes
    params:
      count:
      fail: never
  - id: other
    kind: detector
    plugin:
    params: { count: 1 }
)"));
  EXPECT_TRUE(HasError(d, "p.yaml:7:7",
                       "parameter 'count' must be int in [0, 100] (expected an "
                       "integer, got nothing)"));
  EXPECT_TRUE(HasError(d, "p.yaml:11:5", "'plugin' must be a non-empty string"));
}

TEST_F(Validation, DuplicateStageId) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxes
  - id: detect
    kind: detector
    plugin: spin
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:6:9", "duplicate stage id 'detect' (first defined at p.yaml:3:9)"));
}

TEST_F(Validation, InputFromMissingStage) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
  - id: translate
    kind: translator
    plugin: rules
    inputs: { detections: detetc }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:7:27",
                        "stage 'translate': input from 'detetc', which is not a stage; did you mean "
                        "'detect'? (stages: detect, translate, or 'request')"));
}

TEST_F(Validation, InputListFromMissingStage) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
  - id: translate
    kind: translator
    plugin: rules
    inputs: [detect, nowhere]
)"));
  EXPECT_TRUE(HasError(d, "p.yaml:7:22", "input from 'nowhere', which is not a stage"));
}

TEST_F(Validation, InputFromItself) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: a
    kind: detector
    plugin: refine
    inputs: { previous: a }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:6:25", "stage 'a': a stage cannot take its own output as input"));
}

TEST_F(Validation, UnknownInputPort) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
  - { id: translate, kind: translator, plugin: rules }
  - id: map
    kind: mapper
    plugin: field
    inputs: { plan: translate }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:8:21",
                        "stage 'map': plugin 'field' has no input port 'plan'; did you mean 'plans'? "
                        "(inputs: request, detections, plans)"));
}

TEST_F(Validation, IncompatiblePort) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
  - { id: translate, kind: translator, plugin: rules }
  - id: map
    kind: mapper
    plugin: field
    inputs: { plans: detect }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:8:22",
                        "stage 'map': incompatible port: input 'plans' expects gopla.Plans, but "
                        "stage 'detect' (detector boxes) produces detections: gopla.Detections"));
}

TEST_F(Validation, IncompatibleNamedProducerPort) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
  - id: translate
    kind: translator
    plugin: rules
    inputs: { detections: detect.plans }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:7:27",
                        "incompatible port: input 'detections' expects gopla.Detections, but stage "
                        "'detect' (detector boxes) produces detections: gopla.Detections"));
}

TEST_F(Validation, InputNotPartOfTheRequest) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: translate
    kind: translator
    plugin: rules
    inputs: { detections: request }
)"));
  EXPECT_TRUE(
      OnlyError(d, "p.yaml:6:27", "input 'detections' (gopla.Detections) is not part of the request"));
}

TEST_F(Validation, RequiredInputWithoutProducer) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: translate
    kind: translator
    plugin: rules
)"));
  EXPECT_TRUE(
      OnlyError(d, "p.yaml:3:5", "stage 'translate': input 'detections' (gopla.Detections) has no producer"));
}

TEST_F(Validation, Cycle) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: a
    kind: detector
    plugin: refine
    inputs: { previous: b }
  - id: b
    kind: detector
    plugin: refine
    inputs: { previous: a }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:3:5", "stage 'a': the inputs form a cycle: a <- b <- a"));
}

TEST_F(Validation, CycleOfThreeBehindAGoodStage) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: first, kind: detector, plugin: boxes }
  - { id: a, kind: detector, plugin: refine, inputs: { previous: c } }
  - { id: b, kind: detector, plugin: refine, inputs: { previous: a } }
  - { id: c, kind: detector, plugin: refine, inputs: { previous: b } }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:4:5", "the inputs form a cycle: a <- c <- b <- a"));
}

TEST_F(Validation, CostsUnderAPluginThatTakesNone) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxes
    costs:
      - { plugin: distance }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:7:9", "stage 'detect': plugin 'boxes' takes no cost terms"));
}

// A planner with one cost entry on line 8 (the map starts at column 9).
std::string planner_with_cost(const std::string& cost) {
  return yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
  - { id: translate, kind: translator, plugin: rules }
  - { id: map, kind: mapper, plugin: field }
  - id: plan
    kind: planner
    plugin: grid
    costs:
      )") +
         cost + "\n";
}

TEST_F(Validation, PlannerWithCostsIsClean) {
  EXPECT_TRUE(Clean(validate(planner_with_cost("- { plugin: distance, weight: 3, params: { scale: 2 } }"))));
}

TEST_F(Validation, UnknownCostPlugin) {
  const auto d = validate(planner_with_cost("- { plugin: distanse, weight: 1 }"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:10:19",
                        "stage 'plan' cost 'distanse': unknown cost plugin 'distanse'; did you mean "
                        "'distance'? (registered cost plugins: distance, yaw)"));
}

TEST_F(Validation, CostWithoutPlugin) {
  const auto d = validate(planner_with_cost("- { weight: 1 }"));
  EXPECT_TRUE(HasError(d, "p.yaml:10:9", "a cost term needs 'plugin'"));
}

TEST_F(Validation, CostNotAMap) {
  const auto d = validate(planner_with_cost("- distance"));
  EXPECT_TRUE(HasError(d, "p.yaml:10:9", "a cost term must be a map"));
}

TEST_F(Validation, UnknownCostField) {
  const auto d = validate(planner_with_cost("- { plugin: yaw, wieght: 1 }"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:10:24", "unknown field 'wieght' in a cost term"));
}

TEST_F(Validation, NegativeWeight) {
  const auto d = validate(planner_with_cost("- { plugin: distance, weight: -1 }"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:10:37",
                        "stage 'plan' cost 'distance': parameter 'weight' = -1.0 is out of range: "
                        "must be double >= 0.0"));
}

TEST_F(Validation, WeightNotANumber) {
  const auto d = validate(planner_with_cost("- { plugin: distance, weight: heavy }"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:10:37",
                        "parameter 'weight' must be double >= 0.0 (expected a number, got 'heavy')"));
}

TEST_F(Validation, InfiniteWeight) {
  const auto d = validate(planner_with_cost("- { plugin: distance, weight: .inf }"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:10:37", "stage 'plan' cost 'distance': 'weight' must be finite"));
}

TEST_F(Validation, EnabledNotABool) {
  const auto d = validate(planner_with_cost("- { plugin: distance, enabled: maybe }"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:10:38", "parameter 'enabled' must be bool"));
}

TEST_F(Validation, UnknownCostParameter) {
  const auto d = validate(planner_with_cost("- { plugin: distance, params: { scael: 2 } }"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:10:39",
                        "stage 'plan' cost 'distance': plugin 'distance' has no parameter 'scael'; "
                        "did you mean 'scale'?"));
}

TEST_F(Validation, CostParameterOutOfRange) {
  const auto d = validate(planner_with_cost("- { plugin: distance, params: { scale: 2000 } }"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:10:46", "parameter 'scale' = 2000.0 is out of range"));
}

TEST_F(Validation, DuplicateCostId) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
  - { id: translate, kind: translator, plugin: rules }
  - { id: map, kind: mapper, plugin: field }
  - id: plan
    kind: planner
    plugin: grid
    costs:
      - { plugin: distance }
      - { plugin: distance, weight: 2 }
)"));
  EXPECT_TRUE(OnlyError(d, "p.yaml:11:9", "stage 'plan': duplicate cost term id 'distance'"));
}

TEST_F(Validation, RemoveWithoutExtends) {
  const auto d = validate(yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes, remove: true }
)"));
  EXPECT_TRUE(HasError(d, "p.yaml:3:5", "'remove' is only meaningful in a pipeline that 'extends'"));
}

// Validation goes on past every problem: one run reports all of them.
TEST_F(Validation, ReportsAllErrorsAtOnce) {
  const auto d = validate(yaml(R"(
gopla: 1
author: me
stages:
  - id: detect
    kind: detector
    plugin: boxs
  - id: translate
    kind: translator
    plugin: rules
    params: { relation: sideways }
  - id: map
    kind: mapper
    plugin: field
    inputs: { plans: nowhere }
  - id: plan
    kind: planner
    plugin: grid
    params: { hypotheses: 0, speed: 3 }
    costs:
      - { plugin: distance, weight: -2 }
      - { plugin: nothing }
  - id: plan
    kind: planner
    plugin: grid
)"));
  EXPECT_TRUE(HasError(d, "p.yaml:2:1", "unknown field 'author'"));
  EXPECT_TRUE(HasError(d, "p.yaml:6:13", "unknown detector plugin 'boxs'"));
  EXPECT_TRUE(HasError(d, "p.yaml:10:25", "parameter 'relation' must be one of"));
  EXPECT_TRUE(HasError(d, "p.yaml:14:22", "input from 'nowhere', which is not a stage"));
  EXPECT_TRUE(HasError(d, "p.yaml:18:27", "parameter 'hypotheses' = 0 is out of range"));
  EXPECT_TRUE(HasError(d, "p.yaml:18:30", "has no parameter 'speed'"));
  EXPECT_TRUE(HasError(d, "p.yaml:20:37", "parameter 'weight' = -2.0 is out of range"));
  EXPECT_TRUE(HasError(d, "p.yaml:21:19", "unknown cost plugin 'nothing'"));
  EXPECT_TRUE(HasError(d, "p.yaml:22:9", "duplicate stage id 'plan'"));
  EXPECT_EQ(d.error_count(), 9u) << d.str();
}

// The error class callers see from load_string carries the same diagnostics.
TEST_F(Validation, LoadThrowsValidationErrorWithEveryDiagnostic) {
  const std::string text = yaml(R"(
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxs }
  - { id: other, kind: detector, plugin: boxes, params: { count: -1 } }
)");
  try {
    (void)Pipeline::load_string(registry_, text, "p.yaml");
    FAIL() << "load_string accepted an invalid pipeline";
  } catch (const gopla::ValidationError& e) {
    EXPECT_EQ(e.diagnostics().error_count(), 2u);
    EXPECT_TRUE(HasError(e.diagnostics(), "p.yaml:3:43", "unknown detector plugin 'boxs'"));
    EXPECT_TRUE(HasError(e.diagnostics(), "p.yaml:4:66", "parameter 'count' = -1 is out of range"));
    const std::string what = e.what();
    EXPECT_NE(what.find("p.yaml:3:43: error: stage 'detect': unknown detector plugin"), std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace gopla_test

namespace gopla_test {
namespace {

// A plugin whose constructor reads its parameter with the wrong type (an
// out-of-tree author's slip): its YAML is valid, its construction is not.
class MisreadsItsParameter final : public gopla::Detector {
 public:
  explicit MisreadsItsParameter(const gopla::StageConfig& config)
      : gap_(config.params.get<std::int64_t>("gap")) {}

  static gopla::PluginDescriptor describe() {
    return Detector::describe_kind("misreads", "1.0.0", "reads a double parameter as an int")
        .param(gopla::ParamSpec::real("gap").def(0.5).describe("a distance"));
  }

  gopla::Detections detect(const gopla::DetectorInputs& /*in*/, gopla::RunContext& /*ctx*/) override {
    return {};
  }

 private:
  std::int64_t gap_;
};

TEST(ValidationConstructs, AConstructorThatRefusesItsParametersIsAnErrorAtTheStage) {
  gopla::Registry registry = fixture_registry();
  registry.add_type<MisreadsItsParameter>();
  const std::string text = yaml(R"(
gopla: 1
stages:
  - id: detect
    kind: detector
    plugin: boxes
  - id: odd
    kind: detector
    plugin: misreads
)");
  const Diagnostics d = Pipeline::validate_string(registry, text, "p.yaml");
  EXPECT_TRUE(OnlyError(d, "p.yaml:6:5", "stage 'odd' (plugin misreads): construction failed")) << d.str();
  EXPECT_THROW((void)Pipeline::load_string(registry, text, "p.yaml"), gopla::Error);
}

TEST(ValidationConstructs, ACleanPipelineStaysClean) {
  const gopla::Registry registry = fixture_registry();
  EXPECT_TRUE(Clean(Pipeline::validate_string(registry, kBasePipeline, "p.yaml")));
}

}  // namespace
}  // namespace gopla_test
