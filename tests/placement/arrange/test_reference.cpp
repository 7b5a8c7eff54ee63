// Reference-scene goals (translator `reference`): a demonstration layout
// rendered without one object, with the whole layout as the reference; the
// object goes back near where it was and its original relations hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "arrange_support.hpp"
#include "gopla/datagen/labels.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla_testing {
namespace {

const fs::path kSource(GOPLA_SOURCE_DIR);

struct Removed {
  RenderedScene scene;  // without the object; its folder holds layout.yaml, the full layout
  gopla::geometry::LayoutObject object;
  gopla::geometry::Layout full;
};

// `demo` without object `id`, rendered into a folder that also holds the full
// layout (and, with `as_sample`, a sample.json naming the object, as a generated sample does).
Removed remove_and_render(const std::string& demo, int id, bool as_sample) {
  Removed r;
  r.full = gopla::geometry::read_layout(kSource / "data/demos" / (demo + ".yaml"));
  gopla::geometry::Layout without = r.full;
  const auto it = std::find_if(without.objects.begin(), without.objects.end(),
                               [&](const gopla::geometry::LayoutObject& o) { return o.id == id; });
  r.object = *it;
  without.objects.erase(it);
  const fs::path dir = test_dir(demo + "-without-" + std::to_string(id));
  r.scene = render_to(without, dir);
  gopla::geometry::write_layout(r.full, dir / "layout.yaml");
  if (as_sample) std::ofstream(dir / "sample.json") << R"({"object": {"id": )" << id << "}}";
  return r;
}

gopla::PlaceResult place_from_reference(const Removed& r, const fs::path& reference) {
  gopla::Placer placer =
      offline_placer({"translate.plugin=reference", "translate.scene=" + reference.string()});
  gopla::Request request;
  request.scene = r.scene.dir;
  request.object = r.object.category;
  return placer.place(request);
}

void expect_back_in_place(const Removed& r, const gopla::PlaceResult& result) {
  ASSERT_TRUE(result.placed()) << result.status_text() << ": " << result.note;
  ASSERT_NE(result.plans, nullptr);
  EXPECT_EQ(result.plans->translator, "reference");
  EXPECT_FALSE(result.plans->items.empty());
  const Eigen::Isometry3d T_world_object =
      r.scene.rendered.T_world_camera * Eigen::Isometry3d(result.pose().T_camera_object);
  const Eigen::Vector2d placed = T_world_object.translation().head<2>();
  EXPECT_LE((placed - r.object.position).norm(), 0.10) << "placed at " << placed.transpose();
  // The demonstrations' cameras look along +y: the table frame is the viewer's.
  for (const gopla::Plan& p : gopla::datagen::consistent_plans(r.full, r.object.id)) {
    if (p.relation == gopla::Relation::On) continue;
    const auto anchor =
        std::find_if(r.full.objects.begin(), r.full.objects.end(),
                     [&](const gopla::geometry::LayoutObject& o) { return o.id == p.anchor_id; });
    EXPECT_LE(direction_error_degrees(anchor->position, placed, p.relation), 45.0)
        << to_string(p.relation) << " of " << p.anchor_class << " #" << p.anchor_id;
  }
}

TEST(Reference, TheGlassGoesBackBehindTheKnifeFromASampleFolder) {
  const Removed r = remove_and_render("dining-for-one", 7, /*as_sample=*/true);
  expect_back_in_place(r, place_from_reference(r, r.scene.dir));
}

TEST(Reference, TheForkGoesBackLeftOfThePlateFromALayoutFile) {
  const Removed r = remove_and_render("dining-for-one", 4, /*as_sample=*/false);
  expect_back_in_place(r, place_from_reference(r, r.scene.dir / "layout.yaml"));
}

TEST(Reference, OfTwoCanistersTheMissingOneIsCopied) {
  const Removed r = remove_and_render("dining-for-one", 10, /*as_sample=*/false);
  const gopla::PlaceResult result = place_from_reference(r, r.scene.dir);
  ASSERT_NE(result.plans, nullptr);
  EXPECT_NE(result.plans->rationale.find("canister #10"), std::string::npos) << result.plans->rationale;
  expect_back_in_place(r, result);
}

TEST(Reference, AReferenceWithoutTheObjectIsBadInput) {
  const Removed r = remove_and_render("dining-for-one", 4, /*as_sample=*/false);
  gopla::Placer placer =
      offline_placer({"translate.plugin=reference", "translate.scene=" + r.scene.dir.string()});
  gopla::Request request;
  request.scene = r.scene.dir;
  request.object = "mug";
  try {
    (void)placer.place(request);
    ADD_FAILURE() << "no error";
  } catch (const gopla::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the reference has no mug"), std::string::npos) << e.what();
  }
  EXPECT_THROW(offline_placer({"translate.plugin=reference", "translate.scene=no/such/reference"}),
               gopla::InputError);
}

}  // namespace
}  // namespace gopla_testing
