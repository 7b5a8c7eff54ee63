// The compiled half of the Python package `gopla` (gopla/_gopla*.so): a
// Placer over a loaded pipeline, frames from NumPy arrays, the plugin list and
// the validator. Results cross as the result JSON of DESIGN §5; the package's
// __init__.py turns them into Python objects.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <nlohmann/json.hpp>

#include "frame_arrays.hpp"
#include "gopla/geometry/mesh_io.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/kernel/install_paths.hpp"
#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/kernel/schema.hpp"
#include "gopla/place/placer.hpp"

namespace gopla::python {
namespace {

std::string dump(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// `set={"plan.hypotheses": 120}` as the command line's --set texts.
std::vector<Override> overrides_of(const py::dict& set) {
  std::vector<Override> out;
  for (const auto& [key, value] : set) {
    if (!py::isinstance<py::str>(key)) throw InputError("set: keys must be str (STAGE.PARAM)");
    std::string text;
    if (py::isinstance<py::bool_>(value)) {
      text = value.cast<bool>() ? "true" : "false";
    } else {
      text = py::str(value).cast<std::string>();
    }
    out.push_back({key.cast<std::string>() + "=" + text, static_cast<int>(out.size()) + 1});
  }
  return out;
}

RunOptions run_options(double timeout_ms) {
  RunOptions options;
  if (timeout_ms < 0) throw InputError("timeout_ms: must be 0 (none) or positive");
  if (timeout_ms > 0) options.timeout = std::chrono::milliseconds(static_cast<long long>(timeout_ms));
  return options;
}

class PythonPlacer {
 public:
  PythonPlacer(const std::string& pipeline, const py::dict& set,
               const std::vector<std::filesystem::path>& plugin_path)
      : file_(install::find_pipeline(pipeline)) {
    PlacerOptions options;
    options.overrides = overrides_of(set);
    options.plugin_paths = plugin_path;
    // Process-wide allocator settings are the embedding program's call, not ours.
    options.tune_allocator = false;
    py::gil_scoped_release unlocked;
    placer_ = std::make_unique<Placer>(file_, options);
  }

  std::string place_frame(const FrameArrays& arrays, int support, const std::string& name,
                          const std::string& instruction, const std::filesystem::path& reference,
                          const std::string& object, const py::object& vertices, const py::object& faces,
                          double timeout_ms) {
    Request request;
    request.frame = frame_from_arrays(arrays);
    request.support_instance = support;
    request.scene = name;
    fill_object(request, object, vertices, faces);
    request.instruction = instruction;
    request.reference = reference;
    return run(request, timeout_ms);
  }

  std::string place_scene(const std::filesystem::path& scene, const std::filesystem::path& objects,
                          const std::string& instruction, const std::filesystem::path& reference,
                          const std::string& object, const py::object& vertices, const py::object& faces,
                          double timeout_ms) {
    Request request;
    request.scene = scene;
    request.objects = objects;
    fill_object(request, object, vertices, faces);
    request.instruction = instruction;
    request.reference = reference;
    return run(request, timeout_ms);
  }

  [[nodiscard]] std::string pipeline_name() { return placer_->pipeline().name(); }
  [[nodiscard]] std::string pipeline_file() const { return file_.string(); }

 private:
  // A mesh file or category, or (vertices, faces) with `object` as its category.
  static void fill_object(Request& request, const std::string& object, const py::object& vertices,
                          const py::object& faces) {
    if (vertices.is_none()) {
      if (object.empty())
        throw InputError("object: required (a mesh file, a category, or (vertices, faces))");
      request.object = object;
      return;
    }
    Mesh mesh = mesh_from_arrays(vertices, faces);
    const std::string category = object.empty() ? std::string("object") : object;
    request.object = category;
    request.object_model = std::make_shared<const ObjectModel>(
        geometry::make_object_model(std::move(mesh), category, "python:(vertices, faces)"));
  }

  std::string run(const Request& request, double timeout_ms) {
    const RunOptions options = run_options(timeout_ms);
    PlaceResult result;
    {
      py::gil_scoped_release unlocked;
      result = placer_->place(request, options);
    }
    return dump(result.to_json());
  }

  std::filesystem::path file_;
  std::unique_ptr<Placer> placer_;
};

// The built-in folder, $GOPLA_PLUGIN_PATH, then `plugin_path`; warnings unshown.
void load_plugins(Registry& registry, const std::vector<std::filesystem::path>& plugin_path) {
  PluginLoader(registry, [](const std::string&) {}).load_search_path(plugin_path);
}

std::string plugins_json(const std::vector<std::filesystem::path>& plugin_path) {
  Registry registry;
  load_plugins(registry, plugin_path);
  return dump(describe_plugins(registry));
}

std::string validate_json(const std::string& pipeline, const py::dict& set,
                          const std::vector<std::filesystem::path>& plugin_path) {
  const std::filesystem::path file = install::find_pipeline(pipeline);
  Registry registry;
  load_plugins(registry, plugin_path);
  LoadOptions load;
  load.overrides = overrides_of(set);
  const Diagnostics diagnostics = Pipeline::validate_file(registry, file, load);
  nlohmann::json out = nlohmann::json::array();
  for (const Diagnostic& d : diagnostics.items()) {
    const char* severity = d.severity == Severity::Error     ? "error"
                           : d.severity == Severity::Warning ? "warning"
                                                             : "note";
    out.push_back({{"severity", severity},
                   {"file", d.where.file},
                   {"line", d.where.line},
                   {"column", d.where.column},
                   {"message", d.message},
                   {"text", d.str()}});
  }
  return dump(out);
}

py::dict read_frame(const std::filesystem::path& scene, const std::filesystem::path& objects) {
  geometry::SceneReadOptions options;
  options.objects_file = objects;
  options.fit_support = false;
  Scene read;
  {
    py::gil_scoped_release unlocked;
    read = geometry::read_scene(scene, options);
  }
  return frame_to_arrays(read.frame, read.support_instance);
}

}  // namespace
}  // namespace gopla::python

PYBIND11_MODULE(_gopla, m) {
  namespace py = pybind11;
  using namespace gopla::python;
  m.doc() = "gopla's compiled core; use the package `gopla`, not this module";

  static py::exception<gopla::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<gopla::InputError> input_error(m, "InputError", error.ptr());
  // Most derived first: pybind11 tries the translators last-registered first.
  // pybind11 takes a plain function pointer of this signature.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gopla::InputError& e) {
      input_error(e.what());
    } catch (const gopla::Error& e) {
      error(e.what());
    }
  });

  py::class_<FrameArrays>(m, "_FrameArrays")
      .def(py::init<>())
      .def_readwrite("rgb", &FrameArrays::rgb)
      .def_readwrite("depth", &FrameArrays::depth)
      .def_readwrite("K", &FrameArrays::K)
      .def_readwrite("depth_scale", &FrameArrays::depth_scale)
      .def_readwrite("labels", &FrameArrays::labels)
      .def_readwrite("classes", &FrameArrays::classes)
      .def_readwrite("T_world_camera", &FrameArrays::T_world_camera);

  py::class_<PythonPlacer>(m, "_Placer")
      .def(py::init<const std::string&, const py::dict&, const std::vector<std::filesystem::path>&>(),
           py::arg("pipeline"), py::arg("set"), py::arg("plugin_path"))
      .def("place_frame", &PythonPlacer::place_frame)
      .def("place_scene", &PythonPlacer::place_scene)
      .def_property_readonly("pipeline_name", &PythonPlacer::pipeline_name)
      .def_property_readonly("pipeline_file", &PythonPlacer::pipeline_file);

  m.def("_plugins", &plugins_json);
  m.def("_validate", &validate_json);
  m.def("_read_frame", &read_frame);
  m.def("_find_pipeline",
        [](const std::string& name) { return gopla::install::find_pipeline(name).string(); });
  m.def("_data_directory", [] { return gopla::install::data_directory().string(); });
}
