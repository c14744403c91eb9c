#pragma once
/// \file variable_info.hpp
/// Names, bounds and scales of a plant's states, controls and parameters.
#include <limits>
#include <string>
#include <vector>

namespace dynopt {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// A closed interval [lower, upper]; infinite ends allowed. Units are those of the variable.
struct Bounds {
  double lower = -kInf;
  double upper = kInf;
  bool isFixed() const { return lower == upper; }
  bool isFinite() const { return lower > -kInf && upper < kInf; }
  bool contains(double v) const { return v >= lower && v <= upper; }
  /// Intersection; empty results are the caller's to detect (lower > upper).
  Bounds intersect(const Bounds& o) const {
    return {lower > o.lower ? lower : o.lower, upper < o.upper ? upper : o.upper};
  }
};

/// One named variable of a plant (state, control or parameter).
/// `bounds` hold over the whole motion; `initial` and `final` further restrict the first and
/// last grid values (states and controls only). `scale` is the typical magnitude used when the
/// bounds are not finite (variables are scaled by (upper - lower) when they are).
struct VariableInfo {
  std::string name;
  std::string unit;  ///< SI unit, documentation only ("m", "rad/s", "-")
  Bounds bounds;
  Bounds initial;
  Bounds final;
  double scale = 1.0;
  double guess = std::numeric_limits<double>::quiet_NaN();  ///< NaN = bound midpoint (or 0)
};

}  // namespace dynopt
