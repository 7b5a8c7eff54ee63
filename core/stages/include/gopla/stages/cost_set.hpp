// The cost terms of one planner, weighted and summed. Keeps, per term, the
// weighted cost of the last batch (for breakdowns) and running statistics.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gopla/stages/cost_term.hpp"
#include "gopla/types/placement.hpp"

namespace gopla {

class CostSet {
 public:
  explicit CostSet(const std::vector<CostBinding>& bindings);

  [[nodiscard]] bool empty() const { return terms_.empty(); }
  [[nodiscard]] std::size_t size() const { return terms_.size(); }

  // Calls prepare() on every enabled term and resets the statistics. Keeps
  // `in` (its referents must outlive the evaluate() calls, as for the terms).
  void prepare(const PlannerInputs& in, RunContext& ctx);

  // total = Σ weight·cost over enabled terms; gradient likewise when not null.
  // Builds the CostBatch (resting heights) once and hands it to every term.
  // A term's exception becomes an Error naming the term.
  void evaluate(const PoseBatch& poses, Eigen::ArrayXd& total,
                Eigen::Array<double, Eigen::Dynamic, 3>* gradient = nullptr);

  // Weighted cost of each enabled term for pose `i` of the last evaluate().
  [[nodiscard]] std::vector<std::pair<std::string, double>> breakdown(Eigen::Index i) const;

  [[nodiscard]] std::vector<CostTermStats> stats() const;

 private:
  struct Term {
    CostBinding binding;
    CostTerm* term = nullptr;
    Eigen::ArrayXd last;  // weighted, last batch
    CostTermStats stats;
    double sum = 0;
  };
  std::vector<Term> terms_;
  std::optional<PlannerInputs> inputs_;  // of the last prepare()
  Eigen::ArrayXd scratch_;
  Eigen::Array<double, Eigen::Dynamic, 3> scratch_gradient_;
};

}  // namespace gopla
