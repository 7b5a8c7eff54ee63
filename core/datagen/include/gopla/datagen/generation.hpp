// What flows through a data-generation pipeline (pipelines/datagen/*.yaml):
// the job of one sample, the scene as each stage leaves it, and the labelled
// sample at the end. Every stage draws only from Rng streams derived from the
// job's seed, so a sample depends on (dataset seed, sample index) alone --
// never on which worker, shard or rank made it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gopla/datagen/labels.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/kernel/payload.hpp"

namespace gopla::datagen {

// One sample to make: its index in the data set and its seed
// (Rng::derive(dataset seed, index), then derive(that, attempt) for retries).
struct GenerationJob {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;
  int attempt = 0;  // 0 first; a sample whose scene cannot be labelled is retried with the next

  // A seed of its own for the stage `stage_salt` (e.g. a hash of the stage id): stages stay independent.
  [[nodiscard]] std::uint64_t stream(std::uint64_t stage_salt) const;
};

// A scene on its way through the pipeline.
struct GeneratedScene {
  geometry::Layout layout;
  // Further layouts the source drew for the augmenter (crossover donors).
  std::vector<geometry::Layout> donors;
  // What each stage did, in order: {"stage", "plugin", ...details}. Goes into sample.json.
  nlohmann::json history = nlohmann::json::array();
  // Set by refiners: exact-check collisions before and after, dropped objects.
  nlohmann::json refinement;
};

// The end product of one job: the labelled sample and how it was made.
struct GeneratedSample {
  Sample sample;
  geometry::Layout full_layout;  // the scene with the object to place (table frame)
  nlohmann::json history = nlohmann::json::array();
  nlohmann::json refinement;
};

// data/demos/index.yaml of this source tree or installation (else relative to the working folder).
[[nodiscard]] std::filesystem::path default_demo_index();

// A stable 64-bit salt of a text (FNV-1a): the same on every platform.
[[nodiscard]] std::uint64_t salt_of(const std::string& text);

void gopla_payload_to_json(const GenerationJob& job, nlohmann::json& out);
void gopla_payload_to_json(const GeneratedScene& scene, nlohmann::json& out);
void gopla_payload_to_json(const GeneratedSample& sample, nlohmann::json& out);

}  // namespace gopla::datagen

namespace gopla {
GOPLA_PAYLOAD_TYPE(datagen::GenerationJob, "gopla.datagen.Job");
GOPLA_PAYLOAD_TYPE(datagen::GeneratedScene, "gopla.datagen.Scene");
GOPLA_PAYLOAD_TYPE(datagen::GeneratedSample, "gopla.datagen.Sample");
}  // namespace gopla
