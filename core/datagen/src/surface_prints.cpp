#include "gopla/datagen/surface_prints.hpp"

#include "gopla/datagen/rng.hpp"

namespace gopla::datagen {

void print_surfaces(geometry::Layout& layout, const geometry::CategoryTable& table, std::uint64_t seed) {
  for (geometry::LayoutObject& o : layout.objects) {
    if (o.print) continue;
    const geometry::Category* category = table.find(o.category);
    if (category == nullptr) continue;
    Rng rng(Rng::derive(seed, static_cast<std::uint64_t>(o.id)));
    if (rng.bernoulli(category->printed)) o.print = rng.next();
  }
}

}  // namespace gopla::datagen
