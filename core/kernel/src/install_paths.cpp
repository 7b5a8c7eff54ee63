#include "gopla/kernel/install_paths.hpp"

#include <algorithm>
#include <cstdlib>
#include <vector>

#include <boost/dll/runtime_symbol_info.hpp>

#include "gopla/kernel/error.hpp"

namespace gopla::install {

namespace fs = std::filesystem;

fs::path library_directory() {
  std::error_code ec;
  // The library this function is compiled into, not the executable: the
  // Python interpreter is /usr/bin/python3.
  const fs::path self = boost::dll::this_line_location(ec);
  if (ec || self.empty()) return {};
  return fs::weakly_canonical(self, ec).parent_path();
}

fs::path plugin_directory() {
  const fs::path lib = library_directory();
  return lib.empty() ? fs::path() : lib / "gopla" / "plugins";
}

fs::path data_directory() {
  std::error_code ec;
  if (const char* env = std::getenv("GOPLA_DATA_DIR"); env != nullptr && *env != '\0') return fs::path(env);
  const fs::path lib = library_directory();
  if (lib.empty()) return {};
  // PREFIX is LIBDIR's depth above the libraries ("lib/x86_64-linux-gnu": two);
  // the build tree keeps them in build/lib (one).
  std::vector<fs::path> prefixes;
  fs::path up = lib;
  for (const auto& part : fs::path(GOPLA_INSTALL_LIBDIR)) {
    (void)part;
    up = up.parent_path();
  }
  prefixes.push_back(up);
  prefixes.push_back(lib.parent_path());
  for (const fs::path& prefix : prefixes) {
    fs::path share = prefix / "share" / "gopla";
    if (fs::is_directory(share, ec)) return share;
  }
  return {};
}

fs::path data_file(const fs::path& relative) {
  const fs::path root = data_directory();
  if (root.empty()) return {};
  std::error_code ec;
  const fs::path file = root / relative;
  return fs::exists(file, ec) ? file : fs::path();
}

fs::path pipeline_by_name(const std::string& name) {
  const fs::path given(name);
  // A name, not a path: relative, no way out of the pipelines folder.
  if (name.empty() || given.is_absolute() || name.find("..") != std::string::npos) return {};
  const fs::path root = data_directory();
  if (root.empty()) return {};
  // "pipelines/gopla-offline.yaml", the checkout's path, names the same file
  // from any folder, installed trees included.
  fs::path relative = given;
  if (auto first = relative.begin(); first != relative.end() && *first == "pipelines")
    relative = relative.lexically_relative("pipelines");
  fs::path file = root / "pipelines" / relative;
  if (file.extension() != ".yaml") file += ".yaml";
  std::error_code ec;
  return fs::is_regular_file(file, ec) ? file : fs::path();
}

std::string pipelines_known() {
  const fs::path root = data_directory();
  if (root.empty()) return "no gopla data folder to look names up in (set GOPLA_DATA_DIR)";
  const fs::path folder = root / "pipelines";
  std::vector<std::string> names;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    if (it->path().extension() == ".yaml") names.push_back(it->path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return "in " + folder.string() + (list.empty() ? std::string() : " (" + list + ", and sub-folders)");
}

fs::path find_pipeline(const std::string& name_or_path) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  if (fs::path by_name = pipeline_by_name(name_or_path); !by_name.empty()) return by_name;
  throw InputError(name_or_path + ": no such pipeline file, nor a pipeline of that name " +
                   pipelines_known());
}

}  // namespace gopla::install
