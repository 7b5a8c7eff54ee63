#include "recognition.hpp"

#include <algorithm>
#include <exception>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "gopla/geometry/footprint.hpp"
#include "gopla/geometry/object_descriptor.hpp"
#include "gopla/kernel/error.hpp"
#ifdef GOPLA_WITH_RECOGNISER
#include "gopla/nn/recogniser.hpp"
#endif

namespace gopla::plugins::euclidean_clusters {

#ifdef GOPLA_WITH_RECOGNISER
struct SegmentRecogniser::Model {
  std::vector<nn::CategoryRecogniser> nets;  // the first, then the ensemble's

  // The members' probabilities averaged per category, best first.
  [[nodiscard]] std::vector<CategoryScore> recognise(const std::vector<float>& descriptor) const {
    std::vector<CategoryScore> sum = nets.front().recognise(descriptor);
    if (nets.size() == 1) return sum;
    std::map<std::string, double> total;
    for (const CategoryScore& g : sum) total[g.category] = g.score;
    for (std::size_t m = 1; m < nets.size(); ++m)
      for (const CategoryScore& g : nets[m].recognise(descriptor)) total[g.category] += g.score;
    for (CategoryScore& g : sum) g.score = total[g.category] / static_cast<double>(nets.size());
    std::stable_sort(sum.begin(), sum.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
    return sum;
  }
};

SegmentRecogniser::SegmentRecogniser(const RecognitionOptions& options)
    : options_(options), model_(std::make_unique<Model>()) {
  model_->nets.push_back(nn::CategoryRecogniser::load(options.checkpoint));
  const std::vector<std::string>& categories = model_->nets.front().config().categories;
  for (const std::filesystem::path& member : options.ensemble) {
    model_->nets.push_back(nn::CategoryRecogniser::load(member));
    if (model_->nets.back().config().categories != categories)
      throw InputError("euclidean_clusters: the ensemble's " + member.string() +
                       " names other categories than " + options.checkpoint.string() +
                       " (members must be trained on the same categories)");
  }
}
#else
struct SegmentRecogniser::Model {};

SegmentRecogniser::SegmentRecogniser(const RecognitionOptions& options) : options_(options) {
  throw InputError(
      "euclidean_clusters: the recogniser " + options.checkpoint.string() +
      " needs a build with libtorch (this one has none); leave `recogniser` out for unnamed segments");
}
#endif

SegmentRecogniser::~SegmentRecogniser() = default;

void SegmentRecogniser::name(Detections& detections) const {
#ifdef GOPLA_WITH_RECOGNISER
  if (!detections.scene) return;
  const Scene& scene = *detections.scene;
  const std::map<int, Eigen::Matrix3Xd> members = geometry::instance_points(scene);
  const std::map<int, geometry::RgbPoints> colours = geometry::instance_colours(scene);
  // The descriptors, the costly part (PCL normals), on two threads: a frame
  // has 30-50 segments. Each thread writes only its own entries.
  std::vector<std::vector<float>> descriptors(detections.items.size());
  auto describe = [&](std::size_t first) {
    for (std::size_t k = first; k < detections.items.size(); k += 2)
      descriptors[k] = geometry::instance_descriptor(members, colours, detections.items[k].id);
  };
  std::exception_ptr failure;
  std::thread second([&] {
    try {
      describe(1);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  try {
    describe(0);
  } catch (...) {
    second.join();
    throw;
  }
  second.join();
  if (failure) std::rethrow_exception(failure);
  for (std::size_t k = 0; k < detections.items.size(); ++k) {
    if (descriptors[k].empty()) continue;
    Detection& d = detections.items[k];
    std::vector<CategoryScore> guesses = model_->recognise(descriptors[k]);
    // A recogniser trained on a detector's segments also scores "no whole
    // object" (a fragment, a merge): that is no guess, and when likeliest the
    // segment stays unnamed.
    const bool no_object = !guesses.empty() && guesses.front().category == nn::kNoObjectCategory;
    std::erase_if(guesses, [](const CategoryScore& g) { return g.category == nn::kNoObjectCategory; });
    guesses.resize(std::min<std::size_t>(guesses.size(), static_cast<std::size_t>(options_.top_k)));
    if (d.class_name == "object") {
      const bool confident = !no_object && !guesses.empty() && guesses.front().score >= options_.min_score;
      d.class_name = confident ? guesses.front().category : "object";
      d.score = guesses.empty() ? 0.0 : guesses.front().score;
    }
    d.guesses = std::move(guesses);
  }
#else
  (void)detections;
#endif
}

}  // namespace gopla::plugins::euclidean_clusters
