// Typed, type-erased data passed between stages. Types are identified by a
// registered name ("gopla.Detections"), never by typeid addresses, so a value
// made in one shared library is recognised in another.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json_fwd.hpp>

#include "gopla/kernel/error.hpp"

namespace gopla {

// Specialise (with GOPLA_PAYLOAD_TYPE) for every type that travels between stages.
template <typename T>
struct PayloadTraits;  // { static constexpr std::string_view name; static void to_json(...); }

#define GOPLA_PAYLOAD_TYPE(Type, Name)                                                                 \
  template <>                                                                                          \
  struct PayloadTraits<Type> {                                                                         \
    static constexpr std::string_view name = Name;                                                     \
    static void to_json(const Type& value, nlohmann::json& out) { gopla_payload_to_json(value, out); } \
  }

class Payload {
 public:
  Payload() = default;

  template <typename T>
  static Payload make(T value) {
    Payload p;
    p.type_ = PayloadTraits<T>::name;
    p.data_ = std::make_shared<const T>(std::move(value));
    p.to_json_ = [](const void* v, nlohmann::json& out) {
      PayloadTraits<T>::to_json(*static_cast<const T*>(v), out);
    };
    return p;
  }

  [[nodiscard]] bool empty() const { return !data_; }
  [[nodiscard]] std::string_view type() const { return type_; }

  template <typename T>
  [[nodiscard]] bool holds() const {
    return data_ && type_ == PayloadTraits<T>::name;
  }

  // The value, or an Error naming both types when it holds something else.
  template <typename T>
  [[nodiscard]] const T& get() const {
    if (!holds<T>()) throw_type_mismatch(PayloadTraits<T>::name);
    return *static_cast<const T*>(data_.get());
  }

  void to_json(nlohmann::json& out) const;

  // Keeps the library whose code made this value loaded while the value lives
  // (its deleter and virtual tables live there). Set by the executor. The first
  // owner stays: a stage that forwards another library's value is not its maker.
  void keep_alive(std::shared_ptr<const void> owner) {
    if (!owner_) owner_ = std::move(owner);
  }

 private:
  [[noreturn]] void throw_type_mismatch(std::string_view wanted) const;

  // owner_ is declared first so that it is destroyed after data_.
  std::shared_ptr<const void> owner_;
  std::string_view type_;  // points at a PayloadTraits<T>::name literal
  std::shared_ptr<const void> data_;
  void (*to_json_)(const void*, nlohmann::json&) = nullptr;
};

}  // namespace gopla
