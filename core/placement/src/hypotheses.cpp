#include "gopla/placement/hypotheses.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <nlopt.hpp>

#include "gopla/kernel/error.hpp"
#include "gopla/types/resting_height.hpp"
#include "gopla/types/rng.hpp"

namespace gopla::placement {

PoseBatch draw_hypotheses(const AffordanceField& field, const Eigen::VectorXd& activation,
                          const HypothesisOptions& options, std::vector<Eigen::Index>* source) {
  if (activation.size() != field.size()) throw InputError("hypotheses: activation and field differ in size");
  std::vector<double> weights(static_cast<std::size_t>(activation.size()));
  double sum = 0;
  for (Eigen::Index i = 0; i < activation.size(); ++i) {
    const double a = std::isfinite(activation(i)) ? std::max(0.0, activation(i)) : 0.0;
    weights[static_cast<std::size_t>(i)] = std::pow(a, options.sharpness);
    sum += weights[static_cast<std::size_t>(i)];
  }
  // No point affords the plans (they contradict each other, or their targets
  // lie off the support): the scene's answer, not a broken input.
  if (!(sum > 0))
    throw InfeasibleError("no_free_space",
                          "no scene point affords the plans: the affordance map is zero everywhere");
  Rng rng(options.seed);
  const WeightedIndex pick(weights);
  PoseBatch out;
  out.poses.resize(options.count, 3);
  if (source != nullptr) source->resize(static_cast<std::size_t>(options.count));
  for (int k = 0; k < options.count; ++k) {
    const auto i = static_cast<Eigen::Index>(pick(rng));
    const double x = field.points(0, i) + rng.normal(0.0, options.jitter);
    const double y = field.points(1, i) + rng.normal(0.0, options.jitter);
    out.poses.row(k) << x, y, rng.uniform(-std::numbers::pi, std::numbers::pi);
    if (source != nullptr) (*source)[static_cast<std::size_t>(k)] = i;
  }
  return out;
}

Eigen::VectorXd on_resting_surface(const AffordanceField& field, const Eigen::VectorXd& activation,
                                   const Detections& detections, const Plans* plans, double tolerance) {
  if (activation.size() != field.size()) throw InputError("hypotheses: activation and field differ in size");
  PoseBatch at;
  at.poses.resize(field.size(), 3);
  at.poses.col(0) = field.points.row(0).transpose().array();
  at.poses.col(1) = field.points.row(1).transpose().array();
  at.poses.col(2).setZero();
  const Eigen::VectorXd rest = resting_heights(at, detections, plans);
  Eigen::VectorXd out = activation;
  bool any = false;
  for (Eigen::Index i = 0; i < field.size(); ++i) {
    const bool on_surface = std::abs(field.points(2, i) - rest(i)) <= tolerance;
    if (!on_surface) out(i) = 0;
    any = any || (on_surface && activation(i) > 0);
  }
  return any ? out : activation;
}

namespace {

nlopt::algorithm algorithm_of(const std::string& name) {
  if (name == "lbfgs") return nlopt::LD_LBFGS;
  if (name == "mma") return nlopt::LD_MMA;
  if (name == "slsqp") return nlopt::LD_SLSQP;
  if (name == "bobyqa") return nlopt::LN_BOBYQA;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  throw InputError("unknown optimizer '" + name + "' (expected lbfgs, mma, slsqp, bobyqa or sbplx)");
}

struct Problem {
  CostSet* costs;
  PoseBatch batch;
  Eigen::ArrayXd total;
  Eigen::Array<double, Eigen::Dynamic, 3> gradient;
  PoseBatch best;
  Eigen::ArrayXd best_total;
  int evaluations = 0;
  nlopt::opt* opt = nullptr;
  std::exception_ptr failure = nullptr;  // a cost term's exception, rethrown after NLopt returns
};

double evaluate(Problem& p, unsigned n, const double* x, double* grad);

// NLopt would swallow the exception's type and message: keep it, stop, rethrow later.
double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& p = *static_cast<Problem*>(data);
  try {
    return evaluate(p, n, x, grad);
  } catch (...) {
    p.failure = std::current_exception();
    p.opt->force_stop();
    return HUGE_VAL;
  }
}

double evaluate(Problem& p, unsigned n, const double* x, double* grad) {
  const Eigen::Index count = static_cast<Eigen::Index>(n / 3);
  for (Eigen::Index k = 0; k < count; ++k) p.batch.poses.row(k) << x[3 * k], x[3 * k + 1], x[3 * k + 2];
  p.costs->evaluate(p.batch, p.total, grad != nullptr ? &p.gradient : nullptr);
  p.evaluations += 1;
  double sum = 0;
  for (Eigen::Index k = 0; k < count; ++k) {
    const double t = std::isfinite(p.total(k)) ? p.total(k) : 1e12;
    sum += t;
    if (t < p.best_total(k)) {
      p.best_total(k) = t;
      p.best.poses.row(k) = p.batch.poses.row(k);
    }
    if (grad != nullptr) {
      for (int c = 0; c < 3; ++c) {
        const double g = p.gradient(k, c);
        grad[3 * k + c] = std::isfinite(g) ? g : 0.0;
      }
    }
  }
  return sum;
}

}  // namespace

RefineReport refine_poses(PoseBatch& poses, CostSet& costs, const RefineOptions& options,
                          Eigen::ArrayXd& total) {
  RefineReport report;
  const Eigen::Index count = poses.size();
  Problem p{&costs, poses, {},
            {},     poses, Eigen::ArrayXd::Constant(count, std::numeric_limits<double>::infinity())};
  if (count == 0 || options.max_evaluations <= 0) {
    costs.evaluate(poses, total);
    return report;
  }
  const auto n = static_cast<unsigned>(3 * count);
  nlopt::opt opt(algorithm_of(options.algorithm), n);
  std::vector<double> lower(n), upper(n), x(n);
  for (Eigen::Index k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(3 * k);
    lower[i] = options.lower.x();
    upper[i] = options.upper.x();
    lower[i + 1] = options.lower.y();
    upper[i + 1] = options.upper.y();
    lower[i + 2] = poses.poses(k, 2) - 2 * std::numbers::pi;
    upper[i + 2] = poses.poses(k, 2) + 2 * std::numbers::pi;
    for (int c = 0; c < 3; ++c)
      x[i + static_cast<std::size_t>(c)] = std::clamp(poses.poses(k, c), lower[i + c], upper[i + c]);
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  p.opt = &opt;
  opt.set_min_objective(objective, &p);
  opt.set_maxeval(options.max_evaluations);
  opt.set_xtol_abs(1e-4);
  opt.set_ftol_rel(1e-6);
  if (options.algorithm == "bobyqa" || options.algorithm == "sbplx") {
    std::vector<double> step(n);
    for (std::size_t i = 0; i < n; ++i) step[i] = i % 3 == 2 ? 0.3 : 0.02;
    opt.set_initial_step(step);
  }
  double value = 0;
  try {
    report.stop = std::to_string(static_cast<int>(opt.optimize(x, value)));
  } catch (const nlopt::roundoff_limited&) {
    report.stop = "roundoff_limited";  // the best values reached are kept
  } catch (const nlopt::forced_stop&) {
    report.stop = "forced_stop";
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("NLopt refused the problem: ") + e.what());
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const gopla::Error*>(&e) != nullptr) throw;  // a cost term failed
    report.stop = std::string("failure: ") + e.what();
  }
  if (p.failure) std::rethrow_exception(p.failure);
  report.evaluations = p.evaluations;
  poses = p.best;
  // Wrap yaw back to [-π, π) for the report.
  for (Eigen::Index k = 0; k < count; ++k) {
    poses.poses(k, 2) = std::remainder(poses.poses(k, 2), 2 * std::numbers::pi);
  }
  costs.evaluate(poses, total);
  return report;
}

}  // namespace gopla::placement
