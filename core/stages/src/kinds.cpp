// The kind interfaces: their descriptors (ports) and the typed run() glue.
#include <chrono>

#include "gopla/stages/detector.hpp"
#include "gopla/stages/mapper.hpp"
#include "gopla/stages/planner.hpp"
#include "gopla/stages/translator.hpp"

namespace gopla {

namespace {

constexpr const char* kRequestType = "gopla.Request";

PluginDescriptor base(std::string kind, std::string name, std::string version, std::string doc) {
  PluginDescriptor d;
  d.kind = std::move(kind);
  d.name = std::move(name);
  d.version = std::move(version);
  d.doc = std::move(doc);
  return d;
}

template <typename T>
PortSpec port(const char* name, const char* doc) {
  return PortSpec{name, std::string(PayloadTraits<T>::name), true, doc};
}

}  // namespace

Detector::~Detector() = default;
Translator::~Translator() = default;
Mapper::~Mapper() = default;
Planner::~Planner() = default;
CostTerm::~CostTerm() = default;

PluginDescriptor Detector::describe_kind(std::string name, std::string version, std::string doc) {
  return base(kinds::kDetector, std::move(name), std::move(version), std::move(doc))
      .input({"request", kRequestType, true, "the placement request (scene, object, instruction)"})
      .output(port<Detections>("detections", "anchor proposals"));
}

void Detector::run(StageIO& io, RunContext& ctx) {
  io.output("detections", detect(DetectorInputs{io.input<Request>("request")}, ctx));
}

PluginDescriptor Translator::describe_kind(std::string name, std::string version, std::string doc) {
  return base(kinds::kTranslator, std::move(name), std::move(version), std::move(doc))
      .input({"request", kRequestType, true, "the placement request"})
      .input(port<Detections>("detections", "objects the plans may anchor to"))
      .output(port<Plans>("plans", "(anchor, relation) pairs"));
}

void Translator::run(StageIO& io, RunContext& ctx) {
  io.output(
      "plans",
      translate(TranslatorInputs{io.input<Request>("request"), io.input<Detections>("detections")}, ctx));
}

PluginDescriptor Mapper::describe_kind(std::string name, std::string version, std::string doc) {
  return base(kinds::kMapper, std::move(name), std::move(version), std::move(doc))
      .input({"request", kRequestType, true, "the placement request"})
      .input(port<Detections>("detections", "scene objects"))
      .input(port<Plans>("plans", "plans to map"))
      .output(port<AffordanceField>("affordance", "per-point affordance"));
}

void Mapper::run(StageIO& io, RunContext& ctx) {
  MapperInputs in{io.input<Request>("request"), io.input<Detections>("detections"),
                  io.optional_input<Plans>("plans")};
  io.output("affordance", map(in, ctx));
}

PluginDescriptor Planner::describe_kind(std::string name, std::string version, std::string doc) {
  PluginDescriptor d = base(kinds::kPlanner, std::move(name), std::move(version), std::move(doc))
                           .input({"request", kRequestType, true, "the placement request"})
                           .input(port<Detections>("detections", "scene objects"))
                           .input(port<Plans>("plans", "plans"))
                           .input(port<AffordanceField>("affordance", "composed affordance map"))
                           .output(port<Placement>("placement", "ranked poses"));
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
  return base(kinds::kCost, std::move(name), std::move(version), std::move(doc));
}

void CostTerm::prepare(const PlannerInputs& /*in*/, RunContext& /*ctx*/) {}

}  // namespace gopla
