// MpiSession without MPI (GOPLA_MPI=OFF): always one process.
#include "datagen_mpi.hpp"

namespace gopla::app {

MpiSession::MpiSession() = default;
MpiSession::~MpiSession() = default;
void MpiSession::barrier() const {}
void MpiSession::abort_others() const {}

}  // namespace gopla::app
