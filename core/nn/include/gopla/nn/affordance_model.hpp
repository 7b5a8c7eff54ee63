// The learned spatial mapper g_aff (paper §III-B, eq. 1): per plan, a
// per-point affordance over the scene points. PointNet++ geometric features of
// the scene relative to the anchor go through a first Perceiver conditioned on
// the anchor (position, size, category features) and a second one conditioned
// on the relation (a learned embedding of the nine), which decodes one logit
// per point. The paper's V1 ablation is the same network conditioned on the
// raw instruction instead (`condition: instruction`): one map per instruction,
// the scene points carrying the categories of the objects they lie on.
// libtorch stays behind the pointer: this header is plain C++.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "gopla/nn/checkpoint.hpp"
#include "gopla/nn/features.hpp"

namespace gopla::nn {

struct AffordanceModelConfig {
  int points = 2048;  // scene points per plan
  // Points decoded per example in training, drawn at random (all of them at
  // inference); as many as `points`: all (how models/mapper.pt was trained).
  int query_points = 2048;
  int centers1 = 256, centers2 = 64;       // set-abstraction centres
  int neighbours = 16;                     // ball-query group size
  float radius1 = 0.08F, radius2 = 0.20F;  // ball radii (m)
  int width = 64;                          // feature width
  int latents = 16;                        // Perceiver latents
  int heads = 4;
  int relation_dim = 16;
  int category_dim = 0;                     // set from the category basis
  std::vector<std::string> category_basis;  // names, in order (a checkpoint must match)
  // What a map is conditioned on: "plan" (an anchor and a relation, paper eq. 1)
  // or "instruction" (the raw text: V1, no translator).
  std::string condition = "plan";
  int vocabulary = 1024;  // condition "instruction": word hash buckets
  int max_words = 32;     // condition "instruction": words read
  int word_dim = 32;      // condition "instruction": learned word embedding
  [[nodiscard]] bool by_instruction() const { return condition == "instruction"; }

  [[nodiscard]] nlohmann::json to_json() const;
  static AffordanceModelConfig from_json(const nlohmann::json& j);  // InputError on a bad field
  static AffordanceModelConfig standard();  // the defaults with the standard category basis
};

// The scene and the plans (or the instruction) of one mapping call.
struct AffordanceQuery {
  Eigen::Matrix3Xf points;  // support frame; any count (resampled to config.points internally)
  std::vector<AnchorQuery> plans;
  Eigen::Vector3f object_size = Eigen::Vector3f::Constant(0.1F);
  // Condition "instruction" only (the plans are not read): the text, and the
  // detected objects (box and category; their relation is not read).
  std::string instruction;
  std::vector<AnchorQuery> objects;
};

class AffordanceModel {
 public:
  AffordanceModel(const AffordanceModelConfig& config, std::uint64_t seed);
  ~AffordanceModel();
  AffordanceModel(AffordanceModel&&) noexcept;
  AffordanceModel& operator=(AffordanceModel&&) noexcept;

  // A checkpoint of `gopla train mapper`. InputError naming the file when it
  // is unreadable, corrupted, of another model or of another configuration.
  static AffordanceModel load(const std::filesystem::path& checkpoint);

  // Per plan, one affordance in [0, 1] per point of `query.points`; condition
  // "instruction": one map, of the instruction.
  [[nodiscard]] std::vector<Eigen::VectorXf> predict(const AffordanceQuery& query) const;

  // Writes the weights with `info` (its model and config fields are set here).
  // Throws Error naming the file when it cannot be written.
  void save(const std::filesystem::path& checkpoint, CheckpointInfo info) const;

  [[nodiscard]] const AffordanceModelConfig& config() const;
  [[nodiscard]] std::int64_t parameter_count() const;

  struct Impl;
  [[nodiscard]] Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace gopla::nn
