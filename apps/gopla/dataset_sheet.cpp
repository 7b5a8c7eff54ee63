// The sample sheet: a 3 x 2 grid of 640 x 480 panels under a header, and the
// instructions across the bottom. Everything in the support frame is drawn
// with the sample's own transforms (T_CO and T_support_object of sample.json),
// not a re-fitted plane, so the picture shows exactly what the labels say.
#include "dataset_sheet.hpp"
#include "plan_text.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dataset_drawing.hpp"
#include "gopla/datagen/labels.hpp"
#include "gopla/geometry/cloud_io.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "output_files.hpp"

namespace gopla::app {

namespace {

namespace fs = std::filesystem;
using sheet::draw_text;

constexpr int kPanelWidth = 640, kPanelHeight = 480;
constexpr int kTitleHeight = 32, kHeaderHeight = 48;
constexpr int kInstructionsHeight = kSheetHeight - kHeaderHeight - 2 * (kTitleHeight + kPanelHeight);
const cv::Scalar kBackground(32, 28, 24);
const cv::Scalar kGroundTruth(255, 0, 255);  // magenta: the object to place
constexpr int kAffordanceMap = cv::COLORMAP_JET;
constexpr int kDepthMap = cv::COLORMAP_TURBO;

const cv::Size kPanel(kPanelWidth, kPanelHeight);
constexpr double kDegreesPerRadian = 57.29577951308232;

std::string file_of(const DatasetSample& s) {
  return (s.dir / "sample.json").string();
}

// What the sheet shows of a sample, read and checked once.
struct SampleView {
  Scene scene;        // the rendered frame (no plane fit: the sample's own support frame is used)
  PointCloud points;  // points.pcd, support frame
  PointCloud object;  // object.pcd, object frame (may be empty)
  Eigen::Isometry3d T_CO, T_support_object, T_camera_support;
  Eigen::Vector3d pose_support;  // x, y, yaw
  Eigen::Vector3d target_support;
  Eigen::VectorXf affordance;  // per scene point, the one the sheet colours by
  std::string affordance_name;
  datagen::Sample labels;  // sample.json, typed
};

SampleView read_view(const DatasetSample& s, const SheetOptions& options) {
  SampleView v;
  geometry::SceneReadOptions read;
  read.fit_support = false;
  v.scene = geometry::read_scene(s.dir, read);
  v.points = geometry::read_point_cloud(s.dir / "points.pcd");
  if (fs::exists(s.dir / "object.pcd")) v.object = geometry::read_point_cloud(s.dir / "object.pcd");
  v.labels = datagen::sample_from_json(s.sample, file_of(s));
  v.T_CO = v.labels.T_CO;
  v.T_support_object = v.labels.T_support_object;
  // T_support_object = inverse(T_camera_support) * T_CO (labels.hpp), hence:
  v.T_camera_support = v.T_CO * v.T_support_object.inverse();
  v.pose_support = v.labels.pose_support;
  v.target_support = v.labels.target_support;

  const std::string pcd = (s.dir / "points.pcd").string();
  const auto plan_count = v.labels.plans.size();
  if (options.plan && *options.plan >= plan_count)
    throw InputError(fmt::format("{}: --plan {}: the sample has {} plans (0..{})", file_of(s), *options.plan,
                                 plan_count, plan_count == 0 ? 0 : plan_count - 1));
  for (std::size_t k = 0; k < plan_count; ++k) {
    if (options.plan && k != *options.plan) continue;
    const Eigen::VectorXf* field = v.points.field("affordance_" + std::to_string(k));
    if (field == nullptr)
      throw InputError(
          fmt::format("{}: no field affordance_{} (sample.json has {} plans)", pcd, k, plan_count));
    v.affordance = v.affordance.size() == 0 ? *field : v.affordance.cwiseMax(*field);
  }
  v.affordance_name = options.plan ? fmt::format("plan P{}", *options.plan)
                                   : fmt::format("max of {} plan{}", plan_count, plan_count == 1 ? "" : "s");
  if (v.affordance.size() == 0) v.affordance = Eigen::VectorXf::Zero(v.points.size());
  return v;
}

std::string class_of(const Scene& scene, int id) {
  const auto it = scene.frame.classes.find(id);
  return it == scene.frame.classes.end() ? fmt::format("#{}", id) : it->second;
}

cv::Mat rgb_image(const Scene& scene) {
  const RgbImage& rgb = scene.frame.rgb;
  if (rgb.empty()) return {};
  cv::Mat view(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data.data()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// --- panels ---------------------------------------------------------------

cv::Mat rgb_panel(const SampleView& v) {
  cv::Mat rgb = rgb_image(v.scene);
  if (rgb.empty()) {
    cv::Mat empty(kPanel, CV_8UC3, kBackground);
    draw_text(empty, "no rgb.png in this sample", {20, kPanelHeight / 2});
    return empty;
  }
  return sheet::fit_into(rgb, kPanel, kBackground);
}

cv::Mat depth_panel(const SampleView& v, std::string& title) {
  const DepthImage& depth = v.scene.frame.depth;
  const double unit = v.scene.frame.camera.depth_scale;
  std::vector<std::uint16_t> valid;
  for (const std::uint16_t d : depth.data)
    if (d != 0) valid.push_back(d);
  cv::Mat canvas(kPanel, CV_8UC3, kBackground);
  if (valid.empty()) {
    draw_text(canvas, "no valid depth", {20, kPanelHeight / 2});
    title = "depth";
    return canvas;
  }
  // 1st..99th percentile: a few far or near outliers (noise, the floor) do not flatten the rest.
  auto at = [&](double q) {
    const auto k = static_cast<std::size_t>(q * static_cast<double>(valid.size() - 1));
    std::nth_element(valid.begin(), valid.begin() + static_cast<std::ptrdiff_t>(k), valid.end());
    return valid[k] * unit;
  };
  const double lo = at(0.01), hi = std::max(at(0.99), lo + 1e-3);
  cv::Mat metres;
  cv::Mat(depth.height, depth.width, CV_16UC1, const_cast<std::uint16_t*>(depth.data.data()))
      .convertTo(metres, CV_64F, unit);
  cv::Mat scaled, image;
  metres.convertTo(scaled, CV_8U, 255.0 / (hi - lo), -lo * 255.0 / (hi - lo));  // saturates outside [lo, hi]
  cv::applyColorMap(scaled, image, kDepthMap);
  image.setTo(cv::Scalar(0, 0, 0), cv::Mat(depth.height, depth.width, CV_16UC1,
                                           const_cast<std::uint16_t*>(depth.data.data())) == 0);
  constexpr int kBar = 96;  // room for the scale
  sheet::fit_into(image, {kPanelWidth - kBar, kPanelHeight}, kBackground)
      .copyTo(canvas(cv::Rect(0, 0, kPanelWidth - kBar, kPanelHeight)));
  sheet::draw_colour_bar(canvas, cv::Rect(kPanelWidth - kBar + 14, 48, 60, kPanelHeight - 96), lo, hi,
                         kDepthMap, 6, "depth (m)");
  draw_text(canvas, "black: no depth", {kPanelWidth - kBar - 4, kPanelHeight - 14}, 0.4,
            cv::Scalar(230, 230, 230), false);
  title = fmt::format("depth, {:.2f} - {:.2f} m (1st - 99th percentile)", lo, hi);
  return canvas;
}

cv::Mat instances_panel(const SampleView& v) {
  const InstanceImage& ids = v.scene.frame.instances;
  if (ids.empty()) {
    cv::Mat empty(kPanel, CV_8UC3, kBackground);
    draw_text(empty, "no instances.png in this sample", {20, kPanelHeight / 2});
    return empty;
  }
  cv::Mat image(ids.height, ids.width, CV_8UC3, cv::Scalar(0, 0, 0));
  struct Moments {
    double x = 0, y = 0;
    long n = 0;
  };
  std::map<int, Moments> moments;
  std::map<int, cv::Vec3b> colours;
  for (int y = 0; y < ids.height; ++y)
    for (int x = 0; x < ids.width; ++x) {
      const int id = ids.at(x, y);
      if (id == 0) continue;
      auto it = colours.find(id);
      if (it == colours.end()) {
        const cv::Scalar c =
            id == v.scene.support_instance ? cv::Scalar(110, 110, 110) : sheet::instance_colour(id);
        it = colours
                 .emplace(id, cv::Vec3b(static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                                        static_cast<std::uint8_t>(c[2])))
                 .first;
      }
      image.at<cv::Vec3b>(y, x) = it->second;
      Moments& m = moments[id];
      m.x += x;
      m.y += y;
      ++m.n;
    }
  cv::Mat panel = sheet::fit_into(image, kPanel, kBackground);
  const double scale =
      std::min(static_cast<double>(kPanelWidth) / ids.width, static_cast<double>(kPanelHeight) / ids.height);
  const cv::Point offset((kPanelWidth - static_cast<int>(std::lround(ids.width * scale))) / 2,
                         (kPanelHeight - static_cast<int>(std::lround(ids.height * scale))) / 2);
  for (const auto& [id, m] : moments) {
    // The support's label at its centroid would sit under the objects; a corner is clearer.
    if (id == v.scene.support_instance) {
      draw_text(panel, fmt::format("support: {} #{}", class_of(v.scene, id), id), {8, kPanelHeight - 12});
      continue;
    }
    const cv::Point centre(offset.x + static_cast<int>(std::lround(m.x / m.n * scale)),
                           offset.y + static_cast<int>(std::lround(m.y / m.n * scale)));
    sheet::draw_text_centred(panel, fmt::format("{} #{}", class_of(v.scene, id), id), centre, 0.45);
  }
  return panel;
}

// Indices of the points in ascending affordance: the highest are drawn last, on top.
std::vector<Eigen::Index> by_affordance(const Eigen::VectorXf& affordance) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(affordance.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return affordance[a] < affordance[b]; });
  return order;
}

// The object's footprint on the support: the convex hull of its points, support frame.
std::vector<cv::Point2d> object_footprint(const SampleView& v) {
  std::vector<cv::Point2f> xy;
  for (Eigen::Index i = 0; i < v.object.size(); ++i) {
    const Eigen::Vector3d p = v.T_support_object * v.object.xyz.col(i).cast<double>();
    xy.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  std::vector<cv::Point2d> hull;
  if (xy.size() < 3) return hull;
  std::vector<cv::Point2f> h;
  cv::convexHull(xy, h);
  for (const auto& p : h) hull.emplace_back(p.x, p.y);
  return hull;
}

cv::Mat top_down_panel(const SampleView& v) {
  cv::Mat canvas(kPanel, CV_8UC3, kBackground);
  const std::vector<cv::Point2d> footprint = object_footprint(v);
  double x0 = v.pose_support.x(), x1 = x0, y0 = v.pose_support.y(), y1 = y0;
  for (Eigen::Index i = 0; i < v.points.size(); ++i) {
    x0 = std::min(x0, static_cast<double>(v.points.xyz(0, i)));
    x1 = std::max(x1, static_cast<double>(v.points.xyz(0, i)));
    y0 = std::min(y0, static_cast<double>(v.points.xyz(1, i)));
    y1 = std::max(y1, static_cast<double>(v.points.xyz(1, i)));
  }
  for (const auto& p : footprint) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const double pad = 0.03;
  x0 -= pad;
  x1 += pad;
  y0 -= pad;
  y1 += pad;
  // Plot area: room for tick labels on the left and below, the colour bar on the right.
  const cv::Rect area(58, 30, kPanelWidth - 58 - 100, kPanelHeight - 30 - 56);
  const double scale =
      std::min(area.width / (x1 - x0), area.height / (y1 - y0));  // pixels per metre, equal axes
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  auto to_pixel = [&](double x, double y) {
    return cv::Point(
        static_cast<int>(std::lround(area.x + area.width / 2.0 + (x - cx) * scale)),
        static_cast<int>(std::lround(area.y + area.height / 2.0 - (y - cy) * scale)));  // y away = up
  };
  // Grid every 10 cm, or 20 / 50 cm when the labels would crowd (under 40 pixels apart).
  double step = 0.1;
  for (const double wider : {0.2, 0.5})
    if (step * scale < 40) step = wider;
  const double gx0 = cx - area.width / 2.0 / scale, gx1 = cx + area.width / 2.0 / scale;
  const double gy0 = cy - area.height / 2.0 / scale, gy1 = cy + area.height / 2.0 / scale;
  for (double x = std::ceil(gx0 / step) * step; x <= gx1; x += step) {
    const int px = to_pixel(x, 0).x;
    cv::line(canvas, {px, area.y}, {px, area.y + area.height}, cv::Scalar(70, 64, 58), 1);
    const std::string label = fmt::format("{:.1f}", std::abs(x) < 1e-9 ? 0.0 : x);
    draw_text(canvas, label, {px - sheet::text_width(label, 0.42) / 2, area.y + area.height + 18}, 0.42,
              cv::Scalar(220, 220, 220), false);
  }
  for (double y = std::ceil(gy0 / step) * step; y <= gy1; y += step) {
    const int py = to_pixel(0, y).y;
    cv::line(canvas, {area.x, py}, {area.x + area.width, py}, cv::Scalar(70, 64, 58), 1);
    const std::string label = fmt::format("{:.1f}", std::abs(y) < 1e-9 ? 0.0 : y);
    draw_text(canvas, label, {area.x - 8 - sheet::text_width(label, 0.42), py + 5}, 0.42,
              cv::Scalar(220, 220, 220), false);
  }
  cv::rectangle(canvas, area, cv::Scalar(120, 120, 120), 1);
  draw_text(canvas, "x (m), to the right", {area.x + area.width / 2 - 70, kPanelHeight - 10}, 0.45,
            cv::Scalar(230, 230, 230), false);
  draw_text(canvas, "y (m), away", {4, 18}, 0.45, cv::Scalar(230, 230, 230), false);

  // Points: objects ringed in their colour of the instances panel, so they stand out from the support.
  const int support = v.scene.support_instance;
  const bool labelled = v.points.has_instance();
  for (const Eigen::Index i : by_affordance(v.affordance)) {
    const cv::Point p = to_pixel(v.points.xyz(0, i), v.points.xyz(1, i));
    cv::circle(canvas, p, 3, sheet::map_colour(v.affordance[i], 0, 1, kAffordanceMap), cv::FILLED,
               cv::LINE_AA);
    if (labelled && v.points.instance[i] != support && v.points.instance[i] != 0)
      cv::circle(canvas, p, 4, sheet::instance_colour(v.points.instance[i]), 1, cv::LINE_AA);
  }
  // Object names at the centroid of their points.
  if (labelled) {
    std::map<int, Eigen::Vector3d> sums;  // x, y, n
    for (Eigen::Index i = 0; i < v.points.size(); ++i) {
      const int id = v.points.instance[i];
      if (id == support || id == 0) continue;
      sums.try_emplace(id, Eigen::Vector3d::Zero()).first->second +=
          Eigen::Vector3d(v.points.xyz(0, i), v.points.xyz(1, i), 1.0);
    }
    for (const auto& [id, s] : sums)
      sheet::draw_text_centred(canvas, class_of(v.scene, id),
                               to_pixel(s.x() / s.z(), s.y() / s.z()) + cv::Point(0, -12), 0.4);
  }
  // Ground truth: footprint, origin, heading.
  if (!footprint.empty()) {
    std::vector<cv::Point> outline;
    for (const auto& p : footprint) outline.push_back(to_pixel(p.x, p.y));
    cv::polylines(canvas, outline, true, kGroundTruth, 2, cv::LINE_AA);
  }
  const cv::Point gt = to_pixel(v.pose_support.x(), v.pose_support.y());
  const double yaw = v.pose_support.z();
  cv::drawMarker(canvas, gt, kGroundTruth, cv::MARKER_CROSS, 16, 2, cv::LINE_AA);
  cv::arrowedLine(
      canvas, gt,
      to_pixel(v.pose_support.x() + 0.08 * std::cos(yaw), v.pose_support.y() + 0.08 * std::sin(yaw)),
      kGroundTruth, 2, cv::LINE_AA, 0, 0.3);
  draw_text(canvas,
            fmt::format("GT x {:.3f}  y {:.3f} m  yaw {:.1f} deg", v.pose_support.x(), v.pose_support.y(),
                        yaw * kDegreesPerRadian),
            {150, 18}, 0.45, kGroundTruth, false);
  sheet::draw_colour_bar(canvas, cv::Rect(kPanelWidth - 78, 48, 60, kPanelHeight - 120), 0, 1, kAffordanceMap,
                         6, "affordance", "{:.1f}");
  return canvas;
}

cv::Mat projected_panel(const SampleView& v, Sheet& sheet_out) {
  cv::Mat rgb = rgb_image(v.scene);
  const CameraIntrinsics& K = v.scene.frame.camera;
  if (rgb.empty()) rgb = cv::Mat(K.height, K.width, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat image;
  rgb.convertTo(image, -1, 0.45, 0);  // dimmed: the points carry the colour
  const InstanceImage& ids = v.scene.frame.instances;
  auto project = [&](const Eigen::Vector3d& p_camera, cv::Point& px) {
    if (p_camera.z() <= 1e-6) return false;
    const Eigen::Vector2d uv = K.project(p_camera);
    px = cv::Point(static_cast<int>(std::floor(uv.x())), static_cast<int>(std::floor(uv.y())));
    return px.x >= 0 && px.y >= 0 && px.x < image.cols && px.y < image.rows;
  };
  for (const Eigen::Index i : by_affordance(v.affordance)) {
    cv::Point px;
    if (!project(v.T_camera_support * v.points.xyz.col(i).cast<double>(), px)) continue;
    const bool object = v.points.has_instance() && v.points.instance[i] != 0 &&
                        v.points.instance[i] != v.scene.support_instance;
    const bool own = v.points.has_instance() && !ids.empty() && px.x < ids.width && px.y < ids.height &&
                     ids.at(px.x, px.y) == v.points.instance[i];
    ++sheet_out.projected;
    sheet_out.on_own_instance += own ? 1 : 0;
    sheet_out.object_projected += object ? 1 : 0;
    sheet_out.object_on_own_instance += object && own ? 1 : 0;
    cv::circle(image, px, 2, sheet::map_colour(v.affordance[i], 0, 1, kAffordanceMap), cv::FILLED,
               cv::LINE_AA);
  }
  // The object to place, where the ground truth puts it (it is not in the rendering).
  for (Eigen::Index i = 0; i < v.object.size(); ++i) {
    cv::Point px;
    if (project(v.T_CO * v.object.xyz.col(i).cast<double>(), px))
      cv::circle(image, px, 1, kGroundTruth, cv::FILLED);
  }
  cv::Point gt;
  if (project(v.T_camera_support * v.target_support, gt))
    cv::drawMarker(image, gt, kGroundTruth, cv::MARKER_CROSS, 18, 2, cv::LINE_AA);
  cv::Mat panel = sheet::fit_into(image, kPanel, kBackground);
  draw_text(panel, "magenta: the object to place at its ground-truth pose", {8, kPanelHeight - 12}, 0.45,
            cv::Scalar(255, 160, 255));
  return panel;
}

// Lines of text into a panel, wrapped; returns false when some did not fit.
struct TextWriter {
  cv::Mat& image;
  int x, width, bottom;
  int y;
  double scale = sheet::kTextScale;
  bool full = false;

  void line(const std::string& text, const cv::Scalar& colour = cv::Scalar(235, 235, 235), int indent = 0) {
    for (const std::string& l : sheet::wrap_text(text, width - indent, scale)) {
      if (full) return;
      if (y + sheet::line_height(scale) > bottom) {
        draw_text(image, "...", {x + indent, y}, scale, colour, false);
        full = true;
        return;
      }
      draw_text(image, l, {x + indent, y}, scale, colour, false);
      y += sheet::line_height(scale);
    }
  }
  void gap() { y += sheet::line_height(scale) / 2; }
};

cv::Mat text_panel(const DatasetSample& s, const SampleView& v) {
  cv::Mat canvas(kPanel, CV_8UC3, kBackground);
  TextWriter w{canvas, 14, kPanelWidth - 28, kPanelHeight - 6, 26};
  const datagen::Sample& labels = v.labels;
  const cv::Scalar heading(255, 220, 150);
  w.line(fmt::format("object to place: {} #{}", labels.object_category, labels.object_id),
         cv::Scalar(255, 160, 255));
  w.line(fmt::format("size {:.3f} x {:.3f} x {:.3f} m   model {}", labels.object_size.x(),
                     labels.object_size.y(), labels.object_size.z(),
                     labels.object_model.empty() ? "?" : labels.object_model),
         cv::Scalar(235, 235, 235), 16);
  w.line(fmt::format("ground truth (support frame): x {:.3f} m, y {:.3f} m, yaw {:.1f} deg",
                     v.pose_support.x(), v.pose_support.y(), v.pose_support.z() * kDegreesPerRadian),
         cv::Scalar(235, 235, 235), 16);
  w.line(fmt::format("source {}   attempt {}   seed {}", s.sample.value("source", std::string("?")),
                     s.sample.value("attempt", 0), s.sample.value("job_seed", nlohmann::json()).dump()),
         cv::Scalar(235, 235, 235), 16);
  if (s.sample.contains("refinement") && s.sample["refinement"].is_object()) {
    const nlohmann::json& r = s.sample["refinement"];
    auto count = [&](const char* key) { return r.contains(key) && r[key].is_array() ? r[key].size() : 0; };
    w.line(fmt::format("refinement: {} colliding before, {} after the passes, {} moved, {} dropped",
                       count("colliding_before"), count("colliding_after_passes"), count("moved"),
                       count("dropped")),
           cv::Scalar(235, 235, 235), 16);
  } else {
    w.line("refinement: no refiner", cv::Scalar(235, 235, 235), 16);
  }
  w.gap();
  w.line(fmt::format("plans ({}): every relation the ground truth satisfies", labels.plans.size()), heading);
  for (std::size_t k = 0; k < labels.plans.size(); ++k)
    w.line(fmt::format("P{}  {}", k, plan_text(labels.plans[k])), cv::Scalar(235, 235, 235), 16);
  w.gap();
  w.line(fmt::format("plan subsets ({}): the structured-plan inputs", labels.subsets.size()), heading);
  for (std::size_t k = 0; k < labels.subsets.size(); ++k) {
    std::string items;
    for (const Plan& p : labels.subsets[k].plans) items += (items.empty() ? "" : " + ") + plan_text(p);
    w.line(fmt::format("S{}  {}", k, items), cv::Scalar(235, 235, 235), 16);
  }
  return canvas;
}

cv::Mat instructions_band(const SampleView& v) {
  cv::Mat canvas(kInstructionsHeight - kTitleHeight, kSheetWidth, CV_8UC3, kBackground);
  TextWriter w{canvas, 14, kSheetWidth - 28, canvas.rows - 4, 28, 0.6};
  const std::vector<datagen::Instruction>& instructions = v.labels.instructions;
  if (instructions.empty()) w.line("no instructions in this sample");
  for (const datagen::Instruction& in : instructions)
    w.line(fmt::format("S{} ({}):  \"{}\"", in.subset, in.form.empty() ? "?" : in.form, in.text));
  return sheet::titled(canvas, fmt::format("instructions ({}), by plan subset", instructions.size()),
                       kTitleHeight);
}

}  // namespace

Sheet draw_sample_sheet(const DatasetSample& s, const SheetOptions& options) {
  const SampleView v = read_view(s, options);
  Sheet out;
  out.image = cv::Mat(kSheetHeight, kSheetWidth, CV_8UC3, kBackground);

  cv::Mat header = out.image(cv::Rect(0, 0, kSheetWidth, kHeaderHeight));
  header.setTo(cv::Scalar(70, 58, 46));
  draw_text(
      header,
      fmt::format("sample {} of {}   pipeline {}   source {}", s.index,
                  s.dir.parent_path().parent_path().filename().string(),
                  s.sample.value("pipeline", std::string("?")), s.sample.value("source", std::string("?"))),
      {12, 32}, 0.8, cv::Scalar(255, 255, 255), false, 2);

  std::string depth_title;
  cv::Mat depth = depth_panel(v, depth_title);
  cv::Mat projected = projected_panel(v, out);
  const std::string projected_title =
      out.projected > 0 ? fmt::format("scene points on RGB ({:.0f}% on their own instance)",
                                      100.0 * out.on_own_instance / static_cast<double>(out.projected))
                        : std::string("scene points on RGB (none in view)");
  const std::vector<std::pair<cv::Mat, std::string>> panels = {
      {rgb_panel(v), "RGB"},
      {depth, depth_title},
      {instances_panel(v), "instances (instances.png, objects.yaml)"},
      {top_down_panel(v),
       fmt::format("{} points from above: affordance ({})", v.points.size(), v.affordance_name)},
      {projected, projected_title},
      {text_panel(s, v), "object, plans, subsets"},
  };
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const int col = static_cast<int>(k % 3), row = static_cast<int>(k / 3);
    const cv::Mat panel = sheet::titled(panels[k].first, panels[k].second, kTitleHeight);
    panel.copyTo(out.image(cv::Rect(col * kPanelWidth, kHeaderHeight + row * (kTitleHeight + kPanelHeight),
                                    kPanelWidth, kTitleHeight + kPanelHeight)));
  }
  // Thin separators between the panels.
  for (int col = 1; col < 3; ++col)
    cv::line(out.image, {col * kPanelWidth, kHeaderHeight},
             {col * kPanelWidth, kSheetHeight - kInstructionsHeight}, cv::Scalar(90, 90, 90), 1);
  instructions_band(v).copyTo(
      out.image(cv::Rect(0, kSheetHeight - kInstructionsHeight, kSheetWidth, kInstructionsHeight)));
  return out;
}

void write_sheet(const Sheet& sheet, const fs::path& file) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  bool written = false;
  try {
    write_atomically(
        file, [&](const fs::path& temporary) { written = cv::imwrite(temporary.string(), sheet.image); });
  } catch (const cv::Exception& e) {
    throw InputError(file.string() + ": cannot write the sheet: " + e.what());
  }
  if (!written) throw Error(file.string() + ": cannot write the sheet (OpenCV imwrite failed)");
}

}  // namespace gopla::app
