#include "learned_fixture.hpp"

#include <unistd.h>

#include <memory>
#include <stdexcept>

#include "gopla/kernel/stage_runner.hpp"
#include "gopla/nn/affordance_model.hpp"
#include "gopla/nn/pose_diffusion.hpp"

namespace gopla::test {

namespace {

struct OwnedCheckpoints : LearnedCheckpoints {
  ~OwnedCheckpoints() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

}  // namespace

const LearnedCheckpoints& learned_checkpoints() {
  static const std::unique_ptr<OwnedCheckpoints> made = [] {
    auto c = std::make_unique<OwnedCheckpoints>();
    c->dir = fs::temp_directory_path() / ("gopla-learned-" + std::to_string(::getpid()));
    fs::create_directories(c->dir);
    c->mapper = c->dir / "mapper.pt";
    c->planner = c->dir / "planner.pt";

    nn::AffordanceModelConfig mapper = nn::AffordanceModelConfig::standard();
    mapper.width = 16;
    mapper.latents = 8;
    mapper.heads = 2;
    mapper.centers1 = 64;
    mapper.centers2 = 16;
    mapper.neighbours = 8;
    mapper.points = 512;
    nn::CheckpointInfo info;
    info.command = "tests/placement/learned";
    nn::AffordanceModel(mapper, 1).save(c->mapper, info);
    c->mapper_v1 = c->dir / "mapper_v1.pt";
    mapper.condition = "instruction";
    mapper.vocabulary = 64;
    mapper.max_words = 16;
    mapper.word_dim = 8;
    nn::AffordanceModel(mapper, 3).save(c->mapper_v1, info);

    nn::PoseDiffusionConfig planner;
    planner.object_points = 128;
    planner.object_centers = 16;
    planner.object_neighbours = 8;
    planner.affordance_points = 16;
    planner.scene_neighbours = 8;
    planner.width = 32;
    planner.blocks = 1;
    planner.steps = 20;
    nn::PoseDiffusionModel(planner, 2).save(c->planner, info);
    return c;
  }();
  return *made;
}

AffordanceField run_perceiver(const TableScene& scene, const Plans& plans, const std::string& params) {
  const RunInputs inputs{{"request", Payload::make(scene.request)},
                         {"detections", Payload::make(scene.detections)},
                         {"plans", Payload::make(plans)}};
  const std::string yaml = "kind: mapper\nplugin: perceiver\nparams: {checkpoint: '" +
                           learned_checkpoints().mapper.string() + "'" +
                           (params.empty() ? "" : ", " + params) + "}";
  const RunResult result = run_single_stage(placement_registry(), yaml, inputs);
  const Payload* out = result.find_type("gopla.AffordanceField");
  if (out == nullptr) throw std::runtime_error("perceiver gave no affordance field");
  return out->get<AffordanceField>();
}

AffordanceField run_instruction_perceiver(const TableScene& scene, const std::string& instruction) {
  Request request = scene.request;
  request.instruction = instruction;
  const RunInputs inputs{{"request", Payload::make(request)},
                         {"detections", Payload::make(scene.detections)}};
  const std::string yaml = "kind: mapper\nplugin: perceiver\nparams: {checkpoint: '" +
                           learned_checkpoints().mapper_v1.string() + "'}";
  const RunResult result = run_single_stage(placement_registry(), yaml, inputs);
  const Payload* out = result.find_type("gopla.AffordanceField");
  if (out == nullptr) throw std::runtime_error("perceiver gave no affordance field");
  return out->get<AffordanceField>();
}

Placement run_diffusion(const TableScene& scene, const Plans& plans, const AffordanceField& field,
                        const std::string& params, const std::string& costs) {
  return run_planner(scene, plans, field, "diffusion",
                     "{checkpoint: '" + learned_checkpoints().planner.string() + "'" +
                         (params.empty() ? "" : ", " + params) + "}",
                     costs);
}

}  // namespace gopla::test
