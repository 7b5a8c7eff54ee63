// Reading arrangement plans (read_arrange_plan): every error located as FILE:LINE:COL.
#include <set>

#include <yaml-cpp/yaml.h>

#include "gopla/kernel/input_limits.hpp"
#include "gopla/place/arrange.hpp"

namespace gopla {

namespace fs = std::filesystem;

namespace {

class PlanReader {
 public:
  explicit PlanReader(const fs::path& file) : file_(file), name_(file.string()) {}

  ArrangePlan read() {
    std::error_code ec;
    if (!fs::is_regular_file(file_, ec)) throw InputError(name_ + ": arrangement plan not found");
    YAML::Node root;
    try {
      limits::check_file_size(limits::kYamlBytes, name_);
      root = YAML::LoadFile(name_);
    } catch (const YAML::Exception& e) {
      throw InputError(name_ + ":" + std::to_string(e.mark.line + 1) + ":" +
                       std::to_string(e.mark.column + 1) + ": error: invalid YAML: " + e.msg);
    }
    ArrangePlan plan;
    plan.source = name_;
    // Node::operator= writes through to the node referred to: reset() rebinds.
    YAML::Node steps;
    steps.reset(root);
    if (root.IsMap()) {
      steps.reset();
      for (const auto& kv : root) {
        const std::string key = kv.first.Scalar();
        if (key == "steps") {
          steps.reset(kv.second);
        } else if (key == "on_infeasible") {
          const std::string v = kv.second.IsScalar() ? kv.second.Scalar() : "";
          if (v != "continue" && v != "stop") fail(kv.second, "'on_infeasible' must be 'continue' or 'stop'");
          plan.on_infeasible = v == "stop" ? OnInfeasible::Stop : OnInfeasible::Continue;
        } else {
          fail(kv.first, "unknown field '" + key + "' (expected steps, on_infeasible)");
        }
      }
      if (!steps.IsDefined()) fail(root, "the plan has no 'steps'");
    }
    if (!steps.IsSequence()) fail(steps, "'steps' must be a list of {object, instruction, id}");
    if (steps.size() == 0) fail(steps, "the plan has no steps");
    for (std::size_t k = 0; k < steps.size(); ++k) plan.steps.push_back(step(steps[k], k + 1));
    name_steps(plan);
    return plan;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw InputError(location(node).str() + ": error: " + message);
  }

  [[nodiscard]] SourceLocation location(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    return {name_, m.line + 1, m.column + 1};
  }

  ArrangeStep step(const YAML::Node& node, std::size_t number) {
    const std::string which = "step " + std::to_string(number);
    if (!node.IsMap()) fail(node, which + " must be a map {object, instruction, id}");
    ArrangeStep s;
    s.where = location(node);
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      if (key != "object" && key != "instruction" && key != "id" && key != "class")
        fail(kv.first, std::string(which)
                           .append(": unknown field '")
                           .append(key)
                           .append("' (expected object, instruction, id, class)"));
      if (!kv.second.IsScalar() || kv.second.Scalar().empty())
        fail(kv.second, std::string(which).append(": '").append(key).append("' must be a non-empty string"));
      const std::string value = kv.second.Scalar();
      if (key == "object") s.object = object_path(value);
      if (key == "instruction") s.instruction = value;
      if (key == "id") s.id = value;
      if (key == "class") s.class_name = value;
    }
    if (s.object.empty()) fail(node, which + " has no 'object' (a category or a mesh file)");
    if (s.instruction.empty()) fail(node, which + " has no 'instruction'");
    if (s.class_name.empty()) {
      const fs::path p(s.object);
      s.class_name = looks_like_file(p) ? p.stem().string() : s.object;
    }
    return s;
  }

  // Default ids: the class, numbered from the second of a kind ("fork", "fork-2").
  void name_steps(ArrangePlan& plan) const {
    std::set<std::string> taken;
    for (const ArrangeStep& s : plan.steps) {
      if (s.id.empty()) continue;
      if (!taken.insert(s.id).second)
        throw InputError(s.where.str() + ": error: id '" + s.id + "' is used by an earlier step");
    }
    for (ArrangeStep& s : plan.steps) {
      if (!s.id.empty()) continue;
      std::string id = s.class_name;
      for (int n = 2; taken.count(id) != 0; ++n) id = s.class_name + "-" + std::to_string(n);
      taken.insert(id);
      s.id = id;
    }
  }

  static bool looks_like_file(const fs::path& p) { return p.has_extension() || p.has_parent_path(); }

  // A mesh path is taken from the plan's folder, like a request's object.
  [[nodiscard]] std::string object_path(const std::string& value) const {
    const fs::path p(value);
    if (!looks_like_file(p) || p.is_absolute()) return value;
    return (file_.parent_path() / p).lexically_normal().string();
  }

  fs::path file_;
  std::string name_;
};

}  // namespace

ArrangePlan read_arrange_plan(const fs::path& file) {
  return PlanReader(file).read();
}

}  // namespace gopla
