// Tokeniser and normaliser of English instructions: lower case, punctuation as
// boundary tokens, hyphenated and glued words split, a few typos and spelling
// variants mapped to one form, so that the phrase tables match whole tokens.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gopla::plugins::rule_based {

using Tokens = std::vector<std::string>;

// "I'm left-handed; put it in front of the 2nd mug!" ->
// i am left handed ; put it in front of the second mug .
[[nodiscard]] Tokens tokenize(std::string_view instruction);

// Tokens [begin, end) joined by single spaces.
[[nodiscard]] std::string join(const Tokens& tokens, std::size_t begin, std::size_t end);

// Clause punctuation: "," ";" ":" "." (also for "!" and "?").
[[nodiscard]] bool is_boundary(const std::string& token);

// Singular candidates of a word, most likely first ("knives" -> knife, knive, knives);
// the word itself is always the last candidate.
[[nodiscard]] std::vector<std::string> singular_forms(const std::string& word);

// Plural forms of a (last) word of a category name ("glass" -> glasses, glasss).
[[nodiscard]] std::vector<std::string> plural_forms(const std::string& word);

// Canonical colour word ("grey" -> "gray"), or empty when `word` is no colour.
[[nodiscard]] std::string colour_word(const std::string& word);

}  // namespace gopla::plugins::rule_based
