// `gopla arrange` and `gopla place --reference` as a user runs them: the
// arrangement JSON, the step folders and the picture; exit statuses 0 (all
// placed), 3 (a step not placed), 2 (bad plan).
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "arrange_support.hpp"
#include "run_shell.hpp"

namespace gopla_testing {
namespace {

const fs::path kSource(GOPLA_SOURCE_DIR);

struct Outcome {
  int status = -1;
  std::string out, err;
};

Outcome gopla(const std::string& args) {
  const ShellOutcome o =
      run_shell("cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH '" GOPLA_BIN "' " + args);
  return {o.status, o.out, o.err};
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

const fs::path& dinner_scene() {
  static const fs::path dir = render_to(gopla::geometry::read_layout(kSource / "data/demo/dinner-table.yaml"),
                                        test_dir("cli-dinner") / "scene")
                                  .dir;
  return dir;
}

TEST(ArrangeCommand, SetsTheTableAndWritesTheResultsAndThePicture) {
  const fs::path out = test_dir("cli-set");
  const Outcome o = gopla("arrange --pipeline pipelines/gopla-offline.yaml --scene '" +
                          dinner_scene().string() + "' --plan data/demo/arrange-dinner.yaml --out '" +
                          (out / "set").string() + "' --viz '" + (out / "set.png").string() + "'");
  ASSERT_EQ(o.status, 0) << o.out << o.err;
  const nlohmann::json j = read_json(out / "set/arrangement.json");
  EXPECT_EQ(j["complete"], true);
  ASSERT_EQ(j["steps"].size(), 4u);
  for (const auto& s : j["steps"]) {
    EXPECT_EQ(s["status"], "placed") << s.dump();
    EXPECT_EQ(s["pose"]["T_CO"].size(), 4u);
  }
  EXPECT_EQ(j["steps"][1]["plans"]["plans"][0]["anchor_class"], "plate");
  EXPECT_TRUE(fs::exists(out / "set/steps/01-plate/result.json"));
  EXPECT_TRUE(fs::exists(out / "set/steps/04-glass/scene/depth.png"));
  EXPECT_TRUE(fs::exists(out / "set/final-scene/instances.png"));
  EXPECT_GT(fs::file_size(out / "set.png"), 10000u);
  EXPECT_NE(o.err.find("4 of 4 placed"), std::string::npos) << o.err;
}

TEST(ArrangeCommand, ExitStatusesForAnInfeasibleStepAndABadPlan) {
  const fs::path dir = test_dir("cli-bad");
  std::ofstream(dir / "infeasible.yaml")
      << "steps:\n  - { object: spoon, instruction: \"left of the piano\" }\n";
  Outcome o = gopla("arrange --pipeline pipelines/gopla-offline.yaml --scene '" + dinner_scene().string() +
                    "' --plan '" + (dir / "infeasible.yaml").string() + "'");
  EXPECT_EQ(o.status, 3) << o.err;
  EXPECT_EQ(nlohmann::json::parse(o.out)["steps"][0]["status"], "anchor_not_found");

  std::ofstream(dir / "missing.yaml") << "steps:\n  - { object: spoon }\n";
  o = gopla("arrange --pipeline pipelines/gopla-offline.yaml --scene '" + dinner_scene().string() +
            "' --plan '" + (dir / "missing.yaml").string() + "'");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find((dir / "missing.yaml").string() + ":2:5: error: step 1 has no 'instruction'"),
            std::string::npos)
      << o.err;

  std::ofstream(dir / "unknown.yaml")
      << "steps:\n  - { object: harpsichord, instruction: \"left of the vase\" }\n";
  o = gopla("arrange --pipeline pipelines/gopla-offline.yaml --scene '" + dinner_scene().string() +
            "' --plan '" + (dir / "unknown.yaml").string() + "'");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("harpsichord"), std::string::npos) << o.err;
}

TEST(PlaceCommand, ReferenceReplacesTheInstruction) {
  gopla::geometry::Layout full = gopla::geometry::read_layout(kSource / "data/demos/dining-for-one.yaml");
  gopla::geometry::Layout without = full;
  std::erase_if(without.objects,
                [](const gopla::geometry::LayoutObject& o) { return o.id == 4; });  // the fork
  const fs::path dir = test_dir("cli-reference");
  render_to(without, dir / "scene");
  gopla::geometry::write_layout(full, dir / "reference.yaml");
  const Outcome o = gopla("place --pipeline pipelines/gopla-offline.yaml --scene '" +
                          (dir / "scene").string() + "' --object fork --reference '" +
                          (dir / "reference.yaml").string() + "' --out '" + (dir / "r.json").string() + "'");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json r = read_json(dir / "r.json");
  EXPECT_EQ(r["plans"]["translator"], "reference");
  EXPECT_EQ(r["plans"]["plans"][0]["anchor_class"], "plate");
  EXPECT_EQ(r["plans"]["plans"][0]["relation"], "left");
}

}  // namespace
}  // namespace gopla_testing
