// libFuzzer target: a scene directory from one input, split at lines
// "--depth.png--", "--depth.tiff--", "--depth.npy--", "--rgb.png--" and
// "--objects.yaml--" into camera.yaml and the files named. Only an InputError naming a file of the scene may
// come out.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "scene/scene_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gopla_fuzz::self_test_trap(data, size);
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto dir = gopla_fuzz::fresh_dir() / "scene";
  std::filesystem::create_directories(dir);
  std::string name = "camera.yaml";
  std::size_t start = 0;
  for (;;) {
    std::size_t cut = std::string_view::npos, marker_end = 0;
    std::string next;
    for (const char* file : {"depth.png", "depth.tiff", "depth.npy", "rgb.png", "objects.yaml"}) {
      const std::string marker = std::string("\n--") + file + "--\n";
      const std::size_t at = input.find(marker, start);
      if (at < cut) {
        cut = at;
        marker_end = at + marker.size();
        next = file;
      }
    }
    gopla_fuzz::write_file(dir / name,
                           input.substr(start, cut == std::string_view::npos ? cut : cut - start));
    if (cut == std::string_view::npos) break;
    name = next;
    start = marker_end;
  }
  gopla_fuzz::expect_input_errors_only(dir.string(),
                                       [&] { (void)gopla::geometry::detail::read_scene_directory(dir, {}); });
  return 0;
}
