// The category recogniser (recogniser.hpp): configuration, network, checkpoints, inference.
#include "gopla/nn/recogniser.hpp"

#include <algorithm>
#include <cmath>

#include "checkpoint_io.hpp"
#include "config_json.hpp"
#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/geometry/procedural.hpp"
#include "model_impls.hpp"
#include "recogniser_net.hpp"

namespace gopla::nn {

nlohmann::json RecogniserConfig::to_json() const {
  return {{"categories", categories},
          {"inputs", inputs},
          {"hidden", hidden},
          {"layers", layers},
          {"dropout", dropout},
          {"min_points", min_points},
          {"balanced", balanced},
          {"ignored_inputs", ignored_inputs},
          {"input_dropout", input_dropout},
          {"hidden_bottom_views", hidden_bottom_views},
          {"mask_views", mask_views},
          {"feature_mean", feature_mean},
          {"feature_std", feature_std}};
}

RecogniserConfig RecogniserConfig::from_json(const nlohmann::json& j) {
  const std::string what = "recogniser config";
  reject_unknown(
      j,
      {"categories", "inputs", "hidden", "layers", "dropout", "min_points", "balanced", "ignored_inputs",
       "input_dropout", "hidden_bottom_views", "mask_views", "feature_mean", "feature_std"},
      what);
  RecogniserConfig c = standard();
  read_field(j, "inputs", c.inputs, what);
  read_field(j, "hidden", c.hidden, what);
  read_field(j, "layers", c.layers, what);
  read_field(j, "min_points", c.min_points, what);
  // 0 is allowed here (no copies), unlike read_field's positive numbers.
  if (j.contains("hidden_bottom_views")) {
    const nlohmann::json& v = j.at("hidden_bottom_views");
    if (!v.is_number_integer() || v.get<int>() < 0 || v.get<int>() > 16)
      throw InputError(what + ".hidden_bottom_views: expected 0 to 16 extra views, got " + v.dump());
    c.hidden_bottom_views = v.get<int>();
  }
  auto read_switch = [&](const char* key, bool& value) {
    if (!j.contains(key)) return;
    if (!j.at(key).is_boolean())
      throw InputError(what + "." + key + ": expected true or false, got " + j.at(key).dump());
    value = j.at(key).get<bool>();
  };
  read_switch("balanced", c.balanced);
  read_switch("mask_views", c.mask_views);
  // A probability in [0, 1) when present.
  auto read_rate = [&](const char* key, double& value) {
    if (!j.contains(key)) return;
    const nlohmann::json& v = j.at(key);
    if (!v.is_number() || v.get<double>() < 0 || v.get<double>() >= 1)
      throw InputError(what + "." + key + ": expected a number in [0, 1), got " + v.dump());
    value = v.get<double>();
  };
  read_rate("dropout", c.dropout);
  read_rate("input_dropout", c.input_dropout);
  try {
    if (j.contains("categories")) c.categories = j.at("categories").get<std::vector<std::string>>();
    if (j.contains("feature_mean")) c.feature_mean = j.at("feature_mean").get<std::vector<float>>();
    if (j.contains("feature_std")) c.feature_std = j.at("feature_std").get<std::vector<float>>();
    if (j.contains("ignored_inputs")) c.ignored_inputs = j.at("ignored_inputs").get<std::vector<int>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(what +
                     ": categories must be a list of names, feature_mean / feature_std lists of "
                     "numbers and ignored_inputs a list of entries: " +
                     e.what());
  }
  if (c.categories.size() < 2) throw InputError(what + ": at least two categories are needed");
  if (c.inputs != geometry::kShapeDescriptorSize && c.inputs != geometry::kObjectDescriptorSize)
    throw InputError(what + ": inputs " + std::to_string(c.inputs) + ", this build's descriptors have " +
                     std::to_string(geometry::kShapeDescriptorSize) + " (shape) or " +
                     std::to_string(geometry::kObjectDescriptorSize) +
                     " (shape and appearance) entries (retrain it)");
  for (const int k : c.ignored_inputs)
    if (k < 0 || k >= c.inputs)
      throw InputError(what + ".ignored_inputs: entry " + std::to_string(k) + " is not one of the " +
                       std::to_string(c.inputs) + " inputs");
  const auto n = static_cast<std::size_t>(c.inputs);
  if ((!c.feature_mean.empty() && c.feature_mean.size() != n) ||
      (!c.feature_std.empty() && c.feature_std.size() != n))
    throw InputError(what + ": feature_mean and feature_std must have " + std::to_string(n) + " entries");
  return c;
}

RecogniserConfig RecogniserConfig::standard() {
  RecogniserConfig c;
  c.categories = geometry::procedural_categories();
  c.inputs =
      geometry::kShapeDescriptorSize;  // the shipped checkpoint's; kObjectDescriptorSize adds the appearance
  return c;
}

RecogniserNetImpl::RecogniserNetImpl(const RecogniserConfig& config) {
  body_ = torch::nn::Sequential();
  int64_t width = config.inputs;
  for (int l = 0; l < config.layers; ++l) {
    body_->push_back(torch::nn::Linear(width, config.hidden));
    body_->push_back(torch::nn::ReLU());
    body_->push_back(torch::nn::Dropout(config.dropout));
    width = config.hidden;
  }
  body_->push_back(torch::nn::Linear(width, static_cast<int64_t>(config.categories.size())));
  register_module("body", body_);
  ignored_ = config.ignored_inputs;
  input_dropout_ = config.input_dropout;
  set_standardisation(config.feature_mean, config.feature_std);
}

void RecogniserNetImpl::set_standardisation(const std::vector<float>& mean, const std::vector<float>& std) {
  if (mean.empty() || std.empty()) {
    mean_ = torch::Tensor(), inverse_std_ = torch::Tensor();
    return;
  }
  mean_ = torch::tensor(mean);
  std::vector<float> inverse(std.size());
  // A constant entry (sd 0) carries no information: it is zeroed, not blown up.
  for (std::size_t i = 0; i < std.size(); ++i) inverse[i] = std[i] > 1e-8F ? 1.0F / std[i] : 0.0F;
  // So is an ignored one.
  for (const int k : ignored_)
    if (k >= 0 && static_cast<std::size_t>(k) < inverse.size()) inverse[static_cast<std::size_t>(k)] = 0.0F;
  inverse_std_ = torch::tensor(inverse);
}

torch::Tensor RecogniserNetImpl::forward(const torch::Tensor& descriptors) {
  torch::Tensor x = mean_.defined() ? (descriptors - mean_) * inverse_std_ : descriptors;
  // Not rescaled as torch's dropout is: a dropped entry reads as the mean, a
  // kept one as itself, in training and inference alike.
  if (is_training() && input_dropout_ > 0)
    x = x * torch::bernoulli(torch::full_like(x, 1.0 - input_dropout_));
  return body_->forward(x);
}

CategoryRecogniser::Impl::Impl(const RecogniserConfig& c, std::uint64_t seed) : config(c) {
  torch::manual_seed(seed);
  net = RecogniserNet(config);
}

std::vector<CategoryScore> CategoryRecogniser::Impl::recognise(const std::vector<float>& full) {
  // A shape-only model reads the shape entries of a full object descriptor.
  const auto n = static_cast<std::size_t>(config.inputs);
  if (full.size() != n && full.size() != static_cast<std::size_t>(geometry::kObjectDescriptorSize))
    throw InputError("recogniser: a descriptor of " + std::to_string(full.size()) +
                     " entries, the model reads " + std::to_string(config.inputs));
  const std::vector<float> descriptor(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
  if (std::any_of(descriptor.begin(), descriptor.end(), [](float v) { return !std::isfinite(v); }))
    throw InputError("recogniser: a descriptor entry is not finite");
  torch::NoGradGuard no_grad;
  net->eval();
  const torch::Tensor x = torch::tensor(descriptor).unsqueeze(0);
  const torch::Tensor p = torch::softmax(net->forward(x), 1)[0].contiguous();
  std::vector<CategoryScore> out;
  out.reserve(config.categories.size());
  for (std::size_t k = 0; k < config.categories.size(); ++k)
    out.push_back({config.categories[k], static_cast<double>(p[static_cast<int64_t>(k)].item<float>())});
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return out;
}

CategoryRecogniser::CategoryRecogniser(const RecogniserConfig& config, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(config, seed)) {}
CategoryRecogniser::~CategoryRecogniser() = default;
CategoryRecogniser::CategoryRecogniser(CategoryRecogniser&&) noexcept = default;
CategoryRecogniser& CategoryRecogniser::operator=(CategoryRecogniser&&) noexcept = default;

CategoryRecogniser CategoryRecogniser::load(const std::filesystem::path& checkpoint) {
  if (!std::filesystem::is_regular_file(checkpoint))
    throw InputError(checkpoint.string() + ": no such checkpoint (train one with `gopla train recogniser`)");
  OpenedCheckpoint opened = open_checkpoint(checkpoint, "recogniser");
  RecogniserConfig config;
  try {
    config = RecogniserConfig::from_json(opened.info.config);
  } catch (const InputError& e) {
    throw InputError(checkpoint.string() + ": " + e.what());
  }
  if (config.feature_mean.empty())
    throw InputError(checkpoint.string() +
                     ": the checkpoint has no descriptor standardisation (not trained)");
  CategoryRecogniser model(config, 0);
  load_weights(opened, *model.impl_->net, checkpoint);
  return model;
}

std::vector<CategoryScore> CategoryRecogniser::recognise(const std::vector<float>& descriptor) const {
  return impl_->recognise(descriptor);
}
const RecogniserConfig& CategoryRecogniser::config() const {
  return impl_->config;
}

}  // namespace gopla::nn
