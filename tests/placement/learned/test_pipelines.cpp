// The learned pipeline and its ablations (pipelines/gopla.yaml,
// pipelines/ablations/learned_*.yaml): they validate without any checkpoint
// (validation constructs nothing), load with the test's checkpoints (--set
// overrides, or GOPLA_MODELS_DIR through the gopla command) and configure what
// their comments say; and the checkpoint lookup of both plugins
// (core/placement/include/gopla/placement/learned_checkpoint.hpp).
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/install_paths.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla/placement/learned_checkpoint.hpp"
#include "learned_fixture.hpp"
#include "run_shell.hpp"

namespace gopla::test {
namespace {

const fs::path kPipelines = fs::path(GOPLA_SOURCE_DIR) / "pipelines";

struct Expected {
  const char* file;
  const char* planner;
  std::size_t costs;
  std::optional<int> max_plans;  // of the mapper
  std::optional<bool> guidance;  // of a diffusion planner
  bool exact_check;
  bool translator = true;  // V1 has none (and an instruction-conditioned mapper)
};

const std::vector<Expected>& expected_files() {
  static const std::vector<Expected> files{
      {"gopla.yaml", "diffusion", 4, 0, true, true},
      {"ablations/learned_v1_no_translator.yaml", "diffusion", 3, 0, true, true, false},
      {"ablations/learned_v2_single_plan.yaml", "diffusion", 3, 1, true, true},
      {"ablations/learned_v3_no_planner.yaml", "affordance_sampler", 4, 0, std::nullopt, false},
      {"ablations/learned_v4_no_guidance.yaml", "diffusion", 2, 0, false, false},
  };
  return files;
}

TEST(LearnedPipelines, ValidateWithoutCheckpoints) {
  for (const Expected& e : expected_files()) {
    SCOPED_TRACE(e.file);
    ASSERT_TRUE(fs::exists(kPipelines / e.file));
    const Diagnostics d = Pipeline::validate_file(placement_registry(), kPipelines / e.file);
    EXPECT_FALSE(d.has_errors()) << d.str();
  }
}

TEST(LearnedPipelines, LoadWithTheTestsCheckpointsAndConfigureTheStages) {
  for (const Expected& e : expected_files()) {
    SCOPED_TRACE(e.file);
    LoadOptions load;
    const fs::path mapper = e.translator ? learned_checkpoints().mapper : learned_checkpoints().mapper_v1;
    load.overrides.push_back({"map.checkpoint=" + mapper.string(), 1});
    if (std::string(e.planner) == "diffusion")
      load.overrides.push_back({"plan.checkpoint=" + learned_checkpoints().planner.string(), 2});
    const Pipeline pipeline = Pipeline::load_file(placement_registry(), kPipelines / e.file, load);
    bool mapped = false, planner = false, translator = false;
    for (const StageSummary& s : pipeline.stages()) {
      if (s.id == "detect") {
        EXPECT_EQ(s.plugin, "gt_instances");
      }
      if (s.id == "translate") {
        translator = true;
        EXPECT_EQ(s.plugin, "rule_based");
      }
      if (s.id == "map") {
        mapped = true;
        EXPECT_EQ(s.plugin, "perceiver");
        if (e.max_plans) {
          EXPECT_EQ(s.params.get<int>("max_plans"), *e.max_plans);
        }
      }
      if (s.id == "plan") {
        planner = true;
        EXPECT_EQ(s.plugin, e.planner);
        EXPECT_EQ(s.costs.size(), e.costs);
        EXPECT_EQ(s.params.get<bool>("exact_check"), e.exact_check);
        if (e.guidance) {
          EXPECT_EQ(s.params.get<bool>("guidance"), *e.guidance);
        }
      }
    }
    EXPECT_TRUE(mapped);
    EXPECT_TRUE(planner);
    EXPECT_EQ(translator, e.translator);
  }
}

// `gopla validate` as a user runs it, from the source tree: no checkpoint
// needed; with --graph the stages are built, their checkpoints found through
// GOPLA_MODELS_DIR (models/mapper.pt -> $GOPLA_MODELS_DIR/mapper.pt).
TEST(LearnedPipelines, TheGoplaCommandValidatesThem) {
  std::string files;
  for (const Expected& e : expected_files()) files += " 'pipelines/" + std::string(e.file) + "'";
  const auto plain = gopla_testing::run_shell(
      "cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH -u GOPLA_MODELS_DIR '" GOPLA_BIN "' validate" +
      files);
  EXPECT_EQ(plain.status, 0) << plain.err;
  for (const Expected& e : expected_files())
    EXPECT_NE(plain.out.find(std::string(e.file) + ": ok"), std::string::npos);

  const auto graph = gopla_testing::run_shell(
      "cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH GOPLA_MODELS_DIR='" +
      learned_checkpoints().dir.string() + "' '" GOPLA_BIN "' validate --graph pipelines/gopla.yaml");
  EXPECT_EQ(graph.status, 0) << graph.err;
  EXPECT_NE(graph.out.find("map: mapper perceiver"), std::string::npos) << graph.out;
  EXPECT_NE(graph.out.find("plan: planner diffusion"), std::string::npos) << graph.out;
}

// Sets an environment variable and the current directory for one test, and puts them back.
class Environment {
 public:
  Environment(const fs::path& cwd, const char* models_dir) : cwd_(fs::current_path()) {
    if (const char* v = std::getenv("GOPLA_MODELS_DIR")) old_ = v;
    if (models_dir != nullptr) {
      ::setenv("GOPLA_MODELS_DIR", models_dir, 1);
    } else {
      ::unsetenv("GOPLA_MODELS_DIR");
    }
    fs::current_path(cwd);
  }
  ~Environment() {
    fs::current_path(cwd_);
    if (old_) {
      ::setenv("GOPLA_MODELS_DIR", old_->c_str(), 1);
    } else {
      ::unsetenv("GOPLA_MODELS_DIR");
    }
  }

 private:
  fs::path cwd_;
  std::optional<std::string> old_;
};

bool same(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

TEST(LearnedCheckpoint, RelativePathsAreLookedUpInOrder) {
  const fs::path root = learned_checkpoints().dir / "lookup";
  fs::create_directories(root / "cwd/models");
  fs::create_directories(root / "env/models");
  const auto touch = [](const fs::path& p) { std::ofstream(p) << "x"; };
  touch(root / "env/x.pt");
  touch(root / "env/models/y.pt");
  {
    const Environment env(root / "cwd", (root / "env").c_str());
    // Absolute: as it is.
    EXPECT_TRUE(
        same(placement::resolve_checkpoint((root / "env/x.pt").string(), "t", "mapper"), root / "env/x.pt"));
    // $GOPLA_MODELS_DIR/PATH, then its file name alone there.
    EXPECT_TRUE(same(placement::resolve_checkpoint("models/y.pt", "t", "mapper"), root / "env/models/y.pt"));
    EXPECT_TRUE(same(placement::resolve_checkpoint("models/x.pt", "t", "mapper"), root / "env/x.pt"));
    // The current directory first.
    touch(root / "cwd/models/x.pt");
    EXPECT_TRUE(same(placement::resolve_checkpoint("models/x.pt", "t", "mapper"), root / "cwd/models/x.pt"));
    // Nowhere: every place is named.
    try {
      (void)placement::resolve_checkpoint("models/z.pt", "t", "mapper");
      FAIL() << "no error";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("lookup/cwd/models/z.pt"), std::string::npos) << m;
      EXPECT_NE(m.find("lookup/env/models/z.pt"), std::string::npos) << m;
      EXPECT_NE(m.find("lookup/env/z.pt"), std::string::npos) << m;
      EXPECT_NE(m.find((install::data_directory() / "models/z.pt").lexically_normal().string()),
                std::string::npos)
          << m;
    }
    // Last, gopla's data folder: the shipped checkpoints.
    EXPECT_TRUE(same(placement::resolve_checkpoint("models/mapper.pt", "t", "mapper"),
                     install::data_directory() / "models/mapper.pt"));
  }
  {
    // Without GOPLA_MODELS_DIR: the current directory, then the source tree.
    const Environment env(root / "env", nullptr);
    EXPECT_TRUE(same(placement::resolve_checkpoint("x.pt", "t", "mapper"), root / "env/x.pt"));
    EXPECT_THROW((void)placement::resolve_checkpoint("models/x.pt", "t", "mapper"), InputError);
  }
}

}  // namespace
}  // namespace gopla::test
