// Data-parallel training across processes: a c10d Gloo process group set up
// from the usual RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT variables (rank 0
// hosts the TCP store). Gradients are averaged with one all-reduce per step.
#pragma once

#include <torch/torch.h>

#include <memory>
#include <vector>

namespace gopla::nn {

class Distributed {
 public:
  // World size 1 (no group) when WORLD_SIZE is unset or 1. InputError for
  // malformed variables; Error when the group cannot be formed (timeout).
  static Distributed from_environment();
  ~Distributed();
  Distributed(Distributed&&) noexcept;
  Distributed& operator=(Distributed&&) noexcept;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int world() const { return world_; }

  // Replaces every gradient by its mean over the ranks.
  void average_gradients(const std::vector<torch::Tensor>& parameters);
  // The mean of `value` over the ranks.
  [[nodiscard]] double mean(double value);
  // Same value on every rank: rank 0's.
  [[nodiscard]] double broadcast(double value);

 private:
  Distributed() = default;
  struct Group;
  std::unique_ptr<Group> group_;
  int rank_ = 0, world_ = 1;
};

}  // namespace gopla::nn
