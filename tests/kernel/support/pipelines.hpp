// Pipelines over the fixture plugins that several test files start from.
#pragma once

namespace gopla_test {

// The complete four-stage hierarchy, wired by kind order. Line numbers matter:
// tests point at them.
inline constexpr const char* kBasePipeline = R"(gopla: 1
name: base
stages:
  - id: detect
    kind: detector
    plugin: boxes
    params: { count: 3 }
  - id: translate
    kind: translator
    plugin: rules
  - id: map
    kind: mapper
    plugin: field
  - id: plan
    kind: planner
    plugin: grid
    params: { hypotheses: 5 }
    costs:
      - { plugin: distance, weight: 2 }
      - { plugin: yaw, weight: 0.5 }
)";

}  // namespace gopla_test
