// The training loop on a tiny generated data set (ctest fixture nn.data):
// losses fall, files are written, a stop is resumable and resuming gives the
// run that was never stopped, the same seed gives the same losses, and two
// processes train one model over c10d Gloo on loopback.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/nn/affordance_model.hpp"
#include "gopla/nn/pose_diffusion.hpp"
#include "gopla/nn/recogniser.hpp"
#include "gopla/nn/training.hpp"

namespace gopla::nn {
namespace {

namespace fs = std::filesystem;

const nlohmann::json kSmallMapper = {{"width", 16},      {"latents", 4},   {"heads", 2},
                                     {"centers1", 64},   {"centers2", 16}, {"neighbours", 8},
                                     {"relation_dim", 8}};
const nlohmann::json kSmallPlanner = {
    {"width", 64}, {"blocks", 1}, {"object_points", 128}, {"object_centers", 16}, {"affordance_points", 16},
    {"steps", 50}};

class Training : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gopla-nn-train-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  TrainOptions options(ModelKind model, const std::string& name, int epochs) const {
    TrainOptions o;
    o.model = model;
    o.data = GOPLA_TEST_DATA;
    o.out = dir_ / name;
    o.epochs = epochs;
    o.seed = 3;
    o.lr = 1e-3;
    o.threads = 1;  // one thread: bit-identical sums, so runs compare exactly
    o.config = model == ModelKind::Mapper ? kSmallMapper : kSmallPlanner;
    o.command = "test";
    return o;
  }

  static std::vector<std::vector<double>> csv_rows(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "epoch,train_loss,val_loss,lr,seconds,samples_per_second");
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream cells(line);
      std::string cell;
      while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
      rows.push_back(row);
    }
    return rows;
  }

  fs::path dir_;
};

TEST_F(Training, MapperLossFallsAndItsFilesAreWritten) {
  TrainOptions o = options(ModelKind::Mapper, "mapper.pt", 4);
  o.batch = 2;
  std::vector<std::string> notes;
  int steps = 0;
  TrainCallbacks callbacks;
  callbacks.on_note = [&](const std::string& n) { notes.push_back(n); };
  callbacks.on_step = [&](const StepReport&) { ++steps; };
  const TrainResult r = train(o, callbacks);
  EXPECT_EQ(r.epochs_done, 4);
  EXPECT_FALSE(r.stopped);
  EXPECT_GT(r.val_samples, 0);
  EXPECT_GT(steps, 4);
  ASSERT_TRUE(fs::exists(o.out));
  ASSERT_TRUE(fs::exists(resume_path(o.out)));
  const auto rows = csv_rows(log_path(o.out));
  ASSERT_EQ(rows.size(), 4U);
  EXPECT_LT(rows.back()[1], rows.front()[1]) << "the training loss did not fall";
  EXPECT_FALSE(notes.empty());
  const CheckpointInfo info = read_checkpoint_info(o.out);
  EXPECT_EQ(info.command, "test");
  EXPECT_EQ(info.seed, 3U);
  EXPECT_EQ(info.data_hash.size(), 16U);
  EXPECT_FALSE(info.resumable);
  EXPECT_NO_THROW((void)AffordanceModel::load(o.out));
}

// V1: one example per sample, its instructions drawn per step, a random
// subset of the points decoded.
TEST_F(Training, AnInstructionMapperTrainsOnTheGeneratorsInstructions) {
  TrainOptions o = options(ModelKind::Mapper, "v1.pt", 3);
  o.batch = 2;
  o.config["condition"] = "instruction";
  o.config["query_points"] = 256;
  const TrainResult r = train(o);
  EXPECT_EQ(r.epochs_done, 3);
  EXPECT_EQ(r.train_samples + r.val_samples, 12) << "one example per sample";
  const auto rows = csv_rows(log_path(o.out));
  EXPECT_LT(rows.back()[1], rows.front()[1]) << "the training loss did not fall";
  const AffordanceModel model = AffordanceModel::load(o.out);
  EXPECT_TRUE(model.config().by_instruction());
  EXPECT_EQ(model.config().query_points, 256);
  TrainOptions same = o;
  same.out = dir_ / "v1b.pt";
  const TrainResult again = train(same);
  EXPECT_DOUBLE_EQ(again.last_val_loss, r.last_val_loss) << "the same seed, the same draws";
}

TEST_F(Training, AStoppedRunResumesToTheRunThatNeverStopped) {
  const TrainOptions whole = options(ModelKind::Mapper, "whole.pt", 2);
  const TrainResult uninterrupted = train(whole);

  TrainOptions part = options(ModelKind::Mapper, "part.pt", 2);
  int polls = 0;
  TrainCallbacks stop_in_epoch_two;
  stop_in_epoch_two.on_epoch = [&](const EpochReport&) { polls = 1000; };
  stop_in_epoch_two.stop_requested = [&] { return ++polls > 1002; };  // two steps into epoch 2
  const TrainResult stopped = train(part, stop_in_epoch_two);
  ASSERT_TRUE(stopped.stopped);
  EXPECT_EQ(stopped.epochs_done, 1);
  EXPECT_EQ(read_checkpoint_info(resume_path(part.out)).epoch, 1);

  part.resume = true;
  const TrainResult resumed = train(part);
  EXPECT_EQ(resumed.epochs_done, 2);
  EXPECT_DOUBLE_EQ(resumed.last_val_loss, uninterrupted.last_val_loss);
  EXPECT_EQ(csv_rows(log_path(part.out)).size(), 2U);
}

TEST_F(Training, PlannerTrainsAndItsCheckpointSamples) {
  TrainOptions o = options(ModelKind::Planner, "planner.pt", 3);
  o.batch = 4;
  const TrainResult r = train(o);
  EXPECT_EQ(r.epochs_done, 3);
  EXPECT_TRUE(std::isfinite(r.last_val_loss));
  const auto rows = csv_rows(log_path(o.out));
  EXPECT_LT(rows.back()[1], rows.front()[1]);
  const PoseDiffusionModel model = PoseDiffusionModel::load(o.out);
  PoseCondition c;
  c.scene_points = Eigen::Matrix3Xf::Random(3, 200);
  c.scene_points.row(2).setZero();
  c.fine = c.coarse = Eigen::VectorXf::Constant(200, 0.5F);
  c.object_points = Eigen::Matrix3Xf::Random(3, 100) * 0.05F;
  SamplingOptions s;
  s.hypotheses = 10;
  EXPECT_EQ(model.sample(c, s).poses.size(), 10);
}

// The recogniser reads the objects of the samples' scene folders: its loss
// falls, validation counts its hits, the checkpoint names descriptors.
TEST_F(Training, RecogniserLearnsTheCategoriesOfTheScenesObjects) {
  TrainOptions o = options(ModelKind::Recogniser, "recogniser.pt", 30);
  o.config = nlohmann::json::object();
  o.batch = 16;
  o.lr = 3e-3;
  std::vector<std::string> notes;
  TrainCallbacks callbacks;
  callbacks.on_note = [&](const std::string& n) { notes.push_back(n); };
  const TrainResult r = train(o, callbacks);
  EXPECT_GT(r.train_samples, 30) << "one example per visible object";
  const auto rows = csv_rows(log_path(o.out));
  ASSERT_EQ(rows.size(), 30U);
  EXPECT_LT(rows.back()[1], 0.7 * rows.front()[1]) << "the training loss did not fall";
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("validation top-1") != std::string::npos;
  }));
  const CategoryRecogniser model = CategoryRecogniser::load(o.out);
  EXPECT_EQ(model.config().feature_mean.size(), static_cast<std::size_t>(model.config().inputs));
  std::vector<float> descriptor(static_cast<std::size_t>(model.config().inputs), 0.1F);
  const std::vector<CategoryScore> guesses = model.recognise(descriptor);
  ASSERT_EQ(guesses.size(), model.config().categories.size());
  double total = 0;
  for (const CategoryScore& g : guesses) total += g.score;
  EXPECT_NEAR(total, 1.0, 1e-4);
  EXPECT_GE(guesses.front().score, guesses.back().score);
  descriptor.pop_back();
  EXPECT_THROW((void)model.recognise(descriptor), InputError);
  descriptor.push_back(std::nanf(""));
  EXPECT_THROW((void)model.recognise(descriptor), InputError);
  // Another model's checkpoint, a missing one: errors that name the file.
  const TrainOptions planner = options(ModelKind::Planner, "p.pt", 1);
  (void)train(planner);
  for (const fs::path& bad : {planner.out, dir_ / "missing.pt"}) {
    try {
      (void)CategoryRecogniser::load(bad);
      ADD_FAILURE() << bad << " loaded as a recogniser";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
  }
}

// The shape alone by default (the shipped checkpoint), which reads the shape
// entries of a full descriptor; the shape and the appearance by
// configuration, whose model reads them all. Other lengths are refused.
TEST_F(Training, RecogniserOnTheShapeAloneReadsTheFullDescriptorsShapeEntries) {
  EXPECT_EQ(RecogniserConfig::standard().inputs, geometry::kShapeDescriptorSize);
  TrainOptions o = options(ModelKind::Recogniser, "shape-only.pt", 3);
  o.config = nlohmann::json::object();
  o.batch = 16;
  (void)train(o);
  const CategoryRecogniser model = CategoryRecogniser::load(o.out);
  ASSERT_EQ(model.config().inputs, geometry::kShapeDescriptorSize);
  std::vector<float> full(static_cast<std::size_t>(geometry::kObjectDescriptorSize), 0.2F);
  const std::vector<float> shape(full.begin(), full.begin() + geometry::kShapeDescriptorSize);
  const auto a = model.recognise(full), b = model.recognise(shape);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].category, b[k].category);
    EXPECT_DOUBLE_EQ(a[k].score, b[k].score);
  }
  full.back() = 5.0F;  // an appearance entry: not read
  EXPECT_DOUBLE_EQ(model.recognise(full).front().score, a.front().score);
  o.config = {{"inputs", geometry::kObjectDescriptorSize}};
  o.out = dir_ / "appearance.pt";
  (void)train(o);
  const CategoryRecogniser both = CategoryRecogniser::load(o.out);
  ASSERT_EQ(both.config().inputs, geometry::kObjectDescriptorSize);
  EXPECT_NE(both.recognise(full).front().score,
            both.recognise(std::vector<float>(full.size(), 0.2F)).front().score);
  EXPECT_THROW((void)both.recognise(shape), InputError);
  o.config = {{"inputs", 40}};
  o.out = dir_ / "forty.pt";
  EXPECT_THROW((void)train(o), InputError);
}

// Class-balanced training: kept in the checkpoint, a loss that still falls.
TEST_F(Training, ABalancedRecogniserKeepsItsConfiguration) {
  TrainOptions o = options(ModelKind::Recogniser, "balanced.pt", 10);
  o.config = {{"balanced", true}};
  o.batch = 16;
  o.lr = 3e-3;
  const TrainResult r = train(o);
  EXPECT_TRUE(std::isfinite(r.last_val_loss));
  const auto rows = csv_rows(log_path(o.out));
  EXPECT_LT(rows.back()[1], rows.front()[1]);
  EXPECT_TRUE(CategoryRecogniser::load(o.out).config().balanced);
  EXPECT_FALSE(RecogniserConfig::standard().balanced);
  EXPECT_THROW((void)RecogniserConfig::from_json({{"balanced", 1}}), InputError);
}

// Hidden-bottom copies (hidden_bottom.hpp) are more examples of the same
// objects; the checkpoint says how many were asked for.
TEST_F(Training, ARecogniserLearnsHiddenBottomCopiesToo) {
  TrainOptions plain = options(ModelKind::Recogniser, "plain.pt", 1);
  plain.config = nlohmann::json::object();
  TrainOptions cut = options(ModelKind::Recogniser, "hidden-bottom.pt", 1);
  cut.config = {{"hidden_bottom_views", 2}};
  const TrainResult a = train(plain), b = train(cut);
  EXPECT_GT(b.train_samples, a.train_samples + a.train_samples / 2) << "most objects keep enough points";
  EXPECT_LE(b.train_samples, 3 * a.train_samples);
  EXPECT_EQ(CategoryRecogniser::load(cut.out).config().hidden_bottom_views, 2);
  EXPECT_EQ(RecogniserConfig::standard().hidden_bottom_views, 0);
  EXPECT_EQ(CategoryRecogniser::load(plain.out).config().hidden_bottom_views, 0)
      << "0 is written and read back";
  EXPECT_NO_THROW((void)RecogniserConfig::from_json({{"hidden_bottom_views", 0}}));
  EXPECT_THROW((void)RecogniserConfig::from_json({{"hidden_bottom_views", 1.5}}), InputError);
  EXPECT_THROW((void)RecogniserConfig::from_json({{"hidden_bottom_views", -1}}), InputError);
  EXPECT_THROW((void)RecogniserConfig::from_json({{"hidden_bottom_views", 17}}), InputError);
}

// A recogniser of segments learns the ground-truth masks beside them when
// asked (mask_views): the examples of both, and the checkpoint says so.
TEST_F(Training, ARecogniserOfSegmentsLearnsTheMasksTooWhenAsked) {
  // A stand-in detector: one fragment per scene.
  const auto one_fragment = [] {
    return ObjectViews([](const fs::path&, const HiddenBottom&) {
      ObjectView v;
      v.id = 99;
      v.category = kNoObjectCategory;
      v.points = 500;
      v.descriptor.assign(geometry::kObjectDescriptorSize, 0.1F);
      return std::vector<ObjectView>{v};
    });
  };
  TrainOptions masks = options(ModelKind::Recogniser, "masks.pt", 1);
  masks.config = nlohmann::json::object();
  TrainOptions segments = options(ModelKind::Recogniser, "segments.pt", 1);
  segments.config = nlohmann::json::object();
  segments.object_views = one_fragment;
  TrainOptions both = options(ModelKind::Recogniser, "both.pt", 1);
  both.config = {{"mask_views", true}};
  both.object_views = one_fragment;
  const TrainResult a = train(masks), b = train(segments), c = train(both);
  EXPECT_GT(a.train_samples, b.train_samples);
  EXPECT_EQ(c.train_samples, a.train_samples + b.train_samples);
  EXPECT_TRUE(CategoryRecogniser::load(both.out).config().mask_views);
  EXPECT_FALSE(RecogniserConfig::standard().mask_views);
  EXPECT_THROW((void)RecogniserConfig::from_json({{"mask_views", 1}}), InputError);
}

// An ignored entry changes nothing the model says; one it does not have is refused.
TEST_F(Training, ARecogniserDoesNotReadItsIgnoredInputs) {
  TrainOptions o = options(ModelKind::Recogniser, "ignoring.pt", 3);
  o.config = {{"ignored_inputs", {0, 6}}};
  o.batch = 16;
  (void)train(o);
  const CategoryRecogniser model = CategoryRecogniser::load(o.out);
  EXPECT_EQ(model.config().ignored_inputs, (std::vector<int>{0, 6}));
  std::vector<float> d(static_cast<std::size_t>(model.config().inputs), 0.1F);
  const auto before = model.recognise(d);
  d[0] = 7.0F;
  d[6] = -3.0F;
  const auto after = model.recognise(d);
  for (std::size_t k = 0; k < before.size(); ++k) EXPECT_DOUBLE_EQ(before[k].score, after[k].score);
  d[1] = 7.0F;  // a read entry
  EXPECT_NE(model.recognise(d).front().score, before.front().score);
  EXPECT_THROW((void)RecogniserConfig::from_json({{"ignored_inputs", {35}}}), InputError);
  EXPECT_THROW((void)RecogniserConfig::from_json({{"ignored_inputs", "six"}}), InputError);
}

TEST_F(Training, TheSameSeedGivesTheSameLosses) {
  const TrainResult a = train(options(ModelKind::Planner, "a.pt", 2));
  const TrainResult b = train(options(ModelKind::Planner, "b.pt", 2));
  EXPECT_DOUBLE_EQ(a.last_train_loss, b.last_train_loss);
  EXPECT_DOUBLE_EQ(a.last_val_loss, b.last_val_loss);
}

TEST_F(Training, BadOptionsAndDataAreInputErrors) {
  TrainOptions o = options(ModelKind::Mapper, "x.pt", 1);
  o.data = dir_ / "nowhere";
  EXPECT_THROW((void)train(o), InputError);
  o = options(ModelKind::Mapper, "x.pt", 0);
  EXPECT_THROW((void)train(o), InputError);
  o = options(ModelKind::Mapper, "x.pt", 1);
  o.resume = true;  // nothing to resume
  EXPECT_THROW((void)train(o), InputError);
  o = options(ModelKind::Mapper, "x.pt", 1);
  o.config = {{"width", "wide"}};
  EXPECT_THROW((void)train(o), InputError);
  // A resume with another split than the run it continues.
  o = options(ModelKind::Planner, "y.pt", 1);
  (void)train(o);
  o.epochs = 2;
  o.resume = true;
  o.val_split = 0.3;
  try {
    (void)train(o);
    ADD_FAILURE() << "a resume with another --val-split was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other training options"), std::string::npos) << e.what();
  }
}

// Two `gopla train` processes, one model: rank 0 writes the files, both finish.
TEST_F(Training, TwoProcessesTrainOneModelOverGlooOnLoopback) {
  const int port = 20000 + static_cast<int>(::getpid() % 20000);
  const std::string common =
      std::string(GOPLA_BINARY) + " train mapper --data " + GOPLA_TEST_DATA + " --epochs 2" +
      " --batch 2 --seed 1 --threads 1 --config width=16 --config latents=4 --config heads=2" +
      " --config centers1=64 --config centers2=16 --out ";
  const std::string env = "WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=" + std::to_string(port);
  const fs::path out0 = dir_ / "r0.pt", out1 = dir_ / "r1.pt";
  const std::string script =
      "(RANK=1 " + env + " " + common + out1.string() + " > " + (dir_ / "log1").string() +
      " 2>&1; echo $? > " + (dir_ / "rc1").string() + ") & RANK=0 " + env + " " + common + out0.string() +
      " > " + (dir_ / "log0").string() + " 2>&1; echo $? > " + (dir_ / "rc0").string() + "; wait";
  ASSERT_EQ(std::system(("bash -c '" + script + "'").c_str()), 0);
  auto read = [&](const char* name) {
    std::ifstream in(dir_ / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_EQ(read("rc0"), "0\n") << read("log0");
  EXPECT_EQ(read("rc1"), "0\n") << read("log1");
  EXPECT_TRUE(fs::exists(out0));
  EXPECT_FALSE(fs::exists(out1)) << "only rank 0 writes";
  EXPECT_EQ(csv_rows(log_path(out0)).size(), 2U);
  EXPECT_EQ(read_checkpoint_info(out0).epoch, 2);
}

}  // namespace
}  // namespace gopla::nn
