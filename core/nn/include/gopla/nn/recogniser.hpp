// The category recogniser: which household category one segmented object is,
// from the shape descriptor of its visible points (gopla/geometry/
// shape_descriptor.hpp). A small MLP over the standardised descriptor with a
// softmax over the categories, trained by `gopla train recogniser` on the
// objects of generated scenes only (docs/training.md); the scores are its
// probabilities. libtorch stays behind the pointer: this header is plain C++.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gopla/nn/checkpoint.hpp"
#include "gopla/types/detections.hpp"

namespace gopla::nn {

// The class of segments that are no whole object (a fragment, two objects
// merged), when a recogniser learns them (`gopla train recogniser --segments`).
inline constexpr const char* kNoObjectCategory = "object";

struct RecogniserConfig {
  std::vector<std::string> categories;  // the output classes, in order (a checkpoint must match)
  int inputs = 0;                       // descriptor length (set from the geometry library)
  int hidden = 128;                     // width of the hidden layers
  int layers = 2;                       // hidden layers
  double dropout = 0.1;                 // in training, after each hidden layer
  int min_points = 100;                 // training: objects with fewer visible points are left out
  // Training: each class's examples weigh inversely to their count in the
  // training split, so that the model learns no class prior (the share of
  // fragments among a generated scene's segments is the generator's, not
  // what a robot's frame holds).
  bool balanced = false;
  // Descriptor entries the model does not read (0-based; standardised to 0
  // in training and inference alike): an ablation of what an entry is worth,
  // or an entry whose generated and real values part ways.
  std::vector<int> ignored_inputs;
  // Training only: each standardised entry of an example is set to the
  // training mean (0) with this probability, drawn afresh every step, so that
  // no decision rests on a few entries: a real segment whose lowest point or
  // footprint fill lies outside the generated range is still named by the
  // rest. Inference reads every entry, unscaled.
  double input_dropout = 0;
  // Training only: each object is also learned this many times with its
  // lower part hidden (HiddenBottom in training.hpp, hidden_bottom.hpp), as
  // a robot sees the objects behind or on top of others; 0: not at all.
  int hidden_bottom_views = 0;
  // Training on a detector's segments (`--segments`) only: every object's
  // ground-truth mask is learned too, beside the segments. A bowl's concave
  // inside is cut into pieces by LCCP on generated scenes, so a recogniser of
  // segments alone never sees a whole bowl, which the real frames' LCCP does
  // keep whole; the masks show every category whole.
  bool mask_views = false;
  // The training set's descriptor mean and standard deviation (empty until
  // `gopla train` measures them on the training split).
  std::vector<float> feature_mean, feature_std;

  [[nodiscard]] nlohmann::json to_json() const;
  static RecogniserConfig from_json(const nlohmann::json& j);  // InputError on a bad field
  // Every procedural category of data/categories.yaml, the descriptor's length.
  static RecogniserConfig standard();
};

class CategoryRecogniser {
 public:
  CategoryRecogniser(const RecogniserConfig& config, std::uint64_t seed);
  ~CategoryRecogniser();
  CategoryRecogniser(CategoryRecogniser&&) noexcept;
  CategoryRecogniser& operator=(CategoryRecogniser&&) noexcept;

  // A checkpoint of `gopla train recogniser`. InputError naming the file when
  // it is missing, unreadable, of another model or of another configuration.
  static CategoryRecogniser load(const std::filesystem::path& checkpoint);

  // Every category with its probability, most likely first. InputError when
  // the descriptor has the wrong length or a non-finite entry.
  [[nodiscard]] std::vector<CategoryScore> recognise(const std::vector<float>& descriptor) const;

  [[nodiscard]] const RecogniserConfig& config() const;

  struct Impl;
  [[nodiscard]] Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace gopla::nn
