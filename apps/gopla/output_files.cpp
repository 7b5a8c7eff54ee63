#include "output_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <system_error>

#include "gopla/kernel/error.hpp"

namespace gopla::app {

namespace fs = std::filesystem;

void check_output_file(const std::string& file, const std::string& option,
                       const std::vector<std::string>& extensions) {
  if (file.empty()) return;
  const fs::path path(file);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(option + " " + file + ": is a folder; name a file in it");
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec))
    throw InputError(option + " " + file + ": the folder " + folder.string() + " does not exist");
  if (extensions.empty()) return;
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
    std::string known;
    for (const std::string& e : extensions) known += (known.empty() ? "" : ", ") + e;
    throw InputError(option + " " + file + ": expected a file ending in " + known);
  }
}

void check_output_folder(const std::string& folder, const std::string& option) {
  if (folder.empty()) return;
  std::error_code ec;
  fs::path path(folder);
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw InputError(option + " " + folder + ": is a file, expected a folder");
  for (fs::path above = fs::absolute(path, ec).parent_path(); !above.empty(); above = above.parent_path()) {
    if (fs::exists(above, ec)) {
      if (!fs::is_directory(above, ec))
        throw InputError(option + " " + folder + ": " + above.string() + " is a file, not a folder");
      return;
    }
    if (above == above.root_path()) return;
  }
}

void write_atomically(const fs::path& file, const std::function<void(const fs::path&)>& write) {
  fs::path temporary = file;
  std::string name = ".";
  name += file.stem().string() + ".tmp-" + std::to_string(::getpid()) + file.extension().string();
  temporary.replace_filename(name);
  std::error_code ec;
  try {
    write(temporary);
    fs::rename(temporary, file, ec);
    if (ec) throw Error(file.string() + ": cannot write (" + ec.message() + ")");
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
}

void write_text_atomically(const fs::path& file, const std::string& text) {
  write_atomically(file, [&](const fs::path& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    if (!out || !(out << text) || !out.flush()) throw Error(file.string() + ": cannot write");
  });
}

}  // namespace gopla::app
