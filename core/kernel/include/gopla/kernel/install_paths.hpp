// Where gopla finds its own files: the plugins built with it and its shared
// data (pipelines/, data/, models/, schemas/). Everything is found relative
// to the gopla libraries themselves, so an installed tree works wherever it
// is copied and whatever program loaded it (the gopla command, a robot's
// program, the Python interpreter); the source tree is never consulted.
//
//   installed:  PREFIX/LIBDIR/libgopla_kernel.so  ->  PREFIX/LIBDIR/gopla/plugins,
//                                                     PREFIX/share/gopla
//   build tree: build/lib/libgopla_kernel.so      ->  build/lib/gopla/plugins,
//                                                     build/share/gopla (links into the
//                                                     checkout, made by cmake)
#pragma once

#include <filesystem>
#include <string>

namespace gopla::install {

// The folder holding libgopla_kernel.so.
[[nodiscard]] std::filesystem::path library_directory();

// library_directory()/gopla/plugins.
[[nodiscard]] std::filesystem::path plugin_directory();

// $GOPLA_DATA_DIR when set, else PREFIX/share/gopla beside the libraries.
// Empty when neither exists.
[[nodiscard]] std::filesystem::path data_directory();

// A file of the shared data, e.g. data_file("data/categories.yaml"); empty
// when there is no data directory or it lacks the file.
[[nodiscard]] std::filesystem::path data_file(const std::filesystem::path& relative);

// The pipeline called `name` ("gopla-offline", "ablations/offline_no_collision", with
// or without .yaml, with or without a leading "pipelines/") in
// data_directory()/pipelines; empty when there is none.
[[nodiscard]] std::filesystem::path pipeline_by_name(const std::string& name);

// Where names are looked up and which there are, for messages: "in
// FOLDER (gopla, gopla-offline, ...)", or that there is no data folder.
[[nodiscard]] std::string pipelines_known();

// A pipeline given by path (returned as given when it names a file) or by
// name (pipeline_by_name). Throws InputError saying where it looked.
[[nodiscard]] std::filesystem::path find_pipeline(const std::string& name_or_path);

}  // namespace gopla::install
