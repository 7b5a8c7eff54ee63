// The message of the gopla::InputError that `f` throws, for tests that check
// what bad input is told; "(no InputError)" when it throws none.
#pragma once

#include <functional>
#include <string>

#include "gopla/kernel/error.hpp"

namespace gopla_testing {

inline std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const gopla::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace gopla_testing
