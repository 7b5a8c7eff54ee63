#include "mesh_header.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"

namespace gopla::geometry::detail {
namespace {

constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;

std::uint64_t property_bytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// The PLY header's elements against the limit and the bytes that follow it:
// each element needs at least its fixed-size properties (binary) or one
// character and one separator per property (ascii).
void check_ply(const std::filesystem::path& file, std::uint64_t file_bytes) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::size_t header_bytes = 0;
  int number = 0;
  bool binary = false;
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t min_bytes = 0;  // per element
    int line = 0;
  };
  std::vector<Element> elements;
  while (std::getline(in, line)) {
    ++number;
    header_bytes += line.size() + 1;
    if (header_bytes > kMaxPlyHeaderBytes) {
      throw InputError(file.string() + ": no end_header in the first " + std::to_string(kMaxPlyHeaderBytes) +
                       " bytes (not a PLY file?)");
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "end_header") break;
    if (key == "format") {
      std::string format;
      words >> format;
      binary = format.rfind("binary", 0) == 0;
    } else if (key == "element") {
      Element e;
      words >> e.name;
      std::string count;
      words >> count;
      if (count.empty() || count.size() > 19 || !std::all_of(count.begin(), count.end(), ::isdigit)) {
        throw InputError(file.string() + ":" + std::to_string(number) + ": element '" +
                         limits::excerpt(e.name) + "' has no whole-number count");
      }
      e.count = std::stoull(count);
      e.line = number;
      elements.push_back(e);
    } else if (key == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      // A list costs at least its count (binary) or one value (ascii).
      if (type == "list") words >> type;
      const std::uint64_t bytes = std::max<std::uint64_t>(1, property_bytes(type));
      elements.back().min_bytes += binary ? bytes : 2;
    }
  }
  const std::uint64_t body = file_bytes > header_bytes ? file_bytes - header_bytes : 0;
  std::uint64_t needed = 0;
  for (const Element& e : elements) {
    const std::string where =
        file.string() + ":" + std::to_string(e.line) + ": element '" + limits::excerpt(e.name) + "'";
    limits::check(limits::kMeshElements, e.count, where);
    needed += e.count * std::max<std::uint64_t>(1, e.min_bytes);
  }
  // ASCII's last separator may be missing.
  if (needed > body + 1) {
    throw InputError(file.string() + ": the PLY header declares elements needing at least " +
                     std::to_string(needed) + " bytes, the file holds " + std::to_string(body) +
                     " (truncated?)");
  }
}

}  // namespace

void check_mesh_file(const std::filesystem::path& file) {
  limits::check_file_size(limits::kMeshBytes, file);
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  if (in.gcount() == 4 && std::string(magic, 3) == "ply" && (magic[3] == '\n' || magic[3] == '\r')) {
    std::error_code ec;
    check_ply(file, std::filesystem::file_size(file, ec));
  }
}

}  // namespace gopla::geometry::detail
