// The single-stage runner: one plugin run alone on hand-made inputs, the seam
// for plugin tests (and for tools that need one stage, not a whole graph).
//
//   gopla::RunInputs inputs{{"request", Payload::make(request)},
//                           {"detections", Payload::make(detections)}};
//   auto result = gopla::run_single_stage(registry, "kind: translator\nplugin: rule_based", inputs);
//   const auto& plans = result.find("stage.plans")->get<gopla::Plans>();
#pragma once

#include <string>

#include "gopla/kernel/pipeline.hpp"

namespace gopla {

// `stage_yaml` is the body of one stage entry (kind, plugin, params, costs;
// `id` defaults to "stage"). Every input is offered to the stage as a graph
// source of its payload's type, so the stage's ports wire to them by type.
// Throws what Pipeline::load_string and Pipeline::run throw.
[[nodiscard]] RunResult run_single_stage(const Registry& registry, const std::string& stage_yaml,
                                         const RunInputs& inputs, const RunOptions& options = {});

}  // namespace gopla
