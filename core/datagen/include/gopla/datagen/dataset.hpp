// Generating a data set: a data-generation pipeline (pipelines/datagen/*.yaml)
// run once per sample index, each sample written atomically into its own
// folder (sample_io.hpp), with an index of what was made.
//
//   OUT/dataset.json                      what made the data set: pipeline, seed, sample count
//   OUT/samples/000123/                   sample 123 (sample_io.hpp)
//   OUT/index.json                        every sample: folder, source, object, plans; failures
//   OUT/index.shard-I-of-N.json           the same for one shard (--shard I/N); merge_shard_indexes()
//
// Determinism: sample i's seed is Rng::derive(seed, i), retries derive from
// that; no stage sees wall time, thread or shard. The same pipeline, seed and
// count give byte-identical folders and indexes whatever the jobs or shards.
//
// Atomic and resumable: a sample is written into OUT/samples/.partial-000123
// and renamed into place when complete. A rerun skips the folders already
// there and removes partial ones of its own shard; a data set made with
// another seed or pipeline is refused.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gopla/kernel/pipeline_spec.hpp"
#include "gopla/kernel/registry.hpp"

namespace gopla::datagen {

// Raised whenever the same pipeline and seed start to generate other data
// (rendering, noise, labels), so that caches keyed by a pipeline (the
// benchmark's synthetic splits) do not serve scenes of an older generator.
//   2: instance ids follow the lateral depth noise (depth_noise.hpp).
//   3: instructions name colours after the light's balance (colour_names.hpp).
inline constexpr int kGeneratorRevision = 3;

struct Shard {
  std::uint64_t index = 0;  // I of I/N, 0-based
  std::uint64_t count = 1;  // N
  // Sample i belongs to the shard with i mod N == I.
  [[nodiscard]] bool owns(std::uint64_t sample) const { return sample % count == index; }
  // "I/N" -> Shard; InputError for anything else (N >= 1, I < N).
  static Shard parse(const std::string& text);
};

struct DatasetOptions {
  std::filesystem::path pipeline;   // a data-generation pipeline YAML
  std::vector<Override> overrides;  // `--set STAGE.PARAM=VALUE`
  std::filesystem::path out;
  std::uint64_t samples = 0;
  std::uint64_t seed = 0;
  int jobs = 1;  // samples made in parallel (one pipeline instance each)
  Shard shard;
  int max_attempts = 8;     // per sample; then it is listed as failed
  bool write_index = true;  // index.json (or the shard's index file) at the end
};

struct DatasetProgress {
  std::uint64_t done = 0;   // samples of this run finished (written, skipped or failed)
  std::uint64_t total = 0;  // samples of this shard
  std::uint64_t written = 0, skipped = 0, failed = 0;
  double seconds = 0;  // since the start
};

struct DatasetReport {
  std::uint64_t total = 0, written = 0, skipped = 0, failed = 0, retries = 0;
  double seconds = 0;
  // Milliseconds per stage id over the written samples (summed over jobs), and the writing itself.
  std::map<std::string, double> stage_milliseconds;
  double write_milliseconds = 0;
  std::filesystem::path index;  // the index file written
};

// Runs the pipeline for every sample index of the shard that is not already
// on disk. `progress` is called from the calling thread after each sample.
// Throws InputError for a bad pipeline, a foreign data set in `out`, or a
// stage's InputError (a bad input file: the run stops); a sample whose scene
// cannot be labelled in max_attempts (InfeasibleError) is listed as failed.
DatasetReport generate_dataset(const Registry& registry, const DatasetOptions& options,
                               const std::function<void(const DatasetProgress&)>& progress = {});

// The folder name of sample `index` in a data set of `samples` samples: zero-padded, at least 6 digits.
[[nodiscard]] std::string sample_folder_name(std::uint64_t index, std::uint64_t samples);

// Writes OUT/index.json from the shard indexes OUT/index.shard-*-of-N.json
// (all N of them must be there); returns its path. InputError when some are missing.
std::filesystem::path merge_shard_indexes(const std::filesystem::path& out);

// Reads OUT/index.json (InputError naming the file).
[[nodiscard]] nlohmann::json read_dataset_index(const std::filesystem::path& out);

}  // namespace gopla::datagen
