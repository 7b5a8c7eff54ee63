// Placing an object from a program of your own, through gopla::Placer.
//
//   place_example PIPELINE SCENE OBJECT INSTRUCTION
//
// PIPELINE: e.g. pipelines/gopla-offline.yaml; SCENE: a scene directory or an
// organized PCD file; OBJECT: a mesh file or a category ("mug").
// Exit status: 0 placed, 3 no feasible placement, 2 bad input, 1 failure.
#include <iostream>

#include "gopla/kernel/error.hpp"
#include "gopla/place/placer.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: place_example PIPELINE SCENE OBJECT INSTRUCTION\n";
    return 2;
  }
  try {
    // Load the plugins and the pipeline once; place() may then be called for
    // every new frame or instruction.
    gopla::PlacerOptions options;
    options.plugin_paths = {GOPLA_INSTALLED_PLUGIN_DIR};
    gopla::Placer placer(argv[1], options);

    gopla::Request request;
    request.scene = argv[2];
    request.object = argv[3];
    request.instruction = argv[4];
    const gopla::PlaceResult result = placer.place(request);

    if (!result.placed()) {
      std::cout << "not placed: " << result.reason << ": " << result.note << "\n";
      return 3;
    }
    const gopla::ChosenPose& pose = result.pose();
    std::cout << "placed: x=" << pose.pose.x << " y=" << pose.pose.y << " yaw=" << pose.pose.yaw
              << " (support frame)\nT_CO =\n"
              << pose.T_camera_object << "\n";
    for (const gopla::Plan& plan : result.plans->items) {
      std::cout << "plan: " << gopla::to_string(plan.relation) << " of " << plan.anchor_id << " "
                << plan.anchor_class << "\n";
    }
    std::cout << "took " << result.run.total_milliseconds << " ms\n";
    return 0;
  } catch (const gopla::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
