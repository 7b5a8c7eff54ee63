// What the detector is asked to look for: the configured categories and those
// the instruction names (the project's category table: names and aliases).
#pragma once

#include <string>
#include <vector>

#include "gopla/geometry/categories.hpp"

namespace gopla::plugins::http_open_vocab {

// Categories of `table` whose name or an alias occurs in `instruction` as whole
// words (singular or plural), in order of appearance, as the table names them.
[[nodiscard]] std::vector<std::string> categories_in(const std::string& instruction,
                                                     const geometry::CategoryTable& table);

// `first` then the entries of `more` not already there (case-insensitive).
[[nodiscard]] std::vector<std::string> merge_categories(std::vector<std::string> first,
                                                        const std::vector<std::string>& more);

}  // namespace gopla::plugins::http_open_vocab
