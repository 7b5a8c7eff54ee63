#include "scene/pcd_header.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"

namespace gopla::geometry::detail {
namespace {

// The longest header gopla reads: a real one is a few hundred bytes.
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

struct HeaderLine {
  int number = 0;
  std::vector<std::string> words;  // keyword first
};

std::uint64_t whole_number(const std::string& where, const std::string& key, const std::string& text) {
  if (text.empty() || text.size() > 19 || !std::all_of(text.begin(), text.end(), ::isdigit)) {
    throw InputError(where + ": " + key + " must be a whole number, got '" + limits::excerpt(text) + "'");
  }
  return std::stoull(text);
}

// PCL 1.13's ASCII reader writes out of bounds on some malformed lines
// (found by tests/fuzz/fuzz_pcd.cpp, confirmed by valgrind): it is handed only
// a body of exactly `points` lines of `values` numbers each.
void check_ascii_body(std::istream& in, const std::string& file, int header_lines, std::uint64_t points,
                      std::uint64_t values) {
  std::string line;
  std::uint64_t seen = 0;
  for (int number = header_lines + 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // PCL skips empty lines
    const std::string at = file + ":" + std::to_string(number) + ": ";
    if (++seen > points) throw InputError(at + "more points than the header's " + std::to_string(points));
    std::uint64_t count = 0;
    const char* p = line.c_str();
    for (;;) {
      while (*p == ' ' || *p == '\t') ++p;
      if (*p == '\0') break;
      char* end = nullptr;
      (void)std::strtod(p, &end);
      if (end == p || (*end != '\0' && *end != ' ' && *end != '\t')) {
        throw InputError(at + "'" + limits::excerpt(line) + "' is not a line of numbers");
      }
      ++count;
      p = end;
    }
    if (count != values) {
      throw InputError(at + "point " + std::to_string(seen) + " has " + std::to_string(count) +
                       " values, the header declares " + std::to_string(values));
    }
  }
  if (seen < points) {
    throw InputError(file + ": " + std::to_string(seen) + " points of the header's " +
                     std::to_string(points) + " (truncated?)");
  }
}

// PCL 1.13 keeps reading header lines after DATA: blank and '#' lines are
// skipped, and a line starting like a keyword (FIELDS, COLUMNS, SIZE, ...)
// redefines the cloud whose data it already located (a body starting with
// "COLUMNS" made it read past the cloud). Such a file is refused.
void check_nothing_after_data(const std::string& file, std::size_t header_bytes, int data_line) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(header_bytes));
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') continue;
    static const char* keywords[] = {"VERSION", "FIELDS", "COLUMNS",   "SIZE",   "TYPE", "COUNT",
                                     "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    for (const char* k : keywords) {
      if (line.compare(first, std::strlen(k), k) == 0) {
        throw InputError(file + ":" + std::to_string(data_line) + ": the data after DATA starts with '" + k +
                         "', which PCL would read as a header line");
      }
    }
    return;
  }
}

}  // namespace

void check_pcd_header(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open the file");
  std::map<std::string, HeaderLine> lines;
  std::string line;
  int number = 0;
  std::size_t header_bytes = 0;
  bool data_seen = false;
  while (!data_seen && std::getline(in, line)) {
    ++number;
    header_bytes += line.size() + 1;
    if (header_bytes > kMaxHeaderBytes) {
      throw InputError(file + ": no DATA line in the first " + std::to_string(kMaxHeaderBytes) +
                       " bytes (not a PCD file?)");
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    HeaderLine entry{number, {}};
    for (std::string w; words >> w;) entry.words.push_back(w);
    if (entry.words.empty()) continue;
    const std::string key = entry.words[0];
    static const char* known[] = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                  "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    if (std::none_of(std::begin(known), std::end(known), [&](const char* k) { return key == k; })) {
      throw InputError(file + ":" + std::to_string(number) + ": unknown PCD header line '" +
                       limits::excerpt(line) + "' (not a PCD file?)");
    }
    if (lines.count(key) > 0) {
      throw InputError(file + ":" + std::to_string(number) + ": " + key + " appears twice in the header");
    }
    data_seen = key == "DATA";
    lines[key] = std::move(entry);
  }
  if (!data_seen) throw InputError(file + ": the PCD header has no DATA line");
  auto require = [&](const std::string& key) -> const HeaderLine& {
    const auto it = lines.find(key);
    if (it == lines.end()) throw InputError(file + ": the PCD header has no " + key + " line");
    return it->second;
  };
  auto at = [&](const HeaderLine& l) { return file + ":" + std::to_string(l.number); };

  const HeaderLine& fields = require("FIELDS");
  const std::size_t field_count = fields.words.size() - 1;
  if (field_count == 0) throw InputError(at(fields) + ": FIELDS names no field");
  auto per_field = [&](const std::string& key) -> std::vector<std::string> {
    const HeaderLine& l = require(key);
    if (l.words.size() - 1 != field_count) {
      throw InputError(at(l) + ": " + key + " has " + std::to_string(l.words.size() - 1) + " entries for " +
                       std::to_string(field_count) + " FIELDS");
    }
    return {l.words.begin() + 1, l.words.end()};
  };
  const std::vector<std::string> sizes = per_field("SIZE"), types = per_field("TYPE");
  std::vector<std::string> counts(field_count, "1");
  if (lines.count("COUNT") > 0) counts = per_field("COUNT");
  const HeaderLine& count_line = lines.count("COUNT") > 0 ? lines.at("COUNT") : require("SIZE");
  std::uint64_t point_bytes = 0, values_per_point = 0;
  for (std::size_t f = 0; f < field_count; ++f) {
    const std::string& name = fields.words[f + 1];
    const std::string& type = types[f];
    const std::uint64_t size = whole_number(at(require("SIZE")), "SIZE of '" + name + "'", sizes[f]);
    const std::uint64_t count = whole_number(at(count_line), "COUNT of '" + name + "'", counts[f]);
    const bool type_known =
        (type == "F" && (size == 4 || size == 8)) ||
        ((type == "I" || type == "U") && (size == 1 || size == 2 || size == 4 || size == 8));
    if (!type_known) {
      throw InputError(at(require("TYPE")) + ": field '" + limits::excerpt(name) + "' has TYPE '" +
                       limits::excerpt(type) + "' with SIZE " + sizes[f] +
                       " (expected F with 4 or 8, or I/U with 1, 2, 4 or 8)");
    }
    if (count == 0 || count > 1000000) {
      throw InputError(at(count_line) + ": COUNT of '" + name + "' must be 1 to 1000000");
    }
    point_bytes += size * count;
    values_per_point += count;
  }

  const HeaderLine& width_line = require("WIDTH");
  const HeaderLine& height_line = require("HEIGHT");
  if (width_line.words.size() != 2 || height_line.words.size() != 2) {
    throw InputError(at(width_line.words.size() != 2 ? width_line : height_line) + ": expected one number");
  }
  const std::uint64_t width = whole_number(at(width_line), "WIDTH", width_line.words[1]);
  const std::uint64_t height = whole_number(at(height_line), "HEIGHT", height_line.words[1]);
  if (width == 0 || height == 0) throw InputError(at(width_line) + ": WIDTH and HEIGHT must be positive");
  if (width > (1ULL << 32) || height > (1ULL << 32)) {
    throw InputError(at(width_line) + ": WIDTH x HEIGHT is beyond any cloud");
  }
  const std::uint64_t points = width * height;
  if (lines.count("POINTS") > 0) {
    const HeaderLine& l = lines.at("POINTS");
    if (l.words.size() != 2 || whole_number(at(l), "POINTS", l.words[1]) != points) {
      throw InputError(at(l) + ": POINTS must be WIDTH x HEIGHT = " + std::to_string(points));
    }
  }
  limits::check(limits::kCloudPoints, points, at(width_line) + ": WIDTH x HEIGHT");

  // PCL parses these with streams and goes on when they fail (a VIEWPOINT of
  // "ascii0 0 0 1 0 0 0" made its binary reader read past the cloud).
  if (lines.count("VIEWPOINT") > 0) {
    const HeaderLine& l = lines.at("VIEWPOINT");
    bool numbers = l.words.size() == 8;
    for (std::size_t k = 1; numbers && k < l.words.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(l.words[k].c_str(), &end);
      numbers = *end == '\0' && end != l.words[k].c_str() && std::isfinite(v);
    }
    if (!numbers) throw InputError(at(l) + ": VIEWPOINT must be 7 numbers (tx ty tz qw qx qy qz)");
  }
  if (lines.count("VERSION") > 0 && lines.at("VERSION").words.size() != 2) {
    throw InputError(at(lines.at("VERSION")) + ": VERSION must be one word (e.g. 0.7)");
  }
  const HeaderLine& data = require("DATA");
  check_nothing_after_data(file, header_bytes, data.number);
  const std::string encoding = data.words.size() == 2 ? data.words[1] : "";
  std::error_code ec;
  const std::uint64_t file_bytes = std::filesystem::file_size(file, ec);
  const std::uint64_t body = ec || file_bytes < header_bytes ? 0 : file_bytes - header_bytes;
  const std::uint64_t declared = points * point_bytes;
  if (encoding == "binary") {
    if (body < declared) {
      throw InputError(at(data) + ": the header declares " + std::to_string(points) + " points of " +
                       std::to_string(point_bytes) + " bytes, but the file holds only " +
                       std::to_string(body) + " bytes of data (truncated?)");
    }
  } else if (encoding == "binary_compressed") {
    std::uint32_t sizes_of[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes_of), sizeof sizes_of);
    if (in.gcount() != sizeof sizes_of) throw InputError(at(data) + ": the compressed data is missing");
    if (sizes_of[1] != declared) {
      throw InputError(at(data) + ": the compressed data unpacks to " + std::to_string(sizes_of[1]) +
                       " bytes, the header declares " + std::to_string(declared));
    }
    if (sizes_of[0] > body - std::min<std::uint64_t>(body, 8)) {
      throw InputError(at(data) + ": the compressed data claims " + std::to_string(sizes_of[0]) +
                       " bytes, the file holds " + std::to_string(body) + " (truncated?)");
    }
  } else if (encoding == "ascii") {
    // Each value takes at least one character and one separator.
    if (body < points * values_per_point * 2 - 1) {
      throw InputError(at(data) + ": the header declares " + std::to_string(points) +
                       " points, but the file is too short to hold them in ascii (truncated?)");
    }
    check_ascii_body(in, file, number, points, values_per_point);
  } else {
    throw InputError(at(data) + ": DATA must be ascii, binary or binary_compressed");
  }
}

}  // namespace gopla::geometry::detail
