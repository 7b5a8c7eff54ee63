// libFuzzer target: a mesh file through assimp and gopla's header checks. The
// first byte picks the format (OBJ, PLY, STL), the rest is the file. Only an
// InputError naming the file may come out.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "gopla/geometry/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gopla_fuzz::self_test_trap(data, size);
  if (size == 0) return -1;
  static const char* const kNames[] = {"mesh.obj", "mesh.ply", "mesh.stl"};
  const auto file = gopla_fuzz::fresh_dir() / kNames[data[0] % 3];
  gopla_fuzz::write_file(file, {reinterpret_cast<const char*>(data) + 1, size - 1});
  gopla_fuzz::expect_input_errors_only(
      file.string(), [&] { (void)gopla::geometry::load_mesh(file, [](const std::string&) {}); });
  return 0;
}
