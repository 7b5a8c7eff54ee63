// Printed surfaces for the renderer: the graphics of packaging (cereal boxes,
// cartons, tins, book covers) as a procedural pattern over an object's
// surface, so that generated scenes show what real printed objects show a
// camera: patches of several saturated colours, dark and light lines of
// lettering, over the object's base colour. The pattern is a function of the
// point in the object's own frame, so it moves with the object and the same
// seed prints the same object in every view.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace gopla::geometry {

struct SurfacePrint {
  std::uint64_t seed = 0;  // the pattern: palette, patch size, coverage, lettering
};

// What a seed prints, drawn once per instance (the renderer keeps it).
struct PrintPattern {
  Eigen::Vector3f palette[4];  // 0..255
  int colours = 2;             // palette entries in use
  float patch = 0.03f;         // m: side of the printed patches
  float coverage = 0.5f;       // share of patches printed (the rest keep the base colour)
  float lettering = 0.3f;      // share of patches that carry lines of lettering
  float line = 0.006f;         // m: period of the lettering's lines
  Eigen::Vector3f offset = Eigen::Vector3f::Zero();  // of the patch grid (m)
  std::uint64_t cells = 0;                           // seed of the per-patch draws

  [[nodiscard]] static PrintPattern from(const SurfacePrint& print);
  // The printed colour at `p` (object frame, metres) over `base` (0..255).
  [[nodiscard]] Eigen::Vector3f colour_at(const Eigen::Vector3f& p, const Eigen::Vector3f& base) const;
};

}  // namespace gopla::geometry
