// libFuzzer target: arbitrary bytes as an arrangement plan (gopla arrange
// --plan). Only an InputError naming the file may come out.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "gopla/place/arrange.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gopla_fuzz::read_input_as_file(data, size, "plan.yaml",
                                        [](const auto& file) { (void)gopla::read_arrange_plan(file); });
}
