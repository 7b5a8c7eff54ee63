#include "scene/cloud_pcl2.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

#include <pcl/PCLPointField.h>

#include "gopla/kernel/error.hpp"

namespace gopla::geometry::detail {
namespace {

using Field = pcl::PCLPointField;

std::size_t type_size(std::uint8_t datatype) {
  switch (datatype) {
    case Field::INT8:
    case Field::UINT8:
      return 1;
    case Field::INT16:
    case Field::UINT16:
      return 2;
    case Field::INT32:
    case Field::UINT32:
    case Field::FLOAT32:
      return 4;
    case Field::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

template <typename T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

double value_at(const std::uint8_t* p, std::uint8_t datatype) {
  switch (datatype) {
    case Field::INT8:
      return load<std::int8_t>(p);
    case Field::UINT8:
      return load<std::uint8_t>(p);
    case Field::INT16:
      return load<std::int16_t>(p);
    case Field::UINT16:
      return load<std::uint16_t>(p);
    case Field::INT32:
      return load<std::int32_t>(p);
    case Field::UINT32:
      return load<std::uint32_t>(p);
    case Field::FLOAT32:
      return load<float>(p);
    case Field::FLOAT64:
      return load<double>(p);
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

Field make_field(const std::string& name, std::uint32_t offset, std::uint8_t datatype) {
  Field f;
  f.name = name;
  f.offset = offset;
  f.datatype = datatype;
  f.count = 1;
  return f;
}

}  // namespace

pcl::PCLPointCloud2 to_pcl2(const PointCloud& cloud) {
  pcl::PCLPointCloud2 out;
  std::uint32_t offset = 0;
  for (const char* axis : {"x", "y", "z"}) {
    out.fields.push_back(make_field(axis, offset, Field::FLOAT32));
    offset += 4;
  }
  const bool rgb = cloud.has_rgb(), instance = cloud.has_instance();
  if (rgb) {
    out.fields.push_back(make_field("rgb", offset, Field::FLOAT32));
    offset += 4;
  }
  if (instance) {
    if (cloud.instance.minCoeff() < 0)
      throw InputError("point cloud: a negative instance id cannot be written as a label");
    out.fields.push_back(make_field("label", offset, Field::UINT32));
    offset += 4;
  }
  for (const auto& [name, values] : cloud.fields) {
    const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!plain || name == "x" || name == "y" || name == "z" || name == "rgb" || name == "rgba" ||
        name == "label") {
      throw InputError("point cloud: field name '" + name +
                       "' cannot be written (letters, digits, '_' and '-' only; not x y z rgb rgba label)");
    }
    out.fields.push_back(make_field(name, offset, Field::FLOAT32));
    offset += 4;
  }
  const auto n = static_cast<std::size_t>(cloud.size());
  out.width = static_cast<std::uint32_t>(n);
  out.height = 1;
  out.point_step = offset;
  out.row_step = offset * out.width;
  out.is_dense = cloud.xyz.allFinite();
  out.data.resize(n * offset);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* p = &out.data[i * offset];
    const auto ei = static_cast<Eigen::Index>(i);
    std::memcpy(p, cloud.xyz.col(ei).data(), 12);
    p += 12;
    if (rgb) {
      const std::uint32_t packed = (0xFFU << 24) | (std::uint32_t{cloud.rgb(0, ei)} << 16) |
                                   (std::uint32_t{cloud.rgb(1, ei)} << 8) | std::uint32_t{cloud.rgb(2, ei)};
      std::memcpy(p, &packed, 4);
      p += 4;
    }
    if (instance) {
      const auto label = static_cast<std::uint32_t>(cloud.instance(ei));
      std::memcpy(p, &label, 4);
      p += 4;
    }
    for (const auto& [name, values] : cloud.fields) {
      std::memcpy(p, &values(ei), 4);
      p += 4;
    }
  }
  return out;
}

PointCloud from_pcl2(const pcl::PCLPointCloud2& cloud, const std::string& file, bool keep_invalid) {
  const Field* axes[3] = {nullptr, nullptr, nullptr};
  const Field* colour = nullptr;
  const Field* label = nullptr;
  std::vector<const Field*> scalars;
  for (const auto& f : cloud.fields) {
    if (type_size(f.datatype) == 0 || f.offset + type_size(f.datatype) > cloud.point_step) {
      throw InputError(file + ": field '" + f.name + "' has an unknown type or lies outside the point");
    }
    if (f.name == "x")
      axes[0] = &f;
    else if (f.name == "y")
      axes[1] = &f;
    else if (f.name == "z")
      axes[2] = &f;
    else if ((f.name == "rgb" || f.name == "rgba") && type_size(f.datatype) == 4)
      colour = &f;
    else if (f.name == "label")
      label = &f;
    else if (!f.name.empty() && f.name != "_")
      scalars.push_back(&f);  // "_" is PCL's padding
  }
  for (int a = 0; a < 3; ++a) {
    if (axes[a] == nullptr)
      throw InputError(file + ": the cloud has no '" + std::string(1, "xyz"[a]) + "' field");
  }
  const std::size_t total = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (cloud.data.size() < total * cloud.point_step) throw InputError(file + ": the point data is truncated");

  const auto row_step = cloud.row_step != 0 ? cloud.row_step : cloud.point_step * cloud.width;
  auto point = [&](std::size_t i) {
    return &cloud.data[(i / cloud.width) * row_step + (i % cloud.width) * cloud.point_step];
  };
  std::vector<std::size_t> kept;
  kept.reserve(total);
  for (std::size_t i = 0; i < total; ++i) {
    const std::uint8_t* p = point(i);
    const bool finite = std::isfinite(value_at(p + axes[0]->offset, axes[0]->datatype)) &&
                        std::isfinite(value_at(p + axes[1]->offset, axes[1]->datatype)) &&
                        std::isfinite(value_at(p + axes[2]->offset, axes[2]->datatype));
    if (finite || keep_invalid) kept.push_back(i);
  }
  const auto n = static_cast<Eigen::Index>(kept.size());
  PointCloud out;
  out.xyz.resize(3, n);
  if (colour) out.rgb.resize(3, n);
  if (label) out.instance.resize(n);
  std::vector<Eigen::VectorXf> values(scalars.size(), Eigen::VectorXf(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::uint8_t* p = point(kept[static_cast<std::size_t>(k)]);
    for (int a = 0; a < 3; ++a)
      out.xyz(a, k) = static_cast<float>(value_at(p + axes[a]->offset, axes[a]->datatype));
    if (colour) {
      const auto packed = load<std::uint32_t>(p + colour->offset);
      out.rgb.col(k) << static_cast<std::uint8_t>(packed >> 16), static_cast<std::uint8_t>(packed >> 8),
          static_cast<std::uint8_t>(packed);
    }
    if (label) {
      // An instance id is an int; a float or uint32 label may be anything.
      const double id = value_at(p + label->offset, label->datatype);
      if (!(id >= std::numeric_limits<int>::min() && id <= std::numeric_limits<int>::max()) ||
          id != std::floor(id)) {
        throw InputError(file + ": label " + std::to_string(id) + " of point " +
                         std::to_string(kept[static_cast<std::size_t>(k)]) +
                         " is not a whole number an int holds");
      }
      out.instance(k) = static_cast<int>(id);
    }
    for (std::size_t s = 0; s < scalars.size(); ++s) {
      values[s](k) = static_cast<float>(value_at(p + scalars[s]->offset, scalars[s]->datatype));
    }
  }
  for (std::size_t s = 0; s < scalars.size(); ++s)
    out.fields.emplace_back(scalars[s]->name, std::move(values[s]));
  return out;
}

}  // namespace gopla::geometry::detail
