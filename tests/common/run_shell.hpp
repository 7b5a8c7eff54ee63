// Runs a shell command for the command-line tests: exit status, standard
// output and standard error (the latter through a temporary file).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gopla_testing {

struct ShellOutcome {
  int status = -1;  // exit status; 128 when killed by a signal
  std::string out, err;
};

inline ShellOutcome run_shell(const std::string& command) {
  static int counter = 0;
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() /
      ("gopla-test-" + std::to_string(::getpid()) + "-" + std::to_string(++counter) + ".err");
  ShellOutcome o;
  FILE* pipe = ::popen((command + " 2>'" + err_file.string() + "'").c_str(), "r");
  if (pipe == nullptr) return o;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) o.out.append(buf.data(), n);
  const int raw = ::pclose(pipe);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
  std::ifstream in(err_file);
  std::stringstream s;
  s << in.rdbuf();
  o.err = s.str();
  std::filesystem::remove(err_file);
  return o;
}

}  // namespace gopla_testing
