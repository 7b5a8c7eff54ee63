// Internal to the kernel: the wording shared by its diagnostics.
#pragma once

#include <string>
#include <vector>

namespace gopla::detail {

// "; did you mean 'x'?" when a candidate is within a few edits of `wrong`, else "".
[[nodiscard]] std::string suggestion(const std::string& wrong, const std::vector<std::string>& candidates);

// "a, b, c"; "none" for no items.
[[nodiscard]] std::string join(const std::vector<std::string>& items);

}  // namespace gopla::detail
