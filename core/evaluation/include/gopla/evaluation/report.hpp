// What a benchmark run says: rates per pipeline and split (PA / PP / SR in
// percent, infeasible answers and errors counted as failures), latency
// percentiles per stage, the table in the paper's layout and the JSON report
// with every case's outcome.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "gopla/evaluation/runner.hpp"

namespace gopla::evaluation {

// A 95 % confidence interval of a rate, in percent.
struct Interval {
  double low = 0, high = 0;
};

// The Wilson score interval of `successes` out of `n` (z = 1.96: 95 %), in
// percent; [0, 100] when n is 0. Unlike the normal approximation it stays
// inside [0, 100] and is not empty at 0 or n successes.
[[nodiscard]] Interval wilson_interval(std::size_t successes, std::size_t n, double z = 1.959963985);

struct Rates {
  std::size_t cases = 0, placed = 0, accurate = 0, plausible = 0, success = 0;
  std::size_t infeasible = 0, errors = 0;
  [[nodiscard]] double pa() const { return percent(accurate); }
  [[nodiscard]] double pp() const { return percent(plausible); }
  [[nodiscard]] double sr() const { return percent(success); }
  [[nodiscard]] Interval pa_interval() const { return wilson_interval(accurate, cases); }
  [[nodiscard]] Interval pp_interval() const { return wilson_interval(plausible, cases); }
  [[nodiscard]] Interval sr_interval() const { return wilson_interval(success, cases); }

 private:
  [[nodiscard]] double percent(std::size_t n) const {
    return cases == 0 ? 0.0 : 100.0 * double(n) / double(cases);
  }
};

// The outcomes of `split` (all when empty).
[[nodiscard]] Rates rates_of(const std::vector<CaseOutcome>& outcomes, const std::string& split = {});

struct StageLatency {
  std::string stage;  // a stage id, or "total"
  std::size_t runs = 0;
  double p50 = 0, p90 = 0;  // milliseconds
};
// Per stage id in first-seen order, then "total".
[[nodiscard]] std::vector<StageLatency> latency_of(const std::vector<CaseOutcome>& outcomes);

// The p-th percentile (0..100) by linear interpolation between order statistics; 0 when empty.
[[nodiscard]] double percentile(std::vector<double> values, double p);

// How many outcomes failed for each reason (CaseOutcome::failure() without
// the plan's relation: "gap", "direction", "collision", "no_free_space", ...),
// most frequent first; of `split` only when given.
[[nodiscard]] std::vector<std::pair<std::string, std::size_t>> failure_counts(
    const std::vector<CaseOutcome>& outcomes, const std::string& split = {});

// The detectors' segmentation (CaseOutcome::segmentation: the real frames,
// and the generated scenes, whose instance masks are their labels), of
// `split` only when given: each frame scored once (its first case), precision / recall / F averaged
// over the frames as the OSD / UOIS papers do, objects found at IoU >= 0.5
// summed over them.
struct SegmentationSummary {
  std::size_t frames = 0;
  double precision = 0, recall = 0, f_measure = 0;  // means over the frames
  std::size_t objects = 0, found = 0;
  [[nodiscard]] double found_percent() const {
    return objects == 0 ? 0.0 : 100.0 * double(found) / double(objects);
  }
};
[[nodiscard]] SegmentationSummary segmentation_of(const std::vector<CaseOutcome>& outcomes,
                                                  const std::string& split = {});

// The names of the labelled objects (CaseOutcome::recognition), each frame
// counted once (its first case); of `split` only when given.
[[nodiscard]] RecognitionSummary recognition_of(const std::vector<CaseOutcome>& outcomes,
                                                const std::string& split = {});

// Rows = pipelines x splits with scored frames: objects, top-1 and top-3
// percent, top-1 hits per class (GitHub markdown); empty when none has any.
[[nodiscard]] std::string recognition_markdown(const std::vector<PipelineRun>& runs);

// The colours of the annotated objects (CaseOutcome::colours), each frame
// counted once (its first case); of `split` only when given.
[[nodiscard]] ColourSummary colours_of(const std::vector<CaseOutcome>& outcomes,
                                       const std::string& split = {});

// Rows = pipelines with annotated frames: objects found, main colour and
// accepted colour percent, the commonest confusions (GitHub markdown); empty
// when no pipeline has any.
[[nodiscard]] std::string colour_markdown(const std::vector<PipelineRun>& runs);

// Rows = pipelines x splits with scored frames: frames, overlap P / R / F,
// objects found at IoU >= 0.5 (GitHub markdown); empty when none has any.
[[nodiscard]] std::string segmentation_markdown(const std::vector<PipelineRun>& runs);

// Rows = pipelines, columns = PA / PP / SR for each split, each with its
// 95 % Wilson interval (GitHub markdown).
[[nodiscard]] std::string markdown_table(const std::vector<PipelineRun>& runs,
                                         const std::vector<std::string>& splits);

struct ReportInfo {
  std::vector<std::string> splits;
  std::vector<std::uint64_t> seeds;
  std::size_t cases_requested = 0;
  std::string command;  // how it was made
};

// {gopla_bench: 1, splits, seed, command, metrics (definitions), pipelines: [{name, file,
//  rates: {split: {...}}, failures: {split: {reason: count}}, segmentation (per split with scored frames:
//  {split: {frames, precision, recall, f_measure, objects, found, found_percent}}), recognition (their names,
//  per split: {split: {objects, top1, top3, top1_percent, top3_percent, per_class, confusion: {true:
//  {predicted: n}}}}), colour_naming (their colours, per split with annotations: {split: {objects, found,
//  main, accepted, main_percent, accepted_percent, confusion}}), latency_ms: [...],
//  cases: [{id, split, status, success, accurate, plausible, failure, plans: [...], colliding, pose,
//  predicted, segmentation, recognition: [{id, class, predicted, top1, top3, segment, guesses, descriptor}],
//  colours: [{id, colours, predicted, found, main, accepted}], stage_ms, total_ms}]}]}
// Timings aside, the same cases and deterministic pipelines give the same report.
[[nodiscard]] nlohmann::json report_json(const std::vector<PipelineRun>& runs, const ReportInfo& info);

}  // namespace gopla::evaluation
