// A minimal row-major image buffer: the types layer does not depend on OpenCV
// (it is used only where images are read, written or drawn).
#pragma once

#include <cstdint>
#include <vector>

namespace gopla {

template <typename T>
struct Image {
  int width = 0, height = 0, channels = 1;
  std::vector<T> data;  // row-major, channels interleaved

  Image() = default;
  Image(int w, int h, int c = 1, T fill = T{})
      : width(w), height(h), channels(c), data(static_cast<std::size_t>(w) * h * c, fill) {}

  [[nodiscard]] bool empty() const { return data.empty(); }
  [[nodiscard]] std::size_t index(int x, int y, int c = 0) const {
    return (static_cast<std::size_t>(y) * width + x) * channels + c;
  }
  T& at(int x, int y, int c = 0) { return data[index(x, y, c)]; }
  const T& at(int x, int y, int c = 0) const { return data[index(x, y, c)]; }
};

using RgbImage = Image<std::uint8_t>;        // 3 channels, R G B
using DepthImage = Image<std::uint16_t>;     // depth units (see CameraIntrinsics::depth_scale), 0 = invalid
using InstanceImage = Image<std::uint16_t>;  // instance id per pixel, 0 = none

}  // namespace gopla
