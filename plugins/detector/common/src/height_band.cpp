#include "gopla/detectors/height_band.hpp"

#include "gopla/kernel/error.hpp"

namespace gopla::detectors {

const ParamBindings<HeightBand>& height_band_params() {
  constexpr HeightBand d{};  // the declared defaults are the struct's
  static const auto bindings =
      ParamBindings<HeightBand>()
          .bind(&HeightBand::distance_threshold,
                ParamSpec::real("distance_threshold")
                    .def(d.distance_threshold)
                    .range(0.001, 0.1)
                    .describe("m: points this close to the fitted plane are the support (instance 1)"))
          .bind(&HeightBand::min_height,
                ParamSpec::real("min_height")
                    .def(d.min_height)
                    .range(0.0, 0.5)
                    .describe("m: object points lie at least this high above the plane"))
          .bind(&HeightBand::max_height,
                ParamSpec::real("max_height")
                    .def(d.max_height)
                    .range(0.01, 5.0)
                    .describe("m: object points lie at most this high above the plane"));
  return bindings;
}

void check_height_band(const HeightBand& band, const std::string& plugin) {
  if (band.max_height <= band.min_height) throw InputError(plugin + ": max_height must exceed min_height");
}

}  // namespace gopla::detectors
