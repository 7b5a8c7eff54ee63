// A `gopla datagen` data set read for training: per sample the 2048 scene
// points (support frame) with instance ids, the affordance label, the 512
// object points, the plans the ground truth satisfies and its pose, the
// instances' categories and the instructions.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/types/plans.hpp"
#include "gopla/types/pose.hpp"

namespace gopla::nn {

struct TrainingSample {
  std::uint64_t index = 0;
  std::filesystem::path dir;
  Eigen::Matrix3Xf points;
  std::vector<int> instance;  // per point
  Eigen::VectorXf label;      // the affordance label (the same for every plan: it centres on the truth)
  Eigen::Matrix3Xf object;    // object frame
  std::vector<Plan> plans;
  Pose2 pose;  // the truth, support frame
  std::string object_category;
  std::map<int, std::string> classes;     // instance id -> category (objects.yaml), the support left out
  std::vector<std::string> instructions;  // the generator's phrasings of the plans' subsets
};

struct TrainingData {
  std::vector<TrainingSample> samples;
  std::string hash;  // FNV-1a of dataset.json and index.json
};

// Reads DIR/index.json's samples (the first `limit`, when given), using
// `threads` readers. InputError naming the file and what is wrong.
[[nodiscard]] TrainingData read_training_data(const std::filesystem::path& dir, std::optional<int> limit,
                                              int threads = 1);

// FNV-1a 64 of the bytes of the files, in order, as 16 hex digits.
[[nodiscard]] std::string hash_files(const std::vector<std::filesystem::path>& files);

}  // namespace gopla::nn
