#include "gopla/evaluation/runner.hpp"

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/place/placer.hpp"

namespace gopla::evaluation {

std::string CaseOutcome::failure() const {
  if (!placed()) return status;
  for (const PlanCheck& c : verdict.plans)
    if (!c.holds) return "plan " + std::string(to_string(c.plan.relation)) + ": " + c.why;
  if (!verdict.plausible()) return verdict.plausibility.why;
  return "";
}

namespace {

// The detections' masks (the instance ids of the scene they were made in)
// against a real frame's labels; none for synthetic cases, or when the
// detector saw no frame or another number of points.
std::optional<SegmentationScore> score_detections(const PlaceResult& result, const GroundTruth& truth) {
  const std::vector<int>& labels = truth.object_labels();
  if (labels.empty() || result.detections == nullptr || result.detections->scene == nullptr)
    return std::nullopt;
  const Scene& scene = *result.detections->scene;
  if (static_cast<std::size_t>(scene.cloud.size()) != labels.size()) return std::nullopt;
  std::vector<int> predicted = object_ids(scene);
  if (predicted.empty()) predicted.assign(labels.size(), 0);  // a detector that found nothing
  return score_segmentation(labels, predicted);
}

// The recogniser's input for every found object's segment, computed from the
// detections' scene as the detector's recogniser computes it.
void describe_segments(const Detections& detections, RecognitionScore& recognition) {
  if (detections.scene == nullptr) return;
  const std::map<int, Eigen::Matrix3Xd> members = geometry::instance_points(*detections.scene);
  const std::map<int, geometry::RgbPoints> colours = geometry::instance_colours(*detections.scene);
  for (RecognisedObject& r : recognition.objects)
    if (r.segment != 0) r.descriptor = geometry::instance_descriptor(members, colours, r.segment);
}

CaseOutcome place_case(Placer& placer, const BenchCase& bench_case, const GroundTruth& truth,
                       bool descriptors) {
  CaseOutcome out;
  out.case_id = bench_case.id;
  out.split = bench_case.split;
  out.scene = bench_case.scene.string();
  try {
    const PlaceResult result = placer.place(bench_case.request());
    for (const StageTiming& t : result.run.timings) out.stage_ms.emplace_back(t.id, t.milliseconds);
    out.total_ms = result.run.total_milliseconds;
    if (result.plans != nullptr) out.predicted = result.plans->items;
    out.segmentation = score_detections(result, truth);
    if (out.segmentation)
      out.recognition = score_recognition(*out.segmentation, truth.object_classes(), *result.detections);
    if (out.recognition && descriptors) describe_segments(*result.detections, *out.recognition);
    if (out.segmentation && !bench_case.colours.empty())
      out.colours = score_colours(*out.segmentation, bench_case.colours, *result.detections);
    out.status = result.status_text();
    out.note = result.note;
    if (result.placed()) {
      out.T_camera_object = result.pose().T_camera_object;
      // The pose at face value, on the mesh as the user's file has it: the
      // metric measures what a user applying T_CO gets.
      out.verdict = truth.judge(bench_case.model->file_mesh(), out.T_camera_object, bench_case.plans);
    }
  } catch (const std::exception& e) {
    out.status = "error";
    out.note = e.what();
  }
  return out;
}

}  // namespace

std::vector<PipelineRun> run_bench(const std::vector<BenchCase>& cases,
                                   const std::vector<std::filesystem::path>& pipelines,
                                   const RunBenchOptions& options,
                                   const std::function<void(const BenchProgress&)>& progress) {
  for (const BenchCase& c : cases)
    if (c.model == nullptr) throw InputError("benchmark case " + c.id + " has no object model");
  // One Placer per job and pipeline, all loaded before any work: a bad
  // pipeline file stops the run at once.
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(cases.size())));
  PlacerOptions placer_options;
  placer_options.tune_allocator = false;  // the command tunes it once
  std::vector<std::vector<std::unique_ptr<Placer>>> placers(static_cast<std::size_t>(jobs));
  for (auto& job : placers) {
    job.reserve(pipelines.size());
    for (const auto& file : pipelines) job.push_back(std::make_unique<Placer>(file, placer_options));
  }
  std::vector<PipelineRun> runs(pipelines.size());
  for (std::size_t p = 0; p < pipelines.size(); ++p) {
    runs[p].name = placers.front()[p]->pipeline().name();
    runs[p].file = pipelines[p];
    runs[p].outcomes.resize(cases.size());
  }
  // Ground truth once per case, shared by the pipelines; real frames once per file.
  std::map<std::filesystem::path, std::shared_ptr<const GroundTruth>> frames;
  std::mutex truth_mutex;
  auto truth_of = [&](std::size_t i) -> std::shared_ptr<const GroundTruth> {
    if (!cases[i].layout) {
      const std::lock_guard<std::mutex> lock(truth_mutex);
      auto& slot = frames[cases[i].scene];
      if (slot == nullptr)
        slot = std::make_shared<const GroundTruth>(GroundTruth::for_case(cases[i], options.judge));
      return slot;
    }
    return std::make_shared<const GroundTruth>(GroundTruth::for_case(cases[i], options.judge));
  };

  const std::size_t total = cases.size() * pipelines.size();
  std::atomic<std::size_t> next_case{0};
  std::mutex report_mutex;
  BenchProgress state;
  state.total = total;
  std::exception_ptr failure;
  auto worker = [&](const std::vector<std::unique_ptr<Placer>>& mine) {
    try {
      for (std::size_t i = next_case++; i < cases.size(); i = next_case++) {
        const std::shared_ptr<const GroundTruth> truth = truth_of(i);
        for (std::size_t p = 0; p < pipelines.size(); ++p) {
          CaseOutcome outcome = place_case(*mine[p], cases[i], *truth, options.descriptors);
          const std::lock_guard<std::mutex> lock(report_mutex);
          state.successes += outcome.success() ? 1 : 0;
          runs[p].outcomes[i] = std::move(outcome);
          ++state.done;
          if (progress) progress(state);
        }
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(report_mutex);
      if (!failure) failure = std::current_exception();
      next_case = cases.size();
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t j = 1; j < placers.size(); ++j) threads.emplace_back(worker, std::cref(placers[j]));
  worker(placers.front());
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return runs;
}

}  // namespace gopla::evaluation
