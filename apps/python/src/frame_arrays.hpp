// NumPy arrays to a gopla::Frame and an object mesh: every argument checked
// (dtype, shape, strides, sizes against each other), each refusal an
// InputError that names the argument, as `place(...)` calls it.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "gopla/types/mesh.hpp"
#include "gopla/types/scene.hpp"

namespace gopla::python {

namespace py = pybind11;

struct FrameArrays {
  py::object rgb;    // None or (H, W, 3) uint8
  py::object depth;  // (H, W) uint16 depth units, or float32/float64 metres
  py::object K;      // 3x3 pinhole matrix
  double depth_scale = 0.001;
  py::object labels;          // None or (H, W) integer instance ids, 0 = none
  py::object classes;         // None or {id: "name"}
  py::object T_world_camera;  // None or 4x4
};

// The frame, copied once into gopla's buffers (the only copy: the arrays are
// read where they are, never converted by NumPy first). Call with the GIL held.
[[nodiscard]] std::shared_ptr<const Frame> frame_from_arrays(const FrameArrays& in);

// An object given as (vertices (N, 3) float, faces (M, 3) integer).
[[nodiscard]] Mesh mesh_from_arrays(const py::handle& vertices, const py::handle& faces);

// The frame of a scene file as arrays: {rgb, depth (uint16), K, depth_scale,
// labels, classes, support, T_world_camera}; what `place` takes back.
[[nodiscard]] py::dict frame_to_arrays(const Frame& frame, int support_instance);

}  // namespace gopla::python
