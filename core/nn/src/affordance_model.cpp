// The learned mapper (affordance_model.hpp): configuration, checkpoints, inference.
#include "gopla/nn/affordance_model.hpp"

#include <algorithm>

#include "affordance_net.hpp"
#include "checkpoint_io.hpp"
#include "config_json.hpp"
#include "gopla/nn/category_features.hpp"
#include "model_impls.hpp"
#include "neighbours.hpp"

namespace gopla::nn {

void reject_unknown(const nlohmann::json& j, std::initializer_list<const char*> known,
                    const std::string& what) {
  if (!j.is_object()) throw InputError(what + ": expected an object, got " + j.dump());
  for (const auto& [key, value] : j.items()) {
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; }))
      throw InputError(what + ": unknown field '" + key + "'");
  }
}

nlohmann::json AffordanceModelConfig::to_json() const {
  return {{"points", points},
          {"query_points", query_points},
          {"centers1", centers1},
          {"centers2", centers2},
          {"neighbours", neighbours},
          {"radius1", radius1},
          {"radius2", radius2},
          {"width", width},
          {"latents", latents},
          {"heads", heads},
          {"relation_dim", relation_dim},
          {"category_dim", category_dim},
          {"category_basis", category_basis},
          {"condition", condition},
          {"vocabulary", vocabulary},
          {"max_words", max_words},
          {"word_dim", word_dim}};
}

AffordanceModelConfig AffordanceModelConfig::from_json(const nlohmann::json& j) {
  const std::string what = "mapper config";
  reject_unknown(j,
                 {"points", "query_points", "centers1", "centers2", "neighbours", "radius1", "radius2",
                  "width", "latents", "heads", "relation_dim", "category_dim", "category_basis", "condition",
                  "vocabulary", "max_words", "word_dim"},
                 what);
  AffordanceModelConfig c = standard();
  read_field(j, "points", c.points, what);
  read_field(j, "query_points", c.query_points, what);
  read_field(j, "centers1", c.centers1, what);
  read_field(j, "centers2", c.centers2, what);
  read_field(j, "neighbours", c.neighbours, what);
  read_field(j, "radius1", c.radius1, what);
  read_field(j, "radius2", c.radius2, what);
  read_field(j, "width", c.width, what);
  read_field(j, "latents", c.latents, what);
  read_field(j, "heads", c.heads, what);
  read_field(j, "relation_dim", c.relation_dim, what);
  read_field(j, "condition", c.condition, what);
  read_field(j, "vocabulary", c.vocabulary, what);
  read_field(j, "max_words", c.max_words, what);
  read_field(j, "word_dim", c.word_dim, what);
  if (c.condition != "plan" && c.condition != "instruction")
    throw InputError(what + ": condition '" + c.condition + "' is not 'plan' or 'instruction'");
  if (c.vocabulary < 2 || c.max_words < 1 || c.word_dim < 1)
    throw InputError(what + ": vocabulary must be at least 2, max_words and word_dim at least 1");
  if (j.contains("category_basis")) {
    c.category_basis = j.at("category_basis").get<std::vector<std::string>>();
    c.category_dim = static_cast<int>(c.category_basis.size());
  }
  if (c.width % c.heads != 0)
    throw InputError(what + ": width " + std::to_string(c.width) + " is not a multiple of heads " +
                     std::to_string(c.heads));
  return c;
}

AffordanceModelConfig AffordanceModelConfig::standard() {
  AffordanceModelConfig c;
  for (const auto& [name, sense] : CategoryFeatures::standard().basis()) c.category_basis.push_back(name);
  c.category_dim = static_cast<int>(c.category_basis.size());
  return c;
}

AffordanceModel::Impl::Impl(const AffordanceModelConfig& c, std::uint64_t seed) : config(c) {
  torch::manual_seed(seed);
  net = AffordanceNet(config);
  // The basis of this build must be the one the weights were trained with.
  std::vector<std::pair<std::string, std::string>> basis;
  const auto& standard = CategoryFeatures::standard().basis();
  for (const std::string& name : config.category_basis) {
    const auto hit =
        std::find_if(standard.begin(), standard.end(), [&](const auto& p) { return p.first == name; });
    if (hit == standard.end())
      throw InputError("mapper config: category '" + name + "' of its basis is not in data/categories.yaml");
    basis.push_back(*hit);
  }
  categories = std::make_unique<CategoryFeatures>(std::move(basis));
}

std::vector<Eigen::VectorXf> AffordanceModel::Impl::predict(const AffordanceQuery& query) {
  if (query.points.cols() == 0) throw InputError("perceiver mapper: no scene points");
  if (!query.points.allFinite()) throw InputError("perceiver mapper: a scene point is not finite");
  if (config.by_instruction() ? query.instruction.empty() : query.plans.empty()) return {};
  torch::NoGradGuard no_grad;
  net->eval();
  const SceneIndices indices = scene_indices(query.points, config);
  std::vector<AffordanceExample> examples;
  if (config.by_instruction()) {
    examples.push_back(instruction_example(query.points, indices, query.objects, *categories,
                                           query.object_size,
                                           instruction_tokens(query.instruction, config, *categories)));
  } else {
    examples.reserve(query.plans.size());
    for (const AnchorQuery& plan : query.plans)
      examples.push_back(
          affordance_example(query.points, indices, plan, query.object_size, categories->of(plan.category)));
  }
  std::vector<const AffordanceExample*> pointers;
  for (const auto& e : examples) pointers.push_back(&e);
  const torch::Tensor probability = torch::sigmoid(net->forward(collate(pointers))).contiguous();
  std::vector<Eigen::VectorXf> out;
  for (int64_t p = 0; p < probability.size(0); ++p) {
    const torch::Tensor row = probability[p].contiguous();
    out.emplace_back(Eigen::Map<const Eigen::VectorXf>(row.data_ptr<float>(), row.size(0)));
  }
  return out;
}

AffordanceModel::AffordanceModel(const AffordanceModelConfig& config, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(config, seed)) {}
AffordanceModel::~AffordanceModel() = default;
AffordanceModel::AffordanceModel(AffordanceModel&&) noexcept = default;
AffordanceModel& AffordanceModel::operator=(AffordanceModel&&) noexcept = default;

AffordanceModel AffordanceModel::load(const std::filesystem::path& checkpoint) {
  OpenedCheckpoint opened = open_checkpoint(checkpoint, "mapper");
  AffordanceModelConfig config;
  try {
    config = AffordanceModelConfig::from_json(opened.info.config);
  } catch (const InputError& e) {
    throw InputError(checkpoint.string() + ": " + e.what());
  }
  AffordanceModel model(config, 0);
  load_weights(opened, *model.impl_->net, checkpoint);
  return model;
}

void AffordanceModel::save(const std::filesystem::path& checkpoint, CheckpointInfo info) const {
  info.model = "mapper";
  info.config = impl_->config.to_json();
  info.parameters = parameter_count();
  if (info.torch_version.empty()) info.torch_version = torch_version();
  if (info.gopla_version.empty()) info.gopla_version = GOPLA_VERSION;
  write_checkpoint(checkpoint, info, *impl_->net);
}

std::vector<Eigen::VectorXf> AffordanceModel::predict(const AffordanceQuery& query) const {
  return impl_->predict(query);
}
const AffordanceModelConfig& AffordanceModel::config() const {
  return impl_->config;
}
std::int64_t AffordanceModel::parameter_count() const {
  return count_parameters(*impl_->net);
}

}  // namespace gopla::nn
