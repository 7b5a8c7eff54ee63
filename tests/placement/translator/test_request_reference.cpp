// A request's reference arrangement (Request::reference): the `reference`
// translator reads it before its `scene` parameter, and `rule_based` hands
// such a request to its nested translator `reference`. The plugin libraries
// are loaded by path and run alone; the reference is the dining-for-one
// demonstration, whose fork is left of the plate.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/kernel/registry.hpp"
#include "gopla/kernel/stage_runner.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kDemo = fs::path(GOPLA_SOURCE_DIR) / "data/demos/dining-for-one.yaml";

// The demonstration's plate, knife and glass where it has them; no fork.
gopla::Detections table() {
  gopla::Detections d;
  d.support_min = {-0.6, -0.4};
  d.support_max = {0.6, 0.4};
  auto add = [&](int id, const std::string& cls, double x, double y, Eigen::Vector3d size) {
    gopla::Detection det;
    det.id = id;
    det.class_name = cls;
    det.center = {x, y, size.z() / 2};
    det.size = size;
    d.items.push_back(det);
  };
  add(2, "plate", 0.0, -0.2, {0.27, 0.27, 0.025});
  add(5, "knife", 0.165, -0.2, {0.02, 0.22, 0.012});
  add(7, "glass", 0.17, 0.0, {0.075, 0.075, 0.13});
  return d;
}

class RequestReference : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new gopla::Registry();
    gopla::PluginLoader loader(*registry_);
    loader.load_file(GOPLA_RULE_BASED_PLUGIN);
    loader.load_file(GOPLA_REFERENCE_PLUGIN);
  }
  static void TearDownTestSuite() {
    delete registry_;
    registry_ = nullptr;
  }

  // The stage's plans for placing a fork with `reference` and `instruction`.
  static gopla::Plans translate(const std::string& stage, const fs::path& reference,
                                const std::string& instruction = "") {
    gopla::Request request;
    request.object = "fork";
    request.instruction = instruction;
    request.reference = reference;
    const gopla::RunInputs inputs{{"request", gopla::Payload::make(request)},
                                  {"detections", gopla::Payload::make(table())}};
    return gopla::run_single_stage(*registry_, stage, inputs).find("stage.plans")->get<gopla::Plans>();
  }

  static inline gopla::Registry* registry_ = nullptr;
};

TEST_F(RequestReference, RuleBasedHandsItToItsNestedReferenceTranslator) {
  // The instruction says otherwise: the reference wins.
  const gopla::Plans plans =
      translate("kind: translator\nplugin: rule_based", kDemo, "put the fork to the right of the glass");
  EXPECT_EQ(plans.translator, "reference");
  ASSERT_FALSE(plans.items.empty());
  EXPECT_EQ(plans.items[0].anchor_id, 2);
  EXPECT_EQ(plans.items[0].relation, gopla::Relation::Left);
  EXPECT_NE(plans.rationale.find(kDemo.string()), std::string::npos) << plans.rationale;
}

TEST_F(RequestReference, TheNestedTranslatorTakesItsParams) {
  // The fork is 2 cm from the plate: within the default gap_limit, beyond 1 cm.
  ASSERT_FALSE(translate("kind: translator\nplugin: rule_based", kDemo).items.empty());
  try {
    (void)translate("kind: translator\nplugin: rule_based\nreference: { params: { gap_limit: 0.01 } }",
                    kDemo);
    FAIL() << "expected InfeasibleError";
  } catch (const gopla::InfeasibleError& e) {
    EXPECT_EQ(e.reason(), "anchor_not_found") << e.what();
  }
}

TEST_F(RequestReference, WithoutItRuleBasedReadsTheInstruction) {
  const gopla::Plans plans =
      translate("kind: translator\nplugin: rule_based", {}, "put the fork to the right of the glass");
  EXPECT_EQ(plans.translator, "rule_based");
  ASSERT_EQ(plans.items.size(), 1u);
  EXPECT_EQ(plans.items[0].anchor_id, 7);
  EXPECT_EQ(plans.items[0].relation, gopla::Relation::Right);
}

TEST_F(RequestReference, AnEmptyNestedStageRefusesTheRequest) {
  try {
    (void)translate("kind: translator\nplugin: rule_based\nreference: none", kDemo);
    FAIL() << "expected InputError";
  } catch (const gopla::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stage 'stage' (translator rule_based): the request has a reference "
                                         "arrangement (" +
                                         kDemo.string() + "), but the nested stage 'reference'"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(RequestReference, TheRequestsReferenceWinsOverTheSceneParameter) {
  // The same table mirrored: there the fork is right of the plate.
  const fs::path dir = fs::temp_directory_path() / ("gopla-request-reference-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "mirrored.yaml") << "support: { size: [1.2, 0.8] }\n"
                                          "objects:\n"
                                          "  - { id: 2, class: plate, position: [0.0, -0.2], size: [0.27, "
                                          "0.27, 0.025] }\n"
                                          "  - { id: 4, class: fork, position: [0.17, -0.2], size: [0.025, "
                                          "0.19, 0.015] }\n";
  const std::string stage =
      "kind: translator\nplugin: reference\nparams: { scene: '" + (dir / "mirrored.yaml").string() + "' }";
  const gopla::Plans configured = translate(stage, {});
  const gopla::Plans requested = translate(stage, kDemo);
  fs::remove_all(dir);
  ASSERT_FALSE(configured.items.empty());
  EXPECT_EQ(configured.items[0].relation, gopla::Relation::Right);
  ASSERT_FALSE(requested.items.empty());
  EXPECT_EQ(requested.items[0].relation, gopla::Relation::Left);
}

TEST_F(RequestReference, NeitherIsAnInputErrorNamingTheStage) {
  try {
    (void)translate("id: copy\nkind: translator\nplugin: reference", {});
    FAIL() << "expected InputError";
  } catch (const gopla::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stage 'copy' (translator reference): no reference arrangement"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
