// gopla dataset stats and gopla dataset show, run as a user runs them, on a
// tiny data set made once by `gopla datagen`: the statistics must agree with
// the samples' own sample.json files, the sheet must have its size and its
// projected points must land on their own instances, and broken data sets
// must be refused with exit status 2 and a message naming the file or index.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_shell.hpp"

namespace {

namespace fs = std::filesystem;
using gopla_testing::run_shell;
using gopla_testing::ShellOutcome;

ShellOutcome gopla(const std::string& args) {
  return run_shell("cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH '" GOPLA_BIN "' " + args);
}

// A path quoted for the shell (appended piecewise: GCC 12 warns, wrongly, on "'" + s + "'").
std::string quoted(const fs::path& p) {
  std::string out(1, '\'');
  out.append(p.string());
  out.push_back('\'');
  return out;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian).
std::pair<int, int> png_size(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(24, '\0');
  in.read(head.data(), 24);
  if (!in || head.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    int v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(head[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

class DatasetCli : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("gopla-dataset-cli-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    dataset_ = root_ / "ds";
    const ShellOutcome r = gopla("datagen --pipeline pipelines/datagen/gopla.yaml --out " + quoted(dataset_) +
                                 " --samples 3 --seed 1 -q");
    if (r.status != 0) setup_error_ = "gopla datagen failed (" + std::to_string(r.status) + "): " + r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  void SetUp() override { ASSERT_TRUE(setup_error_.empty()) << setup_error_; }

  // A copy of the data set to break.
  static fs::path copy_of_dataset(const std::string& name) {
    const fs::path copy = root_ / name;
    fs::remove_all(copy);
    fs::copy(dataset_, copy, fs::copy_options::recursive);
    return copy;
  }

  // Every listed sample's sample.json.
  static std::vector<nlohmann::json> samples() {
    std::vector<nlohmann::json> out;
    const nlohmann::json index =
        read_json(dataset_ / "index.json");  // kept: a range-for over a temporary's member dangles
    for (const auto& e : index["entries"])
      out.push_back(read_json(dataset_ / e["dir"].get<std::string>() / "sample.json"));
    return out;
  }

  static inline fs::path root_, dataset_;
  static inline std::string setup_error_;
};

std::uint64_t sum_of(const nlohmann::json& counts) {
  std::uint64_t total = 0;
  for (const auto& [key, n] : counts.items()) total += n.get<std::uint64_t>();
  return total;
}

TEST_F(DatasetCli, StatsJsonAddsUp) {
  const ShellOutcome r = gopla("dataset stats " + quoted(dataset_) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json stats = nlohmann::json::parse(r.out);
  const nlohmann::json index = read_json(dataset_ / "index.json");
  const std::vector<nlohmann::json> all = samples();
  const auto n = all.size();

  EXPECT_EQ(stats["requested"], 3);
  EXPECT_EQ(stats["samples"], n);
  EXPECT_EQ(stats["samples"].get<std::uint64_t>() + stats["failed"].get<std::uint64_t>(), 3u);
  EXPECT_EQ(stats["failed"], index["failed"].size());
  EXPECT_EQ(sum_of(stats["categories"]), n);
  EXPECT_EQ(sum_of(stats["sources"]), n);
  EXPECT_EQ(sum_of(stats["attempts"]["by_attempt"]), n);

  std::map<std::string, std::uint64_t> categories, relations;
  std::uint64_t plans = 0, retries = 0, dropped = 0, colliding_before = 0, objects_before = 0;
  std::vector<double> objects;
  for (const nlohmann::json& s : all) {
    ++categories[s["object"]["category"].get<std::string>()];
    for (const auto& p : s["plans"]) ++relations[p["relation"].get<std::string>()];
    plans += s["plans"].size();
    retries += s["attempt"].get<std::uint64_t>();
    objects.push_back(s["scene_objects"].get<double>());
    ASSERT_TRUE(s.contains("refinement")) << "pipelines/datagen/gopla.yaml has a refiner";
    dropped += s["refinement"]["dropped"].size();
    colliding_before += s["refinement"]["colliding_before"].size();
    objects_before += s["refinement"]["objects_before"].get<std::uint64_t>();
  }
  EXPECT_EQ(stats["categories"], nlohmann::json(categories));
  EXPECT_EQ(stats["relations"], nlohmann::json(relations));
  EXPECT_EQ(stats["plans"], plans);
  EXPECT_EQ(sum_of(stats["relations"]), plans);
  EXPECT_DOUBLE_EQ(stats["plans_per_sample"]["total"].get<double>(), static_cast<double>(plans));
  EXPECT_EQ(stats["attempts"]["retries"], retries);

  std::sort(objects.begin(), objects.end());
  const nlohmann::json& o = stats["objects_per_scene"];
  EXPECT_EQ(o["min"].get<double>(), objects.front());
  EXPECT_EQ(o["max"].get<double>(), objects.back());
  const std::size_t half = objects.size() / 2;
  const double median = objects.size() % 2 == 1 ? objects[half] : 0.5 * (objects[half - 1] + objects[half]);
  EXPECT_DOUBLE_EQ(o["median"].get<double>(), median);
  EXPECT_LE(o["min"].get<double>(), o["mean"].get<double>());
  EXPECT_LE(o["mean"].get<double>(), o["max"].get<double>());

  const nlohmann::json& refinement = stats["refinement"];
  ASSERT_TRUE(refinement.is_object());
  EXPECT_EQ(refinement["samples"], n);
  EXPECT_EQ(refinement["objects_before"], objects_before);
  EXPECT_EQ(refinement["colliding_before"]["objects"], colliding_before);
  EXPECT_EQ(refinement["dropped"]["objects"], dropped);
  EXPECT_DOUBLE_EQ(refinement["dropped_per_sample"]["total"].get<double>(), static_cast<double>(dropped));
  EXPECT_LE(refinement["colliding_before"]["samples"].get<std::uint64_t>(), n);
  EXPECT_LE(refinement["dropped"]["objects"].get<std::uint64_t>(),
            refinement["colliding_after_passes"]["objects"].get<std::uint64_t>() +
                refinement["colliding_before"]["objects"].get<std::uint64_t>());
}

TEST_F(DatasetCli, StatsTextHasItsTables) {
  const ShellOutcome r = gopla("dataset stats " + quoted(dataset_));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* needle : {"samples written", "of 3 requested", "objects per scene", "plans per sample",
                             "instructions per sample", "object to place", "relation", "collision refinement",
                             "colliding before refinement", "dropped", "source"})
    EXPECT_NE(r.out.find(needle), std::string::npos) << needle << " in\n" << r.out;
  for (const nlohmann::json& s : samples()) {
    EXPECT_NE(r.out.find(s["object"]["category"].get<std::string>()), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(s["source"].get<std::string>()), std::string::npos) << r.out;
  }
}

TEST_F(DatasetCli, StatsSaysWhenThereWasNoRefiner) {
  const fs::path copy = copy_of_dataset("no-refiner");
  const nlohmann::json index = read_json(copy / "index.json");
  for (const auto& e : index["entries"]) {
    const fs::path file = copy / e["dir"].get<std::string>() / "sample.json";
    nlohmann::json s = read_json(file);
    s.erase("refinement");
    std::ofstream(file) << s.dump(1);
  }
  const ShellOutcome text = gopla("dataset stats " + quoted(copy));
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("no refiner"), std::string::npos) << text.out;
  const ShellOutcome json = gopla("dataset stats " + quoted(copy) + " --json");
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_TRUE(nlohmann::json::parse(json.out)["refinement"].is_null());
}

TEST_F(DatasetCli, ShowWritesASheetWhosePointsLandOnTheirInstances) {
  const nlohmann::json index = read_json(dataset_ / "index.json");
  ASSERT_FALSE(index["entries"].empty());
  const auto idx = index["entries"].back()["index"].get<std::uint64_t>();
  const fs::path png = root_ / "sheets" / "sample.png";
  const ShellOutcome r =
      gopla("dataset show " + quoted(dataset_) + " " + std::to_string(idx) + " --out " + quoted(png));
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_EQ(png_size(png), std::make_pair(1920, 1384));
  // "K of M scene points project onto their own instance": the support frame,
  // the camera and the labels agree (a wrong transform lands points elsewhere).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m,
      std::regex(R"((\d+) of (\d+) scene points project onto their own instance \((\d+) of (\d+) object)")))
      << r.out;
  const double on_own = std::stod(m[1]), projected = std::stod(m[2]);
  const double object_on_own = std::stod(m[3]), object_projected = std::stod(m[4]);
  EXPECT_GT(projected, 1500) << "most of the 2048 points are in view";
  EXPECT_GE(on_own / projected, 0.9) << r.out;
  // Object points: a transform off by a few centimetres would still keep table points on the table.
  EXPECT_GT(object_projected, 100) << r.out;
  EXPECT_GE(object_on_own / object_projected, 0.85) << r.out;
}

TEST_F(DatasetCli, ShowColoursByOnePlanOnRequest) {
  const fs::path png = root_ / "sheets" / "plan0.png";
  const auto idx = read_json(dataset_ / "index.json")["entries"][0]["index"].get<std::uint64_t>();
  const std::string base = "dataset show " + quoted(dataset_) + " " + std::to_string(idx);
  const ShellOutcome ok = gopla(base + " --plan 0 --out " + quoted(png));
  EXPECT_EQ(ok.status, 0) << ok.err;
  const ShellOutcome bad = gopla(base + " --plan 99 --out " + quoted(png));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--plan 99"), std::string::npos) << bad.err;
}

TEST_F(DatasetCli, AFolderThatIsNotADataSetIsRefused) {
  const fs::path empty = root_ / "not-a-dataset";
  fs::create_directories(empty);
  for (const std::string& cmd : {"dataset stats " + quoted(empty),
                                 "dataset show " + quoted(empty) + " 0 --out " + quoted(root_ / "x.png")}) {
    const ShellOutcome r = gopla(cmd);
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_NE(r.err.find((empty / "index.json").string()), std::string::npos) << r.err;
  }
  const ShellOutcome missing = gopla("dataset stats " + quoted(root_ / "no-such-folder"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no-such-folder: no such folder"), std::string::npos) << missing.err;
}

TEST_F(DatasetCli, AnUnknownIndexIsRefused) {
  const ShellOutcome r = gopla("dataset show " + quoted(dataset_) + " 99 --out " + quoted(root_ / "x.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no sample with index 99"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("index.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root_ / "x.png"));
}

TEST_F(DatasetCli, AMissingSampleFolderIsNamed) {
  const fs::path copy = copy_of_dataset("missing-sample");
  const std::string dir = read_json(copy / "index.json")["entries"][0]["dir"].get<std::string>();
  fs::remove_all(copy / dir);
  const ShellOutcome r = gopla("dataset stats " + quoted(copy));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find((copy / dir).string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
}

TEST_F(DatasetCli, InvalidJsonIsNamed) {
  const fs::path copy = copy_of_dataset("invalid-json");
  const std::string dir = read_json(copy / "index.json")["entries"][0]["dir"].get<std::string>();
  std::ofstream(copy / dir / "sample.json") << "{ \"object\": ";
  const ShellOutcome stats = gopla("dataset stats " + quoted(copy) + " --json");
  EXPECT_EQ(stats.status, 2);
  EXPECT_NE(stats.err.find((copy / dir / "sample.json").string() + ": invalid JSON"), std::string::npos)
      << stats.err;
  std::ofstream(copy / "index.json") << "[1, 2";
  const ShellOutcome index = gopla("dataset stats " + quoted(copy));
  EXPECT_EQ(index.status, 2);
  EXPECT_NE(index.err.find((copy / "index.json").string() + ": invalid JSON"), std::string::npos)
      << index.err;
}

TEST_F(DatasetCli, ShowWantsAPngFile) {
  const ShellOutcome r =
      gopla("dataset show " + quoted(dataset_) + " 0 --out " + quoted(root_ / "sheet.jpg"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("sheet.jpg: --out must name a .png file"), std::string::npos) << r.err;
}

}  // namespace
