#pragma once
/// \file scaling.hpp
/// Variable scaling and default guesses shared by the transcriptions (collocation, shooting).
///
/// A physical value v (SI units of the variable) is represented in the NLP by the scaled
/// variable z with \f$v = s\,z + o\f$. Finite bounds [l, u] with u > l give s = u - l and
/// o = (u + l)/2, so the box maps to [-1/2, 1/2] (Moco-style); a fixed variable (l = u) keeps the
/// fallback scale with o = l; otherwise s = the variable's typical magnitude and o = 0.
///
/// These are the helpers that `collocation.cpp` has in its anonymous namespace, with identical
/// signatures and behaviour, so that both transcriptions scale a problem the same way.
#include <algorithm>
#include <cmath>

#include "engine/core/variable_info.hpp"

namespace dynopt {

/// Scale s and offset o (v = s z + o) from bounds b; `fallback` is the variable's typical
/// magnitude, used when the bounds are not a finite, non-empty interval.
inline void scaleFromBounds(const Bounds& b, double fallback, double& scale, double& offset) {
  if (b.isFinite() && b.upper > b.lower) {
    scale = b.upper - b.lower;
    offset = 0.5 * (b.upper + b.lower);
  } else if (b.isFixed()) {
    scale = std::max(fallback, 1e-12);
    offset = b.lower;
  } else {
    scale = fallback;
    offset = 0.0;
  }
}

/// Default guess of v at normalised time tau in [0, 1]: the explicit guess when given, else the
/// linear blend of the midpoints of the initial and final bounds (each intersected with the
/// whole-motion bounds; a half-open interval contributes its finite end, an open one 0).
inline double midpointGuess(const VariableInfo& v, double tau) {
  if (!std::isnan(v.guess)) return v.guess;
  const Bounds b0 = v.bounds.intersect(v.initial);
  const Bounds b1 = v.bounds.intersect(v.final);
  auto mid = [](const Bounds& b) {
    if (b.isFinite()) return 0.5 * (b.lower + b.upper);
    if (b.lower > -kInf) return b.lower;
    if (b.upper < kInf) return b.upper;
    return 0.0;
  };
  return (1.0 - tau) * mid(b0) + tau * mid(b1);
}

}  // namespace dynopt
