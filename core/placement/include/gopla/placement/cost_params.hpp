// Parameters that several cost terms declare alike, bound once here
// (gopla/kernel/param_binding.hpp).
#pragma once

#include <string>

#include "gopla/kernel/param_binding.hpp"

namespace gopla::placement {

// `reduction` (mean or sum over the object's points, paper eq. 4 sums) on
// an options struct with a `bool mean` field.
template <typename Options>
ParamBindings<Options>& with_point_reduction(ParamBindings<Options>& bindings) {
  return bindings.template bind_with<std::string>(
      ParamSpec::enumeration("reduction", {"mean", "sum"})
          .def(std::string("mean"))
          .describe("over the object's points: eq. 4 sums; the mean keeps weights independent of the count"),
      [](Options& o, const std::string& v) { o.mean = v == "mean"; });
}

}  // namespace gopla::placement
