// A generated data set as the `gopla dataset` subcommands read it: the index
// (DIR/index.json, datagen/dataset.hpp) and each listed sample's sample.json.
// Every problem is an InputError naming the file, so that a user sees which
// folder or file is wrong, not a JSON library's message alone.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gopla::app {

struct DatasetSample {
  std::uint64_t index = 0;
  std::filesystem::path dir;  // the sample folder
  nlohmann::json sample;      // its sample.json
};

struct DatasetFailure {
  std::uint64_t index = 0;
  std::string reason;
};

struct DatasetFolder {
  std::filesystem::path dir;
  nlohmann::json index;                     // index.json
  std::vector<std::uint64_t> indices;       // of the listed samples, in index order
  std::vector<std::filesystem::path> dirs;  // their folders
  std::vector<DatasetFailure> failures;
};

// Reads DIR/index.json and checks that it is a data-set index. InputError
// when DIR is not a folder, has no index (with a hint for shard-only folders)
// or the index is not one.
[[nodiscard]] DatasetFolder open_dataset(const std::filesystem::path& dir);

// Reads the sample.json of the listed sample at position `k` of dataset.indices.
[[nodiscard]] DatasetSample read_listed_sample(const DatasetFolder& dataset, std::size_t k);

// The listed sample with index `index`; InputError naming the index file
// (and the failure's reason when the sample failed) when it is not listed.
[[nodiscard]] DatasetSample read_sample_by_index(const DatasetFolder& dataset, std::uint64_t index);

// `field` of a sample.json (a JSON pointer, e.g. "/object/category"); InputError
// naming the file and the field when it is missing.
[[nodiscard]] const nlohmann::json& sample_field(const DatasetSample& sample, const std::string& pointer);

}  // namespace gopla::app
