// Shared by the detector tests: the two plugins loaded by path, one detector
// run through the single-stage runner, the mOSD frames.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/kernel/registry.hpp"
#include "gopla/kernel/stage_runner.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/request.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::test {

inline const Registry& detector_registry() {
  static Registry registry;
  static const bool loaded = [] {
    PluginLoader loader(registry);
    loader.load_file(GOPLA_GT_INSTANCES_PLUGIN);
    loader.load_file(GOPLA_EUCLIDEAN_CLUSTERS_PLUGIN);
    return true;
  }();
  (void)loaded;
  return registry;
}

// Runs `plugin` on a request for `scene`; `params` is a YAML flow map ("{min_points: 50}").
inline Detections detect(const std::string& plugin, const Request& request,
                         const std::string& params = "{}") {
  const RunInputs inputs{{"request", Payload::make(request)}};
  const RunResult result = run_single_stage(
      detector_registry(), "kind: detector\nplugin: " + plugin + "\nparams: " + params, inputs);
  const Payload* out = result.find("stage.detections");
  if (out == nullptr) throw std::runtime_error("the detector gave no detections");
  return out->get<Detections>();
}

inline Detections detect(const std::string& plugin, const std::filesystem::path& scene,
                         const std::string& params = "{}") {
  Request request;
  request.scene = scene;
  return detect(plugin, request, params);
}

inline std::filesystem::path mosd_dir() {
  return std::filesystem::path(GOPLA_SHARED_DATA) / "real" / "mosd";
}

// The mOSD frame's file, or an empty path (the caller skips) where the shared data is absent.
inline std::filesystem::path mosd_frame(const std::string& name) {
  const auto file = mosd_dir() / (name + ".pcd");
  return std::filesystem::is_regular_file(file) ? file : std::filesystem::path();
}

inline const std::vector<std::string>& mosd_frames() {
  static const std::vector<std::string> names{
      "test44", "test45", "test46", "test47", "test48", "test49", "test50", "test51", "test52", "test53",
      "test54", "test55", "test57", "test59", "test60", "test61", "test62", "test63", "test64"};
  return names;
}

#define GOPLA_REQUIRE_MOSD(file, name)                                                \
  const std::filesystem::path file = ::gopla::test::mosd_frame(name);                 \
  if (file.empty())                                                                   \
  GTEST_SKIP() << "mOSD frame " << (name) << " not found under " << GOPLA_SHARED_DATA \
               << "/real/mosd (the shared reference data is absent)"

}  // namespace gopla::test
