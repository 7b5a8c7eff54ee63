// libtorch's intra-op threads for this process. The learned stages' layers
// are small: on the 2-core machine one thread ran them 2.5x faster than two
// (docs/performance.md), and parallel work (bench jobs, training ranks) is
// better spread over processes or placers.
#pragma once

namespace gopla::nn {

// Sets the threads libtorch uses for its operators (process-wide); 0 leaves them.
void set_torch_threads(int threads);

}  // namespace gopla::nn
