#include "gopla/evaluation/bench_case.hpp"

#include <filesystem>

namespace gopla::evaluation {

Request BenchCase::request() const {
  Request r;
  r.scene = scene;
  r.objects = objects;
  r.instruction = instruction;
  r.object = object;
  if (model != nullptr) {
    // A mesh file is named as a user would name it (its path), else the category; the model rides along.
    r.object = std::filesystem::is_regular_file(model->source) ? model->source : model->category;
    r.object_model = model;
  }
  return r;
}

}  // namespace gopla::evaluation
