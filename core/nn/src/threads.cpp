// libtorch's thread count (threads.hpp).
#include "gopla/nn/threads.hpp"

#include <torch/torch.h>

namespace gopla::nn {

void set_torch_threads(int threads) {
  if (threads > 0 && at::get_num_threads() != threads) at::set_num_threads(threads);
}

}  // namespace gopla::nn
