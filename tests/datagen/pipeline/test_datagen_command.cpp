// The gopla datagen command: output, a killed run resumed, bad arguments, mpirun.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "dataset_support.hpp"
#include "run_shell.hpp"

namespace {

using namespace gopla_testing;

std::string gopla(const std::string& args) {
  return "cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH '" GOPLA_BIN "' " + args;
}

std::string datagen_args(const fs::path& out, int samples) {
  return "datagen --pipeline pipelines/datagen/gopla.yaml --out '" + out.string() + "' --samples " +
         std::to_string(samples) + " --seed 7";
}

// The samples of `a` that `b` has too must be byte-identical, and `b` must have all of `count`.
void expect_same_samples(const fs::path& a, const fs::path& b, int count) {
  for (int i = 0; i < count; ++i) {
    const std::string name =
        "samples/" + gopla::datagen::sample_folder_name(static_cast<std::uint64_t>(i), 6);
    const auto x = tree_contents(a / name);
    const auto y = tree_contents(b / name);
    EXPECT_FALSE(y.empty()) << b / name;
    EXPECT_EQ(x.size(), y.size()) << name;
    for (const auto& [file, bytes] : x)
      EXPECT_TRUE(y.count(file) && y.at(file) == bytes) << name << "/" << file;
  }
}

TEST(DatagenCommand, WritesTheDataSetAndReportsTheRate) {
  const fs::path out = scratch_dir("cli");
  const ShellOutcome r = run_shell(gopla(datagen_args(out, 2) + " --json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["written"], 2);
  EXPECT_GT(summary["samples_per_second"].get<double>(), 0);
  EXPECT_TRUE(summary["ms_per_sample_by_stage"].contains("label"));
  // Not a terminal: plain progress lines, no carriage returns.
  EXPECT_NE(r.err.find("datagen: 2/2 samples"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  expect_same_samples(reference_dataset(), out, 2);
}

TEST(DatagenCommand, AKilledRunResumesToTheSameBytes) {
  const fs::path out = scratch_dir("killed");
  const fs::path pid_file = out.parent_path() / "killed.pid";
  // In the background, its output away from run_shell's pipe (which would wait for it).
  run_shell("(" + gopla(datagen_args(out, 6) + " -q") + ") > /dev/null 2>&1 & echo $! > '" +
            pid_file.string() + "'");
  // Kill it as soon as the first sample is in place (SIGKILL: no clean-up).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "samples/000000/sample.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  run_shell("pkill -9 -f -- '--out " + out.string() + "'; sleep 0.2");
  ASSERT_FALSE(fs::exists(out / "index.json")) << "the run ended before it was killed";
  const ShellOutcome r = run_shell(gopla(datagen_args(out, 6) + " --json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  EXPECT_GE(summary["skipped"].get<int>(), 1);
  for (const auto& e : fs::directory_iterator(out / "samples"))
    EXPECT_EQ(e.path().filename().string().rfind(".partial", 0), std::string::npos) << e.path();
  expect_same_samples(reference_dataset(), out, 6);
  const auto a = tree_contents(reference_dataset()), b = tree_contents(out);
  EXPECT_TRUE(a.at("index.json") == b.at("index.json"));
}

TEST(DatagenCommand, BadArgumentsAreExplained) {
  const fs::path out = scratch_dir("bad-args");
  ShellOutcome r = run_shell(gopla(datagen_args(out, 2) + " --shard 3/2"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--shard '3/2'"), std::string::npos) << r.err;
  r = run_shell(
      gopla("datagen --pipeline pipelines/datagen/nope.yaml --out '" + out.string() + "' --samples 1"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope.yaml"), std::string::npos) << r.err;
  r = run_shell(gopla(datagen_args(out, 0)));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--samples"), std::string::npos) << r.err;
}

TEST(DatagenCommand, ShardsByRankUnderMpirun) {
  if (!GOPLA_MPI_BUILT) GTEST_SKIP() << "built without MPI (GOPLA_MPI)";
  const fs::path out = scratch_dir("mpi");
  const ShellOutcome r = run_shell("cd '" GOPLA_SOURCE_DIR
                                   "' && env -u GOPLA_PLUGIN_PATH OMPI_ALLOW_RUN_AS_ROOT=1 "
                                   "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader "
                                   "mpirun --oversubscribe -np 2 '" GOPLA_BIN "' " +
                                   datagen_args(out, 6) + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "index.shard-0-of-2.json"));
  ASSERT_TRUE(fs::exists(out / "index.shard-1-of-2.json"));
  const auto a = tree_contents(reference_dataset()), b = tree_contents(out);
  ASSERT_TRUE(b.count("index.json")) << "rank 0 did not merge the index";
  EXPECT_TRUE(a.at("index.json") == b.at("index.json"));
  expect_same_samples(reference_dataset(), out, 6);
}

}  // namespace
