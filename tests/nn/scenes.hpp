// Small synthetic scenes for the nn tests: a table of points with a box on it.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "gopla/nn/affordance_model.hpp"
#include "gopla/nn/pose_diffusion.hpp"

namespace gopla::nn::testing {

// A 0.8 m square table (side × side points) with a 0.1 m box at (0.1, 0.1).
inline Eigen::Matrix3Xf table_with_box(int side = 16) {
  Eigen::Matrix3Xf p(3, side * side + 64);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      p.col(i * side + j) << -0.4F + 0.8F * static_cast<float>(i) / static_cast<float>(side - 1),
          -0.4F + 0.8F * static_cast<float>(j) / static_cast<float>(side - 1), 0.0F;
  for (int k = 0; k < 64; ++k)
    p.col(side * side + k) << 0.05F + 0.1F * static_cast<float>(k % 8) / 7.0F,
        0.05F + 0.1F * static_cast<float>(k / 8) / 7.0F, 0.1F;
  return p;
}

inline AnchorQuery box_anchor(Relation relation = Relation::Left) {
  AnchorQuery a;
  a.center = {0.1F, 0.1F, 0.05F};
  a.size = {0.1F, 0.1F, 0.1F};
  a.category = "box";
  a.relation = relation;
  return a;
}

// The label shape around `target` (DESIGN §7).
inline Eigen::VectorXf label_around(const Eigen::Matrix3Xf& points, const Eigen::Vector3f& target) {
  Eigen::VectorXf v(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double d = (points.col(i) - target).norm() * 1000;
    v(i) = static_cast<float>(1 - std::min(std::pow(d, 0.95), 200.0) / 200.0);
  }
  return v;
}

// `count` points spread through a cube of edge `side` resting on z = 0 (a
// fixed pattern: the same points on every call).
inline Eigen::Matrix3Xf cube_points(float side, int count) {
  Eigen::Matrix3Xf p(3, count);
  for (int i = 0; i < count; ++i) {
    const auto f = static_cast<float>(i);
    p.col(i) << std::sin(f * 12.9898F), std::sin(f * 78.233F + 1), std::sin(f * 37.719F + 2);
  }
  p *= side / 2;
  p.row(2).array() += side / 2;
  return p;
}

inline AffordanceModelConfig small_mapper_config() {
  AffordanceModelConfig c = AffordanceModelConfig::standard();
  c.points = 320;
  c.centers1 = 64;
  c.centers2 = 16;
  c.neighbours = 8;
  c.width = 16;
  c.latents = 4;
  c.heads = 2;
  c.relation_dim = 8;
  return c;
}

// The small mapper conditioned on the raw instruction (V1).
inline AffordanceModelConfig small_instruction_config() {
  AffordanceModelConfig c = small_mapper_config();
  c.condition = "instruction";
  c.vocabulary = 64;
  c.max_words = 12;
  c.word_dim = 8;
  return c;
}

inline PoseDiffusionConfig small_planner_config() {
  PoseDiffusionConfig c;
  c.object_points = 128;
  c.object_centers = 16;
  c.object_neighbours = 8;
  c.affordance_points = 16;
  c.scene_neighbours = 8;
  c.width = 64;
  c.blocks = 2;
  c.steps = 50;
  return c;
}

}  // namespace gopla::nn::testing
