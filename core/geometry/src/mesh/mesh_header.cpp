#include "mesh/mesh_header.hpp"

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

bool is_integer_type(const std::string& type) {
  return property_bytes(type) > 0 && type != "float" && type != "float32" && type != "double" &&
         type != "float64";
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
  bool ended = false;
  while (!ended && std::getline(in, line)) {
    ++number;
    header_bytes += line.size() + 1;
    if (header_bytes > kMaxPlyHeaderBytes) {
      throw InputError(file.string() + ": no end_header in the first " + std::to_string(kMaxPlyHeaderBytes) +
                       " bytes (not a PLY file?)");
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string at = file.string() + ":" + std::to_string(number) + ": ";
    // assimp reads a header it does not understand in its own way (a
    // property line with binary bytes in it made it reserve 15 GB): only the
    // header grammar of the PLY format passes.
    if (std::any_of(line.begin(), line.end(), [](char c) { return (c < 0x20 && c != '\t') || c == 0x7f; })) {
      throw InputError(at + "a control byte in the PLY header");
    }
    std::istringstream stream(line);
    std::vector<std::string> words;
    for (std::string w; stream >> w;) words.push_back(w);
    const std::string key = words.empty() ? std::string() : words[0];
    auto expect = [&](bool ok, const std::string& what) {
      if (!ok) throw InputError(at + "'" + limits::excerpt(line) + "': expected " + what);
    };
    if (number == 1) {
      expect(words.size() == 1 && key == "ply", "'ply' as the first line");
    } else if (key == "format") {
      expect(words.size() == 3 && (words[1] == "ascii" || words[1] == "binary_little_endian" ||
                                   words[1] == "binary_big_endian"),
             "format ascii|binary_little_endian|binary_big_endian VERSION");
      binary = words[1] != "ascii";
    } else if (key == "comment" || key == "obj_info") {
      continue;
    } else if (key == "element") {
      expect(words.size() == 3 && words[2].size() <= 19 &&
                 std::all_of(words[2].begin(), words[2].end(), [](char c) { return c >= '0' && c <= '9'; }),
             "element NAME COUNT");
      elements.push_back({words[1], std::stoull(words[2]), 0, number});
    } else if (key == "property") {
      expect(!elements.empty(), "an element before its properties");
      const bool list = words.size() == 5 && words[1] == "list";
      expect((words.size() == 3 && property_bytes(words[1]) > 0) ||
                 (list && is_integer_type(words[2]) && property_bytes(words[3]) > 0),
             "property TYPE NAME or property list COUNT_TYPE TYPE NAME");
      // A list costs at least its count (binary) or one value (ascii).
      const std::uint64_t bytes = property_bytes(list ? words[2] : words[1]);
      elements.back().min_bytes += binary ? bytes : 2;
    } else if (key == "end_header") {
      expect(words.size() == 1, "end_header alone");
      ended = true;
    } else {
      expect(false, "format, comment, obj_info, element, property or end_header");
    }
  }
  if (!ended) throw InputError(file.string() + ": the PLY header has no end_header line");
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
  // assimp takes a file for PLY by its extension or by a first line starting
  // "ply" ("ply0" and three more lines kept it busy for minutes).
  std::ifstream in(file, std::ios::binary);
  char magic[3] = {};
  in.read(magic, 3);
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension == ".ply" || (in.gcount() == 3 && std::string(magic, 3) == "ply")) {
    std::error_code ec;
    check_ply(file, std::filesystem::file_size(file, ec));
  }
}

}  // namespace gopla::geometry::detail
