#include "place_report.hpp"
#include "text_drawing.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "frame_image.hpp"
#include "gopla/geometry/cloud_io.hpp"
#include "gopla/geometry/mesh_sampling.hpp"
#include "gopla/geometry/sampling.hpp"
#include "gopla/kernel/error.hpp"
#include "gopla/placement/object_source.hpp"
#include "gopla/placement/placement_geometry.hpp"
#include "gopla/types/relation.hpp"
#include "gopla/types/scene.hpp"
#include "output_files.hpp"

namespace gopla::app {

namespace {

const Scene& scene_in(const PlaceResult& result) {
  if (result.detections == nullptr || result.detections->scene == nullptr) {
    throw InputError(
        "the result holds no RGB-D scene to draw on (the pipeline stopped before detection, or its "
        "detector reads none)");
  }
  return *result.detections->scene;
}

// Support-frame point -> pixel; false when behind the camera.
bool project(const Scene& scene, const Eigen::Vector3d& p_support, cv::Point& px) {
  const Eigen::Vector3d q = scene.support.T_camera_support * p_support;
  if (q.z() <= 1e-3) return false;
  const Eigen::Vector2d uv = scene.frame.camera.project(q);
  px = cv::Point(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
  return true;
}

cv::Vec3b heat(double value) {
  cv::Mat v(1, 1, CV_8UC1, cv::Scalar(static_cast<int>(std::clamp(value, 0.0, 1.0) * 255)));
  cv::Mat c;
  cv::applyColorMap(v, c, cv::COLORMAP_JET);
  return c.at<cv::Vec3b>(0, 0);
}

void label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour,
           double scale = 0.45) {
  draw_text(img, text, at, scale, colour, /*boxed=*/true);
}

// The corners of an object box (footprint size x, y; height h) at a pose.
std::array<Eigen::Vector3d, 8> box_corners(const Pose2& pose, double z, const Eigen::Vector3f& size) {
  std::array<Eigen::Vector3d, 8> out;
  const Eigen::Isometry3d T = placement::support_T_object(pose, z);
  for (int k = 0; k < 8; ++k) {
    out[static_cast<std::size_t>(k)] =
        T * Eigen::Vector3d(((k & 1) ? 0.5 : -0.5) * size.x(), ((k & 2) ? 0.5 : -0.5) * size.y(),
                            (k & 4) ? static_cast<double>(size.z()) : 0.0);
  }
  return out;
}

void draw_box(cv::Mat& img, const Scene& scene, const std::array<Eigen::Vector3d, 8>& corners,
              const cv::Scalar& colour, int thickness, bool footprint_only) {
  static constexpr std::array<std::array<int, 2>, 12> kEdges{
      {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7}, {7, 6}, {6, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};
  for (std::size_t e = 0; e < (footprint_only ? 4 : kEdges.size()); ++e) {
    cv::Point a, b;
    if (project(scene, corners[static_cast<std::size_t>(kEdges[e][0])], a) &&
        project(scene, corners[static_cast<std::size_t>(kEdges[e][1])], b)) {
      cv::line(img, a, b, colour, thickness, cv::LINE_AA);
    }
  }
}

// "left of", "behind", "on": how a plan reads in a sentence.
std::string relation_phrase(Relation r) {
  if (r == Relation::Behind || r == Relation::On) return std::string(to_string(r));
  return std::string(to_string(r)) + " of";
}

std::string fixed(double v, int digits = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

void write_placement_image(const PlaceResult& result, const std::filesystem::path& file,
                           const std::vector<std::string>& footer) {
  const Scene& scene = scene_in(result);
  cv::Mat img = frame_image_bgr(scene.frame);
  // Affordance heat map, blended over the image.
  if (result.affordance != nullptr && result.affordance->composed.size() == result.affordance->size()) {
    cv::Mat overlay = img.clone();
    const AffordanceField& field = *result.affordance;
    for (Eigen::Index i = 0; i < field.size(); ++i) {
      cv::Point px;
      if (field.composed(i) < 0.05 || !project(scene, field.points.col(i), px)) continue;
      const cv::Vec3b c = heat(field.composed(i));
      cv::circle(overlay, px, 4, cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    }
    cv::addWeighted(overlay, 0.65, img, 0.35, 0, img);
    for (Eigen::Index k = 0; k < field.centers.cols(); ++k) {
      cv::Point px;
      if (project(scene, field.centers.col(k), px)) {
        cv::drawMarker(img, px, cv::Scalar(255, 0, 255), cv::MARKER_CROSS, 14, 2);
      }
    }
  }
  if (result.detections != nullptr) {
    for (const Detection& d : result.detections->items) {
      if (d.box.width <= 0) continue;
      cv::rectangle(img, cv::Rect(d.box.x, d.box.y, d.box.width, d.box.height), cv::Scalar(255, 200, 0), 1);
      label(img, std::to_string(d.id) + " " + d.class_name, cv::Point(d.box.x + 2, d.box.y + 12),
            cv::Scalar(255, 230, 120), 0.4);
    }
  }
  const Eigen::Vector3f size = placement::object_model_for(result.request)->size();
  if (result.placement != nullptr) {
    const Placement& p = *result.placement;
    for (std::size_t i = 0; i < p.candidates.size(); ++i) {
      if (p.chosen && static_cast<int>(i) == p.chosen->candidate) continue;
      draw_box(img, scene, box_corners(p.candidates[i].pose, 0, size), cv::Scalar(0, 140, 255), 1, true);
    }
    if (p.chosen) {
      draw_box(img, scene, box_corners(p.chosen->pose, p.chosen->z, size), cv::Scalar(0, 255, 0), 2, false);
    }
  }
  // Text: the instruction, the plans, the outcome.
  int y = 18;
  label(img, "\"" + result.request.instruction + "\"", cv::Point(6, y), cv::Scalar(255, 255, 255), 0.5);
  if (result.plans != nullptr) {
    for (const Plan& plan : result.plans->items) {
      y += 18;
      label(img,
            "plan: " + relation_phrase(plan.relation) + " " + std::to_string(plan.anchor_id) + " " +
                plan.anchor_class,
            cv::Point(6, y), cv::Scalar(200, 255, 200));
    }
  }
  y += 20;
  if (result.placed()) {
    const ChosenPose& c = result.pose();
    label(img,
          "placed: x " + fixed(c.pose.x) + " y " + fixed(c.pose.y) + " yaw " + fixed(c.pose.yaw) +
              " (support frame)",
          cv::Point(6, y), cv::Scalar(0, 255, 0), 0.5);
  } else {
    label(img, "not placed: " + result.reason, cv::Point(6, y), cv::Scalar(0, 0, 255), 0.5);
  }
  int bottom = img.rows - 8 - 18 * static_cast<int>(footer.size() > 0 ? footer.size() - 1 : 0);
  for (const std::string& line : footer) {
    label(img, line, cv::Point(6, bottom), cv::Scalar(80, 220, 255), 0.5);
    bottom += 18;
  }
  if (!cv::imwrite(file.string(), img)) throw Error(file.string() + ": cannot write the image");
}

void write_placement_cloud(const PlaceResult& result, const std::filesystem::path& file) {
  const Scene& scene = scene_in(result);
  const PointCloud sparse = geometry::voxel_downsample(scene.cloud, 0.004f);
  std::vector<Eigen::Vector3f> xyz;
  std::vector<std::array<std::uint8_t, 3>> rgb;
  std::vector<float> affordance, part;
  for (Eigen::Index i = 0; i < sparse.size(); ++i) {
    xyz.push_back(sparse.xyz.col(i));
    rgb.push_back(sparse.has_rgb()
                      ? std::array<std::uint8_t, 3>{sparse.rgb(0, i), sparse.rgb(1, i), sparse.rgb(2, i)}
                      : std::array<std::uint8_t, 3>{160, 160, 160});
    affordance.push_back(0);
    part.push_back(0);
  }
  if (result.affordance != nullptr && result.affordance->composed.size() == result.affordance->size()) {
    const AffordanceField& field = *result.affordance;
    for (Eigen::Index i = 0; i < field.size(); ++i) {
      xyz.push_back((scene.support.T_camera_support * field.points.col(i)).cast<float>());
      const cv::Vec3b c = heat(field.composed(i));  // BGR
      rgb.push_back({c[2], c[1], c[0]});
      affordance.push_back(static_cast<float>(field.composed(i)));
      part.push_back(1);
    }
  }
  if (result.placed()) {
    const ChosenPose& c = result.pose();
    const auto model = placement::object_model_for(result.request);
    // T_CO is the pose of the mesh file's frame: the file's own mesh is drawn at it.
    const Eigen::Matrix3Xf surface = geometry::sample_surface(model->file_mesh(), 4096, 1).points;
    const Eigen::Isometry3d T(c.T_camera_object);
    for (Eigen::Index k = 0; k < surface.cols(); ++k) {
      xyz.push_back((T * surface.col(k).cast<double>()).cast<float>());
      rgb.push_back({40, 230, 40});
      affordance.push_back(0);
      part.push_back(2);
    }
  }
  PointCloud out;
  const auto n = static_cast<Eigen::Index>(xyz.size());
  out.xyz.resize(3, n);
  out.rgb.resize(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    out.xyz.col(i) = xyz[static_cast<std::size_t>(i)];
    for (int c = 0; c < 3; ++c) out.rgb(c, i) = rgb[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)];
  }
  out.set_field("affordance", Eigen::Map<Eigen::VectorXf>(affordance.data(), n));
  out.set_field("part", Eigen::Map<Eigen::VectorXf>(part.data(), n));
  geometry::write_point_cloud(out, file);
}

void write_placement_outputs(const PlaceResult& result, const std::string& json_file,
                             const std::string& image_file, const std::string& cloud_file) {
  // Bytes of the user's text that are not UTF-8 (an instruction, a path) become U+FFFD, not a lost result.
  const std::string text =
      result.to_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  if (json_file.empty()) {
    std::cout << text;
  } else {
    write_text_atomically(json_file, text);
  }
  if (!image_file.empty())
    write_atomically(image_file, [&](const std::filesystem::path& t) { write_placement_image(result, t); });
  if (!cloud_file.empty())
    write_atomically(cloud_file, [&](const std::filesystem::path& t) { write_placement_cloud(result, t); });
}

void print_placement_summary(const PlaceResult& result) {
  std::cerr << std::fixed << std::setprecision(1) << "pipeline " << result.run.pipeline << ": "
            << result.run.total_milliseconds << " ms (";
  for (std::size_t i = 0; i < result.run.timings.size(); ++i) {
    const auto& t = result.run.timings[i];
    std::cerr << (i ? ", " : "") << t.id << " " << t.milliseconds;
  }
  std::cerr << ")\n";
  if (result.plans != nullptr) {
    for (const Plan& p : result.plans->items) {
      std::cerr << "plan: " << relation_phrase(p.relation) << " " << p.anchor_id << " " << p.anchor_class
                << "\n";
    }
    // What the translator met on the way (an LLM's retries, a repaired reply, a fallback and why).
    for (const std::string& note : result.plans->notes) std::cerr << "note: " << note << "\n";
  }
  if (result.placed()) {
    const ChosenPose& c = result.pose();
    std::cerr << std::setprecision(3) << "placed: x=" << c.pose.x << " y=" << c.pose.y
              << " yaw=" << c.pose.yaw << " z=" << c.z
              << " (footprint centre, support frame, m/rad), candidate " << c.candidate << "\n";
    const Eigen::Isometry3d T(c.T_camera_object);
    const Eigen::Quaterniond q(T.rotation());
    const Eigen::Vector3d t = T.translation();
    std::cerr << std::setprecision(4) << "T_CO: position " << t.x() << " " << t.y() << " " << t.z()
              << ", quaternion (x y z w) " << q.x() << " " << q.y() << " " << q.z() << " " << q.w()
              << " (the mesh file's frame in the camera frame)\n";
  } else {
    std::cerr << "not placed: " << result.reason << (result.note.empty() ? "" : ": " + result.note) << "\n";
  }
}

}  // namespace gopla::app
