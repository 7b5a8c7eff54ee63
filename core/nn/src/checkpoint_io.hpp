// Reading and writing checkpoint files (libtorch archives): the description
// (CheckpointInfo as JSON), the weights and, in a resumable file, the
// optimizer and the training state. Every failure names the file.
#pragma once

#include <torch/torch.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "gopla/nn/checkpoint.hpp"

namespace gopla::nn {

// Writes to FILE.tmp, then renames: an interrupted write never leaves a
// half-written checkpoint under the real name.
void write_checkpoint(const std::filesystem::path& file, const CheckpointInfo& info, torch::nn::Module& model,
                      torch::optim::Optimizer* optimizer = nullptr,
                      const nlohmann::json& state = nlohmann::json::object());

struct OpenedCheckpoint {
  CheckpointInfo info;
  nlohmann::json state;
  torch::serialize::InputArchive archive;
};

// Opens FILE and checks it is a gopla checkpoint of `model` ("mapper" /
// "planner") in the current format. InputError otherwise.
[[nodiscard]] OpenedCheckpoint open_checkpoint(const std::filesystem::path& file, const std::string& model);

// Loads the weights into `module` (built from info.config). InputError when
// they do not fit it (the file was edited or built by another version).
void load_weights(OpenedCheckpoint& opened, torch::nn::Module& module, const std::filesystem::path& file);
void load_optimizer(OpenedCheckpoint& opened, torch::optim::Optimizer& optimizer,
                    const std::filesystem::path& file);

[[nodiscard]] std::string torch_version();

}  // namespace gopla::nn
