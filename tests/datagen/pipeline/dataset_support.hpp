// Shared by the data-generation pipeline tests: the plugin registry, small
// data sets made once per test program, and file comparisons.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "gopla/datagen/dataset.hpp"
#include "gopla/kernel/registry.hpp"

namespace gopla_testing {

namespace fs = std::filesystem;

// The bundled plugins, loaded once.
const gopla::Registry& datagen_registry();

// A fresh empty folder under the temporary directory, removed at exit.
fs::path scratch_dir(const std::string& name);

// pipelines/datagen/NAME of the source tree.
fs::path datagen_pipeline(const std::string& name);

// Options for `samples` samples of `pipeline` into `out`, seed 7.
gopla::datagen::DatasetOptions small_run(const std::string& pipeline, const fs::path& out,
                                         std::uint64_t samples);

// The data set of gopla.yaml, 6 samples, seed 7, made once per process (jobs 1).
const fs::path& reference_dataset();

// Relative path -> bytes of every regular file under `root`.
std::map<std::string, std::string> tree_contents(const fs::path& root);

}  // namespace gopla_testing
