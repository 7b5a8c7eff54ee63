// The example plugins: a complete, small placement pipeline on tabletop scenes
// described in YAML. They show how plugins of every kind are written and
// power `make demo`; the real stages live in plugins/<kind>/<name>/. Each
// class's parameters are the fields of its Options, each bound to its
// ParamSpec once, in the class's .cpp (gopla/kernel/param_binding.hpp).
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

namespace gopla::plugins::examples {

class TabletopDetector final : public Detector {
 public:
  struct Options {
    double default_height = 0;
  };
  explicit TabletopDetector(const StageConfig& config);
  static PluginDescriptor describe();
  Detections detect(const DetectorInputs& in, RunContext& ctx) override;

 private:
  Detections read(const std::string& file, const YAML::Node& root) const;
  Options options_;
};

// Finds one relation phrase and the anchor's class in the instruction.
class KeywordTranslator final : public Translator {
 public:
  struct Options {
    bool any_anchor = false;  // no object named: the first detection
  };
  explicit KeywordTranslator(const StageConfig& config);
  static PluginDescriptor describe();
  Plans translate(const TranslatorInputs& in, RunContext& ctx) override;

 private:
  Options options_;
};

// Affordance on a regular grid over the support, peaked at a target position
// beside the anchor (DESIGN §7 label shape); plans composed by their mean.
class GridFieldMapper final : public Mapper {
 public:
  struct Options {
    double spacing = 0, gap = 0, radius = 0;
  };
  explicit GridFieldMapper(const StageConfig& config);
  static PluginDescriptor describe();
  AffordanceField map(const MapperInputs& in, RunContext& ctx) override;

 private:
  Options options_;
};

// Evaluates the cost terms on the best grid points at several yaws.
class GridSearchPlanner final : public Planner {
 public:
  struct Options {
    int hypotheses = 0, yaws = 0, keep = 0;
  };
  explicit GridSearchPlanner(const StageConfig& config);
  static PluginDescriptor describe();
  Placement plan(const PlannerInputs& in, CostSet& costs, RunContext& ctx) override;

 private:
  Options options_;
};

// 1 − affordance at the pose (inverse-distance interpolation of the nearest points).
class AffordanceCost final : public CostTerm {
 public:
  struct Options {
    int neighbours = 0;
  };
  explicit AffordanceCost(const StageConfig& config);
  static PluginDescriptor describe();
  void prepare(const PlannerInputs& in, RunContext& ctx) override;
  void evaluate(const CostBatch& batch, CostOutput& out) override;

 private:
  [[nodiscard]] double affordance_at(double x, double y) const;
  Options options_;
  const AffordanceField* field_ = nullptr;
};

// Fraction of the object's footprint (with a margin) over other objects or off the support.
class FootprintOverlapCost final : public CostTerm {
 public:
  struct Options {
    double margin = 0;
    bool stay_on_support = false;
  };
  explicit FootprintOverlapCost(const StageConfig& config);
  static PluginDescriptor describe();
  void prepare(const PlannerInputs& in, RunContext& ctx) override;
  void evaluate(const CostBatch& batch, CostOutput& out) override;

 private:
  [[nodiscard]] double cost_at(double x, double y, double yaw) const;
  Options options_;
  const Detections* detections_ = nullptr;
  Eigen::Vector3d object_size_ = Eigen::Vector3d::Zero();
};

}  // namespace gopla::plugins::examples
