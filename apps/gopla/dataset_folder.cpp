// Opening a data set folder and its samples, with errors that name the file.
#include "dataset_folder.hpp"

#include <fmt/format.h>

#include "gopla/datagen/dataset.hpp"
#include "gopla/datagen/sample_io.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::app {

namespace fs = std::filesystem;

namespace {

bool has_shard_indexes(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("index.shard-", 0) == 0 && e.path().extension() == ".json") return true;
  }
  return false;
}

// "samples/000003" of an index entry, checked to stay inside the data set.
fs::path entry_dir(const fs::path& dir, const fs::path& index_file, const nlohmann::json& entry,
                   std::size_t k) {
  const auto it = entry.find("dir");
  if (it == entry.end() || !it->is_string())
    throw InputError(fmt::format("{}: entry {} has no \"dir\" (the sample folder)", index_file.string(), k));
  const fs::path relative = it->get<std::string>();
  if (relative.is_absolute() || relative.lexically_normal().string().rfind("..", 0) == 0)
    throw InputError(fmt::format("{}: entry {}: \"dir\" {} is not a folder inside the data set",
                                 index_file.string(), k, it->dump()));
  return dir / relative;
}

}  // namespace

DatasetFolder open_dataset(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": no such folder (expected a gopla data set)");
  const fs::path index_file = dir / "index.json";
  if (!fs::exists(index_file) && has_shard_indexes(dir))
    throw InputError(index_file.string() +
                     ": missing; the folder holds shard indexes only: merge them with `gopla dataset index " +
                     dir.string() + "`");
  DatasetFolder out;
  out.dir = dir;
  out.index = datagen::read_dataset_index(dir);
  if (!out.index.is_object() || !out.index.contains("gopla_dataset") || !out.index.contains("entries") ||
      !out.index["entries"].is_array())
    throw InputError(index_file.string() +
                     ": not a gopla data set index (expected \"gopla_dataset\" and an \"entries\" list)");
  const nlohmann::json& entries = out.index["entries"];
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const nlohmann::json& e = entries[k];
    if (!e.is_object() || !e.contains("index") || !e["index"].is_number_unsigned())
      throw InputError(fmt::format("{}: entry {} has no sample \"index\"", index_file.string(), k));
    out.indices.push_back(e["index"].get<std::uint64_t>());
    out.dirs.push_back(entry_dir(dir, index_file, e, k));
  }
  if (out.index.contains("failed") && out.index["failed"].is_array()) {
    for (const nlohmann::json& f : out.index["failed"]) {
      DatasetFailure failure;
      failure.index = f.value("index", std::uint64_t{0});
      failure.reason = f.value("reason", std::string());
      out.failures.push_back(failure);
    }
  }
  return out;
}

DatasetSample read_listed_sample(const DatasetFolder& dataset, std::size_t k) {
  DatasetSample s;
  s.index = dataset.indices.at(k);
  s.dir = dataset.dirs.at(k);
  if (!fs::is_directory(s.dir))
    throw InputError(fmt::format("{}: sample {} is listed in {} but its folder is missing", s.dir.string(),
                                 s.index, (dataset.dir / "index.json").string()));
  s.sample = datagen::read_sample_json(s.dir);
  if (!s.sample.is_object())
    throw InputError((s.dir / "sample.json").string() + ": not a sample (expected an object)");
  return s;
}

DatasetSample read_sample_by_index(const DatasetFolder& dataset, std::uint64_t index) {
  for (std::size_t k = 0; k < dataset.indices.size(); ++k)
    if (dataset.indices[k] == index) return read_listed_sample(dataset, k);
  const std::string index_file = (dataset.dir / "index.json").string();
  for (const DatasetFailure& f : dataset.failures)
    if (f.index == index)
      throw InputError(
          fmt::format("{}: sample {} failed to generate ({}): nothing to show", index_file, index, f.reason));
  std::string listed;
  if (!dataset.indices.empty())
    listed = fmt::format(" (it lists {} samples, indices {}..{})", dataset.indices.size(),
                         dataset.indices.front(), dataset.indices.back());
  else
    listed = " (it lists no sample)";
  throw InputError(fmt::format("{}: no sample with index {}{}", index_file, index, listed));
}

const nlohmann::json& sample_field(const DatasetSample& sample, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  if (!sample.sample.contains(p))
    throw InputError(fmt::format("{}: missing field {}", (sample.dir / "sample.json").string(), pointer));
  return sample.sample.at(p);
}

}  // namespace gopla::app
