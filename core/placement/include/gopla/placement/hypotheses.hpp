// Pose hypotheses drawn from an affordance map, and their local refinement by
// NLopt on a planner's weighted cost terms.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "gopla/stages/cost_set.hpp"
#include "gopla/types/affordance.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/pose.hpp"

namespace gopla::placement {

struct HypothesisOptions {
  int count = 80;          // paper: 80 pose hypotheses
  double sharpness = 2.0;  // points drawn with probability ∝ activation^sharpness
  double jitter = 0.01;    // metres: Gaussian spread around the drawn point
  std::uint64_t seed = 0;
};

// Hypotheses (x, y, yaw) around points of `activation` (one value per field
// point, e.g. the coarse map), yaw uniform in [-π, π). `source`, when given,
// receives the index of the field point each was drawn from. Deterministic
// from the seed. Throws InfeasibleError ("no_free_space") when no point has a
// positive activation.
[[nodiscard]] PoseBatch draw_hypotheses(const AffordanceField& field, const Eigen::VectorXd& activation,
                                        const HypothesisOptions& options,
                                        std::vector<Eigen::Index>* source = nullptr);

// `activation` where the field point lies on a surface the object could rest
// on (within `tolerance` of its resting height there: the plane, or the top of
// an `on` anchor), 0 elsewhere: hypotheses are not centred on top of other
// objects. Unchanged when no point qualifies.
[[nodiscard]] Eigen::VectorXd on_resting_surface(const AffordanceField& field,
                                                 const Eigen::VectorXd& activation,
                                                 const Detections& detections, const Plans* plans,
                                                 double tolerance = 0.015);

struct RefineOptions {
  std::string algorithm = "lbfgs";  // lbfgs, mma, slsqp (gradient) or bobyqa, sbplx (derivative-free)
  int max_evaluations = 60;         // batch evaluations of the cost set
  Eigen::Vector2d lower = Eigen::Vector2d::Constant(-10),
                  upper = Eigen::Vector2d::Constant(10);  // x, y bounds
};

struct RefineReport {
  int evaluations = 0;
  std::string stop;  // NLopt's result, or the exception it ended with
};

// Refines every pose of `poses` in place: one NLopt problem over all of them
// (the summed cost is separable), each pose keeping the best value it reached,
// so a failed line search loses nothing. `total` receives each pose's cost.
RefineReport refine_poses(PoseBatch& poses, CostSet& costs, const RefineOptions& options,
                          Eigen::ArrayXd& total);

}  // namespace gopla::placement
