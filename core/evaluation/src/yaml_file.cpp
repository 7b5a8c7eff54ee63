#include "yaml_file.hpp"

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/input_limits.hpp"

namespace gopla::evaluation::detail {

std::string yaml_at(const std::filesystem::path& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return file.string() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": error: ";
}

YAML::Node load_yaml_file(const std::filesystem::path& file, const std::string& what) {
  try {
    limits::check_file_size(limits::kYamlBytes, file.string());
    return YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw InputError(file.string() + ": cannot read the " + what);
  } catch (const YAML::ParserException& e) {
    throw InputError(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": error: invalid YAML: " + e.msg);
  }
}

}  // namespace gopla::evaluation::detail
