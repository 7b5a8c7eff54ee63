// Frames held in memory (Request::frame): the same pose as the scene's files,
// no file read, and a frame that does not hold together refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "e2e_support.hpp"
#include "gopla/geometry/scene_io.hpp"
#include "gopla/kernel/error.hpp"
#include "input_error.hpp"

namespace gopla_testing {
namespace {

const char* kDesk = R"(
support: { size: [1.0, 0.8] }
objects:
  - { id: 2, class: box, position: [0.0, 0.05], size: [0.12, 0.12, 0.10], colour: red }
  - { id: 3, class: bowl, position: [0.3, -0.1] }
)";

const RenderedScene& desk() {
  static const RenderedScene scene = render_scene("in-memory", kDesk);
  return scene;
}

// The desk's frame as a robot would hold it: read once, then only memory.
std::shared_ptr<const gopla::Frame> desk_frame(int* support = nullptr) {
  const gopla::Scene scene = gopla::geometry::read_scene(desk().dir);
  if (support != nullptr) *support = scene.support_instance;
  return std::make_shared<const gopla::Frame>(scene.frame);
}

gopla::Request request_for(std::shared_ptr<const gopla::Frame> frame, int support) {
  gopla::Request request;
  request.frame = std::move(frame);
  request.support_instance = support;
  request.object = "mug";
  request.instruction = "put the mug to the right of the red box";
  return request;
}

TEST(InMemory, AFrameGivesThePoseItsFilesGive) {
  int support = 0;
  auto frame = desk_frame(&support);  // before request_for reads `support`
  gopla::Request request = request_for(frame, support);
  request.scene = "robot/front_camera";  // a name only: no such file
  const gopla::PlaceResult from_memory = offline_placer().place(request);
  const gopla::PlaceResult from_files = place(desk().dir, "mug", request.instruction);
  ASSERT_TRUE(from_memory.placed()) << from_memory.status_text() << ": " << from_memory.note;
  ASSERT_TRUE(from_files.placed());
  EXPECT_TRUE(from_memory.pose().T_camera_object.isApprox(from_files.pose().T_camera_object, 1e-9))
      << "memory\n"
      << from_memory.pose().T_camera_object << "\nfiles\n"
      << from_files.pose().T_camera_object;
  EXPECT_EQ(from_memory.plans->items.at(0).anchor_id, 2);
  const nlohmann::json j = from_memory.to_json();
  EXPECT_EQ(j["request"]["frame"], "in memory");
  EXPECT_EQ(j["request"]["scene"], "robot/front_camera");
}

TEST(InMemory, AFrameWithoutLabelsIsSegmentedByTheClustersPipeline) {
  auto frame = std::make_shared<gopla::Frame>(*desk_frame());
  frame->instances = {};
  frame->classes.clear();
  gopla::PlacerOptions options;
  options.plugin_paths = {GOPLA_PLUGIN_DIR};
  gopla::Placer clusters(fs::path(GOPLA_SOURCE_DIR) / "pipelines/gopla-offline-clusters.yaml", options);
  gopla::Request request = request_for(frame, 0);
  request.instruction = "put the mug to the right of the bowl";
  const gopla::PlaceResult r = clusters.place(request);
  ASSERT_NE(r.detections, nullptr);
  EXPECT_GE(r.detections->items.size(), 2u);
}

TEST(InMemory, AFrameThatDoesNotHoldTogetherIsRefusedByName) {
  int support = 0;
  const gopla::Frame good = *desk_frame(&support);
  auto refused = [&](const std::function<void(gopla::Frame&)>& spoil, int support_id = 0) {
    auto frame = std::make_shared<gopla::Frame>(good);
    spoil(*frame);
    return input_error([&] { (void)offline_placer().place(request_for(frame, support_id)); });
  };
  EXPECT_NE(refused([](gopla::Frame& f) { f.camera.fx = 0; }).find("'camera.fx' must be positive"),
            std::string::npos);
  EXPECT_NE(refused([](gopla::Frame& f) {
              f.camera.fy = std::numeric_limits<double>::quiet_NaN();
            }).find("'camera.fy' must be a finite number"),
            std::string::npos);
  EXPECT_NE(refused([](gopla::Frame& f) {
              f.depth = gopla::DepthImage(10, 10, 1, 500);
            }).find("the in-memory frame: the depth image is 10x10, the camera"),
            std::string::npos);
  EXPECT_NE(refused([](gopla::Frame& f) {
              std::fill(f.depth.data.begin(), f.depth.data.end(), 0);
            }).find("no valid depth"),
            std::string::npos);
  EXPECT_NE(refused([](gopla::Frame& f) { f.rgb.channels = 4; }).find("the colour image has 4 channels"),
            std::string::npos);
  EXPECT_NE(refused([](gopla::Frame& f) {
              f.classes[99] = "ghost";
            }).find("class 'ghost' names instance 99, which has no pixel"),
            std::string::npos);
  EXPECT_NE(refused([](gopla::Frame&) {}, 77).find("the support is instance 77"), std::string::npos);
  EXPECT_NE(refused([](gopla::Frame& f) {
              f.instances = {};
            }).find("names " + std::to_string(good.classes.size()) + " classes but has no instance image"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              gopla::Request none;
              none.object = "mug";
              none.instruction = "put the mug left of the box";
              (void)offline_placer().place(none);
            }).find("names no scene"),
            std::string::npos);
}

}  // namespace
}  // namespace gopla_testing
