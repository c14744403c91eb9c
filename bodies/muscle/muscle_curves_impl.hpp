#pragma once
/// \file muscle_curves_impl.hpp
/// Template bodies of muscle_curves.hpp; included only by muscle_kernels.cpp (and by other
/// _impl headers of this folder).
#include <cmath>

#include "bodies/muscle/muscle_curves.hpp"
#include "bodies/muscle/smooth_math.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {

template <class T>
T activeForceLengthMultiplier(const T& l) {
  using std::exp;
  using C = DeGroote2016Coefficients;
  T f = T(0.0);
  for (int i = 0; i < 3; ++i) {
    const T num = l - C::b[i][1];
    const T den = C::b[i][2] + C::b[i][3] * l;
    f += C::b[i][0] * exp(-0.5 * num * num / (den * den));
  }
  return f;
}

template <class T>
T passiveForceLengthMultiplier(const T& l) {
  using std::exp;
  using C = DeGroote2016Coefficients;
  static const double inv_denom = 1.0 / (std::exp(C::kpe) - 1.0);
  constexpr double k = C::kpe / C::e0;
  return T((exp(k * (l - 1.0)) - 1.0) * inv_denom);
}

template <class T>
T PassiveForceLengthCurve::force(const T& l) const {
  using std::exp;
  using C = DeGroote2016Coefficients;
  static const double inv_denom = 1.0 / (std::exp(C::kpe) - 1.0);
  return T(scale * ((exp(k_ * (l - 1.0)) - 1.0) * inv_denom));
}

template <class T>
T forceVelocityMultiplier(const T& v) {
  using C = DeGroote2016Coefficients;
  return T(C::d1 * smoothAsinh(T(C::d2 * v + C::d3)) + C::d4);
}

template <class T>
T forceVelocityMultiplierDerivative(const T& v) {
  using std::sqrt;
  using C = DeGroote2016Coefficients;
  const T x = C::d2 * v + C::d3;
  return T(C::d1 * C::d2 / sqrt(x * x + 1.0));
}

template <class T>
T forceVelocityMultiplierInverse(const T& f) {
  using std::sinh;
  using C = DeGroote2016Coefficients;
  return T((sinh((f - C::d4) / C::d1) - C::d3) / C::d2);
}

template <class T>
T TendonForceLengthCurve::force(const T& lt) const {
  using std::exp;
  using C = DeGroote2016Coefficients;
  return T(C::c1 * exp(stiffness * (lt - C::c2)) - C::c3 + shift);
}

template <class T>
T TendonForceLengthCurve::normLength(const T& ft) const {
  using std::log;
  using C = DeGroote2016Coefficients;
  constexpr double inv_c1 = 1.0 / C::c1;
  return T(C::c2 + log((ft + C::c3 - shift) * inv_c1) * (1.0 / stiffness));
}

template <class T>
T TendonForceLengthCurve::stiffnessAtForce(const T& ft) const {
  using C = DeGroote2016Coefficients;
  return T(stiffness * (ft + C::c3 - shift));
}

}  // namespace dynopt::bodies
