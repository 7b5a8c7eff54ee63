// A placement request: what the caller asks the pipeline to do.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/payload.hpp"

namespace gopla {

struct Frame;
struct ObjectModel;

struct Request {
  std::string instruction;      // free-form English
  std::filesystem::path scene;  // scene directory, PCD file or scene YAML
  // The RGB-D frame itself, for callers that hold it in memory (a robot's
  // camera, Python): when set, no scene file is read and `scene`, if given,
  // only names the frame in messages and results (and keys per-scene files
  // such as hints). Its `classes` name the instances of `frame->instances`.
  std::shared_ptr<const Frame> frame;
  int support_instance = 0;  // with `frame`: the support's instance id, 0 = unknown
  std::string object;        // mesh file or category name of the object to place
  // Class names of the scene's instances (objects.yaml layout, DESIGN §5)
  // instead of those found beside the scene; empty = the scene's own.
  std::filesystem::path objects;
  // A reference arrangement to copy instead of, or with, the instruction (a
  // generated sample folder, a folder with layout.yaml, a layout YAML, or for
  // the LLM a picture); empty: none. The translators read it (`reference`,
  // `openai`, and `rule_based` through its nested reference translator).
  std::filesystem::path reference;
  std::map<std::string, std::string> options;  // free-form extras for plugins
  // The object already loaded: gopla::place() fills it from `object` before
  // the pipeline runs, and callers holding the model in memory set it
  // themselves; when null (a pipeline run without place()), each stage loads
  // `object` on its own.
  std::shared_ptr<const ObjectModel> object_model;
};

// Reads a request YAML file (instruction, scene, object, objects, reference,
// options); relative paths are taken relative to the file. Throws InputError naming file and line.
[[nodiscard]] Request read_request(const std::filesystem::path& file);

void gopla_payload_to_json(const Request& request, nlohmann::json& out);

GOPLA_PAYLOAD_TYPE(Request, "gopla.Request");
}  // namespace gopla
