// `gopla dataset stats`: what a generated data set holds, summed over every
// sample's sample.json -- what was placed, which relations the plans use, how
// crowded the scenes are, what the collision refinement found and dropped,
// which demonstrations the scenes came from, how many retries it took.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dataset_folder.hpp"

namespace gopla::app {

// min / median / max / mean of a per-sample count.
struct Distribution {
  std::size_t count = 0;
  double min = 0, median = 0, max = 0, mean = 0, total = 0;
  [[nodiscard]] static Distribution of(std::vector<double> values);
};

// One "before / after" line of the collision report: over samples and over objects.
struct CollisionCount {
  std::uint64_t samples = 0;  // samples with at least one such object
  std::uint64_t objects = 0;  // such objects in all
};

struct RefinementStats {
  std::uint64_t samples = 0;         // samples whose sample.json has a refinement report
  std::uint64_t objects_before = 0;  // objects entering the refiner, in all
  std::uint64_t objects_after = 0;
  CollisionCount colliding_before;  // by the exact check, before any move
  CollisionCount colliding_after;   // still colliding after the optimisation passes (then dropped)
  CollisionCount dropped;
  std::uint64_t moved = 0;  // objects whose pose the refiner changed
  Distribution dropped_per_sample;
};

struct AugmentationStats {
  std::uint64_t samples = 0;               // samples whose history has an augmenter entry
  std::uint64_t crossed = 0, mutated = 0;  // samples with at least one crossover swap / mutation
  std::uint64_t crossovers = 0, mutations = 0;
};

struct DatasetStats {
  std::string dir, pipeline;
  nlohmann::json seed;          // as index.json has it
  std::uint64_t requested = 0;  // samples asked for (index.json "samples")
  std::uint64_t samples = 0;    // listed in the index and read
  std::vector<DatasetFailure> failures;
  std::map<std::string, std::uint64_t> categories;  // object to place -> samples
  std::map<std::string, std::uint64_t> relations;   // over all plans of all samples
  std::map<std::string, std::uint64_t> sources;     // demonstration file -> samples
  std::uint64_t plans = 0;
  Distribution objects_per_scene, plans_per_sample, subsets_per_sample, instructions_per_sample;
  std::optional<RefinementStats> refinement;  // none when no sample went through a refiner
  // From the stages' history: crossover swaps and mutations (absent without an augmenter).
  std::optional<AugmentationStats> augmentation;
  std::map<int, std::uint64_t> attempts;  // attempt that succeeded (0 = first try) -> samples
  std::uint64_t retries = 0;              // failed attempts before the written samples
};

// Reads every listed sample of the data set (InputError naming the file on the first bad one).
[[nodiscard]] DatasetStats compute_dataset_stats(const DatasetFolder& dataset);

[[nodiscard]] nlohmann::json stats_to_json(const DatasetStats& stats);

// Aligned tables for a terminal.
[[nodiscard]] std::string stats_to_text(const DatasetStats& stats);

}  // namespace gopla::app
