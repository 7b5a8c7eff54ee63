// Output files of the commands: checked before any work starts (a bad --viz
// must not cost a whole placement), written atomically (a temporary file in
// the same folder, then a rename), so that a failed run leaves the previous
// file intact and a reader never sees half of one.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gopla::app {

// Throws InputError naming `option` when `file` cannot be an output file: it
// is a folder, its folder does not exist (or is not a folder), or its
// extension is not one of `extensions` (lower case, with the dot; none given:
// any). An empty `file` (the option not given) passes.
void check_output_file(const std::string& file, const std::string& option,
                       const std::vector<std::string>& extensions = {});

// Throws InputError naming `option` when `folder` cannot be an output folder:
// it is a file, or the nearest existing folder above it is a file. A folder
// that does not exist yet passes (the command creates it). Empty passes.
void check_output_folder(const std::string& folder, const std::string& option);

// Calls write(temporary) for a temporary path beside `file` with the same
// extension, then renames it to `file`. Throws Error naming `file` when the
// rename fails; the temporary is removed on every failure.
void write_atomically(const std::filesystem::path& file,
                      const std::function<void(const std::filesystem::path&)>& write);

// write_atomically of a text.
void write_text_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace gopla::app
