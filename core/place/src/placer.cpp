#include "gopla/place/placer.hpp"

#include <filesystem>
#include <mutex>
#include <optional>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <nlohmann/json.hpp>

#include "gopla/geometry/object_loading.hpp"
#include "gopla/kernel/plugin_loader.hpp"

namespace gopla {

namespace {

template <typename T>
const T* last_of(const RunResult& run) {
  const Payload* p = run.find_type(PayloadTraits<T>::name);
  return p != nullptr ? &p->get<T>() : nullptr;
}

void point_into(PlaceResult& r) {
  r.detections = last_of<Detections>(r.run);
  r.plans = last_of<Plans>(r.run);
  r.affordance = last_of<AffordanceField>(r.run);
  r.placement = last_of<Placement>(r.run);
}

template <typename T>
nlohmann::json json_of(const T* value) {
  nlohmann::json j;
  if (value != nullptr) gopla_payload_to_json(*value, j);
  return j;
}

}  // namespace

const ChosenPose& PlaceResult::pose() const {
  if (!placed() || placement == nullptr || !placement->chosen) {
    throw Error("no placement: " + reason + (note.empty() ? "" : " (" + note + ")"));
  }
  return *placement->chosen;
}

nlohmann::json PlaceResult::to_json() const {
  nlohmann::json j;
  j["status"] = status_text();
  j["placed"] = placed();
  if (!note.empty()) j["note"] = note;
  nlohmann::json req;
  gopla_payload_to_json(request, req);
  j["request"] = req;
  j["pipeline"] = run.pipeline;
  if (placement != nullptr) {
    nlohmann::json p = json_of(placement);
    if (p.contains("pose")) j["pose"] = p["pose"];
    j["T_CS"] = p["T_CS"];
    j["candidates"] = p["candidates"];
    if (p.contains("unsatisfied")) j["unsatisfied"] = p["unsatisfied"];
    j["cost_terms"] = p["cost_terms"];
  }
  if (plans != nullptr) j["plans"] = json_of(plans);
  if (detections != nullptr) j["detections"] = json_of(detections);
  if (affordance != nullptr) j["affordance"] = json_of(affordance);
  nlohmann::json timing = nlohmann::json::array();
  for (const auto& t : run.timings) {
    timing.push_back({{"stage", t.id}, {"kind", t.kind}, {"plugin", t.plugin}, {"ms", t.milliseconds}});
  }
  j["timings"] = timing;
  j["total_ms"] = run.total_milliseconds;
  return j;
}

PlaceResult place(Pipeline& pipeline, const Request& request, const RunOptions& options) {
  PlaceResult result;
  result.request = request;
  // Loaded once here, it travels with the request: every stage and cost term
  // reads the same model, and the result carries it for the caller's report.
  if (result.request.object_model == nullptr && !result.request.object.empty())
    result.request.object_model = geometry::load_object_model(result.request.object);
  RunOptions run_options = options;
  RunResult partial;
  run_options.partial = &partial;
  try {
    result.run = pipeline.run({{"request", Payload::make(result.request)}}, run_options);
  } catch (const InfeasibleError& e) {
    result.run = std::move(partial);
    result.status = PlaceStatus::Infeasible;
    result.reason = e.reason();
    result.note = e.what();
  }
  point_into(result);
  if (result.placed()) {
    if (result.placement == nullptr)
      throw Error("pipeline '" + pipeline.name() + "' has no planner: nothing placed");
    if (!result.placement->feasible) {
      result.status = PlaceStatus::Infeasible;
      result.reason = result.placement->reason.empty() ? "no_free_space" : result.placement->reason;
      result.note = result.placement->note;
    }
  }
  return result;
}

void tune_allocator_for_placement() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 256 << 20);
#endif
}

struct Placer::Impl {
  Registry registry;
  std::optional<Pipeline> pipeline;
  // The last request's object and its model (Placer's doc): one, not a cache.
  std::mutex model_mutex;
  std::string model_object;
  std::optional<std::filesystem::file_time_type> model_file_time;  // a mesh file's
  std::shared_ptr<const ObjectModel> model;

  std::shared_ptr<const ObjectModel> model_of(const std::string& object) {
    std::error_code ec;
    std::optional<std::filesystem::file_time_type> time;
    if (const auto t = std::filesystem::last_write_time(object, ec); !ec) time = t;
    const std::lock_guard<std::mutex> lock(model_mutex);
    if (model == nullptr || object != model_object || time != model_file_time) {
      model = geometry::load_object_model(object);
      model_object = object;
      model_file_time = time;
    }
    return model;
  }
};

Placer::Placer(const std::filesystem::path& pipeline_file, const PlacerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (options.tune_allocator) tune_allocator_for_placement();
  PluginLoader(impl_->registry).load_search_path(options.plugin_paths);
  LoadOptions load;
  load.overrides = options.overrides;
  impl_->pipeline.emplace(Pipeline::load_file(impl_->registry, pipeline_file, load));
}

Placer::~Placer() = default;
Placer::Placer(Placer&&) noexcept = default;
Placer& Placer::operator=(Placer&&) noexcept = default;

PlaceResult Placer::place(const Request& request, const RunOptions& options) {
  if (request.object_model != nullptr || request.object.empty())
    return gopla::place(*impl_->pipeline, request, options);
  Request with_model = request;
  with_model.object_model = impl_->model_of(request.object);
  return gopla::place(*impl_->pipeline, with_model, options);
}

Pipeline& Placer::pipeline() {
  return *impl_->pipeline;
}

}  // namespace gopla
