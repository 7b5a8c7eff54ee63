// The placement API for programs that embed gopla: load a pipeline once, then
// place(request) -> result as often as needed.
//
//   gopla::Placer placer("pipelines/gopla-offline.yaml");
//   gopla::Request request;
//   request.scene = "scene_dir";
//   request.object = "mug";            // or a mesh file
//   request.instruction = "put the mug in front of the bowl";
//   gopla::PlaceResult result = placer.place(request);
//   if (result.placed()) use(result.pose().T_camera_object);
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/registry.hpp"
#include "gopla/types/affordance.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"

namespace gopla {

enum class PlaceStatus : std::uint8_t { Placed, Infeasible };

// What one placement produced. The payloads point into `run` (null where the
// pipeline stopped before making them, or has no such stage).
struct PlaceResult {
  Request request;
  RunResult run;
  PlaceStatus status = PlaceStatus::Placed;
  // Why not placed: the planner's reason ("no_free_space",
  // "object_too_large") or an infeasible stage's ("anchor_not_found"); empty when placed.
  std::string reason;
  std::string note;  // in words, when not placed
  const Detections* detections = nullptr;
  const Plans* plans = nullptr;
  const AffordanceField* affordance = nullptr;
  const Placement* placement = nullptr;

  [[nodiscard]] bool placed() const { return status == PlaceStatus::Placed; }
  // "placed", or the reason: the word of the result JSON and of the CLI.
  [[nodiscard]] std::string status_text() const { return placed() ? "placed" : reason; }
  // The chosen pose; throws gopla::Error when not placed.
  [[nodiscard]] const ChosenPose& pose() const;
  // The result JSON of DESIGN §5: status, pose (T_CO row-major, x/y/yaw/z),
  // plans, detections, candidates with their cost breakdown, cost-term
  // statistics, per-stage timings (ms).
  [[nodiscard]] nlohmann::json to_json() const;
};

// Runs `pipeline` on `request`. A request that cannot be satisfied
// (InfeasibleError from a stage, or an infeasible placement) is a result, not
// an exception; bad input (InputError) and failures (Error) still throw.
[[nodiscard]] PlaceResult place(Pipeline& pipeline, const Request& request, const RunOptions& options = {});

// Keeps freed large buffers in the heap for reuse instead of returning them to
// the kernel (glibc mallopt: mmap threshold 256 MB, trim threshold 1 GB, top
// pad 256 MB). Each placement allocates and frees tens of MB (clouds, images,
// volumes); on the 2-core VM the page faults of fresh memory cost half the
// run: gopla-bench-place takes 54-57 ms with it, 105-110 ms without. Process-wide; the gopla
// command calls it, Placer does unless told not to. No-op without glibc.
void tune_allocator_for_placement();

struct PlacerOptions {
  std::vector<std::filesystem::path>
      plugin_paths;                 // searched after the built-in folder and GOPLA_PLUGIN_PATH
  std::vector<Override> overrides;  // like --set
  bool tune_allocator = true;       // call tune_allocator_for_placement()
};

// A registry and one loaded pipeline. A request without an object_model
// gets the model of its `object`, loaded once and kept while the requests
// name the same object (a mesh file: the same file, unchanged on disk): a
// robot placing one object again and again does not reload it (a 8k-vertex
// scan takes about 26 ms to load, a placement about 55 ms).
class Placer {
 public:
  explicit Placer(const std::filesystem::path& pipeline_file, const PlacerOptions& options = {});
  ~Placer();
  Placer(Placer&&) noexcept;
  Placer& operator=(Placer&&) noexcept;

  [[nodiscard]] PlaceResult place(const Request& request, const RunOptions& options = {});
  [[nodiscard]] Pipeline& pipeline();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gopla
