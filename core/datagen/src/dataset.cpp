// The data-set generator: jobs over sample indices, atomic sample folders,
// resume, shard indexes.
#include "gopla/datagen/dataset.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <thread>

#include "gopla/datagen/generation.hpp"
#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/sample_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/pipeline.hpp"

namespace gopla::datagen {

namespace fs = std::filesystem;

namespace {

constexpr const char* kJobType = "gopla.datagen.Job";

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file.string() + ": invalid JSON: " + e.what());
  }
}

// Written to a temporary file beside it, then renamed: readers never see half a file.
void write_json_atomically(const fs::path& file, const nlohmann::json& j) {
  const fs::path partial = file.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << j.dump(1) << '\n';
    if (!out) throw Error("cannot write " + partial.string());
  }
  fs::rename(partial, file);
}

GenerationJob job_for(std::uint64_t seed, std::uint64_t index, int attempt) {
  GenerationJob job;
  job.index = index;
  const std::uint64_t base = Rng::derive(seed, index);
  job.seed = attempt == 0 ? base : Rng::derive(base, static_cast<std::uint64_t>(attempt));
  job.attempt = attempt;
  return job;
}

// What the index says of one sample.
nlohmann::json index_entry(const nlohmann::json& sample, const std::string& folder) {
  return {{"index", sample.at("index")},          {"dir", "samples/" + folder},
          {"source", sample.value("source", "")}, {"category", sample.at("object").at("category")},
          {"plans", sample.at("plans").size()},   {"objects", sample.value("scene_objects", 0)},
          {"attempt", sample.value("attempt", 0)}};
}

// dataset.json: refuses to mix data sets in one folder.
void check_manifest(const DatasetOptions& options, const std::string& pipeline_name) {
  const fs::path file = options.out / "dataset.json";
  const nlohmann::json want = {{"gopla_dataset", 1},
                               {"pipeline", pipeline_name},
                               {"pipeline_file", options.pipeline.filename().string()},
                               {"seed", options.seed}};
  if (fs::exists(file)) {
    nlohmann::json have = read_json(file);
    for (const char* key : {"pipeline", "seed"}) {
      if (have.value(key, nlohmann::json()) != want[key])
        throw InputError(options.out.string() + " holds a data set made with " + key + " " +
                         have[key].dump() + ", not " + want[key].dump() + ": write to another --out folder");
    }
    // A rerun may ask for more samples, not fewer: the index would then list
    // a part of the folder and dataset.json the whole (both are rewritten).
    const std::uint64_t had = have.value("samples", std::uint64_t{0});
    if (options.samples < had) {
      throw InputError(options.out.string() + " holds a data set of " + std::to_string(had) +
                       " samples (dataset.json); --samples " + std::to_string(options.samples) +
                       " would index only part of it: rerun with --samples " + std::to_string(had) +
                       " or more, or write to another --out folder");
    }
    if (options.samples == had) return;
    have["samples"] = options.samples;
    write_json_atomically(file, have);
    return;
  }
  nlohmann::json manifest = want;
  manifest["samples"] = options.samples;
  manifest["layout"] =
      "samples/NNNNNN/{rgb.png, depth.png, instances.png, camera.yaml, objects.yaml, "
      "layout.yaml, sample.json, points.pcd, object.pcd}";
  write_json_atomically(file, manifest);
}

fs::path shard_index_file(const fs::path& out, const Shard& shard) {
  if (shard.count == 1) return out / "index.json";
  return out /
         ("index.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json");
}

}  // namespace

Shard Shard::parse(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    std::size_t used = 0;
    s.index = std::stoull(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument(text);
    const std::string n = text.substr(slash + 1);
    s.count = std::stoull(n, &used);
    if (used != n.size()) throw std::invalid_argument(text);
  } catch (const std::logic_error&) {
    throw InputError("--shard '" + text + "': expected I/N, e.g. 0/4 (shard I of N, counted from 0)");
  }
  if (s.count == 0 || s.index >= s.count)
    throw InputError("--shard '" + text + "': I must be below N and N at least 1");
  return s;
}

std::string sample_folder_name(std::uint64_t index, std::uint64_t samples) {
  std::size_t width = 6;
  for (std::uint64_t n = samples > 0 ? samples - 1 : 0; n >= 1000000; n /= 10) ++width;
  std::string digits = std::to_string(index);
  return std::string(digits.size() < width ? width - digits.size() : 0, '0') + digits;
}

DatasetReport generate_dataset(const Registry& registry, const DatasetOptions& options,
                               const std::function<void(const DatasetProgress&)>& progress) {
  if (options.samples == 0) throw InputError("--samples must be at least 1");
  if (options.jobs < 1) throw InputError("--jobs must be at least 1");
  std::error_code ec;
  if (fs::exists(options.out, ec) && !fs::is_directory(options.out, ec)) {
    throw InputError("--out " + options.out.string() + ": is a file, expected a data set folder");
  }
  LoadOptions load;
  load.overrides = options.overrides;
  load.sources = {{"job", kJobType, true, "the sample to make: index, seed, attempt"}};
  // One pipeline per job: a pipeline runs one sample at a time.
  std::vector<Pipeline> pipelines;
  pipelines.push_back(Pipeline::load_file(registry, options.pipeline, load));
  for (int j = 1; j < options.jobs; ++j)
    pipelines.push_back(Pipeline::load_file(registry, options.pipeline, load));
  const std::string pipeline_name = pipelines.front().name();

  fs::create_directories(options.out / "samples", ec);
  if (ec) {
    throw InputError("--out " + options.out.string() +
                     ": cannot create the data set folder: " + ec.message());
  }
  check_manifest(options, pipeline_name);

  std::vector<std::uint64_t> todo;
  DatasetReport report;
  std::map<std::uint64_t, nlohmann::json> entries;  // index -> index entry
  std::map<std::uint64_t, std::string> failures;
  for (std::uint64_t i = 0; i < options.samples; ++i) {
    if (!options.shard.owns(i)) continue;
    ++report.total;
    const std::string name = sample_folder_name(i, options.samples);
    const fs::path partial = options.out / "samples" / (".partial-" + name);
    if (fs::exists(partial)) fs::remove_all(partial);  // left by a killed run of this shard
    const fs::path done = options.out / "samples" / name;
    if (fs::exists(done / "sample.json")) {
      entries[i] = index_entry(read_sample_json(done), name);
      ++report.skipped;
    } else {
      todo.push_back(i);
    }
  }

  const auto start = std::chrono::steady_clock::now();
  std::mutex mutex;
  std::condition_variable finished_one;
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::exception_ptr error;
  std::atomic<bool> stop{false};

  auto worker = [&](Pipeline& pipeline) {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size() || stop.load()) return;
      const std::uint64_t index = todo[k];
      const std::string name = sample_folder_name(index, options.samples);
      std::optional<nlohmann::json> entry;
      std::string failure;
      int retries = 0;
      std::map<std::string, double> stage_ms;
      double write_ms = 0;
      try {
        for (int attempt = 0; attempt < options.max_attempts && !entry; ++attempt) {
          const GenerationJob job = job_for(options.seed, index, attempt);
          RunResult result;
          try {
            result = pipeline.run({{"job", Payload::make(job)}});
          } catch (const InfeasibleError& e) {
            failure = e.what();
            ++retries;
            continue;
          }
          for (const StageTiming& t : result.timings) stage_ms[t.id] += t.milliseconds;
          const Payload* out = result.find_type("gopla.datagen.Sample");
          if (out == nullptr)
            throw InputError(options.pipeline.string() + ": the pipeline has no labeller stage");
          const auto& sample = out->get<GeneratedSample>();
          const auto w0 = std::chrono::steady_clock::now();
          const fs::path partial = options.out / "samples" / (".partial-" + name);
          const nlohmann::json labels = write_sample(sample, job, pipeline_name, partial);
          fs::rename(partial, options.out / "samples" / name);
          write_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
          entry = index_entry(labels, name);
        }
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
        finished_one.notify_all();
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      report.retries += static_cast<std::uint64_t>(retries);
      if (entry) {
        entries[index] = *entry;
        ++report.written;
        for (const auto& [id, ms] : stage_ms) report.stage_milliseconds[id] += ms;
        report.write_milliseconds += write_ms;
      } else {
        failures[index] = failure;
        ++report.failed;
      }
      ++finished;
      finished_one.notify_all();
    }
  };

  // Workers make samples; the calling thread reports progress.
  std::vector<std::thread> threads;
  for (Pipeline& pipeline : pipelines) threads.emplace_back(worker, std::ref(pipeline));
  {
    std::unique_lock<std::mutex> lock(mutex);
    std::size_t reported = static_cast<std::size_t>(-1);
    while (finished < todo.size() && !stop.load()) {
      if (reported != finished && progress) {
        DatasetProgress p;
        p.total = report.total;
        p.done = report.skipped + finished;
        p.written = report.written;
        p.skipped = report.skipped;
        p.failed = report.failed;
        p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        reported = finished;
        lock.unlock();
        progress(p);
        lock.lock();
        continue;
      }
      finished_one.wait_for(lock, std::chrono::milliseconds(500));
    }
  }
  for (std::thread& t : threads) t.join();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (error) std::rethrow_exception(error);
  if (progress) {
    DatasetProgress p{report.total,   report.total,  report.written,
                      report.skipped, report.failed, report.seconds};
    progress(p);
  }

  if (options.write_index) {
    nlohmann::json index = {{"gopla_dataset", 1},
                            {"pipeline", pipeline_name},
                            {"seed", options.seed},
                            {"samples", options.samples}};
    if (options.shard.count > 1)
      index["shard"] = std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count);
    nlohmann::json list = nlohmann::json::array();
    for (auto& [i, e] : entries) list.push_back(e);
    index["entries"] = list;
    nlohmann::json failed = nlohmann::json::array();
    for (auto& [i, why] : failures) failed.push_back({{"index", i}, {"reason", why}});
    index["failed"] = failed;
    report.index = shard_index_file(options.out, options.shard);
    write_json_atomically(report.index, index);
  }
  return report;
}

fs::path merge_shard_indexes(const fs::path& out) {
  std::vector<fs::path> files;
  if (fs::is_directory(out))
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("index.shard-", 0) == 0 && e.path().extension() == ".json") files.push_back(e.path());
    }
  if (files.empty()) throw InputError(out.string() + ": no shard index (index.shard-I-of-N.json) to merge");
  std::sort(files.begin(), files.end());
  nlohmann::json merged;
  std::map<std::uint64_t, nlohmann::json> entries, failed;
  std::uint64_t count = 0;
  std::vector<bool> seen;
  for (const fs::path& f : files) {
    const nlohmann::json j = read_json(f);
    const Shard s = Shard::parse(j.value("shard", std::string("0/1")));
    if (count == 0) {
      count = s.count;
      seen.assign(count, false);
      merged = {
          {"gopla_dataset", 1}, {"pipeline", j["pipeline"]}, {"seed", j["seed"]}, {"samples", j["samples"]}};
    } else if (s.count != count || j["seed"] != merged["seed"] || j["pipeline"] != merged["pipeline"] ||
               j["samples"] != merged["samples"]) {
      throw InputError(f.string() + ": belongs to another run than " + files.front().string() +
                       " (shard count, seed, pipeline or samples differ)");
    }
    seen[s.index] = true;
    for (const auto& e : j["entries"]) entries[e["index"].get<std::uint64_t>()] = e;
    for (const auto& e : j["failed"]) failed[e["index"].get<std::uint64_t>()] = e;
  }
  std::string missing;
  for (std::uint64_t i = 0; i < count; ++i)
    if (!seen[i]) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw InputError(out.string() + ": shard indexes missing for shards " + missing + " of " +
                     std::to_string(count));
  nlohmann::json list = nlohmann::json::array(), fails = nlohmann::json::array();
  for (auto& [i, e] : entries) list.push_back(e);
  for (auto& [i, e] : failed) fails.push_back(e);
  merged["entries"] = list;
  merged["failed"] = fails;
  const fs::path file = out / "index.json";
  write_json_atomically(file, merged);
  return file;
}

nlohmann::json read_dataset_index(const fs::path& out) {
  const fs::path file = out / "index.json";
  if (!fs::exists(file))
    throw InputError(file.string() +
                     ": no data set index here (run gopla datagen, or gopla dataset index for shards)");
  return read_json(file);
}

}  // namespace gopla::datagen
