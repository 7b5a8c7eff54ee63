// Data-set statistics: one pass over the samples' sample.json, then JSON or
// aligned text. A sample.json with unexpected content is reported with its
// file name, never skipped silently: a statistic over part of a data set
// would mislead.
#include "dataset_stats.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "dataset_table.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::app {

namespace {

std::string percent(std::uint64_t part, std::uint64_t whole) {
  if (whole == 0) return "-";
  return fmt::format("{:.1f}%", 100.0 * static_cast<double>(part) / static_cast<double>(whole));
}

std::string number(double v) {
  if (v == static_cast<double>(static_cast<long long>(v)))
    return fmt::format("{}", static_cast<long long>(v));
  return fmt::format("{:.2f}", v);
}

nlohmann::json distribution_json(const Distribution& d) {
  return {{"min", d.min}, {"median", d.median}, {"max", d.max}, {"mean", d.mean}, {"total", d.total}};
}

nlohmann::json collision_json(const CollisionCount& c, const RefinementStats& r) {
  return {
      {"samples", c.samples},
      {"objects", c.objects},
      {"sample_rate", r.samples > 0 ? static_cast<double>(c.samples) / static_cast<double>(r.samples) : 0.0},
      {"object_rate",
       r.objects_before > 0 ? static_cast<double>(c.objects) / static_cast<double>(r.objects_before) : 0.0}};
}

// Content of a sample.json that is well-formed JSON but not what a sample holds.
struct BadContent : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::size_t list_size(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) return 0;
  if (!it->is_array()) throw BadContent(std::string("\"") + key + "\" is not a list");
  return it->size();
}

void count_collisions(CollisionCount& count, std::size_t objects) {
  count.objects += objects;
  count.samples += objects > 0 ? 1 : 0;
}

// Adds one sample's sample.json to the statistics; nlohmann exceptions for bad content.
void add_sample(DatasetStats& stats, const nlohmann::json& s, std::vector<double>& objects,
                std::vector<double>& plans, std::vector<double>& subsets, std::vector<double>& instructions,
                std::vector<double>& dropped) {
  ++stats.categories[s.at("object").at("category").get<std::string>()];
  const nlohmann::json& sample_plans = s.at("plans");
  for (const nlohmann::json& p : sample_plans) ++stats.relations[p.at("relation").get<std::string>()];
  stats.plans += sample_plans.size();
  plans.push_back(static_cast<double>(sample_plans.size()));
  objects.push_back(s.at("scene_objects").get<double>());
  subsets.push_back(static_cast<double>(list_size(s, "subsets")));
  instructions.push_back(static_cast<double>(list_size(s, "instructions")));
  ++stats.sources[s.value("source", std::string("(unknown)"))];
  const int attempt = s.value("attempt", 0);
  ++stats.attempts[attempt];
  stats.retries += static_cast<std::uint64_t>(std::max(attempt, 0));

  if (s.contains("refinement") && !s["refinement"].is_null()) {
    const nlohmann::json& r = s["refinement"];
    if (!stats.refinement) stats.refinement.emplace();
    RefinementStats& rs = *stats.refinement;
    ++rs.samples;
    rs.objects_before += r.at("objects_before").get<std::uint64_t>();
    rs.objects_after += r.at("objects_after").get<std::uint64_t>();
    count_collisions(rs.colliding_before, list_size(r, "colliding_before"));
    count_collisions(rs.colliding_after, list_size(r, "colliding_after_passes"));
    const std::size_t drops = list_size(r, "dropped");
    count_collisions(rs.dropped, drops);
    dropped.push_back(static_cast<double>(drops));
    rs.moved += list_size(r, "moved");
  }

  // The augmenter's history entry: whatever stage wrote "crossovers" / "mutations".
  if (s.contains("history") && s["history"].is_array()) {
    for (const nlohmann::json& h : s["history"]) {
      if (!h.is_object() || (!h.contains("crossovers") && !h.contains("mutations"))) continue;
      if (!stats.augmentation) stats.augmentation.emplace();
      AugmentationStats& a = *stats.augmentation;
      ++a.samples;
      const std::size_t swaps = list_size(h, "crossovers"), mutations = list_size(h, "mutations");
      a.crossovers += swaps;
      a.mutations += mutations;
      a.crossed += swaps > 0 ? 1 : 0;
      a.mutated += mutations > 0 ? 1 : 0;
    }
  }
}

std::string distribution_text(const Distribution& d) {
  return fmt::format("min {}  median {}  mean {:.2f}  max {}", number(d.min), number(d.median), d.mean,
                     number(d.max));
}

// Rows "name  count  share" sorted by count (then name), with a total.
std::string count_table(const std::string& what, const std::string& unit,
                        const std::map<std::string, std::uint64_t>& counts) {
  std::vector<std::pair<std::string, std::uint64_t>> rows(counts.begin(), counts.end());
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::uint64_t total = 0;
  for (const auto& [name, n] : rows) total += n;
  TextTable table({what, unit, "share"});
  for (const auto& [name, n] : rows) table.add({name, std::to_string(n), percent(n, total)});
  table.add({"total", std::to_string(total), ""});
  return table.str();
}

}  // namespace

Distribution Distribution::of(std::vector<double> values) {
  Distribution d;
  d.count = values.size();
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.min = values.front();
  d.max = values.back();
  const std::size_t n = values.size();
  d.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  d.total = std::accumulate(values.begin(), values.end(), 0.0);
  d.mean = d.total / static_cast<double>(n);
  return d;
}

DatasetStats compute_dataset_stats(const DatasetFolder& dataset) {
  DatasetStats stats;
  stats.dir = dataset.dir.string();
  stats.pipeline = dataset.index.value("pipeline", std::string());
  stats.seed = dataset.index.value("seed", nlohmann::json());
  stats.requested = dataset.index.value("samples", std::uint64_t{0});
  stats.failures = dataset.failures;
  std::vector<double> objects, plans, subsets, instructions, dropped;
  for (std::size_t k = 0; k < dataset.indices.size(); ++k) {
    const DatasetSample sample = read_listed_sample(dataset, k);
    try {
      add_sample(stats, sample.sample, objects, plans, subsets, instructions, dropped);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(
          fmt::format("{}: unexpected content: {}", (sample.dir / "sample.json").string(), e.what()));
    } catch (const BadContent& e) {
      throw InputError(
          fmt::format("{}: unexpected content: {}", (sample.dir / "sample.json").string(), e.what()));
    }
    ++stats.samples;
  }
  stats.objects_per_scene = Distribution::of(objects);
  stats.plans_per_sample = Distribution::of(plans);
  stats.subsets_per_sample = Distribution::of(subsets);
  stats.instructions_per_sample = Distribution::of(instructions);
  if (stats.refinement) stats.refinement->dropped_per_sample = Distribution::of(dropped);
  return stats;
}

nlohmann::json stats_to_json(const DatasetStats& stats) {
  nlohmann::json failures = nlohmann::json::array();
  for (const DatasetFailure& f : stats.failures)
    failures.push_back({{"index", f.index}, {"reason", f.reason}});
  nlohmann::json attempts = nlohmann::json::object();
  std::uint64_t first_try = 0;
  for (const auto& [attempt, n] : stats.attempts) {
    attempts[std::to_string(attempt)] = n;
    if (attempt == 0) first_try = n;
  }
  nlohmann::json j = {
      {"dataset", stats.dir},
      {"pipeline", stats.pipeline},
      {"seed", stats.seed},
      {"requested", stats.requested},
      {"samples", stats.samples},
      {"failed", stats.failures.size()},
      {"failures", failures},
      {"categories", stats.categories},
      {"relations", stats.relations},
      {"plans", stats.plans},
      {"sources", stats.sources},
      {"objects_per_scene", distribution_json(stats.objects_per_scene)},
      {"plans_per_sample", distribution_json(stats.plans_per_sample)},
      {"subsets_per_sample", distribution_json(stats.subsets_per_sample)},
      {"instructions_per_sample", distribution_json(stats.instructions_per_sample)},
      {"attempts", {{"first_try", first_try}, {"retries", stats.retries}, {"by_attempt", attempts}}}};
  if (stats.refinement) {
    const RefinementStats& r = *stats.refinement;
    j["refinement"] = {{"samples", r.samples},
                       {"objects_before", r.objects_before},
                       {"objects_after", r.objects_after},
                       {"colliding_before", collision_json(r.colliding_before, r)},
                       {"colliding_after_passes", collision_json(r.colliding_after, r)},
                       {"dropped", collision_json(r.dropped, r)},
                       {"dropped_per_sample", distribution_json(r.dropped_per_sample)},
                       {"moved", r.moved}};
  } else {
    j["refinement"] = nullptr;  // the pipeline had no refiner
  }
  if (stats.augmentation) {
    const AugmentationStats& a = *stats.augmentation;
    j["augmentation"] = {{"samples", a.samples},
                         {"crossed", a.crossed},
                         {"mutated", a.mutated},
                         {"crossovers", a.crossovers},
                         {"mutations", a.mutations}};
  } else {
    j["augmentation"] = nullptr;
  }
  return j;
}

std::string stats_to_text(const DatasetStats& stats) {
  std::ostringstream out;
  out << "data set " << stats.dir << "  (pipeline " << (stats.pipeline.empty() ? "?" : stats.pipeline)
      << ", seed " << (stats.seed.is_null() ? "?" : stats.seed.dump()) << ")\n\n";

  std::uint64_t first_try = 0;
  for (const auto& [attempt, n] : stats.attempts)
    if (attempt == 0) first_try = n;
  TextTable overview({"summary", ""}, 2);
  overview.add({"samples written", fmt::format("{} of {} requested", stats.samples, stats.requested)});
  overview.add({"samples failed", std::to_string(stats.failures.size())});
  overview.add(
      {"made at the first attempt", fmt::format("{} ({})", first_try, percent(first_try, stats.samples))});
  overview.add({"retries (failed attempts)", std::to_string(stats.retries)});
  overview.add({"objects per scene", distribution_text(stats.objects_per_scene)});
  overview.add({"plans per sample", distribution_text(stats.plans_per_sample)});
  overview.add({"plan subsets per sample", distribution_text(stats.subsets_per_sample)});
  overview.add({"instructions per sample", distribution_text(stats.instructions_per_sample)});
  out << overview.str() << '\n';

  out << count_table("object to place", "samples", stats.categories) << '\n';
  out << count_table("relation", "plans", stats.relations) << '\n';

  if (stats.refinement) {
    const RefinementStats& r = *stats.refinement;
    out << fmt::format("collision refinement ({} of {} samples, {} objects before, {} after)\n", r.samples,
                       stats.samples, r.objects_before, r.objects_after);
    TextTable collisions({"", "samples", "share", "objects", "share"});
    auto row = [&](const std::string& name, const CollisionCount& c) {
      collisions.add({name, std::to_string(c.samples), percent(c.samples, r.samples),
                      std::to_string(c.objects), percent(c.objects, r.objects_before)});
    };
    row("colliding before refinement", r.colliding_before);
    row("colliding after the passes", r.colliding_after);
    row("dropped", r.dropped);
    out << collisions.str();
    out << fmt::format("  moved objects: {}; dropped per sample: {}\n\n", r.moved,
                       distribution_text(r.dropped_per_sample));
  } else {
    out << "collision refinement: no refiner (no sample has a refinement report)\n\n";
  }

  if (stats.augmentation) {
    const AugmentationStats& a = *stats.augmentation;
    TextTable aug({"augmentation", "samples", "share", "operations"});
    aug.add({"crossover", std::to_string(a.crossed), percent(a.crossed, a.samples),
             std::to_string(a.crossovers)});
    aug.add(
        {"mutation", std::to_string(a.mutated), percent(a.mutated, a.samples), std::to_string(a.mutations)});
    out << aug.str() << '\n';
  }

  out << count_table("source", "samples", stats.sources);

  if (!stats.failures.empty()) {
    out << '\n';
    TextTable failed({"failed sample", "reason"}, 2);
    for (const DatasetFailure& f : stats.failures) failed.add({std::to_string(f.index), f.reason});
    out << failed.str();
  }
  return out.str();
}

}  // namespace gopla::app
