#pragma once
/// \file activation_dynamics_impl.hpp
/// Template body of ActivationDynamics; included only by muscle_kernels.cpp.
#include <cmath>

#include "bodies/muscle/activation_dynamics.hpp"

namespace dynopt::bodies {

template <class T>
T ActivationDynamics::calcActivationRate(const T& e, const T& a) const {
  using std::tanh;
  const T diff = e - a;
  const T f = 0.5 * tanh(smoothing * diff);
  const T factor = 0.5 + 1.5 * a;
  const T activating = (f + 0.5) / (activation_time_constant * factor);
  const T deactivating = factor * (0.5 - f) * (1.0 / deactivation_time_constant);
  return T((activating + deactivating) * diff);
}

}  // namespace dynopt::bodies
