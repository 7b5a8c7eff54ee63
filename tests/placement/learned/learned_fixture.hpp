// Shared by the tests of the learned stages (mapper `perceiver`, planner
// `diffusion`): the shipped checkpoints are not needed; each test process
// makes small randomly initialised models of core/nn and saves them, once, to
// a temporary folder removed at exit. Built on the placement stage fixture
// (../mapper/stage_fixture.hpp: plugins from the build, rendered table tops).
#pragma once

#include <filesystem>
#include <string>

#include "gopla/types/affordance.hpp"
#include "gopla/types/plans.hpp"
#include "stage_fixture.hpp"

namespace gopla::test {

struct LearnedCheckpoints {
  fs::path dir;        // holds mapper.pt, mapper_v1.pt and planner.pt
  fs::path mapper;     // a small AffordanceModel (width 16)
  fs::path mapper_v1;  // the same conditioned on the instruction (the V1 ablation)
  fs::path planner;    // a small PoseDiffusionModel (width 32)
};

// Made on first use in this process.
const LearnedCheckpoints& learned_checkpoints();

// The mapper `perceiver` run alone with the test's mapper checkpoint; `params`
// the rest of a YAML flow map's entries ("" or "max_plans: 1, seed: 3").
AffordanceField run_perceiver(const TableScene& scene, const Plans& plans, const std::string& params = "");

// The mapper `perceiver` run alone with the test's instruction-conditioned
// checkpoint on `instruction`, no plans given.
AffordanceField run_instruction_perceiver(const TableScene& scene, const std::string& instruction);

// The planner `diffusion` run alone with the test's planner checkpoint.
Placement run_diffusion(const TableScene& scene, const Plans& plans, const AffordanceField& field,
                        const std::string& params, const std::string& costs);

// The pipelines' cost terms (pipelines/gopla.yaml).
inline const std::string kLearnedCosts =
    "[{plugin: affordance, weight: 500}, {plugin: tsdf_collision, weight: 1000}, "
    "{plugin: support, weight: 1000}, {plugin: workspace, weight: 100}]";

}  // namespace gopla::test
