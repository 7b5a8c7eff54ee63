// Checkpoint files (checkpoint.hpp, checkpoint_io.hpp).
#include <torch/version.h>

#include <system_error>

#include "checkpoint_io.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::nn {

nlohmann::json CheckpointInfo::to_json() const {
  return {{"format", format},
          {"model", model},
          {"config", config},
          {"command", command},
          {"data", data},
          {"data_hash", data_hash},
          {"seed", seed},
          {"gopla_version", gopla_version},
          {"torch_version", torch_version},
          {"epoch", epoch},
          {"epochs", epochs},
          {"train_loss", train_loss},
          {"val_loss", val_loss},
          {"samples", samples},
          {"parameters", parameters},
          {"seconds", seconds},
          {"resumable", resumable}};
}

CheckpointInfo CheckpointInfo::from_json(const nlohmann::json& j) {
  CheckpointInfo info;
  info.format = j.at("format").get<int>();
  info.model = j.at("model").get<std::string>();
  info.config = j.at("config");
  info.command = j.value("command", "");
  info.data = j.value("data", "");
  info.data_hash = j.value("data_hash", "");
  info.seed = j.value("seed", std::uint64_t{0});
  info.gopla_version = j.value("gopla_version", "");
  info.torch_version = j.value("torch_version", "");
  info.epoch = j.value("epoch", 0);
  info.epochs = j.value("epochs", 0);
  info.train_loss = j.value("train_loss", 0.0);
  info.val_loss = j.value("val_loss", 0.0);
  info.samples = j.value("samples", std::int64_t{0});
  info.parameters = j.value("parameters", std::int64_t{0});
  info.seconds = j.value("seconds", 0.0);
  info.resumable = j.value("resumable", false);
  return info;
}

std::string torch_version() {
  return TORCH_VERSION;
}

void write_checkpoint(const std::filesystem::path& file, const CheckpointInfo& info, torch::nn::Module& model,
                      torch::optim::Optimizer* optimizer, const nlohmann::json& state) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  try {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    torch::serialize::OutputArchive archive;
    archive.write("gopla_checkpoint", c10::IValue(info.to_json().dump()));
    archive.write("gopla_state", c10::IValue(state.dump()));
    torch::serialize::OutputArchive weights;
    model.save(weights);
    archive.write("model", weights);
    if (optimizer != nullptr) {
      torch::serialize::OutputArchive optim;
      optimizer->save(optim);
      archive.write("optimizer", optim);
    }
    archive.save_to(tmp.string());
    std::filesystem::rename(tmp, file);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error(file.string() + ": cannot write the checkpoint: " + e.what());
  }
}

OpenedCheckpoint open_checkpoint(const std::filesystem::path& file, const std::string& model) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file.string() + ": no such checkpoint (train one with `gopla train " + model + "`)");
  OpenedCheckpoint opened;
  c10::IValue meta, state;
  try {
    opened.archive.load_from(file.string());
    if (!opened.archive.try_read("gopla_checkpoint", meta) || !meta.isString())
      throw InputError(file.string() + ": not a gopla checkpoint (no description inside)");
  } catch (const c10::Error& e) {
    throw InputError(file.string() +
                     ": not a readable checkpoint (corrupted or truncated?): " + e.what_without_backtrace());
  }
  try {
    opened.info = CheckpointInfo::from_json(nlohmann::json::parse(meta.toStringRef()));
    if (opened.archive.try_read("gopla_state", state) && state.isString())
      opened.state = nlohmann::json::parse(state.toStringRef());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": the checkpoint's description is malformed: " + e.what());
  }
  if (opened.info.format != kCheckpointFormat)
    throw InputError(file.string() + ": checkpoint format " + std::to_string(opened.info.format) +
                     ", this gopla reads format " + std::to_string(kCheckpointFormat) + " (retrain it)");
  if (opened.info.model != model)
    throw InputError(file.string() + ": a " + opened.info.model + " checkpoint, expected a " + model +
                     " checkpoint");
  return opened;
}

void load_weights(OpenedCheckpoint& opened, torch::nn::Module& module, const std::filesystem::path& file) {
  const std::string why =
      "the weights do not fit the model its description names (edited, or built by another "
      "gopla version " +
      opened.info.gopla_version + ")";
  // libtorch replaces each tensor by the file's, whatever its shape: check the shapes.
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& item : module.named_parameters())
    expected.emplace_back(item.key(), item.value().sizes().vec());
  try {
    torch::serialize::InputArchive weights;
    opened.archive.read("model", weights);
    module.load(weights);
  } catch (const c10::Error& e) {
    throw InputError(file.string() + ": " + why + ": " + e.what_without_backtrace());
  }
  const auto loaded = module.named_parameters();
  for (const auto& [name, shape] : expected) {
    const std::vector<int64_t> got = loaded[name].sizes().vec();
    if (got != shape) {
      auto text = [](const std::vector<int64_t>& v) {
        std::string s;
        for (const int64_t d : v) s += (s.empty() ? "" : "x") + std::to_string(d);
        return s;
      };
      throw InputError(file.string() + ": " + why + ": " + name + " is " + text(got) + ", the model needs " +
                       text(shape));
    }
  }
}

void load_optimizer(OpenedCheckpoint& opened, torch::optim::Optimizer& optimizer,
                    const std::filesystem::path& file) {
  try {
    torch::serialize::InputArchive optim;
    if (!opened.archive.try_read("optimizer", optim))
      throw InputError(file.string() + ": not resumable (no optimizer state): resume from the .resume file");
    optimizer.load(optim);
  } catch (const c10::Error& e) {
    throw InputError(file.string() + ": the optimizer state does not fit: " + e.what_without_backtrace());
  }
}

CheckpointInfo read_checkpoint_info(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string() + ": no such checkpoint");
  torch::serialize::InputArchive archive;
  c10::IValue meta;
  try {
    archive.load_from(file.string());
    if (!archive.try_read("gopla_checkpoint", meta) || !meta.isString())
      throw InputError(file.string() + ": not a gopla checkpoint (no description inside)");
    return CheckpointInfo::from_json(nlohmann::json::parse(meta.toStringRef()));
  } catch (const c10::Error& e) {
    throw InputError(file.string() +
                     ": not a readable checkpoint (corrupted or truncated?): " + e.what_without_backtrace());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": the checkpoint's description is malformed: " + e.what());
  }
}

}  // namespace gopla::nn
