// The data generator draws from gopla's one portable random-number engine
// (gopla/types/rng.hpp), also used by the planners.
#pragma once

#include "gopla/types/rng.hpp"

namespace gopla::datagen {

using gopla::Rng;

}  // namespace gopla::datagen
