// Where the learned stages' plugins (mapper `perceiver`, planner `diffusion`,
// the recogniser of detector `euclidean_clusters`) find their checkpoint, all
// the same way.
//
// An absolute path is used as it is. A relative one (the default
// "models/mapper.pt") is looked up, first match wins:
//   1. against the current directory;
//   2. when GOPLA_MODELS_DIR is set: against that folder, then its file name
//      alone in that folder ($GOPLA_MODELS_DIR/mapper.pt);
//   3. against gopla's data folder (install::data_directory(): PREFIX/share/gopla,
//      holding models/).
// None there: InputError naming the file and every place looked in.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/install_paths.hpp"

namespace gopla::placement {

[[nodiscard]] inline std::filesystem::path resolve_checkpoint(const std::string& checkpoint,
                                                              std::string_view who, std::string_view trains) {
  namespace fs = std::filesystem;
  if (checkpoint.empty()) throw InputError(std::string(who) + ": the checkpoint parameter is empty");
  const fs::path given(checkpoint);
  std::vector<fs::path> tried;
  if (given.is_absolute()) {
    tried.push_back(given);
  } else {
    tried.push_back(fs::current_path() / given);
    if (const char* dir = std::getenv("GOPLA_MODELS_DIR"); dir != nullptr && *dir != '\0') {
      tried.push_back(fs::path(dir) / given);
      if (given.has_parent_path()) tried.push_back(fs::path(dir) / given.filename());
    }
    if (const fs::path shared = install::data_directory(); !shared.empty()) tried.push_back(shared / given);
  }
  std::error_code ec;
  for (const fs::path& p : tried) {
    if (fs::is_regular_file(p, ec)) return p.lexically_normal();
  }
  std::vector<std::string> named;  // each place once (the current directory may be the source tree)
  std::string where;
  for (const fs::path& p : tried) {
    const std::string s = p.lexically_normal().string();
    if (std::find(named.begin(), named.end(), s) != named.end()) continue;
    named.push_back(s);
    where += (where.empty() ? "" : ", ") + s;
  }
  const std::string looked = given.is_absolute() ? "" : " (looked for " + where + ")";
  throw InputError(std::string(who) + ": checkpoint '" + checkpoint + "' not found" + looked +
                   "; train one with `gopla train " + std::string(trains) +
                   "` or point the `checkpoint` parameter (or GOPLA_MODELS_DIR) at one");
}

}  // namespace gopla::placement
