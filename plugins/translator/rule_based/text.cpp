#include "text.hpp"

#include <array>
#include <cctype>
#include <map>
#include <set>

namespace gopla::plugins::rule_based {

namespace {

// Glued words, typos and spelling variants people write, as token sequences.
const std::map<std::string, Tokens>& rewrites() {
  static const std::map<std::string, Tokens> table{{"infront", {"in", "front"}},
                                                   {"ontop", {"on", "top"}},
                                                   {"besides", {"beside"}},
                                                   {"lefthand", {"left", "hand"}},
                                                   {"righthand", {"right", "hand"}},
                                                   {"lefthanded", {"left", "handed"}},
                                                   {"righthanded", {"right", "handed"}},
                                                   {"nextto", {"next", "to"}},
                                                   {"centre", {"center"}},
                                                   {"towards", {"toward"}},
                                                   {"behing", {"behind"}},
                                                   {"infornt", {"in", "front"}},
                                                   {"frnt", {"front"}},
                                                   {"lft", {"left"}},
                                                   {"rigth", {"right"}},
                                                   {"leftside", {"left", "side"}},
                                                   {"rightside", {"right", "side"}},
                                                   {"amongst", {"among"}},
                                                   {"neighbouring", {"next", "to"}},
                                                   {"neighboring", {"next", "to"}},
                                                   {"1st", {"first"}},
                                                   {"2nd", {"second"}},
                                                   {"3rd", {"third"}},
                                                   {"4th", {"fourth"}},
                                                   {"5th", {"fifth"}},
                                                   {"6th", {"sixth"}},
                                                   {"plz", {"please"}},
                                                   {"pls", {"please"}},
                                                   {"im", {"i", "am"}}};
  return table;
}

// Words that carry no placement meaning but split phrases ("diagonally behind").
const std::set<std::string>& fillers() {
  static const std::set<std::string> words{"slightly",  "just",    "directly", "diagonally",    "immediately",
                                           "somewhere", "exactly", "roughly",  "approximately", "kindly"};
  return words;
}

// "right" as an intensifier ("right behind", "right next to") is dropped.
bool intensifier_right(const Tokens& out, const std::string& next) {
  static const std::set<std::string> heads{"behind", "next", "in",    "beside",  "by",      "on",   "above",
                                           "before", "near", "close", "between", "against", "over", "onto"};
  static const std::set<std::string> owners{"the", "to",  "my",    "your", "on",
                                            "at",  "far", "front", "back", "and"};
  return heads.count(next) != 0 && (out.empty() || owners.count(out.back()) == 0);
}

void push_word(Tokens& out, std::string word) {
  if (word.empty()) return;
  // Apostrophes: possessive 's stays a token ("the mug's left"); contractions expand.
  if (const auto q = word.find('\''); q != std::string::npos) {
    const std::string head = word.substr(0, q), tail = word.substr(q + 1);
    static const std::map<std::string, std::string> contractions{
        {"m", "am"}, {"re", "are"}, {"ll", "will"}, {"ve", "have"}, {"d", "would"}, {"t", "not"}};
    if (tail == "s") {
      if (head == "it" || head == "that" || head == "there" || head == "what" || head == "let") {
        push_word(out, head);
        out.emplace_back(head == "let" ? "us" : "is");
      } else {
        push_word(out, head);
        out.emplace_back("'s");
      }
      return;
    }
    if (auto it = contractions.find(tail); it != contractions.end()) {
      push_word(
          out, tail == "t" && head.size() > 1 && head.back() == 'n' ? head.substr(0, head.size() - 1) : head);
      out.push_back(it->second);
      return;
    }
    word = head + tail;
  }
  if (auto it = rewrites().find(word); it != rewrites().end()) {
    out.insert(out.end(), it->second.begin(), it->second.end());
    return;
  }
  if (fillers().count(word) != 0) return;
  out.push_back(std::move(word));
}

}  // namespace

Tokens tokenize(std::string_view instruction) {
  // Curly quotes to ASCII first, so that "I’m" contracts like "I'm".
  std::string text;
  for (std::size_t i = 0; i < instruction.size(); ++i) {
    if (instruction.substr(i, 3) == "\xE2\x80\x99" || instruction.substr(i, 3) == "\xE2\x80\x98") {
      text += '\'';
      i += 2;
    } else {
      text += instruction[i];
    }
  }
  Tokens words;
  std::string word;
  auto flush = [&] {
    push_word(words, word);
    word.clear();
  };
  for (const char raw : text) {
    const auto c = static_cast<unsigned char>(raw);
    if (std::isalnum(c) != 0 || raw == '\'') {
      word += static_cast<char>(std::tolower(c));
    } else if (raw == ',' || raw == ';' || raw == ':' || raw == '.' || raw == '!' || raw == '?') {
      flush();
      words.emplace_back(raw == '!' || raw == '?' ? "." : std::string(1, raw));
    } else {
      flush();  // spaces, hyphens, slashes, brackets
    }
  }
  flush();
  // Second pass: intensifiers and "left most" -> "leftmost".
  Tokens out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    const std::string next = i + 1 < words.size() ? words[i + 1] : "";
    if (w == "right" && intensifier_right(out, next)) continue;
    if ((w == "left" || w == "right" || w == "front" || w == "back") && next == "most") {
      out.push_back(w + "most");
      ++i;
      continue;
    }
    out.push_back(w);
  }
  return out;
}

std::string join(const Tokens& tokens, std::size_t begin, std::size_t end) {
  std::string s;
  for (std::size_t i = begin; i < end && i < tokens.size(); ++i) {
    if (!s.empty() && !is_boundary(tokens[i]) && tokens[i] != "'s") s += ' ';
    s += tokens[i];
  }
  return s;
}

bool is_boundary(const std::string& token) {
  return token == "," || token == ";" || token == ":" || token == ".";
}

std::vector<std::string> singular_forms(const std::string& word) {
  static const std::map<std::string, std::string> irregular{
      {"mice", "mouse"}, {"knives", "knife"}, {"leaves", "leaf"}, {"shelves", "shelf"}};
  std::vector<std::string> out;
  if (auto it = irregular.find(word); it != irregular.end()) out.push_back(it->second);
  auto ends = [&](std::string_view s) { return word.size() > s.size() && word.ends_with(s); };
  if (ends("ies")) out.push_back(word.substr(0, word.size() - 3) + "y");
  if (ends("ves")) {
    out.push_back(word.substr(0, word.size() - 3) + "fe");
    out.push_back(word.substr(0, word.size() - 3) + "f");
  }
  // "es" after a sibilant only: boxes -> box, but bottles -> bottle.
  for (const std::string_view sibilant : {"ses", "xes", "zes", "ches", "shes"}) {
    if (ends(sibilant)) out.push_back(word.substr(0, word.size() - 2));
  }
  if (ends("s") && !ends("ss")) out.push_back(word.substr(0, word.size() - 1));
  out.push_back(word);
  return out;
}

std::vector<std::string> plural_forms(const std::string& word) {
  static const std::map<std::string, std::string> irregular{{"mouse", "mice"}, {"knife", "knives"}};
  std::vector<std::string> out;
  if (auto it = irregular.find(word); it != irregular.end()) out.push_back(it->second);
  const bool sibilant =
      word.ends_with("s") || word.ends_with("x") || word.ends_with("ch") || word.ends_with("sh");
  if (sibilant) out.push_back(word + "es");
  if (word.size() > 1 && word.back() == 'y' &&
      std::string("aeiou").find(word[word.size() - 2]) == std::string::npos) {
    out.push_back(word.substr(0, word.size() - 1) + "ies");
  }
  if (word.ends_with("fe")) out.push_back(word.substr(0, word.size() - 2) + "ves");
  if (!sibilant) out.push_back(word + "s");
  return out;
}

std::string colour_word(const std::string& word) {
  static const std::map<std::string, std::string> colours{{"red", "red"},
                                                          {"green", "green"},
                                                          {"blue", "blue"},
                                                          {"yellow", "yellow"},
                                                          {"orange", "orange"},
                                                          {"purple", "purple"},
                                                          {"violet", "purple"},
                                                          {"pink", "pink"},
                                                          {"brown", "brown"},
                                                          {"black", "black"},
                                                          {"white", "white"},
                                                          {"gray", "gray"},
                                                          {"grey", "gray"},
                                                          {"silver", "silver"},
                                                          {"gold", "gold"},
                                                          {"golden", "gold"},
                                                          {"beige", "beige"},
                                                          {"cyan", "cyan"},
                                                          {"turquoise", "cyan"},
                                                          {"teal", "teal"},
                                                          {"navy", "navy"},
                                                          {"magenta", "magenta"},
                                                          {"maroon", "maroon"},
                                                          {"cream", "cream"},
                                                          {"transparent", "transparent"},
                                                          {"clear", "transparent"}};
  auto it = colours.find(word);
  return it == colours.end() ? std::string() : it->second;
}

}  // namespace gopla::plugins::rule_based
