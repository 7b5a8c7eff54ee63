// The example plugins: a complete, small placement pipeline on tabletop scenes
// described in YAML. They show how plugins of every kind are written and
// power `make demo`; the real stages live in plugins/<kind>/<name>/.
#pragma once

#include <memory>
#include <string>

#include "gopla/stages/cost_term.hpp"
#include "gopla/stages/detector.hpp"
#include "gopla/stages/mapper.hpp"
#include "gopla/stages/planner.hpp"
#include "gopla/stages/translator.hpp"

namespace YAML {
class Node;
}

namespace gopla::examples {

class TabletopDetector final : public Detector {
 public:
  explicit TabletopDetector(const StageConfig& config);
  static PluginDescriptor describe();
  Detections detect(const DetectorInputs& in, RunContext& ctx) override;

 private:
  Detections read(const std::string& file, const YAML::Node& root) const;
  double default_height_;
};

// Finds one relation phrase and the anchor's class in the instruction.
class KeywordTranslator final : public Translator {
 public:
  explicit KeywordTranslator(const StageConfig& config);
  static PluginDescriptor describe();
  Plans translate(const TranslatorInputs& in, RunContext& ctx) override;

 private:
  bool fallback_to_nearest_;
};

// Affordance on a regular grid over the support, peaked at a target position
// beside the anchor (DESIGN §7 label shape); plans composed by their mean.
class GridFieldMapper final : public Mapper {
 public:
  explicit GridFieldMapper(const StageConfig& config);
  static PluginDescriptor describe();
  AffordanceField map(const MapperInputs& in, RunContext& ctx) override;

 private:
  double spacing_, gap_, radius_;
};

// Evaluates the cost terms on the best grid points at several yaws.
class GridSearchPlanner final : public Planner {
 public:
  explicit GridSearchPlanner(const StageConfig& config);
  static PluginDescriptor describe();
  Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& ctx) override;

 private:
  int hypotheses_, yaws_, keep_;
};

// 1 − affordance at the pose (inverse-distance interpolation of the nearest points).
class AffordanceCost final : public CostTerm {
 public:
  explicit AffordanceCost(const StageConfig& config);
  static PluginDescriptor describe();
  void prepare(const PlannerInputs& in, RunContext& ctx) override;
  void evaluate(const PoseBatch& poses, CostOutput& out) override;

 private:
  [[nodiscard]] double affordance_at(double x, double y) const;
  int neighbours_;
  const AffordanceField* field_ = nullptr;
};

// Fraction of the object's footprint (with a margin) over other objects or off the support.
class FootprintOverlapCost final : public CostTerm {
 public:
  explicit FootprintOverlapCost(const StageConfig& config);
  static PluginDescriptor describe();
  void prepare(const PlannerInputs& in, RunContext& ctx) override;
  void evaluate(const PoseBatch& poses, CostOutput& out) override;

 private:
  [[nodiscard]] double cost_at(double x, double y, double yaw) const;
  double margin_;
  bool support_;
  const Detections* detections_ = nullptr;
  Eigen::Vector3d object_size_ = Eigen::Vector3d::Zero();
};

}  // namespace gopla::examples
