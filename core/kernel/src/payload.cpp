#include "gopla/kernel/payload.hpp"

#include <nlohmann/json.hpp>

namespace gopla {

void Payload::to_json(nlohmann::json& out) const {
  if (!data_ || to_json_ == nullptr) {
    out = nullptr;
    return;
  }
  to_json_(data_.get(), out);
}

void Payload::throw_type_mismatch(std::string_view wanted) const {
  throw Error("payload type mismatch: expected " + std::string(wanted) + ", got " +
              (data_ ? std::string(type_) : std::string("nothing")));
}

}  // namespace gopla
