#include "gopla/evaluation/splits.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "gopla/datagen/dataset.hpp"
#include "gopla/datagen/rng.hpp"
#include "gopla/datagen/sample_io.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/install_paths.hpp"
#include "yaml_file.hpp"

namespace fs = std::filesystem;

namespace gopla::evaluation {

namespace {

using detail::yaml_at;

// The folder holding data/ and pipelines/ (install::data_directory), else
// the current directory.
fs::path data_root() {
  const fs::path shared = install::data_directory();
  return shared.empty() ? fs::current_path() : shared;
}

std::shared_ptr<const ObjectModel> model_of(Mesh mesh, const std::string& category,
                                            const std::string& source) {
  return std::make_shared<ObjectModel>(
      geometry::make_object_model(std::move(mesh), category, source, 512, 0));
}

std::string scalar(const fs::path& file, const YAML::Node& parent, const char* key) {
  const YAML::Node n = parent[key];
  if (!n || !n.IsScalar() || n.Scalar().empty())
    throw InputError(yaml_at(file, parent) + "a case needs '" + key + "' (a non-empty string)");
  return n.Scalar();
}

// "ycb/<name>": the YCB scan in data/meshes/ycb/<name>/mesh.obj; else a procedural category.
void resolve_object(BenchCase& c, const fs::path& file, const YAML::Node& node, const fs::path& data) {
  if (c.object.rfind("ycb/", 0) == 0) {
    const std::string name = c.object.substr(4);
    const fs::path mesh = data / "meshes" / "ycb" / name / "mesh.obj";
    if (!fs::is_regular_file(mesh))
      throw InputError(yaml_at(file, node["object"]) + "no YCB mesh '" + name + "' (looked for " +
                       mesh.string() + ")");
    c.model = model_of(geometry::load_mesh(mesh, [](const std::string&) {}), name, mesh.string());
    return;
  }
  try {
    c.model =
        model_of(geometry::make_procedural_mesh(c.object, 0), c.object, "procedural:" + c.object + ":0");
  } catch (const InputError& e) {
    throw InputError(yaml_at(file, node["object"]) + "object '" + c.object + "' is neither ycb/<name> nor " +
                     e.what());
  }
}

// FNV-1a of the split's generator pipeline and every file it extends, and of
// the generator's revision: the cache folder changes when the pipeline or the
// generator's code does, so that neither serves stale cases.
std::uint64_t pipeline_fingerprint(const fs::path& file, int depth = 0) {
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  if (depth < 16) {
    try {
      const YAML::Node root = YAML::Load(text);
      if (root.IsMap() && root["extends"] && root["extends"].IsScalar())
        h ^= pipeline_fingerprint(file.parent_path() / root["extends"].Scalar(), depth + 1) * 31;
    } catch (const YAML::Exception&) {
      // generate_dataset reports the malformed file with its line.
    }
  }
  if (depth == 0) h = (h ^ static_cast<std::uint64_t>(datagen::kGeneratorRevision)) * 1099511628211ull;
  return h;
}

}  // namespace

const std::vector<std::string>& split_names() {
  static const std::vector<std::string> names{"syn-easy", "syn-hard", "real"};
  return names;
}

fs::path default_data_root() {
  if (const char* env = std::getenv("GOPLA_SHARED_DATA"); env != nullptr && *env != 0) return env;
  // The build tree links it as shared-data when the checkout has one beside it.
  const fs::path linked = install::data_file("shared-data");
  return linked.empty() ? (fs::current_path() / ".." / "shared" / "data").lexically_normal() : linked;
}

fs::path default_cache_root() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != 0)
    return fs::path(xdg) / "gopla" / "bench";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != 0)
    return fs::path(home) / ".cache" / "gopla" / "bench";
  return fs::temp_directory_path() / "gopla-bench";
}

std::vector<BenchCase> read_generated_cases(const fs::path& dataset, const std::string& split,
                                            std::size_t limit) {
  const nlohmann::json index = datagen::read_dataset_index(dataset);
  std::vector<BenchCase> cases;
  for (const nlohmann::json& entry : index.at("entries")) {
    if (limit > 0 && cases.size() >= limit) break;
    const fs::path dir = dataset / entry.at("dir").get<std::string>();
    const datagen::Sample sample = datagen::read_sample(dir);
    BenchCase c;
    c.split = split;
    c.id = split + "/" + dir.filename().string();
    c.scene = dir;
    if (sample.instructions.empty())
      throw InputError((dir / "sample.json").string() + ": the sample has no instruction");
    c.instruction = sample.instructions.front().text;
    c.plans = sample.subsets.at(sample.instructions.front().subset).plans;  // read_sample checked the index
    const int object_id = sample.object_id;
    geometry::Layout layout = geometry::read_layout(dir / "layout.yaml");
    const auto it = std::find_if(layout.objects.begin(), layout.objects.end(),
                                 [&](const geometry::LayoutObject& o) { return o.id == object_id; });
    if (it == layout.objects.end())
      throw InputError((dir / "layout.yaml").string() + ": the object to place (id " +
                       std::to_string(object_id) + ") is not in the layout");
    c.object = geometry::layout_object_source(*it);
    c.model = model_of(geometry::layout_object_mesh(*it), it->category, c.object);
    layout.objects.erase(it);
    c.layout = std::move(layout);
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<BenchCase> read_real_cases(const fs::path& file, const fs::path& data) {
  const YAML::Node root = detail::load_yaml_file(file, "cases file");
  if (!root.IsMap() || !root["gopla_bench_cases"] || !root["cases"] || !root["cases"].IsSequence())
    throw InputError(file.string() +
                     ":1:1: error: a cases file needs 'gopla_bench_cases: 1' and 'cases' (a list)");
  if (root["gopla_bench_cases"].as<std::string>() != "1")
    throw InputError(yaml_at(file, root["gopla_bench_cases"]) + "unsupported cases format version " +
                     root["gopla_bench_cases"].as<std::string>() + " (this build reads 1)");
  const fs::path mosd = data / "real" / "mosd";
  if (!fs::is_directory(mosd))
    throw InputError("the real split needs the mOSD frames in " + mosd.string() +
                     " (set GOPLA_SHARED_DATA or --data to the shared data folder)");
  // `colours: FILE`, beside the cases file: a person's colour names of the
  // frames' objects (colour_naming.hpp), optional.
  std::map<std::string, ColourAnnotation> colours;
  if (const YAML::Node n = root["colours"]) {
    if (!n.IsScalar() || n.Scalar().empty())
      throw InputError(yaml_at(file, n) +
                       "'colours' names the colour annotation file (a path beside this one)");
    colours = read_colour_annotations(file.parent_path() / n.Scalar());
  }
  std::vector<BenchCase> cases;
  std::set<std::string> ids;
  for (const YAML::Node& node : root["cases"]) {
    if (!node.IsMap())
      throw InputError(yaml_at(file, node) + "each case is a map (id, frame, object, instruction, plans)");
    BenchCase c;
    c.split = "real";
    const std::string id = scalar(file, node, "id");
    if (!ids.insert(id).second)
      throw InputError(yaml_at(file, node["id"]) + "case id '" + id + "' is used twice");
    c.id = "real/" + id;
    const std::string frame = scalar(file, node, "frame");
    c.scene = mosd / (frame + ".pcd");
    if (!fs::is_regular_file(c.scene))
      throw InputError(yaml_at(file, node["frame"]) + "no frame '" + frame + "' (" + c.scene.string() + ")");
    c.objects = mosd / "objects.yaml";
    if (const auto annotated = colours.find(frame); annotated != colours.end()) c.colours = annotated->second;
    c.object = scalar(file, node, "object");
    c.instruction = scalar(file, node, "instruction");
    const YAML::Node plans = node["plans"];
    if (!plans || !plans.IsSequence() || plans.size() == 0)
      throw InputError(yaml_at(file, node) + "a case needs 'plans': a list of {anchor: ID, relation: NAME}");
    for (const YAML::Node& p : plans) {
      Plan plan;
      if (!p.IsMap() || !p["anchor"] || !p["relation"])
        throw InputError(yaml_at(file, p) + "a plan is {anchor: ID, relation: NAME}");
      try {
        plan.anchor_id = p["anchor"].as<int>();
      } catch (const YAML::Exception&) {
        throw InputError(yaml_at(file, p["anchor"]) + "'anchor' must be an instance id (an integer)");
      }
      const auto relation = parse_relation(p["relation"].as<std::string>());
      if (!relation)
        throw InputError(
            yaml_at(file, p["relation"]) + "unknown relation '" + p["relation"].as<std::string>() +
            "' (left, right, front, behind, left-front, left-behind, right-front, right-behind, on)");
      plan.relation = *relation;
      c.plans.push_back(plan);
    }
    resolve_object(c, file, node, data);
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<BenchCase> load_split(const Registry& registry, const std::string& split,
                                  const SplitOptions& options,
                                  const std::function<void(const SplitProgress&)>& progress) {
  if (std::find(split_names().begin(), split_names().end(), split) == split_names().end())
    throw InputError("unknown split '" + split + "' (syn-easy, syn-hard, real)");
  if (split == "real") {
    const fs::path file =
        options.real_cases.empty() ? data_root() / "data" / "bench" / "real.yaml" : options.real_cases;
    std::vector<BenchCase> cases =
        read_real_cases(file, options.data.empty() ? default_data_root() : options.data);
    if (options.cases > 0 && options.cases < cases.size()) {
      // A seeded choice, kept in file order: the same seed gives the same cases.
      std::vector<std::size_t> order(cases.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      datagen::Rng rng(options.seed);
      for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
      order.resize(options.cases);
      std::sort(order.begin(), order.end());
      std::vector<BenchCase> chosen;
      chosen.reserve(order.size());
      for (const std::size_t i : order) chosen.push_back(std::move(cases[i]));
      cases = std::move(chosen);
    }
    return cases;
  }
  const std::size_t count = options.cases > 0 ? options.cases : 100;
  datagen::DatasetOptions generate;
  generate.pipeline = (options.pipelines.empty() ? data_root() / "pipelines" / "bench" : options.pipelines) /
                      (split + ".yaml");
  if (!fs::is_regular_file(generate.pipeline))
    throw InputError("no generator pipeline for split '" + split + "': " + generate.pipeline.string());
  generate.out = (options.cache.empty() ? default_cache_root() : options.cache) /
                 fmt::format("{}-seed{}-{:08x}", split, options.seed,
                             pipeline_fingerprint(generate.pipeline) & 0xffffffffu);
  generate.samples = count;
  generate.seed = options.seed;
  generate.jobs = std::max(1, options.jobs);
  datagen::generate_dataset(registry, generate, [&](const datagen::DatasetProgress& p) {
    if (progress) progress({p.done, p.total});
  });
  return read_generated_cases(generate.out, split, count);
}

}  // namespace gopla::evaluation
