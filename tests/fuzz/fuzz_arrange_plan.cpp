// libFuzzer target: arbitrary bytes as an arrangement plan (gopla arrange
// --plan). Only an InputError naming the file may come out.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "gopla/place/arrange.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gopla_fuzz::self_test_trap(data, size);
  const auto file = gopla_fuzz::fresh_dir() / "plan.yaml";
  gopla_fuzz::write_file(file, {reinterpret_cast<const char*>(data), size});
  gopla_fuzz::expect_input_errors_only(file.string(), [&] { (void)gopla::read_arrange_plan(file); });
  return 0;
}
