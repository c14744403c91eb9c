#pragma once
/// \file hill_muscle_impl.hpp
/// Template bodies of HillMuscle; included only by muscle_kernels.cpp.
#include <cmath>

#include "bodies/muscle/activation_dynamics_impl.hpp"
#include "bodies/muscle/hill_muscle.hpp"
#include "bodies/muscle/muscle_curves_impl.hpp"

namespace dynopt::bodies {
namespace detail {

/// Derivative order carried by a scalar type: the number of Newton polish steps needed after a
/// converged double solve for the derivatives to be exact (Newton doubles the order of the
/// Taylor jet that is correct).
template <class T>
inline constexpr int kDerivativeOrder = 0;
template <>
inline constexpr int kDerivativeOrder<Dual> = 1;
template <>
inline constexpr int kDerivativeOrder<Dual2> = 2;

/// Solves \f$g(v) = A f_V(v) + P + \beta v - R = 0\f$ for the normalised fibre velocity v, in
/// double. g is strictly increasing when A > 0 or beta > 0. Safeguarded Newton (Newton steps
/// kept inside a sign-change bracket, bisection otherwise), converged to machine precision.
double solveNormFiberVelocity(double A, double P, double beta, double R);

}  // namespace detail

template <class T>
void HillMuscle::calcLengths(const T& ft, const T& lmt, MuscleOutputs<T>& o,
                             bool with_angle) const {
  o.norm_tendon_force = ft;
  o.tendon_force = parameters_.max_isometric_force * ft;
  o.norm_tendon_length = tendon_.normLength(ft);
  o.tendon_length = parameters_.tendon_slack_length * o.norm_tendon_length;
  calcFiberGeometry(T(lmt - o.tendon_length), o, with_angle);
}

template <class T>
void HillMuscle::calcFiberGeometry(const T& projected, MuscleOutputs<T>& o,
                                   bool with_angle) const {
  using std::acos;
  using std::sqrt;
  // projected = l^M cos(alpha)
  if (height_ > 0.0) {
    o.fiber_length = sqrt(height_ * height_ + projected * projected);
    o.cos_pennation = projected / o.fiber_length;
    if (with_angle) o.pennation_angle = acos(o.cos_pennation);
  } else {
    o.fiber_length = projected;
    o.cos_pennation = T(1.0);
    o.pennation_angle = T(0.0);
  }
  // constant reciprocals: off the dependency chain (a division on it costs ~15 cycles)
  o.norm_fiber_length = o.fiber_length * (1.0 / parameters_.optimal_fiber_length);
  o.active_force_length_multiplier = activeForceLengthMultiplier(o.norm_fiber_length);
  o.passive_force_multiplier = passive_.force(o.norm_fiber_length);
}

template <class T>
void HillMuscle::calcForces(const T& a, const T& v, const T& vmt, MuscleOutputs<T>& o) const {
  const double f0 = parameters_.max_isometric_force;
  const double beta = parameters_.fiber_damping;
  o.norm_fiber_velocity = v;
  o.fiber_velocity = vmax_ * v;
  o.force_velocity_multiplier = forceVelocityMultiplier(v);
  o.isometric_active_fiber_force = f0 * a * o.active_force_length_multiplier;
  o.active_fiber_force = o.isometric_active_fiber_force * o.force_velocity_multiplier;
  o.passive_fiber_force = f0 * o.passive_force_multiplier;
  o.damping_force = (f0 * beta) * v;
  o.fiber_force = o.active_fiber_force + o.passive_fiber_force + o.damping_force;
  o.fiber_force_along_tendon = o.fiber_force * o.cos_pennation;
  o.equilibrium_residual = o.fiber_force_along_tendon / f0 - o.norm_tendon_force;
  o.active_fiber_power = -o.active_fiber_force * o.fiber_velocity;
  o.fiber_power = -o.fiber_force * o.fiber_velocity;
  o.tendon_power = -o.tendon_force * o.tendon_velocity;
  o.musculotendon_power = -o.tendon_force * vmt;
}

template <class T>
T HillMuscle::calcExplicitRate(const T& a, const T& ft, const T& vmt, MuscleOutputs<T>& o) const {
  const double beta = parameters_.fiber_damping;
  const T A = a * o.active_force_length_multiplier;
  const T& P = o.passive_force_multiplier;
  // 1 / cos(alpha) once (it divides R and the fibre velocity)
  const T inv_cos = height_ > 0.0 ? T(1.0 / o.cos_pennation) : T(1.0);
  const T R = ft * inv_cos;
  T v = T(detail::solveNormFiberVelocity(value(A), value(P), beta, value(R)));
  for (int k = 0; k < detail::kDerivativeOrder<T>; ++k) {
    const T g = A * forceVelocityMultiplier(v) + P + beta * v - R;
    const T dg = A * forceVelocityMultiplierDerivative(v) + beta;
    v = T(v - g / dg);
  }
  // v^T = v^MT - v^M / cos(alpha);  dFt/dt = f_T'(l~T) v^T / l^T_s
  o.tendon_velocity = vmt - (vmax_ * v) * inv_cos;
  o.norm_tendon_force_derivative = tendon_.stiffnessAtForce(ft) * o.tendon_velocity *
                                   (1.0 / parameters_.tendon_slack_length);
  return v;
}

template <class T>
MuscleOutputs<T> HillMuscle::calcExplicit(const T& a, const T& ft, const T& lmt,
                                          const T& vmt) const {
  MuscleOutputs<T> o;
  calcLengths(ft, lmt, o);
  const T v = calcExplicitRate(a, ft, vmt, o);
  calcForces(a, v, vmt, o);
  return o;
}

template <class T>
MuscleOutputs<T> HillMuscle::calcImplicit(const T& a, const T& ft, const T& dft, const T& lmt,
                                          const T& vmt) const {
  MuscleOutputs<T> o;
  calcLengths(ft, lmt, o);
  o.norm_tendon_force_derivative = dft;
  // v^T = l^T_s dFt/dt / f_T'(l~T);  v^M = (v^MT - v^T) cos(alpha)
  o.tendon_velocity = parameters_.tendon_slack_length * dft / tendon_.stiffnessAtForce(ft);
  const T v = (vmt - o.tendon_velocity) * o.cos_pennation / vmax_;
  calcForces(a, v, vmt, o);
  return o;
}

template <class T>
T HillMuscle::calcNormTendonForceDerivative(const T& a, const T& ft, const T& lmt,
                                            const T& vmt) const {
  // the rate alone: no pennation angle, no forces and powers
  MuscleOutputs<T> o;
  calcLengths(ft, lmt, o, false);
  calcExplicitRate(a, ft, vmt, o);
  return o.norm_tendon_force_derivative;
}

template <class T>
T HillMuscle::calcImplicitResidual(const T& a, const T& ft, const T& dft, const T& lmt,
                                   const T& vmt) const {
  return calcImplicit(a, ft, dft, lmt, vmt).equilibrium_residual;
}

template <class T>
MuscleOutputs<T> HillMuscle::calcRigid(const T& a, const T& lmt, const T& vmt,
                                       bool with_angle) const {
  MuscleOutputs<T> o;
  const double lts = parameters_.tendon_slack_length;
  o.norm_tendon_length = T(1.0);
  o.tendon_length = T(lts);
  o.tendon_velocity = T(0.0);
  o.norm_tendon_force_derivative = T(0.0);
  calcFiberGeometry(T(lmt - lts), o, with_angle);
  // l^M v^M = (l^MT - l^T_s) v^MT, i.e. v^M = cos(alpha) v^MT
  const T v = vmt * o.cos_pennation * (1.0 / vmax_);
  o.norm_tendon_force = T(0.0);  // set below, once the fibre force is known
  o.tendon_force = T(0.0);
  calcForces(a, v, vmt, o);
  o.tendon_force = o.fiber_force_along_tendon;
  o.norm_tendon_force = o.tendon_force * (1.0 / parameters_.max_isometric_force);
  o.equilibrium_residual = T(0.0);
  o.tendon_power = T(0.0);
  o.musculotendon_power = -o.tendon_force * vmt;
  return o;
}

template <class T>
T HillMuscle::calcRigidTendonForce(const T& a, const T& lmt, const T& vmt) const {
  return calcRigid(a, lmt, vmt, false).tendon_force;
}

}  // namespace dynopt::bodies
