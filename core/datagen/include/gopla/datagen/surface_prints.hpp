// Printed surfaces in generated scenes: each object of a layout is printed
// (LayoutObject::print, geometry/surface_print.hpp) with its category's
// `printed` share (data/categories.yaml), so that cereal boxes, cartons and
// tins carry graphics as real ones do and mugs mostly stay plain. A
// category the table does not know stays plain.
#pragma once

#include <cstdint>

#include "gopla/geometry/categories.hpp"
#include "gopla/geometry/layout.hpp"

namespace gopla::datagen {

// Draws each object's print from `seed` and its id alone, so that an
// object's print does not depend on the other objects of the layout.
// Objects already printed keep their print.
void print_surfaces(geometry::Layout& layout, const geometry::CategoryTable& table, std::uint64_t seed);

}  // namespace gopla::datagen
