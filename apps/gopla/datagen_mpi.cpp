// MpiSession with OpenMPI (GOPLA_MPI=ON).
// The C API only: the deprecated C++ bindings need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <cstdlib>
#include <initializer_list>

#include "datagen_mpi.hpp"

namespace gopla::app {

namespace {
bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}
}  // namespace

MpiSession::MpiSession() {
  if (!launched_by_mpirun()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised == 0) {
    MPI_Init(nullptr, nullptr);
    started_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (started_) MPI_Finalize();
}

void MpiSession::barrier() const {
  if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
}

void MpiSession::abort_others() const {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, 2);
}

}  // namespace gopla::app
