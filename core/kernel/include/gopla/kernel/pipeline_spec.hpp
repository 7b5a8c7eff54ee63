// A pipeline as written: the YAML graph parsed, with the file position of
// every field kept so that validation can point at the right line. Values are
// still untyped here; the validator types them against the descriptors.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gopla/kernel/error.hpp"

namespace gopla {

// A YAML value, detached from the YAML library.
struct RawValue {
  enum class Form : std::uint8_t { Null, Scalar, Sequence, Map };
  Form form = Form::Null;
  std::string scalar;
  bool quoted = false;  // "5" stays a string; 5 may be an int
  std::vector<RawValue> items;
  std::vector<std::pair<std::string, RawValue>> entries;
  SourceLocation where;
  std::filesystem::path base_dir;  // relative paths in this value resolve against it

  [[nodiscard]] std::string describe() const;  // "a map", "the scalar 'abc'", ...

  // Declared here, defaulted below the class: `entries` nests RawValue in a
  // std::pair, which clang (with libstdc++) needs complete before it can
  // define these members.
  RawValue();
  RawValue(const RawValue&);
  RawValue(RawValue&&) noexcept;
  RawValue& operator=(const RawValue&);
  RawValue& operator=(RawValue&&) noexcept;
  ~RawValue();
};

inline RawValue::RawValue() = default;
inline RawValue::RawValue(const RawValue&) = default;
inline RawValue::RawValue(RawValue&&) noexcept = default;
inline RawValue& RawValue::operator=(const RawValue&) = default;
inline RawValue& RawValue::operator=(RawValue&&) noexcept = default;
inline RawValue::~RawValue() = default;

struct RawParam {
  std::string name;
  SourceLocation key_at;
  RawValue value;
};

struct CostSpec {
  std::string id;  // defaults to plugin
  std::string plugin;
  SourceLocation where, plugin_at;
  std::optional<RawValue> weight, enabled;
  std::vector<RawParam> params;
  bool remove = false;
};

// The fields of a stage entry and of a nested stage's map, sorted; any other
// key of either names a nested stage (NestedSpec).
inline constexpr std::array<const char*, 7> kStageFields{"costs",  "id",     "inputs", "kind",
                                                         "params", "plugin", "remove"};
inline constexpr std::array<const char*, 2> kNestedFields{"params", "plugin"};

// A nested stage as written on a stage (or on another nested stage) under
// the name of a slot its plugin declares: `SLOT: PLUGIN`, `SLOT: none` or
// `SLOT: { plugin: NAME, params: {...}, SUBSLOT: ... }`. Which names are
// slots only the descriptors know: the parser takes every other key of a
// stage for one, and keeps its form's errors in `problems` for the validator
// to report once the plugin declares the slot.
struct NestedSpec {
  std::string slot;
  SourceLocation where;  // of the key
  bool none = false;     // `SLOT: none`: the slot stays empty
  std::string plugin;    // empty: the slot's default plugin
  SourceLocation plugin_at;
  std::vector<RawParam> params;
  std::vector<NestedSpec> nested;
  Diagnostics problems;
};

// `inputs:` entry: PORT from PRODUCER[.PORT]; port empty in the list form.
struct InputSpec {
  std::string port;
  std::string producer;
  std::string producer_port;
  SourceLocation where;
};

struct StageSpec {
  std::string id, kind, plugin;
  SourceLocation where, id_at, kind_at, plugin_at;
  std::vector<RawParam> params;
  bool has_inputs = false;
  std::vector<InputSpec> inputs;
  bool has_costs = false;
  std::vector<CostSpec> costs;
  std::vector<NestedSpec> nested;
  bool remove = false;
};

// `sources:` entry: a value the caller hands to run() (NAME: PAYLOAD_TYPE).
struct SourceSpec {
  std::string name, type;
  SourceLocation where;
};

struct PipelineSpec {
  std::filesystem::path file;
  int version = 0;
  std::string name, description;
  // The graph's sources when the file declares them (`sources: {job:
  // gopla.datagen.Job}`); otherwise the caller's (LoadOptions::sources, else
  // those the stages' caller inputs declare). Inherited through `extends`.
  bool has_sources = false;
  std::vector<SourceSpec> sources;
  std::vector<StageSpec> stages;
};

// A command-line override: STAGE.PARAM=VALUE, STAGE.plugin=NAME,
// STAGE.costs.COST.{weight,enabled,plugin,PARAM}=VALUE, or
// STAGE.SLOT[.SLOT...].{plugin,PARAM}=VALUE (plugin `none` empties the slot). VALUE is YAML.
struct Override {
  std::string text;
  int index = 1;  // 1-based position among the overrides, for error locations
};

// Reads a pipeline file (following `extends:`) or string, applies overrides.
// Syntax and structure errors go into `diagnostics`; parsing goes on past
// them so that all are reported at once. Semantic checks are the validator's.
PipelineSpec parse_pipeline_file(const std::filesystem::path& file, Diagnostics& diagnostics);
PipelineSpec parse_pipeline_string(const std::string& yaml, const std::string& name,
                                   const std::filesystem::path& base_dir, Diagnostics& diagnostics);
void apply_overrides(PipelineSpec& spec, const std::vector<Override>& overrides, Diagnostics& diagnostics);

}  // namespace gopla
