// Layouts back to YAML, byte for byte the same for the same layout, so that
// generated data sets are reproducible and diffable.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gopla/geometry/layout.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::geometry {

namespace {

// Shortest text that reads back to the same double.
std::string number(double v) {
  char buffer[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

std::string numbers(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i > 0 ? ", " : "") + number(v[i]);
  return out + "]";
}

std::string rgb(const Eigen::Matrix<std::uint8_t, 3, 1>& c) {
  std::string out = "[";
  out += std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) + "]";
  return out;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string layout_to_yaml(const Layout& layout) {
  std::ostringstream out;
  out << "support: { size: " << numbers(layout.support_size) << ", colour: " << rgb(layout.support_colour)
      << " }\n";
  const auto& k = layout.camera.intrinsics;
  out << "camera: { eye: " << numbers(layout.camera.eye) << ", target: " << numbers(layout.camera.target)
      << ", width: " << k.width << ", height: " << k.height << ", fx: " << number(k.fx) << " }\n";
  out << "objects:\n";
  for (const LayoutObject& o : layout.objects) {
    out << "  - { id: " << o.id << ", class: " << quoted(o.category) << ", position: " << numbers(o.position)
        << ", yaw: " << number(o.yaw);
    if (o.size) out << ", size: " << numbers(*o.size);
    if (o.colour) out << ", colour: " << rgb(*o.colour);
    if (o.on != 0) out << ", on: " << o.on;
    if (o.seed != 0) out << ", seed: " << o.seed;
    if (!o.mesh.empty()) out << ", mesh: " << quoted(o.mesh.string());
    if (o.print) out << ", print: " << *o.print;
    out << " }\n";
  }
  return out.str();
}

void write_layout(const Layout& layout, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw Error("cannot write the layout file " + file.string());
  out << layout_to_yaml(layout);
  if (!out) throw Error("cannot write the layout file " + file.string());
}

}  // namespace gopla::geometry
