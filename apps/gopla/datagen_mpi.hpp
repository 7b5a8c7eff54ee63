// The MPI side of `gopla datagen`: under mpirun each rank makes the shard of
// its rank and rank 0 merges the shard indexes. Built with MPI only when
// GOPLA_MPI is on (datagen_mpi.cpp); otherwise (datagen_mpi_none.cpp) one
// process is rank 0 of 1. MPI is started only when the process was launched
// by mpirun, so a plain run never pays for it.
#pragma once

namespace gopla::app {

class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  void barrier() const;
  // After a failure on this rank: stop the others instead of leaving them at the barrier.
  void abort_others() const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool started_ = false;
};

}  // namespace gopla::app
