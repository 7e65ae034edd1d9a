// The checks the planner's parameter structs run in validate(): each throws
// std::invalid_argument naming its owner and field, e.g. "navigator: goal_radius must be
// positive, got -1.000000".
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace hip_planner {

// A finite value > 0.
inline void requirePositive(const char* owner, const char* name, double value) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(owner) + ": " + name + " must be positive, got " +
                                std::to_string(value));
  }
}

// A finite value >= 0.
inline void requireNonNegative(const char* owner, const char* name, double value) {
  if (!(value >= 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(owner) + ": " + name + " must be >= 0, got " +
                                std::to_string(value));
  }
}

}  // namespace hip_planner
