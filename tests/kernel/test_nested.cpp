// Nested stages (gopla::NestedSlot): the slots a plugin declares, filled from
// the stage's YAML (`SLOT: PLUGIN`, `SLOT: none`, `SLOT: { plugin, params }`),
// from an extending file or --set, else from their defaults; built by the
// kernel and handed to the plugin. The fixture's `chain` translator returns
// the plans of its `fallback` (default `rules`) and notes what it holds.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

using gopla::Diagnostics;
using gopla::LoadOptions;
using gopla::NestedSummary;
using gopla::Pipeline;

// Two detections, then the chain translator with `translate` as its stage
// entry's further lines (line 7 on).
std::string pipeline(const std::string& translate) {
  return "gopla: 1\n"
         "stages:\n"
         "  - { id: detect, kind: detector, plugin: boxes, params: { count: 2 } }\n"
         "  - id: translate\n"
         "    kind: translator\n"
         "    plugin: chain\n" +
         translate;
}

class Nested : public testing::Test {
 protected:
  Diagnostics validate(const std::string& text, const std::vector<std::string>& sets = {}) const {
    return Pipeline::validate_string(registry_, text, "p.yaml", with(sets));
  }
  Pipeline load(const std::string& text, const std::vector<std::string>& sets = {}) const {
    return Pipeline::load_string(registry_, text, "p.yaml", with(sets));
  }
  // The plans of the translate stage.
  static gopla::Plans plans(Pipeline& p) {
    return p.run({{"request", gopla::Payload::make(gopla::Request{})}})
        .find("translate.plans")
        ->get<gopla::Plans>();
  }
  static std::vector<NestedSummary> nested(const Pipeline& p) { return p.stages().at(1).nested; }
  static std::vector<std::string> slots(const Pipeline& p) {
    std::vector<std::string> out;
    for (const NestedSummary& n : nested(p))
      out.push_back(n.slot + ": " + (n.plugin.empty() ? "none" : n.plugin));
    return out;
  }
  static LoadOptions with(const std::vector<std::string>& sets) {
    LoadOptions options;
    for (const auto& s : sets)
      options.overrides.push_back({s, static_cast<int>(options.overrides.size()) + 1});
    return options;
  }

  gopla::Registry registry_ = fixture_registry();
};

TEST_F(Nested, DefaultsFillTheSlots) {
  const std::string text = pipeline("");
  EXPECT_TRUE(Clean(validate(text)));
  Pipeline p = load(text);
  EXPECT_EQ(slots(p), (std::vector<std::string>{"fallback: rules", "probe: none"}));
  EXPECT_EQ(nested(p)[0].params.get<std::string>("relation"), "left");  // the default, filled in
  const gopla::Plans out = plans(p);
  EXPECT_EQ(out.translator, "chain");
  ASSERT_EQ(out.items.size(), 2u);  // one per detection, from rules
  EXPECT_EQ(out.items[0].relation, gopla::Relation::Left);
  EXPECT_EQ(out.notes, (std::vector<std::string>{"chain: fallback rules, probe none"}));
}

TEST_F(Nested, OverridesPluginAndParams) {
  Pipeline p =
      load(pipeline("    fallback: { plugin: rules, params: { relation: right } }\n"
                    "    probe: boxes\n"));
  EXPECT_EQ(slots(p), (std::vector<std::string>{"fallback: rules", "probe: boxes"}));
  EXPECT_EQ(nested(p)[1].params.get<int>("count"), 2);  // boxes' default
  const gopla::Plans out = plans(p);
  EXPECT_EQ(out.items.at(0).relation, gopla::Relation::Right);
  EXPECT_EQ(out.notes, (std::vector<std::string>{"chain: fallback rules, probe set"}));
}

TEST_F(Nested, ParamsAloneKeepTheDefaultPlugin) {
  Pipeline p = load(pipeline("    fallback: { params: { relation: front } }\n"));
  EXPECT_EQ(plans(p).items.at(0).relation, gopla::Relation::Front);
}

TEST_F(Nested, NoneEmptiesTheSlot) {
  for (const char* none : {"    fallback: none\n", "    fallback: { plugin: none }\n"}) {
    Pipeline p = load(pipeline(none));
    EXPECT_EQ(slots(p), (std::vector<std::string>{"fallback: none", "probe: none"})) << none;
    const gopla::Plans out = plans(p);
    EXPECT_TRUE(out.items.empty());
    EXPECT_EQ(out.notes, (std::vector<std::string>{"chain: fallback none, probe none"}));
  }
}

TEST_F(Nested, NestedStagesNest) {
  Pipeline p =
      load(pipeline("    fallback:\n"
                    "      plugin: chain\n"
                    "      params: { tag: inner }\n"
                    "      fallback: { params: { relation: behind } }\n"));
  EXPECT_EQ(slots(p), (std::vector<std::string>{"fallback: chain", "fallback.fallback: rules",
                                                "fallback.probe: none", "probe: none"}));
  const gopla::Plans out = plans(p);
  EXPECT_EQ(out.items.at(0).relation, gopla::Relation::Behind);
  EXPECT_EQ(out.notes, (std::vector<std::string>{"inner: fallback rules, probe none",
                                                 "chain: fallback chain, probe none"}));
}

TEST_F(Nested, UnknownPluginIsSuggested) {
  EXPECT_TRUE(OnlyError(validate(pipeline("    fallback: { plugin: rulez }\n")), "p.yaml:7:25",
                        "stage 'translate' nested stage 'fallback': unknown translator plugin 'rulez'; did "
                        "you mean 'rules'? (registered translator plugins: chain, rules)"));
  EXPECT_TRUE(OnlyError(validate(pipeline("    fallback: rulez\n")), "p.yaml:7:15",
                        "unknown translator plugin 'rulez'; did you mean 'rules'?"));
}

TEST_F(Nested, PluginOfAnotherKindIsRefused) {
  EXPECT_TRUE(
      OnlyError(validate(pipeline("    probe: rules\n")), "p.yaml:7:12",
                "stage 'translate' nested stage 'probe': 'rules' is a plugin of kind translator, the "
                "slot takes kind detector (registered detector plugins: boxes, refine, spin, typed)"));
}

TEST_F(Nested, BadParamIsLocated) {
  EXPECT_TRUE(OnlyError(
      validate(pipeline("    fallback: { plugin: rules, params: { relation: sideways } }\n")), "p.yaml:7:52",
      "stage 'translate' nested stage 'fallback': parameter 'relation' must be one of"));
  EXPECT_TRUE(
      OnlyError(validate(pipeline("    fallback: { params: { colour: red } }\n")), "p.yaml:7:27",
                "stage 'translate' nested stage 'fallback': plugin 'rules' has no parameter 'colour'"));
  const auto deeper =
      validate(pipeline("    fallback:\n"
                        "      plugin: chain\n"
                        "      fallback: { params: { relation: 5 } }\n"));
  EXPECT_TRUE(OnlyError(deeper, "p.yaml:9:39",
                        "stage 'translate' nested stage 'fallback.fallback': parameter 'relation' must be"));
}

TEST_F(Nested, UnknownKeysAreFieldsTheStageLacks) {
  EXPECT_TRUE(
      OnlyError(validate(pipeline("    fallbak: none\n")), "p.yaml:7:5",
                "unknown field 'fallbak' in a stage (expected one of: costs, id, inputs, kind, params, "
                "plugin, remove; nested stages of plugin 'chain': fallback, probe); did you mean "
                "'fallback'?"));
  EXPECT_TRUE(OnlyError(validate(pipeline("    fallback: { plugin: rules, parms: {} }\n")), "p.yaml:7:32",
                        "unknown field 'parms' in nested stage 'fallback' (expected one of: params, plugin); "
                        "did you mean 'params'?"));
}

TEST_F(Nested, FormErrorsOfASlot) {
  EXPECT_TRUE(OnlyError(validate(pipeline("    fallback: [rules]\n")), "p.yaml:7:15",
                        "nested stage 'fallback' must be a plugin name, none, or a map"));
  EXPECT_TRUE(OnlyError(validate(pipeline("    fallback: { plugin: none, params: { relation: left } }\n")),
                        "p.yaml:7:15", "nested stage 'fallback' is none: it takes no params"));
  EXPECT_TRUE(OnlyError(validate(pipeline("    probe: { params: { count: 2 } }\n")), "p.yaml:7:5",
                        "stage 'translate' nested stage 'probe': the slot has no default plugin; name one "
                        "with 'plugin:'"));
}

TEST_F(Nested, ASlotWrittenAsAParameterSaysWhereItGoes) {
  EXPECT_TRUE(
      OnlyError(validate(pipeline("    params: { fallback: none }\n")), "p.yaml:7:15",
                "stage 'translate': 'fallback' of plugin 'chain' is a nested stage, not a parameter"));
}

TEST_F(Nested, AMissingDefaultLeavesTheSlotEmptyWithAWarning) {
  gopla::Registry registry;
  registry.add_type<Boxes>();
  registry.add_type<Chain>();
  const std::string text = pipeline("");
  const Diagnostics d = Pipeline::validate_string(registry, text, "p.yaml");
  EXPECT_FALSE(d.has_errors()) << d.str();
  ASSERT_EQ(d.items().size(), 1u) << d.str();
  EXPECT_EQ(d.items()[0].str(),
            "p.yaml:4:5: warning: stage 'translate' nested stage 'fallback': the default translator plugin "
            "'rules' is not registered; the slot stays empty (fallback: none says so, fallback: PLUGIN "
            "names another)");
  Pipeline p = Pipeline::load_string(registry, text, "p.yaml");
  EXPECT_EQ(plans(p).notes, (std::vector<std::string>{"chain: fallback none, probe none"}));
}

TEST_F(Nested, SetOverridesSlots) {
  const std::string text = pipeline("    fallback: { params: { relation: right } }\n");
  Pipeline p = load(text, {"translate.fallback.relation=behind", "translate.probe.plugin=spin"});
  EXPECT_EQ(slots(p), (std::vector<std::string>{"fallback: rules", "probe: spin"}));
  EXPECT_EQ(plans(p).items.at(0).relation, gopla::Relation::Behind);

  Pipeline emptied = load(text, {"translate.fallback.plugin=none"});
  EXPECT_EQ(slots(emptied), (std::vector<std::string>{"fallback: none", "probe: none"}));

  Pipeline deeper =
      load(text, {"translate.fallback.plugin=chain", "translate.fallback.fallback.relation=on"});
  EXPECT_EQ(slots(deeper), (std::vector<std::string>{"fallback: chain", "fallback.fallback: rules",
                                                     "fallback.probe: none", "probe: none"}));
  EXPECT_EQ(plans(deeper).items.at(0).relation, gopla::Relation::On);

  EXPECT_TRUE(OnlyError(validate(text, {"translate.probe.plugin=rules"}), "--set:1:24",
                        "'rules' is a plugin of kind translator, the slot takes kind detector"));
  EXPECT_TRUE(OnlyError(validate(text, {"translate.fallbak.plugin=rules"}), "--set:1:1",
                        "unknown field 'fallbak' in a stage"));
  EXPECT_TRUE(OnlyError(validate(text, {"translate.fallback.relation=sideways"}), "--set:1:29",
                        "nested stage 'fallback': parameter 'relation' must be one of"));
}

TEST_F(Nested, ExtendsMergesSlotsBySlot) {
  TempDir dir;
  dir.write("base.yaml",
            pipeline("    fallback: { plugin: rules, params: { relation: right } }\n    probe: boxes\n"));
  auto child = [&](const std::string& translate) {
    return Pipeline::load_file(registry_, dir.write("child.yaml",
                                                    "gopla: 1\nextends: base.yaml\nstages:\n"
                                                    "  - id: translate\n" +
                                                        translate));
  };
  // Params merge key by key; an unmentioned slot stays as the base wrote it.
  Pipeline merged = child("    fallback: { params: { relation: front } }\n");
  EXPECT_EQ(slots(merged), (std::vector<std::string>{"fallback: rules", "probe: boxes"}));
  EXPECT_EQ(plans(merged).items.at(0).relation, gopla::Relation::Front);
  // none replaces the base's nested stage.
  EXPECT_EQ(slots(child("    probe: none\n")), (std::vector<std::string>{"fallback: rules", "probe: none"}));
  // Another plugin for the stage drops its nested stages, as it drops its params.
  const auto replaced = child("    plugin: rules\n").stages().at(1);
  EXPECT_EQ(replaced.plugin, "rules");
  EXPECT_TRUE(replaced.nested.empty());
}

TEST(NestedDescriptor, SlotsAreCheckedAtRegistration) {
  auto refused = [](gopla::NestedSlot slot) -> std::string {
    gopla::Registry registry;
    gopla::PluginDescriptor d = Rules::describe();
    d.name = "slotted";
    d.nested_slot(std::move(slot));
    try {
      registry.add({nullptr, d, nullptr, "(test)"});
    } catch (const gopla::Error& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(refused({"helper", "translator", "rules", "doc"}), "accepted");
  EXPECT_NE(refused({"params", "translator", "", "doc"}).find("has the name of a stage field"),
            std::string::npos);
  EXPECT_NE(refused({"relation", "translator", "", "doc"}).find("has the name of a parameter"),
            std::string::npos);
  EXPECT_NE(refused({"a.b", "translator", "", "doc"}).find("needs a name of letters"), std::string::npos);
  EXPECT_NE(refused({"terms", "cost", "", "doc"}).find("other than cost"), std::string::npos);
  EXPECT_NE(refused({"helper", "translator", "none", "doc"}).find("'none' is not a plugin name"),
            std::string::npos);
}

}  // namespace
}  // namespace gopla_test
