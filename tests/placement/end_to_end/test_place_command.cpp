// `gopla place` as a user runs it: the result JSON, the picture and the cloud,
// and the exit statuses 0 (placed), 3 (infeasible, result still written), 2 (bad input).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "e2e_support.hpp"
#include "run_shell.hpp"

namespace gopla_testing {
namespace {

struct Outcome {
  int status = -1;
  std::string out;  // standard output and error together
};

Outcome gopla(const std::string& args) {
  const ShellOutcome o =
      run_shell("cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH '" GOPLA_BIN "' " + args);
  return {o.status, o.out + o.err};
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

fs::path out_dir() {
  const fs::path d = fs::temp_directory_path() / ("gopla-e2e-cli-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

const char* kDesk = R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: keyboard, position: [0.0, 0.0] }
  - { id: 3, class: bowl, position: [0.3, 0.2], colour: white }
)";

TEST(PlaceCommand, PlacesAndWritesResultPictureAndCloud) {
  const RenderedScene scene = render_scene("cli-desk", kDesk);
  const fs::path d = out_dir();
  const Outcome o = gopla("place --pipeline pipelines/gopla-offline.yaml --scene '" + scene.dir.string() +
                          "' --object mug --instruction 'put the mug in front of the bowl' --out '" +
                          (d / "r.json").string() + "' --viz '" + (d / "v.png").string() + "' --ply '" +
                          (d / "c.ply").string() + "'");
  ASSERT_EQ(o.status, 0) << o.out;
  const nlohmann::json r = read_json(d / "r.json");
  EXPECT_EQ(r["status"], "placed");
  ASSERT_EQ(r["pose"]["T_CO"].size(), 4u);
  EXPECT_EQ(r["pose"]["T_CO"][3], nlohmann::json({0.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(r["plans"]["plans"][0]["relation"], "front");
  EXPECT_FALSE(r["candidates"].empty());
  EXPECT_TRUE(r["candidates"][0]["costs"].contains("tsdf_collision"));
  EXPECT_EQ(r["timings"].size(), 4u);
  EXPECT_GT(fs::file_size(d / "v.png"), 10000u);
  EXPECT_GT(fs::file_size(d / "c.ply"), 10000u);
  EXPECT_NE(o.out.find("placed:"), std::string::npos) << o.out;
}

TEST(PlaceCommand, AMissingAnchorExitsThreeWithTheResultWritten) {
  const RenderedScene scene = render_scene("cli-desk", kDesk);
  const fs::path d = out_dir();
  const Outcome o = gopla("place --pipeline pipelines/gopla-offline.yaml --scene '" + scene.dir.string() +
                          "' --object mug --instruction 'put the mug left of the teapot' --out '" +
                          (d / "missing.json").string() + "' --viz '" + (d / "missing.png").string() + "'");
  EXPECT_EQ(o.status, 3) << o.out;
  const nlohmann::json r = read_json(d / "missing.json");
  EXPECT_EQ(r["status"], "anchor_not_found");
  EXPECT_NE(r["note"].get<std::string>().find("keyboard"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "missing.png"));  // the picture of what was detected
}

TEST(PlaceCommand, BadInputExitsTwoNamingTheProblem) {
  const Outcome missing = gopla(
      "place --pipeline pipelines/gopla-offline.yaml --scene /nonexistent/scene --object mug --instruction "
      "'left of the "
      "mug' --out /dev/null");
  EXPECT_EQ(missing.status, 2) << missing.out;
  EXPECT_NE(missing.out.find("/nonexistent/scene"), std::string::npos) << missing.out;
  const RenderedScene scene = render_scene("cli-desk", kDesk);
  const Outcome unknown =
      gopla("place --pipeline pipelines/gopla-offline.yaml --scene '" + scene.dir.string() +
            "' --object unicorn --instruction 'put it left of the bowl' --out /dev/null");
  EXPECT_EQ(unknown.status, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("unicorn"), std::string::npos) << unknown.out;
  const Outcome no_instruction = gopla("place --pipeline pipelines/gopla-offline.yaml --scene '" +
                                       scene.dir.string() + "' --object mug");
  EXPECT_EQ(no_instruction.status, 2) << no_instruction.out;
}

TEST(PlaceCommand, DoneCriterionOnTheRealFrame) {
  const fs::path data(GOPLA_SHARED_DATA);
  if (!fs::exists(data / "real/mosd/test62.pcd")) GTEST_SKIP() << "SKIPPED: no shared data";
  const fs::path d = out_dir();
  const Outcome o = gopla("place --pipeline pipelines/gopla-offline.yaml --scene '" +
                          (data / "real/mosd/test62.pcd").string() + "' --object '" +
                          (data / "meshes/ycb/mug/mesh.obj").string() +
                          "' --instruction 'put the mug in front of the bowl' --out '" +
                          (d / "62.json").string() + "' --viz '" + (d / "62.png").string() + "'");
  ASSERT_EQ(o.status, 0) << o.out;
  const nlohmann::json r = read_json(d / "62.json");
  EXPECT_EQ(r["plans"]["plans"][0]["anchor"], 15);  // the bowl
  EXPECT_EQ(r["plans"]["plans"][0]["relation"], "front");
}

}  // namespace
}  // namespace gopla_testing
