// libFuzzer target: arbitrary bytes as a PCD file, read as a scene (organized
// frame) and as a plain cloud. Only an InputError naming the file may come out.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "gopla/geometry/cloud_io.hpp"
#include "scene/scene_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gopla_fuzz::self_test_trap(data, size);
  const auto file = gopla_fuzz::fresh_dir() / "frame.pcd";
  gopla_fuzz::write_file(file, {reinterpret_cast<const char*>(data), size});
  gopla_fuzz::expect_input_errors_only(file.string(), [&] {
    (void)gopla::geometry::detail::read_scene_pcd(file, gopla::geometry::SceneReadOptions{});
  });
  gopla_fuzz::expect_input_errors_only(file.string(), [&] { (void)gopla::geometry::read_point_cloud(file); });
  return 0;
}
