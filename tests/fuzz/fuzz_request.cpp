// libFuzzer target: arbitrary bytes as a request YAML file (gopla run
// --request). Only an InputError naming the file may come out.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "gopla/types/request.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gopla_fuzz::read_input_as_file(data, size, "request.yaml",
                                        [](const auto& file) { (void)gopla::read_request(file); });
}
