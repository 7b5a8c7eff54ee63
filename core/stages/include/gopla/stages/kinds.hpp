// The stage kinds of the placement hierarchy and the payload types on their ports.
#pragma once

#include "gopla/kernel/descriptor.hpp"

namespace gopla::kinds {

inline constexpr const char* kDetector = "detector";
inline constexpr const char* kTranslator = "translator";
inline constexpr const char* kMapper = "mapper";
inline constexpr const char* kPlanner = "planner";
inline constexpr const char* kCost = kCostKind;  // the one kind the kernel itself knows

}  // namespace gopla::kinds
