// MeshLibrary: procedural categories and mesh folders given by the user.
#include <algorithm>
#include <map>
#include <mutex>

#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {
namespace {

bool is_mesh_file(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".off";
}

std::string category_of_folder(const std::string& folder) {
  std::string name = folder;
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

}  // namespace

struct MeshLibrary::State {
  struct File {
    std::filesystem::path path;
    float scale = 1.0f;
  };
  bool procedural = true;
  WarningSink warn;
  std::map<std::string, std::vector<File>> files;  // category -> files sorted by path
  mutable std::mutex cache_mutex;
  mutable std::map<std::string, Mesh> cache;  // path -> mesh as loaded and scaled
};

MeshLibrary::MeshLibrary(bool procedural, WarningSink warn) : state_(std::make_unique<State>()) {
  state_->procedural = procedural;
  state_->warn = std::move(warn);
}
MeshLibrary::~MeshLibrary() = default;
MeshLibrary::MeshLibrary(MeshLibrary&&) noexcept = default;
MeshLibrary& MeshLibrary::operator=(MeshLibrary&&) noexcept = default;

void MeshLibrary::add_folder(const std::filesystem::path& root, float scale) {
  std::error_code ec;
  if (!std::filesystem::is_directory(root, ec)) throw InputError(root.string() + ": not a mesh folder");
  if (!(scale > 0)) throw InputError(root.string() + ": the scale must be positive");
  std::size_t added = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    std::vector<State::File> found;
    for (const auto& file : std::filesystem::recursive_directory_iterator(entry.path())) {
      if (file.is_regular_file() && is_mesh_file(file.path())) found.push_back({file.path(), scale});
    }
    if (found.empty()) continue;
    auto& list = state_->files[category_of_folder(entry.path().filename().string())];
    list.insert(list.end(), found.begin(), found.end());
    std::sort(list.begin(), list.end(),
              [](const State::File& a, const State::File& b) { return a.path < b.path; });
    added += found.size();
  }
  if (added == 0) {
    throw InputError(root.string() + ": no mesh file (OBJ, PLY, STL, OFF) under <category>/ folders");
  }
}

std::vector<std::string> MeshLibrary::categories() const {
  std::vector<std::string> names;
  for (const auto& [name, files] : state_->files) names.push_back(name);
  if (state_->procedural) {
    for (const auto& name : procedural_categories()) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

bool MeshLibrary::has(const std::string& category) const {
  return state_->files.count(category) > 0 || (state_->procedural && is_procedural_category(category));
}

std::size_t MeshLibrary::file_count(const std::string& category) const {
  const auto it = state_->files.find(category);
  return it == state_->files.end() ? 0 : it->second.size();
}

ObjectModel MeshLibrary::model(const std::string& category, std::uint64_t seed,
                               Eigen::Index sample_count) const {
  const auto it = state_->files.find(category);
  if (it != state_->files.end()) {
    const State::File& file = it->second[seed % it->second.size()];
    Mesh mesh;
    {
      std::lock_guard<std::mutex> lock(state_->cache_mutex);
      auto cached = state_->cache.find(file.path.string());
      if (cached == state_->cache.end()) {
        Mesh loaded = load_mesh(file.path, state_->warn);
        if (file.scale != 1.0f) loaded.vertices *= file.scale;
        cached = state_->cache.emplace(file.path.string(), std::move(loaded)).first;
      }
      mesh = cached->second;
    }
    return make_object_model(std::move(mesh), category, file.path.string(), sample_count, seed);
  }
  if (state_->procedural && is_procedural_category(category)) {
    return make_object_model(make_procedural_mesh(category, seed), category,
                             "procedural:" + category + ":" + std::to_string(seed), sample_count, seed);
  }
  std::string known;
  for (const auto& name : categories()) known += (known.empty() ? "" : ", ") + name;
  throw InputError("unknown object category '" + category + "' (known: " + known + ")");
}

}  // namespace gopla::geometry
