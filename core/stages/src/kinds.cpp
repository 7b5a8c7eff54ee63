// The kind interfaces: their descriptors (ports) and the typed run() glue.
#include <chrono>

#include "gopla/stages/detector.hpp"
#include "gopla/stages/mapper.hpp"
#include "gopla/stages/planner.hpp"
#include "gopla/stages/translator.hpp"

namespace gopla {

namespace {

constexpr const char* kRequestType = "gopla.Request";

}  // namespace

Detector::~Detector() = default;
Translator::~Translator() = default;
Mapper::~Mapper() = default;
Planner::~Planner() = default;
CostTerm::~CostTerm() = default;

PluginDescriptor Detector::describe_kind(std::string name, std::string version, std::string doc) {
  return describe_plugin(kinds::kDetector, std::move(name), std::move(version), std::move(doc))
      .caller_input({"request", kRequestType, true, "the placement request (scene, object, instruction)"})
      .output(typed_port<Detections>("detections", "anchor proposals"));
}

void Detector::run(StageIO& io, RunContext& ctx) {
  io.output("detections", detect(DetectorInputs{io.input<Request>("request")}, ctx));
}

PluginDescriptor Translator::describe_kind(std::string name, std::string version, std::string doc) {
  return describe_plugin(kinds::kTranslator, std::move(name), std::move(version), std::move(doc))
      .caller_input({"request", kRequestType, true, "the placement request"})
      .input(typed_port<Detections>("detections", "objects the plans may anchor to"))
      .output(typed_port<Plans>("plans", "(anchor, relation) pairs"));
}

void Translator::run(StageIO& io, RunContext& ctx) {
  io.output(
      "plans",
      translate(TranslatorInputs{io.input<Request>("request"), io.input<Detections>("detections")}, ctx));
}

PluginDescriptor Mapper::describe_kind(std::string name, std::string version, std::string doc) {
  return describe_plugin(kinds::kMapper, std::move(name), std::move(version), std::move(doc))
      .caller_input({"request", kRequestType, true, "the placement request"})
      .input(typed_port<Detections>("detections", "scene objects"))
      .input(typed_port<Plans>("plans", "plans to map"))
      .output(typed_port<AffordanceField>("affordance", "per-point affordance"));
}

void Mapper::run(StageIO& io, RunContext& ctx) {
  MapperInputs in{io.input<Request>("request"), io.input<Detections>("detections"),
                  io.optional_input<Plans>("plans")};
  io.output("affordance", map(in, ctx));
}

PluginDescriptor Planner::describe_kind(std::string name, std::string version, std::string doc) {
  PluginDescriptor d = describe_plugin(kinds::kPlanner, std::move(name), std::move(version), std::move(doc))
                           .caller_input({"request", kRequestType, true, "the placement request"})
                           .input(typed_port<Detections>("detections", "scene objects"))
                           .input(typed_port<Plans>("plans", "plans"))
                           .input(typed_port<AffordanceField>("affordance", "composed affordance map"))
                           .output(typed_port<Placement>("placement", "ranked poses"));
  d.accepts_costs = true;
  return d;
}

void Planner::run(StageIO& io, RunContext& ctx) {
  PlannerInputs in{io.input<Request>("request"), io.input<Detections>("detections"),
                   io.optional_input<Plans>("plans"), io.optional_input<AffordanceField>("affordance")};
  costs_.prepare(in, ctx);
  Placement placement = plan(in, costs_, ctx);
  placement.cost_stats = costs_.stats();
  io.output("placement", std::move(placement));
}

PluginDescriptor CostTerm::describe_kind(std::string name, std::string version, std::string doc) {
  return describe_plugin(kinds::kCost, std::move(name), std::move(version), std::move(doc));
}

void CostTerm::prepare(const PlannerInputs& /*in*/, RunContext& /*ctx*/) {}

}  // namespace gopla
