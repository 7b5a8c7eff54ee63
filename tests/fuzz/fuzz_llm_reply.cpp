// libFuzzer target: arbitrary bytes as a language model's reply, read by the
// openai translator against a fixed scene of three detections. Reading never
// throws: whatever the reply, it gives valid plans or a non-empty error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "reply.hpp"

namespace {

const gopla::Detections& scene() {
  static const gopla::Detections detections = [] {
    gopla::Detections d;
    const char* names[] = {"mug", "bowl", "book"};
    for (int i = 0; i < 3; ++i) {
      gopla::Detection det;
      det.id = i + 1;
      det.class_name = names[i];
      d.items.push_back(det);
    }
    return d;
  }();
  return detections;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gopla_fuzz::self_test_trap(data, size);
  const std::string_view reply(reinterpret_cast<const char*>(data), size);
  const gopla::plugins::openai::ReplyCheck check = gopla::plugins::openai::read_reply(reply, scene(), 4);
  if (check.ok()) {
    if (check.plans.items.empty() || check.plans.items.size() > 4) __builtin_trap();
    for (const auto& plan : check.plans.items) {
      if (plan.anchor_id < 1 || plan.anchor_id > 3) __builtin_trap();
    }
  }
  (void)gopla::plugins::openai::first_json_object(reply);
  return 0;
}
