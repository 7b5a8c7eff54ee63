// YAML → PipelineSpec (pipeline_spec.hpp): the parser of pipeline files;
// `extends:` merging is in pipeline_extends.cpp, `--set` in pipeline_overrides.cpp.
#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "gopla/kernel/input_limits.hpp"
#include "gopla/kernel/install_paths.hpp"
#include "gopla/kernel/pipeline_spec.hpp"
#include "pipeline_merge.hpp"

namespace gopla {

namespace fs = std::filesystem;

std::string RawValue::describe() const {
  switch (form) {
    case Form::Null:
      return "nothing";
    case Form::Scalar:
      return "'" + scalar + "'";
    case Form::Sequence:
      return "a list";
    case Form::Map:
      return "a map";
  }
  return "?";
}

namespace {

constexpr int kFormatVersion = 1;
// Bounds of one parameter value (raw()): far beyond any real pipeline (the
// largest list parameter has tens of elements), far below a memory problem.
constexpr int kMaxValueDepth = 64;
constexpr long kMaxValueNodes = 100000;
// Bounds of nested stages: real ones nest two deep, a handful to a file; a
// YAML alias could otherwise make them recurse, or multiply, without end.
constexpr int kMaxNestedDepth = 8;
constexpr long kMaxNestedStages = 256;

class Parser {
 public:
  Parser(Diagnostics& diagnostics, std::string file, fs::path base_dir)
      : diag_(diagnostics), file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  SourceLocation at(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0) return {file_, 0, 0};
    return {file_, mark.line + 1, mark.column + 1};
  }

  // A key written without a value (`plugin:`) gives a null node whose mark is
  // that of the next token, possibly lines below: report such a value at its key.
  SourceLocation value_at(const YAML::Node& key, const YAML::Node& value) const {
    return value.IsNull() ? at(key) : at(value);
  }

  void error(const YAML::Node& node, std::string message) { diag_.error(at(node), std::move(message)); }

  // A parameter value as the kernel keeps it. YAML aliases make the document
  // a graph: `&a [*a]` refers to itself and ten levels of ten aliases expand
  // to 10^10 nodes, so the copy is bounded in depth and in size (a value
  // beyond either is an error at its place, and is not copied).
  RawValue raw(const YAML::Node& node) {
    nodes_left_ = kMaxValueNodes;
    value_refused_ = false;
    return raw_bounded(node, 0);
  }

  RawValue raw_bounded(const YAML::Node& node, int depth) {
    RawValue v;
    v.where = at(node);
    v.base_dir = base_dir_;
    if (value_refused_) return v;
    if (depth > kMaxValueDepth || --nodes_left_ < 0) {
      value_refused_ = true;  // one message per value
      error(node, depth > kMaxValueDepth
                      ? "the value is nested deeper than " + std::to_string(kMaxValueDepth) +
                            " levels (does a YAML alias refer to itself?)"
                      : "the value has more than " + std::to_string(kMaxValueNodes) +
                            " elements (do YAML aliases expand it?)");
      return v;
    }
    switch (node.Type()) {
      case YAML::NodeType::Scalar:
        v.form = RawValue::Form::Scalar;
        v.scalar = node.Scalar();
        v.quoted = node.Tag() == "!";
        break;
      case YAML::NodeType::Sequence:
        v.form = RawValue::Form::Sequence;
        for (const auto& item : node) {
          if (value_refused_) break;
          v.items.push_back(raw_bounded(item, depth + 1));
        }
        break;
      case YAML::NodeType::Map:
        v.form = RawValue::Form::Map;
        for (const auto& kv : node) {
          if (value_refused_) break;
          v.entries.emplace_back(kv.first.Scalar(), raw_bounded(kv.second, depth + 1));
        }
        break;
      default:
        v.form = RawValue::Form::Null;
        break;
    }
    return v;
  }

  // The value of `key: value`, located as value_at() says.
  RawValue raw(const YAML::Node& key, const YAML::Node& value) {
    RawValue v = raw(value);
    v.where = value_at(key, value);
    return v;
  }

  // A scalar string field; reports at `where` and returns false when it is not one.
  bool scalar(const YAML::Node& node, const std::string& field, std::string& out,
              const SourceLocation& where) {
    if (!node.IsScalar() || node.Scalar().empty()) {
      diag_.error(where, "'" + field + "' must be a non-empty string");
      return false;
    }
    out = node.Scalar();
    return true;
  }

  bool boolean(const YAML::Node& node, const std::string& field, bool& out, const SourceLocation& where) {
    if (node.IsScalar()) {
      std::string s = node.Scalar();
      std::transform(s.begin(), s.end(), s.begin(), ::tolower);
      if (s == "true" || s == "false") {
        out = s == "true";
        return true;
      }
    }
    diag_.error(where, "'" + field + "' must be true or false");
    return false;
  }

  std::vector<RawParam> params(const YAML::Node& node) {
    std::vector<RawParam> out;
    if (node.IsNull()) return out;
    if (!node.IsMap()) {
      error(node, "'params' must be a map of parameter names to values");
      return out;
    }
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (!seen.insert(key).second) {
        error(kv.first, "parameter '" + key + "' is set twice");
        continue;
      }
      out.push_back({key, at(kv.first), raw(kv.first, kv.second)});
    }
    return out;
  }

  // Calls fn(key, key node, value node) for each allowed key. Any other key
  // is a nested stage appended to `*nested` when that is given, else an error.
  template <typename Fn>
  void for_each_key(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& what,
                    Fn&& fn) {
    for_each_key(map, allowed, what, nullptr, std::forward<Fn>(fn));
  }
  template <typename Fn>
  void for_each_key(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& what,
                    std::vector<NestedSpec>* nested_out, Fn&& fn) {
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (!seen.insert(key).second) {
        error(kv.first, "'" + key + "' appears twice in " + what);
        continue;
      }
      if (nested_out != nullptr && allowed.count(key) == 0) {
        nested_out->push_back(nested(kv.first, kv.second));
        continue;
      }
      if (allowed.count(key) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        error(kv.first,
              "unknown field '" + limits::excerpt(key) + "' in " + what + " (expected one of: " + list + ")");
        continue;
      }
      fn(key, kv.first, kv.second);
    }
  }

  CostSpec cost(const YAML::Node& node) {
    CostSpec c;
    c.where = at(node);
    if (!node.IsMap()) {
      error(node, "a cost term must be a map like { plugin: NAME, weight: W }");
      return c;
    }
    for_each_key(node, {"id", "plugin", "weight", "enabled", "params", "remove"}, "a cost term",
                 [&](const std::string& key, const YAML::Node& k, const YAML::Node& v) {
                   const SourceLocation where = value_at(k, v);
                   if (key == "id") scalar(v, key, c.id, where);
                   if (key == "plugin") {
                     scalar(v, key, c.plugin, where);
                     c.plugin_at = where;
                   }
                   if (key == "weight") c.weight = raw(k, v);
                   if (key == "enabled") c.enabled = raw(k, v);
                   if (key == "params") c.params = params(v);
                   if (key == "remove") boolean(v, key, c.remove, where);
                 });
    if (c.id.empty()) c.id = c.plugin;
    if (c.id.empty()) error(node, "a cost term needs 'plugin' (or, to remove one, 'id')");
    return c;
  }

  // A key of a stage (or nested stage) that is none of its fields: a nested
  // stage under the name of a slot. Its form's errors go into its own
  // `problems`; the validator reports them once the plugin declares the slot.
  NestedSpec nested(const YAML::Node& key, const YAML::Node& value) {
    NestedSpec n;
    n.slot = key.Scalar();
    n.where = at(key);
    if (nested_depth_ >= kMaxNestedDepth || --*nested_left_ < 0) {
      // Reported now: its name is not known to be a slot, but no pipeline goes this far.
      error(key, nested_depth_ >= kMaxNestedDepth
                     ? "nested stages go deeper than " + std::to_string(kMaxNestedDepth) +
                           " levels (does a YAML alias refer to itself?)"
                     : "more than " + std::to_string(kMaxNestedStages) +
                           " nested stages in one file (do YAML aliases repeat them?)");
      n.none = true;
      return n;
    }
    Parser own(n.problems, file_, base_dir_);
    own.nested_depth_ = nested_depth_ + 1;
    own.nested_left_ = nested_left_;
    own.nested_body(key, value, n);
    return n;
  }

  void nested_body(const YAML::Node& key, const YAML::Node& value, NestedSpec& n) {
    const SourceLocation where = value_at(key, value);
    const std::string what = "nested stage '" + n.slot + "'";
    if (value.IsScalar() && !value.Scalar().empty()) {
      n.none = value.Scalar() == "none";
      if (!n.none) n.plugin = value.Scalar();
      n.plugin_at = where;
      return;
    }
    if (!value.IsMap()) {
      diag_.error(where,
                  what + " must be a plugin name, none, or a map like { plugin: NAME, params: {...} }");
      return;
    }
    static const std::set<std::string> fields(kNestedFields.begin(), kNestedFields.end());
    for_each_key(value, fields, what, &n.nested,
                 [&](const std::string& field, const YAML::Node& k, const YAML::Node& v) {
                   if (field == "plugin") {
                     n.plugin_at = value_at(k, v);
                     if (scalar(v, field, n.plugin, n.plugin_at) && n.plugin == "none") {
                       n.none = true;
                       n.plugin.clear();
                     }
                   }
                   if (field == "params") n.params = params(v);
                 });
    if (n.none && (!n.params.empty() || !n.nested.empty()))
      diag_.error(where, what + " is none: it takes no params and no nested stages");
  }

  void inputs(const YAML::Node& node, StageSpec& s) {
    s.has_inputs = true;
    auto split = [](const std::string& text, InputSpec& in) {
      const auto dot = text.find('.');
      in.producer = text.substr(0, dot);
      if (dot != std::string::npos) in.producer_port = text.substr(dot + 1);
    };
    if (node.IsMap()) {
      for (const auto& kv : node) {
        InputSpec in;
        in.port = kv.first.Scalar();
        in.where = value_at(kv.first, kv.second);
        if (!kv.second.IsScalar()) {
          error(kv.second, "input '" + in.port + "' must name a producer: STAGE or STAGE.PORT");
          continue;
        }
        split(kv.second.Scalar(), in);
        s.inputs.push_back(in);
      }
    } else if (node.IsSequence()) {
      for (const auto& item : node) {
        InputSpec in;
        in.where = at(item);
        if (!item.IsScalar()) {
          error(item, "each entry of 'inputs' must be a stage id");
          continue;
        }
        split(item.Scalar(), in);
        s.inputs.push_back(in);
      }
    } else {
      error(node, "'inputs' must be a map (PORT: STAGE[.PORT]) or a list of stage ids");
    }
  }

  StageSpec stage(const YAML::Node& node) {
    StageSpec s;
    s.where = at(node);
    if (!node.IsMap()) {
      error(node, "a stage must be a map with id, kind, plugin and optional params");
      return s;
    }
    static const std::set<std::string> fields(kStageFields.begin(), kStageFields.end());
    for_each_key(node, fields, "a stage", &s.nested,
                 [&](const std::string& key, const YAML::Node& k, const YAML::Node& v) {
                   const SourceLocation where = value_at(k, v);
                   if (key == "id") {
                     scalar(v, key, s.id, where);
                     s.id_at = where;
                   } else if (key == "kind") {
                     scalar(v, key, s.kind, where);
                     s.kind_at = where;
                   } else if (key == "plugin") {
                     scalar(v, key, s.plugin, where);
                     s.plugin_at = where;
                   } else if (key == "params") {
                     s.params = params(v);
                   } else if (key == "inputs") {
                     inputs(v, s);
                   } else if (key == "costs") {
                     s.has_costs = true;
                     if (!v.IsSequence()) {
                       error(v, "'costs' must be a list of cost terms");
                     } else {
                       for (const auto& c : v) s.costs.push_back(cost(c));
                     }
                   } else if (key == "remove") {
                     boolean(v, key, s.remove, where);
                   }
                 });
    if (s.id.empty()) error(node, "a stage needs an 'id'");
    if (s.id_at.file.empty()) s.id_at = s.where;
    if (s.kind_at.file.empty()) s.kind_at = s.where;
    if (s.plugin_at.file.empty()) s.plugin_at = s.where;
    return s;
  }

 private:
  Diagnostics& diag_;
  std::string file_;
  fs::path base_dir_;
  long nodes_left_ = 0;         // of the value raw() is copying
  bool value_refused_ = false;  // it went beyond a bound
  int nested_depth_ = 0;        // of the nested stage this parser reads
  long nested_budget_ = kMaxNestedStages;
  long* nested_left_ = &nested_budget_;  // the file's, shared with the parsers of its nested stages
};

PipelineSpec parse_node(const YAML::Node& root, const std::string& file, const fs::path& base_dir,
                        Diagnostics& diag, std::vector<fs::path>& chain);

PipelineSpec parse_file_impl(const fs::path& file, const SourceLocation& referenced_from, Diagnostics& diag,
                             std::vector<fs::path>& chain) {
  PipelineSpec spec;
  spec.file = file;
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    if (referenced_from.known()) {
      diag.error(referenced_from, "extended pipeline '" + name + "' not found");
      return spec;
    }
    // Not a file: a pipeline given by name ("gopla-offline") from gopla's data folder.
    if (const fs::path by_name = install::pipeline_by_name(name); !by_name.empty()) {
      return parse_file_impl(by_name, referenced_from, diag, chain);
    }
    diag.error({name, 0, 0},
               "pipeline file not found, nor a pipeline of that name " + install::pipelines_known());
    return spec;
  }
  const fs::path canonical = fs::weakly_canonical(file, ec);
  if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
    diag.error(referenced_from, "'extends' forms a cycle through " + name);
    return spec;
  }
  YAML::Node root;
  try {
    limits::check_file_size(limits::kYamlBytes, file);
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    diag.error({name, e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
    if (referenced_from.known()) diag.error(referenced_from, "extended pipeline '" + name + "' is invalid");
    return spec;
  } catch (const InputError& e) {  // larger than the YAML limit
    diag.error(referenced_from.known() ? referenced_from : SourceLocation{name, 0, 0}, e.what());
    return spec;
  }
  chain.push_back(canonical);
  const std::size_t errors_before = diag.error_count();
  spec = parse_node(root, name, file.parent_path(), diag, chain);
  chain.pop_back();
  spec.file = file;
  if (referenced_from.known() && diag.error_count() > errors_before) {
    diag.error(referenced_from, "extended pipeline '" + name + "' is invalid (errors above)");
  }
  return spec;
}

PipelineSpec parse_node(const YAML::Node& root, const std::string& file, const fs::path& base_dir,
                        Diagnostics& diag, std::vector<fs::path>& chain) {
  PipelineSpec spec;
  Parser p(diag, file, base_dir);
  if (!root.IsMap()) {
    diag.error(p.at(root).known() ? p.at(root) : SourceLocation{file, 1, 1},
               "a pipeline must be a YAML map with 'gopla', 'name' and 'stages'");
    return spec;
  }
  // A file that is YAML by accident (a password file, a CSV): one error,
  // without quoting its content back.
  static const std::set<std::string> top_level{"gopla",   "name",    "description",
                                               "sources", "extends", "stages"};
  if (std::none_of(root.begin(), root.end(), [](const auto& kv) {
        return kv.first.IsScalar() && top_level.count(kv.first.Scalar()) > 0;
      })) {
    diag.error(p.at(root).known() ? p.at(root) : SourceLocation{file, 1, 1},
               "not a gopla pipeline: none of its " + std::to_string(root.size()) +
                   " top-level fields is gopla, name, description, sources, extends or stages");
    return spec;
  }
  bool has_version = false;
  bool has_extends = false;
  bool has_stages = false;
  YAML::Node extends, stages;
  SourceLocation extends_at;
  p.for_each_key(
      root, top_level, "a pipeline", [&](const std::string& key, const YAML::Node& k, const YAML::Node& v) {
        if (key == "gopla") {
          has_version = true;
          int version = 0;
          if (!v.IsScalar() || !YAML::convert<int>::decode(v, version)) {
            diag.error(p.value_at(k, v),
                       "'gopla' must be the integer format version " + std::to_string(kFormatVersion));
          } else if (version != kFormatVersion) {
            p.error(v, "unsupported format version " + std::to_string(version) +
                           "; this gopla reads version " + std::to_string(kFormatVersion));
          }
          spec.version = version;
        } else if (key == "name") {
          p.scalar(v, key, spec.name, p.value_at(k, v));
        } else if (key == "description") {
          p.scalar(v, key, spec.description, p.value_at(k, v));
        } else if (key == "sources") {
          spec.has_sources = true;
          if (!v.IsMap() || v.size() == 0) {
            diag.error(p.value_at(k, v),
                       "'sources' must be a map of NAME: PAYLOAD_TYPE, e.g. { job: gopla.datagen.Job }");
          } else {
            for (const auto& entry : v) {
              SourceSpec source;
              source.where = p.at(entry.first);
              if (p.scalar(entry.first, "sources", source.name, source.where) &&
                  p.scalar(entry.second, "sources." + source.name, source.type, p.at(entry.second)))
                spec.sources.push_back(std::move(source));
            }
          }
        } else if (key == "extends") {
          has_extends = true;
          extends = v;
          extends_at = p.value_at(k, v);
        } else if (key == "stages") {
          has_stages = true;
          stages = v;
        }
      });
  if (!has_version) {
    diag.error({file, 1, 1}, "missing 'gopla: " + std::to_string(kFormatVersion) +
                                 "' (the pipeline format version) at the top of the file");
  }

  std::vector<StageSpec> own;
  if (has_stages && !stages.IsNull()) {
    if (!stages.IsSequence()) {
      p.error(stages, "'stages' must be a list of stages");
    } else {
      for (const auto& s : stages) own.push_back(p.stage(s));
    }
  }

  if (!has_extends) {
    for (const StageSpec& s : own) {
      if (s.remove) diag.error(s.where, "'remove' is only meaningful in a pipeline that 'extends' another");
    }
    spec.stages = std::move(own);
    if (!has_stages) diag.error({file, 1, 1}, "a pipeline needs a 'stages' list");
    return spec;
  }

  std::string base_name;
  if (!p.scalar(extends, "extends", base_name, extends_at)) return spec;
  const std::size_t errors_before = diag.error_count();
  PipelineSpec base = parse_file_impl(base_dir / base_name, extends_at, diag, chain);
  // A broken base says nothing reliable about the stages: merging into it would
  // only add errors that are consequences of the first ones.
  if (diag.error_count() > errors_before) return spec;
  spec.stages = std::move(base.stages);
  if (!spec.has_sources) {
    spec.has_sources = base.has_sources;
    spec.sources = std::move(base.sources);
  }
  if (spec.name.empty()) spec.name = base.name;
  if (spec.description.empty()) spec.description = base.description;
  detail::merge_extended_stages(spec.stages, own, base_name, diag);
  return spec;
}

}  // namespace

RawValue detail::raw_value(const YAML::Node& node, Diagnostics& diagnostics, const std::string& file,
                           const fs::path& base_dir) {
  Parser p(diagnostics, file, base_dir);
  return p.raw(node);
}

PipelineSpec parse_pipeline_file(const fs::path& file, Diagnostics& diagnostics) {
  std::vector<fs::path> chain;
  return parse_file_impl(file, {}, diagnostics, chain);
}

PipelineSpec parse_pipeline_string(const std::string& yaml, const std::string& name, const fs::path& base_dir,
                                   Diagnostics& diagnostics) {
  PipelineSpec spec;
  spec.file = name;
  YAML::Node root;
  try {
    limits::check(limits::kYamlBytes, yaml.size(), name);
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    diagnostics.error({name, e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
    return spec;
  } catch (const InputError& e) {
    diagnostics.error({name, 0, 0}, e.what());
    return spec;
  }
  std::vector<fs::path> chain;
  spec = parse_node(root, name, base_dir, diagnostics, chain);
  spec.file = name;
  return spec;
}

}  // namespace gopla
