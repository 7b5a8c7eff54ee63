// What a checkpoint of `gopla train` says about itself, readable without
// building the model: which model, its configuration, how it was made.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace gopla::nn {

inline constexpr int kCheckpointFormat = 1;

struct CheckpointInfo {
  int format = kCheckpointFormat;
  std::string model;      // "mapper" or "planner"
  nlohmann::json config;  // the model's configuration (AffordanceModelConfig / PoseDiffusionConfig)
  std::string command;    // the training command line
  std::string data;       // the data set's folder as given
  std::string data_hash;  // FNV-1a of its dataset.json and index.json
  std::uint64_t seed = 0;
  std::string gopla_version, torch_version;
  int epoch = 0;   // epochs done
  int epochs = 0;  // epochs asked for
  double train_loss = 0, val_loss = 0;
  std::int64_t samples = 0, parameters = 0;
  double seconds = 0;      // training time so far
  bool resumable = false;  // holds the optimizer state (the Ctrl-C / last-epoch file)

  [[nodiscard]] nlohmann::json to_json() const;
  static CheckpointInfo from_json(const nlohmann::json& j);
};

// Reads only the description. Throws InputError naming the file when it is
// missing, truncated, not a gopla checkpoint or of another format version.
[[nodiscard]] CheckpointInfo read_checkpoint_info(const std::filesystem::path& file);

}  // namespace gopla::nn
