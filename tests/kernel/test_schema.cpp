// The generated JSON Schema and plugin listing. The schema is checked with an
// independent validator (valijson): it must accept what the kernel accepts and
// reject what the kernel rejects.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/schema.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

using nlohmann::json;

class Schema : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new gopla::Registry(fixture_registry());
    schema_json_ = new json(gopla::pipeline_schema(*registry_));
    schema_ = new valijson::Schema;
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(*schema_json_);
    parser.populateSchema(adapter, *schema_);
  }
  static void TearDownTestSuite() {
    delete schema_;
    delete schema_json_;
    delete registry_;
  }

  // Empty when the schema accepts `doc`, else valijson's reasons.
  static std::string schema_errors(const json& doc) {
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter adapter(doc);
    if (validator.validate(*schema_, adapter, &results)) return {};
    std::string out;
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
      std::string path;
      for (const auto& c : error.context) path += c;
      out += path + ": " + error.description + "\n";
    }
    return out.empty() ? "rejected" : out;
  }

  // The same document through the kernel (JSON is YAML).
  static gopla::Diagnostics kernel(const json& doc) {
    return gopla::Pipeline::validate_string(*registry_, doc.dump(2), "p.json");
  }

  static inline gopla::Registry* registry_ = nullptr;
  static inline json* schema_json_ = nullptr;
  static inline valijson::Schema* schema_ = nullptr;
};

json good_pipeline() {
  return json::parse(R"({
    "gopla": 1,
    "name": "base",
    "stages": [
      {"id": "detect", "kind": "detector", "plugin": "typed",
       "params": {"seed": 1, "flag": true, "count": 4, "ratio": 0.5, "label": "cup",
                  "model": "m.bin", "mode": "accurate", "weights": [1, 2.5], "sizes": [3],
                  "names": ["a"]}},
      {"id": "translate", "kind": "translator", "plugin": "rules", "params": {"relation": "left-front"}},
      {"id": "map", "kind": "mapper", "plugin": "field", "inputs": {"plans": "translate"}},
      {"id": "plan", "kind": "planner", "plugin": "grid", "params": {"hypotheses": 80},
       "costs": [{"plugin": "distance", "weight": 500, "params": {"scale": 2}},
                 {"id": "y", "plugin": "yaw", "enabled": false}]},
      {"id": "again", "kind": "translator", "plugin": "chain",
       "fallback": {"plugin": "chain", "params": {"tag": "inner"}, "fallback": {"params": {"relation": "on"}},
                    "probe": "none"},
       "probe": {"plugin": "boxes", "params": {"count": 1}}}
    ]
  })");
}

TEST_F(Schema, IsADraft7Schema) {
  EXPECT_EQ((*schema_json_)["$schema"], "http://json-schema.org/draft-07/schema#");
  EXPECT_TRUE(schema_json_->at("definitions").contains("params.detector.typed"));
  EXPECT_TRUE(schema_json_->at("definitions").contains("params.cost.distance"));
  EXPECT_EQ(schema_json_->at("definitions").at("params.detector.typed").at("required"),
            json::array({"seed"}));
}

TEST_F(Schema, AcceptsAValidPipeline) {
  const json doc = good_pipeline();
  EXPECT_EQ(schema_errors(doc), "");
  EXPECT_TRUE(Clean(kernel(doc)));
}

TEST_F(Schema, AcceptsAnAblationWithoutKinds) {
  const json doc = json::parse(R"({"gopla": 1, "extends": "base.yaml",
                                   "stages": [{"id": "plan", "params": {"hypotheses": 5}},
                                              {"id": "map", "remove": true}]})");
  EXPECT_EQ(schema_errors(doc), "");
}

struct Mistake {
  const char* name;
  const char* pointer;  // JSON pointer into good_pipeline()
  const char* value;    // JSON to put there; "null" removes it
  const char* kernel_message;
};

void PrintTo(const Mistake& m, std::ostream* out) {
  *out << m.name;
}

class SchemaRejects : public Schema, public testing::WithParamInterface<Mistake> {};

TEST_P(SchemaRejects, WhatTheKernelRejects) {
  const Mistake& m = GetParam();
  json doc = good_pipeline();
  const json::json_pointer at(m.pointer);
  if (std::string(m.value) == "null") {
    doc.at(at.parent_pointer()).erase(at.back());
  } else {
    doc[at] = json::parse(m.value);
  }
  EXPECT_NE(schema_errors(doc), "") << "the schema accepted:\n" << doc.dump(2);
  const auto d = kernel(doc);
  EXPECT_TRUE(d.has_errors()) << "the kernel accepted:\n" << doc.dump(2);
  EXPECT_NE(d.str().find(m.kernel_message), std::string::npos) << d.str();
}

INSTANTIATE_TEST_SUITE_P(
    Schema, SchemaRejects,
    testing::Values(
        Mistake{"missing_version", "/gopla", "null", "missing 'gopla: 1'"},
        Mistake{"wrong_version", "/gopla", "2", "unsupported format version 2"},
        Mistake{"unknown_field", "/author", "\"me\"", "unknown field 'author'"},
        Mistake{"unknown_kind", "/stages/1/kind", "\"translater\"", "unknown kind 'translater'"},
        Mistake{"unknown_plugin", "/stages/0/plugin", "\"typd\"", "unknown detector plugin 'typd'"},
        Mistake{"plugin_of_other_kind", "/stages/1/plugin", "\"field\"", "unknown translator plugin 'field'"},
        Mistake{"missing_plugin", "/stages/1/plugin", "null", "missing 'plugin'"},
        Mistake{"unknown_param", "/stages/0/params/colour", "\"red\"", "has no parameter 'colour'"},
        Mistake{"missing_required", "/stages/0/params/seed", "null", "missing required parameter 'seed'"},
        Mistake{"bool_type", "/stages/0/params/flag", "1", "parameter 'flag' must be bool"},
        Mistake{"int_type", "/stages/0/params/count", "2.5", "parameter 'count' must be int"},
        Mistake{"int_range", "/stages/0/params/count", "101", "parameter 'count' = 101 is out of range"},
        Mistake{"double_type", "/stages/0/params/ratio", "\"half\"", "parameter 'ratio' must be double"},
        Mistake{"double_range", "/stages/0/params/ratio", "1.5", "parameter 'ratio' = 1.5 is out of range"},
        Mistake{"string_type", "/stages/0/params/label", "[\"cup\"]", "parameter 'label' must be string"},
        Mistake{"path_type", "/stages/0/params/model", "{}", "parameter 'model' must be path"},
        Mistake{"enum_value", "/stages/0/params/mode", "\"slow\"", "parameter 'mode' must be one of"},
        Mistake{"list_type", "/stages/0/params/weights", "3", "parameter 'weights' must be list of double"},
        Mistake{"list_element", "/stages/0/params/names/0", "[1]", "element of 'names' must be string"},
        Mistake{"list_range", "/stages/0/params/weights/1", "11",
                "element 11.0 of 'weights' is out of range"},
        Mistake{"bad_stage_id", "/stages/0/id", "\"de tect\"", "may use only letters, digits"},
        Mistake{"unknown_stage_field", "/stages/0/parameters", "{}", "unknown field 'parameters' in a stage"},
        Mistake{"costs_on_detector", "/stages/0/costs", "[{\"plugin\": \"yaw\"}]", "takes no cost terms"},
        Mistake{"unknown_cost", "/stages/3/costs/0/plugin", "\"distanse\"", "unknown cost plugin 'distanse'"},
        Mistake{"negative_weight", "/stages/3/costs/0/weight", "-1",
                "parameter 'weight' = -1.0 is out of range"},
        Mistake{"weight_type", "/stages/3/costs/0/weight", "\"heavy\"", "parameter 'weight' must be double"},
        Mistake{"enabled_type", "/stages/3/costs/1/enabled", "\"no\"", "parameter 'enabled' must be bool"},
        Mistake{"cost_param_range", "/stages/3/costs/0/params/scale", "2000",
                "'scale' = 2000.0 is out of range"},
        Mistake{"unknown_cost_param", "/stages/3/costs/0/params/sacle", "1", "has no parameter 'sacle'"},
        Mistake{"nested_unknown_plugin", "/stages/4/probe/plugin", "\"bxes\"",
                "unknown detector plugin 'bxes'"},
        Mistake{"nested_other_kind", "/stages/4/probe", "\"rules\"",
                "'rules' is a plugin of kind translator"},
        Mistake{"nested_without_default", "/stages/4/probe/plugin", "null", "the slot has no default plugin"},
        Mistake{"nested_param_range", "/stages/4/probe/params/count", "101", "'count' = 101 is out of range"},
        Mistake{"nested_default_param", "/stages/4/fallback/fallback/params/relation", "\"up\"",
                "parameter 'relation' must be one of"},
        Mistake{"nested_unknown_param", "/stages/4/fallback/params/colour", "1", "has no parameter 'colour'"},
        Mistake{"nested_unknown_field", "/stages/4/fallback/parms", "{}",
                "unknown field 'parms' in nested stage 'fallback'"},
        Mistake{"nested_on_plugin_without_slots", "/stages/1/fallback", "\"rules\"",
                "unknown field 'fallback' in a stage"},
        Mistake{"nested_form", "/stages/4/fallback", "[1]", "must be a plugin name, none, or a map"},
        Mistake{"inputs_type", "/stages/2/inputs", "3", "'inputs' must be a map"},
        Mistake{"stages_type", "/stages", "{}", "'stages' must be a list"}),
    [](const testing::TestParamInfo<Mistake>& info) { return std::string(info.param.name); });

TEST_F(Schema, DescribePluginsIsSortedAndComplete) {
  const json plugins = gopla::describe_plugins(*registry_);
  ASSERT_EQ(plugins.size(), 10u);
  std::vector<std::string> names;
  for (const auto& p : plugins)
    names.push_back(p["kind"].get<std::string>() + "/" + p["name"].get<std::string>());
  EXPECT_EQ(names, (std::vector<std::string>{"cost/distance", "cost/yaw", "detector/boxes", "detector/refine",
                                             "detector/spin", "detector/typed", "mapper/field",
                                             "planner/grid", "translator/chain", "translator/rules"}));
  EXPECT_EQ(plugins[8]["nested"],
            json::parse(R"([{"name": "fallback", "kind": "translator", "default": "rules",
                             "doc": "the translator whose plans it returns"},
                            {"name": "probe", "kind": "detector", "doc": "a detector it holds, never runs"}])"));
  EXPECT_EQ(plugins[9]["nested"], json::array());
  const json& typed = plugins[5];
  EXPECT_EQ(typed["library"], "(built in)");
  EXPECT_EQ(typed["version"], "1.0.0");
  EXPECT_FALSE(typed["accepts_costs"].get<bool>());
  EXPECT_TRUE(plugins[7]["accepts_costs"].get<bool>());
  const json& params = typed["params"];
  ASSERT_EQ(params.size(), 10u);
  EXPECT_EQ(params[1]["name"], "count");
  EXPECT_EQ(params[1]["type"], "int");
  EXPECT_EQ(params[1]["default"], 3);
  EXPECT_EQ(params[1]["min"], 0);
  EXPECT_EQ(params[1]["max"], 100);
  EXPECT_EQ(params[1]["type_text"], "int in [0, 100]");
  EXPECT_EQ(params[5]["choices"], json::array({"fast", "accurate"}));
  EXPECT_EQ(params[6]["element"], "double");
  EXPECT_EQ(params[6]["default"], json::array({1.0, 2.0}));
  EXPECT_TRUE(params[9]["required"].get<bool>());
  EXPECT_FALSE(params[9].contains("default"));
  EXPECT_EQ(typed["outputs"][0]["type"], "gopla.Detections");
  const json& refine = plugins[3];
  ASSERT_EQ(refine["inputs"].size(), 2u);
  EXPECT_EQ(refine["inputs"][1]["name"], "previous");
  EXPECT_FALSE(refine["inputs"][1]["required"].get<bool>());
  EXPECT_TRUE(refine["inputs"][0]["from_caller"].get<bool>());  // the detector's request
  EXPECT_FALSE(refine["inputs"][1]["from_caller"].get<bool>());
  EXPECT_FALSE(refine["outputs"][0].contains("from_caller"));
}

}  // namespace
}  // namespace gopla_test
