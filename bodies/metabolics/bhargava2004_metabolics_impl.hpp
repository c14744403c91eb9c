#pragma once
/// \file bhargava2004_metabolics_impl.hpp
/// Template bodies of Bhargava2004Metabolics; included only by metabolics_kernels.cpp.
#include <cmath>
#include <numbers>

#include "bodies/metabolics/bhargava2004_metabolics.hpp"
#include "bodies/muscle/smooth_math.hpp"

namespace dynopt::bodies {

template <class T>
T Bhargava2004Metabolics::maintenanceLengthFactor(const T& l) const {
  // Bhargava et al. (2004): L = 0.5 (l <= 0.5), l (0.5..1), -2 l + 3 (1..1.5), 0 (l >= 1.5).
  static constexpr double xs[4] = {0.5, 1.0, 1.5, 2.0};
  static constexpr double ys[4] = {0.5, 1.0, 0.0, 0.0};
  return smoothPiecewiseLinear(l, xs, ys, parameters_.length_smoothing);
}

template <class T>
MetabolicRates<T> Bhargava2004Metabolics::calcRates(const MetabolicMuscleParameters& muscle,
                                                    const MetabolicInputs<T>& in) const {
  using std::cos;
  using std::sin;
  const Bhargava2004Parameters& p = parameters_;
  const double m = muscle.mass;
  const double r = muscle.slow_twitch_fraction;
  // orderly recruitment of slow then fast fibres
  const T u_slow = sin(0.5 * std::numbers::pi * in.excitation);
  const T u_fast = 1.0 - cos(0.5 * std::numbers::pi * in.excitation);

  MetabolicRates<T> out;
  out.activation_heat = m * (p.activation_constant_slow_twitch * r * u_slow +
                             p.activation_constant_fast_twitch * (1.0 - r) * u_fast);
  out.maintenance_heat = m * maintenanceLengthFactor(in.norm_fiber_length) *
                         (p.maintenance_constant_slow_twitch * r * u_slow +
                          p.maintenance_constant_fast_twitch * (1.0 - r) * u_fast);

  const T& v = in.fiber_velocity;
  const T lengthening = smoothStep(v, p.velocity_smoothing);  // ~0 shortening, ~1 lengthening
  T alpha_short, alpha_long;
  if (p.force_dependent_shortening) {
    alpha_short = 0.16 * in.isometric_active_fiber_force + 0.18 * in.active_fiber_force;
    alpha_long = 0.157 * in.active_fiber_force;
  } else {
    alpha_short = 0.25 * (in.active_fiber_force + in.passive_fiber_force);
    alpha_long = T(0.0);
  }
  const T alpha = alpha_short + (alpha_long - alpha_short) * lengthening;
  out.shortening_heat = -alpha * v;

  out.mechanical_work = -in.active_fiber_force * v;
  if (!p.include_negative_work) out.mechanical_work = out.mechanical_work * (1.0 - lengthening);

  const double w_power = p.power_smoothing * m;
  if (p.forbid_negative_total_power) {
    const T total = out.activation_heat + out.maintenance_heat + out.shortening_heat +
                    out.mechanical_work;
    out.shortening_heat += softplus(total, w_power) - total;
  }
  T heat = out.activation_heat + out.maintenance_heat + out.shortening_heat;
  if (p.enforce_minimum_heat_rate) heat = m + softplus(T(heat - m), w_power);  // 1 W/kg * m
  out.total = heat + out.mechanical_work;
  return out;
}

}  // namespace dynopt::bodies
