#pragma once
/// \file umberger2003_metabolics_impl.hpp
/// Template bodies of Umberger2003Metabolics; included only by metabolics_kernels.cpp.
#include <cmath>

#include "bodies/metabolics/umberger2003_metabolics.hpp"
#include "bodies/muscle/smooth_math.hpp"

namespace dynopt::bodies {

template <class T>
MetabolicRates<T> Umberger2003Metabolics::calcRates(const MetabolicMuscleParameters& muscle,
                                                    const MetabolicInputs<T>& in) const {
  using std::exp;
  using std::log;
  const Umberger2003Parameters& p = parameters_;
  const double m = muscle.mass;
  const double r = muscle.slow_twitch_fraction;
  const double ft = 1.0 - r;
  const double S = p.scaling;

  // A = u if u > a, else (u + a) / 2
  const T& u = in.excitation;
  const T& a = in.activation;
  const T A = 0.5 * (u + a) + 0.5 * (u - a) * smoothStep(T(u - a), p.excitation_smoothing);
  // (A^2 + eps^2)^0.3 via exp/log: Eigen's pow(AutoDiff, double) does not nest (Dual2)
  const T A06 = exp(0.3 * log(A * A + p.activation_floor * p.activation_floor));

  // length dependence beyond optimal length: F_iso = f_L
  const T beyond = smoothStep(T(in.norm_fiber_length - 1.0), p.length_smoothing);
  const T& f_iso = in.active_force_length_multiplier;

  // activation + maintenance (W/kg)
  const double h_am0 = 128.0 * ft + 25.0;
  const T h_am = h_am0 * (1.0 + 0.6 * (f_iso - 1.0) * beyond) * A06 * S;

  // shortening / lengthening (W/kg), velocity in optimal lengths per second
  const T vbar = in.fiber_velocity / muscle.optimal_fiber_length;
  const double vmax_fast = muscle.max_contraction_velocity;
  const double vmax_slow = vmax_fast / 2.5;
  const double alpha_fast = 153.0 / vmax_fast;
  const double alpha_slow = 100.0 / vmax_slow;
  const double alpha_long = 4.0 * alpha_slow;
  const T lengthening = smoothStep(vbar, p.velocity_smoothing);
  const T h_short = -(alpha_slow * r + alpha_fast * ft) * vbar * A * A * S;
  const T h_long = alpha_long * vbar * A * S;
  const T h_sl = (h_short + (h_long - h_short) * lengthening) *
                 (1.0 + (f_iso - 1.0) * beyond);

  // mechanical work (W/kg)
  T w = -in.active_fiber_force * in.fiber_velocity / m;
  if (!p.include_negative_work) w = w * (1.0 - lengthening);

  T heat = h_am + h_sl;
  if (p.enforce_minimum_heat_rate) heat = 1.0 + softplus(T(heat - 1.0), p.power_smoothing);

  MetabolicRates<T> out;
  out.activation_heat = m * h_am;
  out.maintenance_heat = T(0.0);
  out.shortening_heat = m * h_sl;
  out.mechanical_work = m * w;
  out.total = m * (heat + w);
  return out;
}

}  // namespace dynopt::bodies
