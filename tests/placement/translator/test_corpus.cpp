// The instruction corpus: every case of corpus.yaml through the plugin library
// (loaded by path, run by the single-stage runner), expected plans compared
// order-insensitively. Every failing case is reported with its instruction.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/kernel/registry.hpp"
#include "gopla/kernel/stage_runner.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"

namespace {

gopla::Detections read_scene(const YAML::Node& node) {
  gopla::Detections d;
  if (node["support"]) {
    d.support_min = {node["support"]["min"][0].as<double>(), node["support"]["min"][1].as<double>()};
    d.support_max = {node["support"]["max"][0].as<double>(), node["support"]["max"][1].as<double>()};
  }
  for (const auto& o : node["objects"]) {
    gopla::Detection det;
    det.id = o["id"].as<int>();
    det.class_name = o["class"].as<std::string>();
    det.colour = o["colour"] ? o["colour"].as<std::string>() : "";
    for (int i = 0; i < 3; ++i) {
      det.center[i] = o["center"][i].as<double>();
      det.size[i] = o["size"][i].as<double>();
    }
    det.yaw = o["yaw"] ? o["yaw"].as<double>() : 0.0;
    d.items.push_back(det);
  }
  return d;
}

using PlanSet = std::multiset<std::pair<int, std::string>>;

std::string show(const PlanSet& plans) {
  std::string s = "[";
  for (const auto& [id, r] : plans) s += (s.size() > 1 ? ", " : "") + std::to_string(id) + " " + r;
  return s + "]";
}

class Corpus : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new gopla::Registry();
    gopla::PluginLoader(*registry_).load_file(GOPLA_RULE_BASED_PLUGIN);
  }
  static void TearDownTestSuite() {
    delete registry_;
    registry_ = nullptr;
  }
  static gopla::Registry* registry_;
};

gopla::Registry* Corpus::registry_ = nullptr;

TEST_F(Corpus, EveryCasePasses) {
  const YAML::Node corpus = YAML::LoadFile(GOPLA_TRANSLATOR_CORPUS);
  std::map<std::string, gopla::Detections> scenes;
  for (const auto& s : corpus["scenes"]) scenes[s.first.as<std::string>()] = read_scene(s.second);
  std::vector<std::string> failures;
  std::size_t total = 0;
  for (const auto& c : corpus["cases"]) {
    ++total;
    const std::string instruction = c["instruction"].as<std::string>();
    const std::string scene = c["scene"].as<std::string>();
    gopla::Request request;
    request.instruction = instruction;
    request.object = c["object"] ? c["object"].as<std::string>() : "";
    const gopla::RunInputs inputs{{"request", gopla::Payload::make(request)},
                                  {"detections", gopla::Payload::make(scenes.at(scene))}};
    const std::string params = c["params"] ? "\nparams: " + YAML::Dump(c["params"]) : "";
    std::string got, want;
    std::string rationale;
    try {
      const auto result =
          gopla::run_single_stage(*registry_, "kind: translator\nplugin: rule_based" + params, inputs);
      const auto& plans = result.find("stage.plans")->get<gopla::Plans>();
      PlanSet set;
      for (const auto& p : plans.items) set.insert({p.anchor_id, std::string(gopla::to_string(p.relation))});
      got = show(set);
      rationale = plans.rationale;
      if (plans.translator != "rule_based" || plans.rationale.empty())
        got += " (no translator name or rationale)";
    } catch (const gopla::InfeasibleError& e) {
      got = "infeasible " + e.reason();
      rationale = e.what();
    } catch (const gopla::InputError& e) {
      got = "input";
      rationale = e.what();
    } catch (const std::exception& e) {
      got = std::string("other error: ") + e.what();
    }
    if (c["error"]) {
      const std::string kind = c["error"].as<std::string>();
      want = kind == "input" ? "input" : "infeasible " + kind;
    } else {
      PlanSet set;
      for (const auto& p : c["expect"]) set.insert({p[0].as<int>(), p[1].as<std::string>()});
      want = show(set);
    }
    if (got != want) {
      failures.push_back("[" + scene + "] \"" + instruction + "\"\n      want " + want + "\n      got  " +
                         got + "\n      why  " + rationale);
    }
  }
  std::ostringstream report;
  report << "corpus: " << (total - failures.size()) << "/" << total << " cases pass ("
         << (total == 0 ? 0.0
                        : 100.0 * static_cast<double>(total - failures.size()) / static_cast<double>(total))
         << " %)\n";
  for (const auto& f : failures) report << "  FAIL " << f << "\n";
  std::cout << report.str().substr(0, report.str().find('\n') + 1);
  EXPECT_GE(total, 120u) << "the corpus should hold at least 120 instructions";
  EXPECT_TRUE(failures.empty()) << report.str();
}

TEST_F(Corpus, ErrorsSayWhatIsThere) {
  gopla::Detections scene;
  gopla::Detection mug;
  mug.id = 3;
  mug.class_name = "mug";
  mug.colour = "blue";
  mug.size = {0.1, 0.1, 0.1};
  scene.items.push_back(mug);
  gopla::Request request;
  request.instruction = "put it next to the teapot";
  const gopla::RunInputs inputs{{"request", gopla::Payload::make(request)},
                                {"detections", gopla::Payload::make(scene)}};
  try {
    (void)gopla::run_single_stage(*registry_, "kind: translator\nplugin: rule_based", inputs);
    FAIL() << "expected InfeasibleError";
  } catch (const gopla::InfeasibleError& e) {
    EXPECT_EQ(e.reason(), "anchor_not_found");
    EXPECT_NE(std::string(e.what()).find("no 'teapot' in the scene; it has: 3 mug (blue)"), std::string::npos)
        << e.what();
  }
  request.instruction = "";
  const gopla::RunInputs empty{{"request", gopla::Payload::make(request)},
                               {"detections", gopla::Payload::make(scene)}};
  try {
    (void)gopla::run_single_stage(*registry_, "kind: translator\nplugin: rule_based", empty);
    FAIL() << "expected InputError";
  } catch (const gopla::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("e.g."), std::string::npos) << e.what();
  }
}

TEST_F(Corpus, ParamsAreValidated) {
  const gopla::RunInputs inputs{{"request", gopla::Payload::make(gopla::Request{})},
                                {"detections", gopla::Payload::make(gopla::Detections{})}};
  EXPECT_THROW(
      (void)gopla::run_single_stage(
          *registry_, "kind: translator\nplugin: rule_based\nparams: {synonym_threshold: 2}", inputs),
      gopla::InputError);
  EXPECT_THROW((void)gopla::run_single_stage(
                   *registry_,
                   "kind: translator\nplugin: rule_based\nparams: {default_relation_for_near: on}", inputs),
               gopla::InputError);
}

}  // namespace
