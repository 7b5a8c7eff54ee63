// The benchmark's gallery: a picture of each of a pipeline's worst failures
// (the case placed again, drawn like `gopla place --viz`, with the ground
// truth plans and why the verdict failed at the bottom), and an index.md.
#pragma once

#include <filesystem>
#include <vector>

#include "gopla/evaluation/bench_case.hpp"
#include "gopla/evaluation/runner.hpp"

namespace gopla::app {

// Up to `per_pipeline` failures of each run, worst first (errors, infeasible
// answers, collisions with a wrong place, collisions, wrong places by angle).
// Returns the number of pictures written.
std::size_t write_bench_gallery(const std::vector<evaluation::BenchCase>& cases,
                                const std::vector<evaluation::PipelineRun>& runs,
                                const std::filesystem::path& directory, std::size_t per_pipeline);

}  // namespace gopla::app
