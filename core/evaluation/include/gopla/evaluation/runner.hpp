// Running pipelines over benchmark cases: each case placed by each pipeline
// (jobs in parallel, one Placer per worker and pipeline), each answer judged
// against the case's ground truth.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gopla/evaluation/bench_case.hpp"
#include "gopla/evaluation/colour_naming.hpp"
#include "gopla/evaluation/ground_truth.hpp"
#include "gopla/evaluation/recognition.hpp"
#include "gopla/evaluation/segmentation.hpp"

namespace gopla::evaluation {

struct CaseOutcome {
  std::string case_id, split;
  std::string scene;  // the case's scene (directory or PCD file)
  // "placed"; an infeasible answer's reason (exit 3 of `gopla place`:
  // "no_free_space", "anchor_not_found", ...); or "error" (the pipeline threw).
  std::string status;
  std::string note;             // why not placed, in words
  Verdict verdict;              // when placed
  std::vector<Plan> predicted;  // the translator's plans, when it ran
  Eigen::Matrix4d T_camera_object = Eigen::Matrix4d::Identity();
  std::vector<std::pair<std::string, double>> stage_ms;  // stage id -> milliseconds, in order
  double total_ms = 0;
  // Real frames: the detector's instances scored against the labels
  // (segmentation.hpp), whichever detector the pipeline has.
  std::optional<SegmentationScore> segmentation;
  // Their class names against the frame's (recognition.hpp), with the segmentation.
  std::optional<RecognitionScore> recognition;
  // Their colours against a person's annotation (colour_naming.hpp), with the
  // segmentation, when the case has one.
  std::optional<ColourScore> colours;

  [[nodiscard]] bool placed() const { return status == "placed"; }
  [[nodiscard]] bool accurate() const { return placed() && verdict.accurate; }
  [[nodiscard]] bool plausible() const { return placed() && verdict.plausible(); }
  [[nodiscard]] bool success() const { return placed() && verdict.success(); }
  // The first reason it failed, for tables and galleries ("" on success).
  [[nodiscard]] std::string failure() const;
};

struct PipelineRun {
  std::string name;  // the pipeline's `name:`
  std::filesystem::path file;
  std::vector<CaseOutcome> outcomes;  // in case order
};

struct RunBenchOptions {
  int jobs = 1;
  JudgeOptions judge;
  // Each recognised object's descriptor in its outcome (RecognisedObject): the
  // recogniser's input, for measuring how generated and real segments differ.
  bool descriptors = false;
};

struct BenchProgress {
  std::size_t done = 0, total = 0;  // placements (cases × pipelines)
  std::size_t successes = 0;
};

// Every case by every pipeline. Throws InputError when a pipeline file does
// not load; a failing placement is an outcome ("error"), not an exception.
[[nodiscard]] std::vector<PipelineRun> run_bench(
    const std::vector<BenchCase>& cases, const std::vector<std::filesystem::path>& pipelines,
    const RunBenchOptions& options = {}, const std::function<void(const BenchProgress&)>& progress = {});

}  // namespace gopla::evaluation
