#include "pcd_header.hpp"

#include <algorithm>
#include <cstdint>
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

  const HeaderLine& data = require("DATA");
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
  } else {
    throw InputError(at(data) + ": DATA must be ascii, binary or binary_compressed");
  }
}

}  // namespace gopla::geometry::detail
