// The learned spatial mapper g_aff (paper §III-B, eq. 1): per plan, a
// per-point affordance over the scene points. PointNet++ geometric features of
// the scene relative to the anchor go through a first Perceiver conditioned on
// the anchor (position, size, category features) and a second one conditioned
// on the relation (a learned embedding of the nine), which decodes one logit
// per point. libtorch stays behind the pointer: this header is plain C++.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "gopla/nn/checkpoint.hpp"
#include "gopla/nn/features.hpp"

namespace gopla::nn {

struct AffordanceModelConfig {
  int points = 2048;                       // scene points per plan
  int query_points = 512;                  // points decoded per plan in training (all at inference)
  int centers1 = 256, centers2 = 64;       // set-abstraction centres
  int neighbours = 16;                     // ball-query group size
  float radius1 = 0.08F, radius2 = 0.20F;  // ball radii (m)
  int width = 64;                          // feature width
  int latents = 16;                        // Perceiver latents
  int heads = 4;
  int relation_dim = 16;
  int category_dim = 0;                     // set from the category basis
  std::vector<std::string> category_basis;  // names, in order (a checkpoint must match)

  [[nodiscard]] nlohmann::json to_json() const;
  static AffordanceModelConfig from_json(const nlohmann::json& j);  // InputError on a bad field
  static AffordanceModelConfig standard();  // the defaults with the standard category basis
};

// The scene and the plans of one mapping call.
struct AffordanceQuery {
  Eigen::Matrix3Xf points;  // support frame; any count (resampled to config.points internally)
  std::vector<AnchorQuery> plans;
  Eigen::Vector3f object_size = Eigen::Vector3f::Constant(0.1F);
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

  // Per plan, one affordance in [0, 1] per point of `query.points`.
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
