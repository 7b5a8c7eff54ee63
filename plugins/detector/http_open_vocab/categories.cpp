#include "categories.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace gopla::plugins::http_open_vocab {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Words that are categories only after a determiner ("the can", not "can you").
bool needs_determiner(const std::string& word) {
  static const std::set<std::string> words{"can", "cans", "orange", "pad", "display", "plant", "remote"};
  return words.count(word) != 0;
}

bool determiner_before(const std::string& text, std::size_t at) {
  static const std::set<std::string> determiners{"the",   "a",     "an",   "my",  "your", "this", "that",
                                                 "these", "those", "some", "its", "our",  "their"};
  std::size_t end = at;
  while (end > 0 && !std::isalnum(static_cast<unsigned char>(text[end - 1]))) --end;
  std::size_t start = end;
  while (start > 0 && std::isalnum(static_cast<unsigned char>(text[start - 1]))) --start;
  return determiners.count(text.substr(start, end - start)) != 0;
}

// Position of `phrase` in `text` as whole words, or npos.
std::size_t find_words(const std::string& text, const std::string& phrase) {
  for (auto at = text.find(phrase); at != std::string::npos; at = text.find(phrase, at + 1)) {
    const bool starts = at == 0 || !std::isalnum(static_cast<unsigned char>(text[at - 1]));
    const std::size_t end = at + phrase.size();
    const bool ends = end == text.size() || !std::isalnum(static_cast<unsigned char>(text[end]));
    if (starts && ends && (!needs_determiner(phrase) || determiner_before(text, at))) return at;
  }
  return std::string::npos;
}

}  // namespace

std::vector<std::string> categories_in(const std::string& instruction, const geometry::CategoryTable& table) {
  std::string text = lower(instruction);
  std::replace(text.begin(), text.end(), '-', ' ');
  std::multimap<std::size_t, std::string> found;  // position -> category
  for (const std::string& name : table.names()) {
    const geometry::Category* category = table.find(name);
    std::vector<std::string> words{name};
    if (category != nullptr) words.insert(words.end(), category->aliases.begin(), category->aliases.end());
    std::size_t first = std::string::npos;
    for (const std::string& w : words) {
      const std::string lw = lower(w);
      for (const std::string& form : {lw, lw + "s", lw + "es"})
        first = std::min(first, find_words(text, form));
    }
    if (first != std::string::npos) found.emplace(first, name);
  }
  std::vector<std::string> out;
  for (const auto& [at, name] : found) out.push_back(name);
  return out;
}

std::vector<std::string> merge_categories(std::vector<std::string> first,
                                          const std::vector<std::string>& more) {
  for (const std::string& m : more) {
    const bool present =
        std::any_of(first.begin(), first.end(), [&](const std::string& f) { return lower(f) == lower(m); });
    if (!present && !m.empty()) first.push_back(m);
  }
  return first;
}

}  // namespace gopla::plugins::http_open_vocab
