#include "gopla/detectors/height_band.hpp"

#include "gopla/kernel/error.hpp"

namespace gopla::detectors {

void add_height_band_params(PluginDescriptor& descriptor) {
  const HeightBand d;
  descriptor
      .param(ParamSpec::real("distance_threshold")
                 .def(d.distance_threshold)
                 .range(0.001, 0.1)
                 .describe("m: points this close to the fitted plane are the support (instance 1)"))
      .param(ParamSpec::real("min_height")
                 .def(d.min_height)
                 .range(0.0, 0.5)
                 .describe("m: object points lie at least this high above the plane"))
      .param(ParamSpec::real("max_height")
                 .def(d.max_height)
                 .range(0.01, 5.0)
                 .describe("m: object points lie at most this high above the plane"));
}

HeightBand height_band_from(const Params& params, const std::string& plugin) {
  HeightBand band;
  band.distance_threshold = params.get<double>("distance_threshold");
  band.min_height = params.get<double>("min_height");
  band.max_height = params.get<double>("max_height");
  if (band.max_height <= band.min_height) throw InputError(plugin + ": max_height must exceed min_height");
  return band;
}

}  // namespace gopla::detectors
