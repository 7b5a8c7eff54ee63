// The payloads of data-generation pipelines: seeds and JSON views.
#include "gopla/datagen/generation.hpp"

#include "gopla/datagen/rng.hpp"
#include "gopla/kernel/install_paths.hpp"

namespace gopla::datagen {

std::uint64_t GenerationJob::stream(std::uint64_t stage_salt) const {
  return Rng::derive(seed, stage_salt);
}

std::filesystem::path default_demo_index() {
  const std::filesystem::path shared = install::data_file("data/demos/index.yaml");
  return shared.empty() ? std::filesystem::path("data/demos/index.yaml") : shared;
}

std::uint64_t salt_of(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

void gopla_payload_to_json(const GenerationJob& job, nlohmann::json& out) {
  out = {{"index", job.index}, {"seed", job.seed}, {"attempt", job.attempt}};
}

void gopla_payload_to_json(const GeneratedScene& scene, nlohmann::json& out) {
  out = {{"source", scene.layout.source},
         {"objects", scene.layout.objects.size()},
         {"donors", scene.donors.size()},
         {"history", scene.history}};
}

void gopla_payload_to_json(const GeneratedSample& sample, nlohmann::json& out) {
  out = sample_to_json(sample.sample);
  out["history"] = sample.history;
}

}  // namespace gopla::datagen
