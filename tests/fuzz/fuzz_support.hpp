// What the reader fuzz targets share: the input written as a file (the
// readers take paths), the rule that only an InputError naming the file may
// leave a reader, and the marker that makes a target crash on purpose for the
// ctest self-tests (GOPLA_FUZZ_SELF_TEST set, input starting with the marker).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "gopla/kernel/error.hpp"

namespace gopla_fuzz {

inline void self_test_trap(const std::uint8_t* data, std::size_t size) {
  constexpr std::string_view kMarker = "gopla-fuzz-self-test";
  if (std::getenv("GOPLA_FUZZ_SELF_TEST") != nullptr && size >= kMarker.size() &&
      std::string_view(reinterpret_cast<const char*>(data), kMarker.size()) == kMarker) {
    __builtin_trap();
  }
}

// A folder of this process below the working directory (run_fuzz.cmake runs
// each target in an empty one), emptied of the previous input's files.
inline std::filesystem::path fresh_dir() {
  static const std::filesystem::path dir =
      std::filesystem::current_path() / ("inputs-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_file(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Runs read(); an InputError must name `file` (the user is told which file is
// wrong); any other exception escapes and libFuzzer reports it as a crash.
template <class Read>
void expect_input_errors_only(const std::string& file, Read&& read) {
  try {
    read();
  } catch (const gopla::InputError& e) {
    if (std::string_view(e.what()).find(file) == std::string_view::npos) {
      std::fprintf(stderr, "the error does not name %s: %s\n", file.c_str(), e.what());
      __builtin_trap();
    }
  }
}

// The shape of most targets: the input written to a fresh file `name`, then
// read(file) under expect_input_errors_only.
template <class Read>
int read_input_as_file(const std::uint8_t* data, std::size_t size, const std::string& name, Read&& read) {
  self_test_trap(data, size);
  const std::filesystem::path file = fresh_dir() / name;
  write_file(file, {reinterpret_cast<const char*>(data), size});
  expect_input_errors_only(file.string(), [&] { read(file); });
  return 0;
}

}  // namespace gopla_fuzz
