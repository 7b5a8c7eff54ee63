// `gopla train` as a user runs it: bad input refused with status 2, the loss
// plot drawn from a CSV log (and a broken log refused with its line), and a
// tiny training end to end on a data set made once by `gopla datagen`: both
// models, resuming, and Ctrl-C saving a resumable state with status 130.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "gopla/kernel/error.hpp"
#include "gopla/nn/checkpoint.hpp"
#include "gopla/nn/training.hpp"
#include "run_shell.hpp"
#include "training_plot.hpp"

namespace {

namespace fs = std::filesystem;
using gopla_testing::ShellOutcome;

// Runs `gopla ARGS` from the source tree, alone (no plugin path, not a rank of a distributed run).
ShellOutcome run_gopla(const std::string& args) {
  return gopla_testing::run_shell(
      "cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH -u RANK -u WORLD_SIZE '" GOPLA_BIN "' " + args);
}

// A path quoted for the shell (appended piecewise: GCC 12 warns, wrongly, on "'" + s + "'").
std::string quoted(const fs::path& p) {
  std::string out(1, '\'');
  out.append(p.string());
  out.push_back('\'');
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::vector<std::string> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

fs::path scratch_root() {
  return fs::temp_directory_path() / ("gopla-train-cli-" + std::to_string(::getpid()));
}

// The scratch folders of the tests outside the end-to-end suite, removed at exit.
class ScratchCleanup : public testing::Environment {
 public:
  void TearDown() override { fs::remove_all(scratch_root()); }
};
[[maybe_unused]] testing::Environment* const kScratchCleanup =
    testing::AddGlobalTestEnvironment(new ScratchCleanup);

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = scratch_root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const char* const kCsvHeader = "epoch,train_loss,val_loss,lr,seconds,samples_per_second\n";

}  // namespace

TEST(TrainCli, UnknownModelWordIsBadInput) {
  const fs::path dir = fresh_dir("word");
  const ShellOutcome o = run_gopla("train mappr --data " + quoted(dir) + " --out " + quoted(dir / "m.pt"));
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("mappr"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("mapper"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("planner"), std::string::npos) << o.err;
}

TEST(TrainCli, MissingDataFolderIsBadInput) {
  const fs::path dir = fresh_dir("missing");
  const fs::path data = dir / "no-such-data";
  const ShellOutcome o = run_gopla("train mapper --data " + quoted(data) + " --out " + quoted(dir / "m.pt"));
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find(data.string()), std::string::npos) << o.err;
}

TEST(TrainCli, BadConfigItemIsBadInput) {
  const fs::path dir = fresh_dir("config");
  const ShellOutcome o =
      run_gopla("train mapper --data " + quoted(dir) + " --out " + quoted(dir / "m.pt") + " --config width");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("KEY=VALUE"), std::string::npos) << o.err;
}

TEST(TrainingPlot, ThreeRowsMakeAReadablePng) {
  const fs::path dir = fresh_dir("plot");
  std::ofstream(dir / "log.csv") << kCsvHeader << "1,0.9,0.95,1e-4,1.5,10\n2,0.5,0.6,1e-4,1.4,11\n"
                                 << "3,0.3,0.45,1e-4,1.4,11\n";
  gopla::app::write_training_plot(dir / "log.csv", dir / "log.png", "three epochs");
  const cv::Mat img = cv::imread((dir / "log.png").string());
  ASSERT_FALSE(img.empty());
  EXPECT_GT(img.cols, 100);
  EXPECT_GT(img.rows, 100);
  EXPECT_FALSE(fs::exists(dir / "log.png.part"));
}

TEST(TrainingPlot, OneRowAndNoValidationStillPlot) {
  const fs::path dir = fresh_dir("plot-one");
  std::ofstream(dir / "one.csv") << kCsvHeader << "1,0.7,,1e-4,2,5\n";
  gopla::app::write_training_plot(dir / "one.csv", dir / "one.png", "one epoch");
  EXPECT_FALSE(cv::imread((dir / "one.png").string()).empty());
}

TEST(TrainingPlot, MalformedCsvNamesFileAndLine) {
  const fs::path dir = fresh_dir("plot-bad");
  std::ofstream(dir / "bad.csv") << kCsvHeader << "1,0.9,0.95,1e-4,1.5,10\n2,zero,0.6,1e-4,1.4,11\n";
  std::ofstream(dir / "short.csv") << kCsvHeader << "1,0.9,0.95\n";
  std::ofstream(dir / "header.csv") << "epoch,loss\n1,0.9\n";
  const std::pair<const char*, const char*> cases[] = {
      {"bad.csv", "bad.csv:3:"}, {"short.csv", "short.csv:2:"}, {"header.csv", "header.csv:1:"}};
  for (const auto& [file, where] : cases) {
    try {
      gopla::app::write_training_plot(dir / file, dir / "x.png", "bad");
      ADD_FAILURE() << file << " was accepted";
    } catch (const gopla::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(gopla::app::write_training_plot(dir / "none.csv", dir / "x.png", "none"), gopla::InputError);
}

// The trainings share one tiny data set: made once per run of this suite.
class TrainEndToEnd : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("gopla-train-e2e-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    data_ = root_ / "data";
    const ShellOutcome r = run_gopla("datagen --pipeline pipelines/datagen/no_augmentation.yaml --out " +
                                     quoted(data_) + " --samples 6 --seed 1 --jobs 2 -q");
    if (r.status != 0) setup_error_ = "gopla datagen failed (" + std::to_string(r.status) + "): " + r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  void SetUp() override { ASSERT_TRUE(setup_error_.empty()) << setup_error_; }

  // The options of a training small enough for a test on two cores.
  static std::string tiny(const std::string& model, const fs::path& out, int epochs) {
    const std::string config = model == "mapper" ? " --config width=16 --config latents=4"
                                                 : " --config width=32 --config blocks=1 --config steps=10";
    return "train " + model + " --data " + quoted(data_) + " --out " + quoted(out) + " --epochs " +
           std::to_string(epochs) + " --limit 6 --val-split 0.34 --threads 1" + config;
  }

  static inline fs::path root_, data_;
  static inline std::string setup_error_;
};

TEST_F(TrainEndToEnd, BothModelsWriteCheckpointLogAndPlot) {
  for (const std::string model : {"mapper", "planner"}) {
    SCOPED_TRACE(model);
    const fs::path out = root_ / model / "m.pt";
    const ShellOutcome o = run_gopla(tiny(model, out, 2));
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(fs::is_regular_file(out));
    const fs::path csv = gopla::nn::log_path(out);
    ASSERT_TRUE(fs::is_regular_file(csv));
    const std::vector<std::string> rows = lines_of(csv);
    ASSERT_EQ(rows.size(), 3U) << read_text(csv);
    EXPECT_EQ(rows[0] + "\n", kCsvHeader);
    EXPECT_FALSE(cv::imread((root_ / model / "m.png").string()).empty());
    // Progress went to stderr, the summary to stdout.
    EXPECT_NE(o.err.find("epoch 2/2"), std::string::npos) << o.err;
    EXPECT_NE(o.out.find(out.string()), std::string::npos) << o.out;
    EXPECT_NE(o.out.find(csv.string()), std::string::npos) << o.out;
    const gopla::nn::CheckpointInfo info = gopla::nn::read_checkpoint_info(out);
    EXPECT_EQ(info.model, model);
    EXPECT_NE(info.command.find("train " + model + " --data"), std::string::npos) << info.command;
  }
}

// --config takes true and false as booleans (the recogniser's `balanced`).
TEST_F(TrainEndToEnd, ConfigTakesBooleans) {
  const fs::path out = root_ / "balanced" / "r.pt";
  const ShellOutcome o =
      run_gopla("train recogniser --data " + quoted(data_) + " --out " + quoted(out) +
                " --epochs 1 --limit 6 --val-split 0.34 --threads 1 --config balanced=true -q");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(gopla::nn::read_checkpoint_info(out).config.value("balanced", false), true);
}

TEST_F(TrainEndToEnd, PlotGoesWherePlotSays) {
  const fs::path out = root_ / "plot-flag" / "m.pt";
  const fs::path png = root_ / "plot-flag" / "curves.png";
  const ShellOutcome o = run_gopla(tiny("mapper", out, 1) + " --plot " + quoted(png) + " -q");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_FALSE(cv::imread(png.string()).empty());
  EXPECT_TRUE(o.out.empty()) << o.out;  // --quiet: no summary
  EXPECT_EQ(o.err.find("epoch 1/1"), std::string::npos) << o.err;
}

TEST_F(TrainEndToEnd, ResumeContinuesTheLog) {
  const fs::path out = root_ / "resume" / "m.pt";
  const ShellOutcome first = run_gopla(tiny("mapper", out, 1));
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_TRUE(fs::is_regular_file(gopla::nn::resume_path(out)));
  ASSERT_EQ(lines_of(gopla::nn::log_path(out)).size(), 2U);
  const ShellOutcome second = run_gopla(tiny("mapper", out, 2) + " --resume");
  ASSERT_EQ(second.status, 0) << second.err;
  const std::vector<std::string> rows = lines_of(gopla::nn::log_path(out));
  ASSERT_EQ(rows.size(), 3U) << read_text(gopla::nn::log_path(out));
  EXPECT_EQ(rows[1].substr(0, 2), "1,");
  EXPECT_EQ(rows[2].substr(0, 2), "2,");
}

TEST_F(TrainEndToEnd, CtrlCSavesAResumableStateAndExits130) {
  const fs::path dir = root_ / "sigint";
  fs::create_directories(dir);
  const fs::path out = dir / "m.pt", err_file = dir / "stderr.txt";
  const std::vector<std::string> args = {
      GOPLA_BIN, "train", "mapper",      "--data", data_,       "--out", out,        "--epochs", "1000",
      "--limit", "6",     "--val-split", "0.34",   "--threads", "1",     "--config", "width=16"};
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // The child: the default SIGINT action (a test runner may ignore it), output to files.
    ::signal(SIGINT, SIG_DFL);
    ::unsetenv("GOPLA_PLUGIN_PATH");
    ::unsetenv("RANK");
    ::unsetenv("WORLD_SIZE");
    if (::chdir(GOPLA_SOURCE_DIR) != 0) ::_exit(127);
    FILE* err = std::freopen(err_file.c_str(), "w", stderr);
    FILE* out_file = std::freopen((dir / "stdout.txt").c_str(), "w", stdout);
    if (err == nullptr || out_file == nullptr) ::_exit(127);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  // Ctrl-C once the first epoch is done (or after 60 s, whatever it is doing then).
  const std::regex first_epoch(R"(epoch 1/1000  train)");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && !std::regex_search(read_text(err_file), first_epoch))
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string err = read_text(err_file);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << "\n" << err;
  EXPECT_EQ(WEXITSTATUS(status), 130) << err;
  EXPECT_TRUE(fs::is_regular_file(gopla::nn::resume_path(out))) << err;
  EXPECT_NE(err.find("stopped at epoch"), std::string::npos) << err;
  EXPECT_NE(err.find("train mapper --data"), std::string::npos) << err;
  EXPECT_NE(err.find(" --resume\n"), std::string::npos) << err;

  // Resumed to the end of the epoch it stopped in: the log has every epoch once.
  std::smatch stopped;
  ASSERT_TRUE(std::regex_search(err, stopped, std::regex(R"(stopped at epoch (\d+))"))) << err;
  const int epoch = std::stoi(stopped[1]);
  const ShellOutcome resumed =
      run_gopla("train mapper --data " + quoted(data_) + " --out " + quoted(out) + " --epochs " +
                std::to_string(epoch) + " --limit 6 --val-split 0.34 --threads 1 --config width=16 --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(lines_of(gopla::nn::log_path(out)).size(), static_cast<std::size_t>(epoch) + 1);
}
