// Resource limits of gopla's readers, checked before anything is allocated:
// a 1 KB file declaring 10^9 points or vertices must be refused at once, not
// after gigabytes. Each limit has a default far above any real input and can
// be raised through its environment variable (docs/data-formats.md, "Limits").
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace gopla::limits {

struct Limit {
  const char* env;              // environment variable that overrides the default
  std::uint64_t default_value;  // used when the variable is unset
  const char* what;             // "bytes of a YAML file": completes "more than N ..."
};

inline constexpr Limit kYamlBytes{"GOPLA_MAX_YAML_BYTES", 16ULL << 20, "bytes a YAML file may have"};
inline constexpr Limit kImagePixels{"GOPLA_MAX_IMAGE_PIXELS", 4096ULL * 4096, "pixels an image may have"};
inline constexpr Limit kCloudPoints{"GOPLA_MAX_CLOUD_POINTS", 4096ULL * 4096, "points a cloud may have"};
inline constexpr Limit kMeshBytes{"GOPLA_MAX_MESH_BYTES", 512ULL << 20, "bytes a mesh file may have"};
inline constexpr Limit kMeshElements{"GOPLA_MAX_MESH_ELEMENTS", 10000000ULL,
                                     "vertices or faces a mesh may have"};

// The limit in force: the environment variable when it is a positive whole
// number, else the default (an unreadable value is an InputError naming it).
[[nodiscard]] std::uint64_t value(const Limit& limit);

// Throws InputError "FILE: COUNT is more than the LIMIT WHAT (set ENV to raise it)"
// when count exceeds the limit.
void check(const Limit& limit, std::uint64_t count, const std::string& where);

// check() on the size of `file` in bytes (a file that cannot be sized is left
// to the reader's own "no such file").
void check_file_size(const Limit& limit, const std::filesystem::path& file);

// `text` as an error message may quote it: at most `max_chars` characters,
// control bytes as \xNN, "..." when cut. Files that are not
// what they claim to be (a password file named as a pipeline) are not
// echoed beyond that.
[[nodiscard]] std::string excerpt(std::string_view text, std::size_t max_chars = 40);

}  // namespace gopla::limits
