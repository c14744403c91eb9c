#pragma once
/// \file muscle_metabolics_impl.hpp
/// Template bodies of muscle_metabolics.hpp; included only by metabolics_kernels.cpp.
#include "bodies/metabolics/muscle_metabolics.hpp"

namespace dynopt::bodies {

template <class T>
MetabolicInputs<T> metabolicInputs(const T& excitation, const T& activation,
                                   const MuscleOutputs<T>& muscle) {
  MetabolicInputs<T> in;
  in.excitation = excitation;
  in.activation = activation;
  in.norm_fiber_length = muscle.norm_fiber_length;
  in.fiber_velocity = muscle.fiber_velocity;
  in.active_fiber_force = muscle.active_fiber_force;
  in.isometric_active_fiber_force = muscle.isometric_active_fiber_force;
  in.passive_fiber_force = muscle.passive_fiber_force;
  in.active_force_length_multiplier = muscle.active_force_length_multiplier;
  return in;
}

template <class T>
MetabolicRates<T> sumMetabolicRates(std::span<const MetabolicRates<T>> rates) {
  MetabolicRates<T> s{T(0.0), T(0.0), T(0.0), T(0.0), T(0.0)};
  for (const MetabolicRates<T>& r : rates) {
    s.activation_heat += r.activation_heat;
    s.maintenance_heat += r.maintenance_heat;
    s.shortening_heat += r.shortening_heat;
    s.mechanical_work += r.mechanical_work;
    s.total += r.total;
  }
  return s;
}

template <class T>
T totalMetabolicRate(std::span<const MetabolicRates<T>> rates, double basal_rate) {
  T total = T(basal_rate);
  for (const MetabolicRates<T>& r : rates) total += r.total;
  return total;
}

}  // namespace dynopt::bodies
