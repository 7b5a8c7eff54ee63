// `gopla bench` as a user runs it, on a few cases per split: the table and the
// report, the same report again from the same seed (and other --jobs), a
// gallery, and bad input refused with exit status 2 and a message naming it.
// The real split runs where the shared data is present (GOPLA_SHARED_DATA).
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gopla/evaluation/ground_truth.hpp"
#include "gopla/evaluation/splits.hpp"
#include "gopla/geometry/object_descriptor.hpp"
#include "run_shell.hpp"

namespace {

namespace fs = std::filesystem;
using gopla_testing::run_shell;
using gopla_testing::ShellOutcome;

ShellOutcome gopla(const std::string& args) {
  return run_shell("cd '" GOPLA_SOURCE_DIR
                   "' && env -u GOPLA_PLUGIN_PATH GOPLA_SHARED_DATA='" GOPLA_SHARED_DATA "' '" GOPLA_BIN
                   "' " +
                   args);
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

bool have_real_data() {
  return fs::is_directory(fs::path(GOPLA_SHARED_DATA) / "real" / "mosd");
}

// The outcomes without timings: what must not change between runs.
nlohmann::json verdicts(const nlohmann::json& report) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : report.at("pipelines"))
    for (auto c : p.at("cases")) {
      c.erase("stage_ms");
      c.erase("total_ms");
      if (c.contains("recognition"))  // only the first run asks for them
        for (auto& r : c.at("recognition")) r.erase("descriptor");
      out.push_back(c);
    }
  return out;
}

class BenchCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("gopla-bench-cli-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    splits_ = "--split syn-easy --split syn-hard";
    if (have_real_data()) splits_ += " --split real";
    first_ = gopla("bench " + splits_ +
                   " --pipeline pipelines/gopla-offline.yaml --pipeline pipelines/baselines/box_sampler.yaml"
                   " --cases 2 --seed 3 --jobs 2 --descriptors --cache '" +
                   (root_ / "cache").string() + "' --out '" + (root_ / "a.json").string() + "' --markdown '" +
                   (root_ / "t.md").string() + "' --gallery '" + (root_ / "gallery").string() +
                   "' --gallery-size 1");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path root_;
  static std::string splits_;
  static ShellOutcome first_;
};
fs::path BenchCli::root_;
std::string BenchCli::splits_;
ShellOutcome BenchCli::first_;

TEST_F(BenchCli, PrintsTheTableAndWritesTheReport) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  EXPECT_NE(first_.out.find("| gopla-offline |"), std::string::npos) << first_.out;
  EXPECT_NE(first_.out.find("syn-hard PA"), std::string::npos) << first_.out;
  const nlohmann::json report = read_json(root_ / "a.json");
  EXPECT_EQ(report.at("gopla_bench"), 1);
  ASSERT_EQ(report.at("pipelines").size(), 2u);
  const std::size_t splits = have_real_data() ? 3 : 2;
  for (const auto& p : report.at("pipelines")) {
    EXPECT_EQ(p.at("cases").size(), 2 * splits);
    for (const auto& [split, rates] : p.at("rates").items()) {
      EXPECT_EQ(rates.at("cases"), 2);
      EXPECT_LE(rates.at("SR").get<double>(), rates.at("PA").get<double>());
      EXPECT_LE(rates.at("SR").get<double>(), rates.at("PP").get<double>());
    }
    EXPECT_FALSE(p.at("latency_ms").empty());
    // Both pipelines detect with gt_instances: their masks are the labels,
    // the real frames' and the generated scenes' alike, scored per split.
    const auto& segmentation = p.at("segmentation");
    EXPECT_EQ(segmentation.size(), splits) << segmentation.dump();
    EXPECT_EQ(segmentation.contains("real"), have_real_data());
    for (const auto& [split, seg] : segmentation.items()) {
      EXPECT_GE(seg.at("frames").get<int>(), 1) << split;
      EXPECT_DOUBLE_EQ(seg.at("f_measure").get<double>(), 1.0) << split << seg.dump();
      EXPECT_EQ(seg.at("found"), seg.at("objects")) << split << seg.dump();
      EXPECT_GT(seg.at("objects").get<int>(), 0) << split;
    }
    EXPECT_TRUE(p.at("recognition").contains("syn-easy"));
    for (const auto& c : p.at("cases")) {
      EXPECT_TRUE(c.contains("status"));
      if (c.at("status") == "placed") {
        EXPECT_TRUE(c.contains("plans"));
      }
      EXPECT_EQ(c.at("success").get<bool>(), c.at("failure").get<std::string>().empty()) << c.dump();
    }
  }
  std::ifstream table(root_ / "t.md");
  std::string line;
  std::getline(table, line);
  EXPECT_NE(line.find("syn-easy PA"), std::string::npos);
  EXPECT_TRUE(fs::exists(root_ / "gallery" / "index.md"));
}

// --descriptors: every found object's recogniser input beside its segment,
// for comparing generated and real segments per category.
TEST_F(BenchCli, DescriptorsComeWithTheSegmentsTheyDescribe) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  int described = 0;
  const nlohmann::json report = read_json(root_ / "a.json");
  for (const auto& p : report.at("pipelines"))
    for (const auto& c : p.at("cases")) {
      if (!c.contains("recognition")) continue;
      for (const auto& r : c.at("recognition")) {
        ASSERT_EQ(r.contains("segment"), r.at("predicted") != "") << r.dump();
        if (!r.contains("descriptor")) continue;
        EXPECT_TRUE(r.contains("guesses")) << r.dump();
        EXPECT_EQ(r.at("descriptor").size(),
                  static_cast<std::size_t>(gopla::geometry::kObjectDescriptorSize));
        ++described;
      }
    }
  EXPECT_GT(described, 0);
}

TEST_F(BenchCli, TheSameSeedGivesTheSameReportWhateverTheJobs) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const ShellOutcome again =
      gopla("bench " + splits_ +
            " --pipeline pipelines/gopla-offline.yaml --pipeline "
            "pipelines/baselines/box_sampler.yaml --cases 2 --seed 3 --jobs 1 --cache '" +
            (root_ / "cache").string() + "' --out '" + (root_ / "b.json").string() + "'");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(verdicts(read_json(root_ / "a.json")), verdicts(read_json(root_ / "b.json")));
}

// Several seeds pool one data set each into the split; every rate has its
// interval. (A cache of its own: other tests read the first cached data set.)
TEST_F(BenchCli, SeveralSeedsPoolTheirCasesWithIntervals) {
  const ShellOutcome o = gopla(
      "bench --split syn-easy --pipeline pipelines/baselines/box_sampler.yaml"
      " --cases 1 --seed 3 --seed 4 --jobs 1 --cache '" +
      (root_ / "cache-seeds").string() + "' --out '" + (root_ / "seeds.json").string() + "'");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json report = read_json(root_ / "seeds.json");
  EXPECT_EQ(report.at("seeds"), nlohmann::json::array({3, 4}));
  const auto& cases = report.at("pipelines").at(0).at("cases");
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_NE(cases[0].at("id").get<std::string>().find("seed3/"), std::string::npos) << cases[0].at("id");
  EXPECT_NE(cases[1].at("id").get<std::string>().find("seed4/"), std::string::npos) << cases[1].at("id");
  const auto& rates = report.at("pipelines").at(0).at("rates").at("syn-easy");
  EXPECT_EQ(rates.at("cases"), 2);
  const auto ci = rates.at("SR_ci95");
  EXPECT_LE(ci[0].get<double>(), rates.at("SR").get<double>());
  EXPECT_GE(ci[1].get<double>(), rates.at("SR").get<double>());
  EXPECT_NE(o.out.find("–"), std::string::npos) << "the table shows the intervals: " << o.out;
}

// The generator's own ground-truth pose of every cached synthetic case passes
// the judges: the splits and the metrics agree on what a right answer is.
TEST_F(BenchCli, TheTruthOfEverySyntheticCaseSucceeds) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  std::size_t judged = 0;
  for (const auto& entry : fs::directory_iterator(root_ / "cache")) {
    const std::string split = entry.path().filename().string().substr(0, 8);  // syn-easy, syn-hard
    for (const gopla::evaluation::BenchCase& c :
         gopla::evaluation::read_generated_cases(entry.path(), split)) {
      const nlohmann::json sample = read_json(c.scene / "sample.json");
      Eigen::Matrix4d T;
      for (int k = 0; k < 16; ++k)
        T(k / 4, k % 4) = sample.at("pose").at("T_CO").at(k / 4).at(k % 4).get<double>();
      const auto truth = gopla::evaluation::GroundTruth::for_case(c);
      const gopla::evaluation::Verdict v = truth.judge(c.model->mesh, T, c.plans);
      EXPECT_TRUE(v.accurate) << c.id << " " << c.instruction;
      EXPECT_TRUE(v.plausible()) << c.id << " " << v.plausibility.why;
      ++judged;
    }
  }
  EXPECT_EQ(judged, 4u);
}

// A data set of the user's own (here: a cached split) is one more column.
TEST_F(BenchCli, AGeneratedDataSetIsASplitOfItsOwn) {
  ASSERT_EQ(first_.status, 0) << first_.err;
  const fs::path dataset = fs::directory_iterator(root_ / "cache")->path();
  const ShellOutcome run = gopla("bench --dataset '" + dataset.string() +
                                 "' --pipeline pipelines/gopla-offline.yaml --jobs 1 --out '" +
                                 (root_ / "own.json").string() + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find(dataset.filename().string() + " PA"), std::string::npos) << run.out;
  const nlohmann::json report = read_json(root_ / "own.json");
  EXPECT_EQ(report.at("pipelines").at(0).at("rates").at(dataset.filename().string()).at("cases"), 2);
}

TEST_F(BenchCli, BadInputIsRefusedWithItsName) {
  const ShellOutcome split = gopla("bench --split syn-medium --pipeline pipelines/gopla-offline.yaml");
  EXPECT_EQ(split.status, 2);
  EXPECT_NE((split.out + split.err).find("syn-medium"), std::string::npos) << split.err;
  const ShellOutcome nothing = gopla("bench --pipeline pipelines/gopla-offline.yaml");
  EXPECT_EQ(nothing.status, 2);
  EXPECT_NE(nothing.err.find("--split or a --dataset"), std::string::npos) << nothing.err;
  const ShellOutcome pipeline = gopla("bench --split syn-easy --pipeline no/such.yaml");
  EXPECT_EQ(pipeline.status, 2);
  EXPECT_NE((pipeline.out + pipeline.err).find("no/such.yaml"), std::string::npos) << pipeline.err;
  fs::create_directories(root_ / "real" / "mosd");
  std::ofstream(root_ / "real" / "mosd" / "test44.pcd") << "never read: the cases file is refused first";
  const fs::path cases = root_ / "bad-cases.yaml";
  std::ofstream(cases) << "gopla_bench_cases: 1\ncases:\n  - id: x\n    frame: test44\n";
  const ShellOutcome file =
      gopla("bench --split real --pipeline pipelines/gopla-offline.yaml --cases-file '" + cases.string() +
            "' --data '" + root_.string() + "'");
  EXPECT_EQ(file.status, 2);
  EXPECT_NE(file.err.find("bad-cases.yaml"), std::string::npos) << file.err;
  // The confusion picture is a PNG, checked before any placement.
  const ShellOutcome picture =
      gopla("bench --split syn-easy --pipeline pipelines/gopla-offline.yaml --confusion '" +
            (root_ / "confusion.txt").string() + "'");
  EXPECT_EQ(picture.status, 2);
  EXPECT_NE(picture.err.find("--confusion"), std::string::npos) << picture.err;
}

}  // namespace
