#include "frame_arrays.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gopla/kernel/error.hpp"

namespace gopla::python {

namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i == 0 ? "" : ", ") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtype_text(const py::array& a) {
  return py::str(a.dtype()).cast<std::string>();
}

// Images must already be NumPy arrays: a nested list of 300 000 pixels is a
// mistake, not an input.
py::array image_array(const py::handle& value, const char* name) {
  if (!py::isinstance<py::array>(value)) {
    throw InputError(std::string(name) + ": expected a numpy.ndarray, got " +
                     py::str(py::type::of(value)).cast<std::string>());
  }
  return py::reinterpret_borrow<py::array>(value);
}

template <typename T>
bool is_dtype(const py::array& a) {
  return py::isinstance<py::array_t<T>>(a);
}

void check_shape(const py::array& a, const char* name, int ndim, const char* expected) {
  if (a.ndim() != ndim) {
    throw InputError(std::string(name) + ": expected shape " + expected + ", got " + shape_text(a));
  }
}

// Reads an (H, W) array of T, whatever its strides (views, slices, Fortran order).
template <typename T, typename F>
void for_each_pixel(const py::array& a, F&& f) {
  const auto view = py::reinterpret_borrow<py::array_t<T>>(a).template unchecked<2>();
  for (py::ssize_t y = 0; y < view.shape(0); ++y) {
    for (py::ssize_t x = 0; x < view.shape(1); ++x) f(static_cast<int>(x), static_cast<int>(y), view(y, x));
  }
}

DepthImage depth_image(const py::array& a, double depth_scale) {
  check_shape(a, "depth", 2, "(H, W)");
  DepthImage out(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  auto put = [&](int x, int y, std::uint16_t d) { out.at(x, y) = d; };
  if (is_dtype<std::uint16_t>(a)) {
    for_each_pixel<std::uint16_t>(a, put);
    return out;
  }
  // Metres to depth units; NaN, non-positive and out-of-range depth is invalid (0).
  auto metres = [&](int x, int y, double m) { put(x, y, depth_units(m, depth_scale)); };
  if (is_dtype<float>(a)) {
    for_each_pixel<float>(a, [&](int x, int y, float m) { metres(x, y, m); });
  } else if (is_dtype<double>(a)) {
    for_each_pixel<double>(a, metres);
  } else {
    throw InputError("depth: dtype " + dtype_text(a) +
                     "; expected uint16 (depth units, depth_scale metres each) or float32/float64 (metres)");
  }
  return out;
}

RgbImage rgb_image(const py::array& a) {
  if (a.ndim() != 3 || a.shape(2) != 3) {
    throw InputError("rgb: expected shape (H, W, 3), got " + shape_text(a));
  }
  if (!is_dtype<std::uint8_t>(a)) throw InputError("rgb: dtype " + dtype_text(a) + "; expected uint8");
  RgbImage out(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)), 3);
  const auto view = py::reinterpret_borrow<py::array_t<std::uint8_t>>(a).unchecked<3>();
  for (py::ssize_t y = 0; y < view.shape(0); ++y) {
    for (py::ssize_t x = 0; x < view.shape(1); ++x) {
      for (int c = 0; c < 3; ++c) out.at(static_cast<int>(x), static_cast<int>(y), c) = view(y, x, c);
    }
  }
  return out;
}

template <typename T>
bool read_labels(const py::array& a, InstanceImage& out) {
  if (!is_dtype<T>(a)) return false;
  for_each_pixel<T>(a, [&](int x, int y, T id) {
    if (id < 0 || static_cast<std::uint64_t>(id) > 65535) {
      throw InputError("labels: instance id " + std::to_string(id) + " at pixel (" + std::to_string(x) +
                       ", " + std::to_string(y) + ") is outside 0 to 65535");
    }
    out.at(x, y) = static_cast<std::uint16_t>(static_cast<std::int64_t>(id));
  });
  return true;
}

InstanceImage label_image(const py::array& a) {
  check_shape(a, "labels", 2, "(H, W)");
  InstanceImage out(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  if (!(read_labels<std::uint8_t>(a, out) || read_labels<std::uint16_t>(a, out) ||
        read_labels<std::uint32_t>(a, out) || read_labels<std::uint64_t>(a, out) ||
        read_labels<std::int8_t>(a, out) || read_labels<std::int16_t>(a, out) ||
        read_labels<std::int32_t>(a, out) || read_labels<std::int64_t>(a, out))) {
    throw InputError("labels: dtype " + dtype_text(a) +
                     "; expected an integer type (instance ids, 0 = none)");
  }
  return out;
}

// A small matrix given as anything numpy.asarray takes.
Eigen::MatrixXd small_matrix(const py::handle& value, const char* name, int rows, int cols) {
  py::array_t<double> a;
  try {
    a = py::array_t<double, py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!a)
    throw InputError(std::string(name) + ": expected a " + std::to_string(rows) + "x" + std::to_string(cols) +
                     " matrix of numbers");
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols) {
    throw InputError(std::string(name) + ": expected shape (" + std::to_string(rows) + ", " +
                     std::to_string(cols) + "), got " + shape_text(a));
  }
  const auto v = a.unchecked<2>();
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) m(r, c) = v(r, c);
  }
  if (!m.allFinite()) throw InputError(std::string(name) + ": holds NaN or infinity");
  return m;
}

}  // namespace

std::shared_ptr<const Frame> frame_from_arrays(const FrameArrays& in) {
  auto frame = std::make_shared<Frame>();
  if (!(std::isfinite(in.depth_scale) && in.depth_scale > 0 && in.depth_scale <= 1)) {
    throw InputError("depth_scale: " + std::to_string(in.depth_scale) +
                     " is not metres per depth unit in (0, 1]");
  }
  if (in.depth.is_none()) throw InputError("depth: required");
  frame->depth = depth_image(image_array(in.depth, "depth"), in.depth_scale);
  const int width = frame->depth.width, height = frame->depth.height;

  if (in.K.is_none()) throw InputError("K: required (the 3x3 pinhole matrix)");
  const Eigen::MatrixXd K = small_matrix(in.K, "K", 3, 3);
  if (K(0, 1) != 0 || K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1) {
    throw InputError("K: expected a pinhole matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]");
  }
  CameraIntrinsics& cam = frame->camera;
  cam.fx = K(0, 0), cam.fy = K(1, 1), cam.cx = K(0, 2), cam.cy = K(1, 2);
  cam.width = width, cam.height = height;
  cam.depth_scale = in.depth_scale;
  if (!(cam.fx > 0 && cam.fy > 0)) {
    throw InputError("K: the focal lengths fx = K[0, 0] and fy = K[1, 1] must be positive");
  }

  auto same_size = [&](int w, int h, const char* name) {
    if (w != width || h != height) {
      throw InputError(std::string(name) + ": " + std::to_string(h) + "x" + std::to_string(w) +
                       " (H x W), the depth is " + std::to_string(height) + "x" + std::to_string(width));
    }
  };
  if (!in.rgb.is_none()) {
    frame->rgb = rgb_image(image_array(in.rgb, "rgb"));
    same_size(frame->rgb.width, frame->rgb.height, "rgb");
  }
  if (!in.labels.is_none()) {
    frame->instances = label_image(image_array(in.labels, "labels"));
    same_size(frame->instances.width, frame->instances.height, "labels");
  }
  if (!in.classes.is_none()) {
    if (!py::isinstance<py::dict>(in.classes))
      throw InputError("classes: expected a dict {instance id: name}");
    if (in.labels.is_none()) throw InputError("classes: given without labels (the instance ids they name)");
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(in.classes)) {
      if (!py::isinstance<py::int_>(key) || !py::isinstance<py::str>(value)) {
        throw InputError("classes: expected int ids and str names, got " + py::repr(key).cast<std::string>() +
                         ": " + py::repr(value).cast<std::string>());
      }
      const long id = key.cast<long>();
      if (id <= 0 || id > 65535)
        throw InputError("classes: id " + std::to_string(id) + " is outside 1 to 65535");
      frame->classes[static_cast<int>(id)] = value.cast<std::string>();
    }
  }
  if (!in.T_world_camera.is_none()) {
    const Eigen::Matrix4d T = small_matrix(in.T_world_camera, "T_world_camera", 4, 4);
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.linear() = T.topLeftCorner<3, 3>();
    iso.translation() = T.topRightCorner<3, 1>();
    frame->T_world_camera = iso;
  }
  return frame;
}

Mesh mesh_from_arrays(const py::handle& vertices, const py::handle& faces) {
  const auto v = py::array_t<double, py::array::forcecast>::ensure(vertices);
  if (!v || v.ndim() != 2 || v.shape(1) != 3)
    throw InputError("object: vertices must be an (N, 3) array of numbers");
  // Indices must be integers: floats are not vertex numbers.
  const auto probe = py::array::ensure(faces);
  if (!probe || (probe.dtype().kind() != 'i' && probe.dtype().kind() != 'u')) {
    throw InputError("object: faces must be an (M, 3) array of integer vertex indices");
  }
  const auto f = py::array_t<std::int64_t, py::array::forcecast>::ensure(probe);
  if (!f || f.ndim() != 2 || f.shape(1) != 3)
    throw InputError("object: faces must be an (M, 3) array of vertex indices");
  if (f.shape(0) == 0) throw InputError("object: the mesh has no faces");
  if (v.shape(0) < 3) throw InputError("object: the mesh has fewer than 3 vertices");
  Mesh mesh;
  mesh.vertices.resize(3, v.shape(0));
  const auto vv = v.unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(vv(i, c)))
        throw InputError("object: vertex " + std::to_string(i) + " is not finite");
      mesh.vertices(c, i) = static_cast<float>(vv(i, c));
    }
  }
  mesh.faces.resize(3, f.shape(0));
  const auto ff = f.unchecked<2>();
  for (py::ssize_t i = 0; i < f.shape(0); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (ff(i, c) < 0 || ff(i, c) >= v.shape(0)) {
        throw InputError("object: face " + std::to_string(i) + " names vertex " + std::to_string(ff(i, c)) +
                         " of " + std::to_string(v.shape(0)));
      }
      mesh.faces(c, i) = static_cast<int>(ff(i, c));
    }
  }
  return mesh;
}

py::dict frame_to_arrays(const Frame& frame, int support_instance) {
  const CameraIntrinsics& cam = frame.camera;
  py::dict out;
  const auto h = static_cast<py::ssize_t>(cam.height), w = static_cast<py::ssize_t>(cam.width);
  py::array_t<std::uint16_t> depth({h, w});
  std::copy(frame.depth.data.begin(), frame.depth.data.end(), depth.mutable_data());
  out["depth"] = depth;
  out["depth_scale"] = cam.depth_scale;
  py::array_t<double> K({py::ssize_t{3}, py::ssize_t{3}});
  double* k = K.mutable_data();
  const double values[9] = {cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1};
  std::copy(values, values + 9, k);
  out["K"] = K;
  if (!frame.rgb.empty()) {
    py::array_t<std::uint8_t> rgb({h, w, py::ssize_t{3}});
    std::copy(frame.rgb.data.begin(), frame.rgb.data.end(), rgb.mutable_data());
    out["rgb"] = rgb;
  } else {
    out["rgb"] = py::none();
  }
  if (!frame.instances.empty()) {
    py::array_t<std::uint16_t> labels({h, w});
    std::copy(frame.instances.data.begin(), frame.instances.data.end(), labels.mutable_data());
    out["labels"] = labels;
  } else {
    out["labels"] = py::none();
  }
  py::dict classes;
  for (const auto& [id, name] : frame.classes) classes[py::int_(id)] = name;
  out["classes"] = classes;
  out["support"] = support_instance;
  if (frame.T_world_camera) {
    py::array_t<double> T({py::ssize_t{4}, py::ssize_t{4}});
    const Eigen::Matrix4d m = frame.T_world_camera->matrix();
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) T.mutable_data()[4 * r + c] = m(r, c);
    }
    out["T_world_camera"] = T;
  } else {
    out["T_world_camera"] = py::none();
  }
  return out;
}

}  // namespace gopla::python
