// Checkpoints: a save/load round trip predicts the same; corrupted,
// truncated, missing, mismatched and wrong-model files are refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "checkpoint_io.hpp"
#include "gopla/kernel/error.hpp"
#include "model_impls.hpp"
#include "scenes.hpp"

namespace gopla::nn {
namespace {

namespace fs = std::filesystem;

class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gopla-nn-ckpt-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// The InputError message of `f`, or "" when it does not throw one.
template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

AffordanceQuery query() {
  AffordanceQuery q;
  q.points = testing::table_with_box();
  q.plans = {testing::box_anchor(Relation::Left), testing::box_anchor(Relation::Behind)};
  return q;
}

TEST_F(Checkpoint, MapperRoundTripPredictsTheSameAndKeepsItsDescription) {
  const AffordanceModel model(testing::small_mapper_config(), 1);
  CheckpointInfo info;
  info.command = "gopla train mapper --seed 9";
  info.seed = 9;
  info.data_hash = "00ff";
  model.save(dir_ / "m.pt", info);
  const AffordanceModel loaded = AffordanceModel::load(dir_ / "m.pt");
  EXPECT_EQ(loaded.predict(query())[1], model.predict(query())[1]);
  EXPECT_EQ(loaded.parameter_count(), model.parameter_count());
  const CheckpointInfo read = read_checkpoint_info(dir_ / "m.pt");
  EXPECT_EQ(read.model, "mapper");
  EXPECT_EQ(read.command, info.command);
  EXPECT_EQ(read.seed, 9U);
  EXPECT_EQ(read.parameters, model.parameter_count());
  EXPECT_EQ(read.config.at("width"), 16);
  EXPECT_FALSE(read.torch_version.empty());
  EXPECT_FALSE(fs::exists(dir_ / "m.pt.tmp"));
}

TEST_F(Checkpoint, AnInstructionMapperRoundTripsAndCannotPassForAPlanMapper) {
  const AffordanceModel model(testing::small_instruction_config(), 4);
  model.save(dir_ / "v1.pt", {});
  AffordanceQuery q = query();
  q.objects = {testing::box_anchor()};
  q.instruction = "place the mug to the right of the box";
  const AffordanceModel loaded = AffordanceModel::load(dir_ / "v1.pt");
  EXPECT_TRUE(loaded.config().by_instruction());
  EXPECT_EQ(loaded.predict(q)[0], model.predict(q)[0]);
  EXPECT_EQ(read_checkpoint_info(dir_ / "v1.pt").config.at("condition"), "instruction");
  // The weights of one conditioning do not load into the other's network.
  OpenedCheckpoint opened = open_checkpoint(dir_ / "v1.pt", "mapper");
  AffordanceModel plan_model(testing::small_mapper_config(), 0);
  EXPECT_THROW(load_weights(opened, *plan_model.impl().net, dir_ / "v1.pt"), InputError);
}

TEST_F(Checkpoint, PlannerRoundTripSamplesTheSame) {
  const PoseDiffusionModel model(testing::small_planner_config(), 2);
  model.save(dir_ / "p.pt", {});
  const PoseDiffusionModel loaded = PoseDiffusionModel::load(dir_ / "p.pt");
  PoseCondition c;
  c.scene_points = testing::table_with_box();
  c.fine = c.coarse = testing::label_around(c.scene_points, {0.2F, -0.1F, 0});
  c.object_points = testing::cube_points(0.05F, 100);
  SamplingOptions options;
  options.hypotheses = 8;
  EXPECT_TRUE((loaded.sample(c, options).poses.poses == model.sample(c, options).poses.poses).all());
}

TEST_F(Checkpoint, CorruptedTruncatedAndMissingFilesAreRefusedByName) {
  const AffordanceModel model(testing::small_mapper_config(), 1);
  model.save(dir_ / "good.pt", {});
  {
    std::ofstream garbage(dir_ / "garbage.pt", std::ios::binary);
    garbage << "this is not a checkpoint at all";
  }
  const auto size = fs::file_size(dir_ / "good.pt");
  fs::copy_file(dir_ / "good.pt", dir_ / "half.pt");
  fs::resize_file(dir_ / "half.pt", size / 2);
  for (const char* name : {"garbage.pt", "half.pt", "missing.pt"}) {
    const std::string message = input_error([&] { (void)AffordanceModel::load(dir_ / name); });
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_FALSE(input_error([&] { (void)read_checkpoint_info(dir_ / name); }).empty()) << name;
  }
}

TEST_F(Checkpoint, TheWrongModelAndAMismatchedConfigAreRefused) {
  const AffordanceModel mapper(testing::small_mapper_config(), 1);
  mapper.save(dir_ / "m.pt", {});
  const std::string wrong = input_error([&] { (void)PoseDiffusionModel::load(dir_ / "m.pt"); });
  EXPECT_NE(wrong.find("a mapper checkpoint, expected a planner"), std::string::npos) << wrong;

  // A description that names another width than the weights have.
  AffordanceModelConfig other = testing::small_mapper_config();
  other.width = 32;
  CheckpointInfo info;
  info.model = "mapper";
  info.config = other.to_json();
  write_checkpoint(dir_ / "mismatch.pt", info, *mapper.impl().net);
  const std::string mismatch = input_error([&] { (void)AffordanceModel::load(dir_ / "mismatch.pt"); });
  EXPECT_NE(mismatch.find("do not fit"), std::string::npos) << "[" << mismatch << "]";

  info.format = kCheckpointFormat + 1;
  info.config = testing::small_mapper_config().to_json();
  write_checkpoint(dir_ / "future.pt", info, *mapper.impl().net);
  const std::string future = input_error([&] { (void)AffordanceModel::load(dir_ / "future.pt"); });
  EXPECT_NE(future.find("format"), std::string::npos) << future;
}

TEST_F(Checkpoint, ConfigFieldsAreChecked) {
  EXPECT_NE(input_error([] {
              (void)AffordanceModelConfig::from_json({{"width", "wide"}});
            }).find("mapper config.width"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              (void)AffordanceModelConfig::from_json({{"widht", 3}});
            }).find("unknown field 'widht'"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              (void)AffordanceModelConfig::from_json({{"width", 30}, {"heads", 4}});
            }).find("multiple"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              (void)PoseDiffusionConfig::from_json({{"steps", -1}});
            }).find("positive"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              (void)AffordanceModelConfig::from_json({{"condition", "image"}});
            }).find("condition 'image'"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              (void)AffordanceModelConfig::from_json({{"condition", 3}});
            }).find("expected a string"),
            std::string::npos);
}

}  // namespace
}  // namespace gopla::nn
