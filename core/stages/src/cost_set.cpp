#include "gopla/stages/cost_set.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace gopla {

CostSet::CostSet(const std::vector<CostBinding>& bindings) {
  for (const CostBinding& b : bindings) {
    auto* term = dynamic_cast<CostTerm*>(b.object.get());
    if (term == nullptr)
      throw Error("cost '" + b.id + "' (plugin " + b.plugin + ") is not a gopla::CostTerm");
    Term t;
    t.binding = b;
    t.term = term;
    t.stats.id = b.id;
    t.stats.plugin = b.plugin;
    t.stats.weight = b.weight;
    t.stats.enabled = b.enabled;
    terms_.push_back(std::move(t));
  }
}

void CostSet::prepare(const PlannerInputs& in, RunContext& ctx) {
  inputs_.emplace(in);
  for (Term& t : terms_) {
    t.stats.evaluations = t.stats.poses = 0;
    t.stats.milliseconds = t.sum = 0;
    t.stats.min = t.stats.max = t.stats.mean = 0;
    t.last.resize(0);
    if (!t.binding.enabled) continue;
    try {
      t.term->prepare(in, ctx);
    } catch (const CancelledError&) {
      throw;
    } catch (const InputError& e) {  // bad input stays bad input (exit 2)
      throw InputError("cost '" + t.binding.id + "' (" + t.binding.plugin + "): " + e.what());
    } catch (const InfeasibleError& e) {
      throw InfeasibleError(e.reason(),
                            "cost '" + t.binding.id + "' (" + t.binding.plugin + "): " + e.what());
    } catch (const std::exception& e) {
      throw Error("cost '" + t.binding.id + "' (" + t.binding.plugin + "): prepare failed: " + e.what());
    }
  }
}

void CostSet::evaluate(const PoseBatch& poses, Eigen::ArrayXd& total,
                       Eigen::Array<double, Eigen::Dynamic, 3>* gradient) {
  const Eigen::Index n = poses.size();
  total.setZero(n);
  if (gradient != nullptr) gradient->setZero(n, 3);
  const bool any_enabled =
      std::any_of(terms_.begin(), terms_.end(), [](const Term& t) { return t.binding.enabled; });
  if (!any_enabled) return;                                           // nothing to build the batch for
  if (!inputs_) throw Error("CostSet::evaluate() before prepare()");  // the terms are not ready either
  const CostBatch batch = make_cost_batch(poses, *inputs_);
  for (Term& t : terms_) {
    if (!t.binding.enabled) continue;
    scratch_.setZero(n);
    if (gradient != nullptr) scratch_gradient_.setZero(n, 3);
    CostOutput out{scratch_, gradient != nullptr ? &scratch_gradient_ : nullptr};
    const auto start = std::chrono::steady_clock::now();
    try {
      t.term->evaluate(batch, out);
    } catch (const InputError& e) {
      throw InputError("cost '" + t.binding.id + "' (" + t.binding.plugin + "): " + e.what());
    } catch (const std::exception& e) {
      throw Error("cost '" + t.binding.id + "' (" + t.binding.plugin + "): " + e.what());
    }
    t.stats.milliseconds +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (scratch_.size() != n) {
      throw Error("cost '" + t.binding.id + "' (" + t.binding.plugin + ") resized its output");
    }
    const double w = t.binding.weight;
    t.last = w * scratch_;
    total += t.last;
    if (gradient != nullptr) *gradient += w * scratch_gradient_;
    if (n > 0) {
      const double lo = t.last.minCoeff();
      const double hi = t.last.maxCoeff();
      t.stats.min = t.stats.poses == 0 ? lo : std::min(t.stats.min, lo);
      t.stats.max = t.stats.poses == 0 ? hi : std::max(t.stats.max, hi);
      t.sum += t.last.sum();
    }
    t.stats.evaluations += 1;
    t.stats.poses += n;
    t.stats.mean = t.stats.poses > 0 ? t.sum / static_cast<double>(t.stats.poses) : 0;
  }
}

std::vector<std::pair<std::string, double>> CostSet::breakdown(Eigen::Index i) const {
  std::vector<std::pair<std::string, double>> out;
  for (const Term& t : terms_) {
    if (t.binding.enabled && i < t.last.size()) out.emplace_back(t.binding.id, t.last(i));
  }
  return out;
}

std::vector<CostTermStats> CostSet::stats() const {
  std::vector<CostTermStats> out;
  for (const Term& t : terms_) out.push_back(t.stats);
  return out;
}

}  // namespace gopla
