/// \file muscle_kernels.cpp
/// Non-template parts of the muscle kernels and their explicit instantiations for double, Dual
/// and Dual2 (the only translation unit that includes the _impl headers of this folder).
#include <cmath>
#include <numbers>
#include <limits>
#include <string>

#include "bodies/muscle/activation_dynamics_impl.hpp"
#include "bodies/muscle/hill_muscle_impl.hpp"
#include "bodies/muscle/muscle_curves_impl.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {

namespace {

void require(bool ok, const std::string& what, double got) {
  if (!ok) throw InputError("muscle: " + what + " (got " + std::to_string(got) + ")");
}

}  // namespace

// --- tendon curve --------------------------------------------------------------------------------

TendonForceLengthCurve TendonForceLengthCurve::fromStrainAtMaxForce(double strain, bool shifted) {
  using C = DeGroote2016Coefficients;
  require(strain > 0.0 && strain < 1.0, "tendon_strain_at_max_force must be in (0, 1)", strain);
  TendonForceLengthCurve curve;
  curve.stiffness = std::log((1.0 + C::c3) / C::c1) / (1.0 + strain - C::c2);
  curve.shift = shifted ? C::c1 * (std::exp(C::kt_reference * (1.0 - C::c2)) -
                                   std::exp(curve.stiffness * (1.0 - C::c2)))
                        : 0.0;
  return curve;
}

// --- passive curve ------------------------------------------------------------------------------

PassiveForceLengthCurve PassiveForceLengthCurve::make(double strain, double scale) {
  require(strain > 0.0 && std::isfinite(strain), "passive_strain_at_max_force must be > 0",
          strain);
  require(scale >= 0.0 && std::isfinite(scale), "passive_force_scale must be >= 0", scale);
  PassiveForceLengthCurve curve;
  curve.strain_at_max_force = strain;
  curve.scale = scale;
  curve.k_ = DeGroote2016Coefficients::kpe / strain;
  return curve;
}

// --- activation dynamics -------------------------------------------------------------------------

void ActivationDynamics::validate() const {
  require(activation_time_constant > 0.0, "activation_time_constant must be > 0 s",
          activation_time_constant);
  require(deactivation_time_constant > 0.0, "deactivation_time_constant must be > 0 s",
          deactivation_time_constant);
  require(smoothing > 0.0, "activation smoothing must be > 0", smoothing);
}

// --- Hill muscle ---------------------------------------------------------------------------------

HillMuscle::HillMuscle(const HillMuscleParameters& p) : parameters_(p) {
  require(p.max_isometric_force > 0.0, "max_isometric_force must be > 0 N", p.max_isometric_force);
  require(p.optimal_fiber_length > 0.0, "optimal_fiber_length must be > 0 m",
          p.optimal_fiber_length);
  require(p.tendon_slack_length > 0.0, "tendon_slack_length must be > 0 m",
          p.tendon_slack_length);
  require(p.pennation_at_optimal >= 0.0 && p.pennation_at_optimal < 0.5 * std::numbers::pi,
          "pennation_at_optimal must be in [0, pi/2) rad", p.pennation_at_optimal);
  require(p.max_contraction_velocity > 0.0, "max_contraction_velocity must be > 0 l_opt/s",
          p.max_contraction_velocity);
  require(p.fiber_damping >= 0.0, "fiber_damping must be >= 0", p.fiber_damping);
  tendon_ = TendonForceLengthCurve::fromStrainAtMaxForce(p.tendon_strain_at_max_force,
                                                         p.shift_tendon_curve);
  passive_ = PassiveForceLengthCurve::make(p.passive_strain_at_max_force, p.passive_force_scale);
  activation_.activation_time_constant = p.activation_time_constant;
  activation_.deactivation_time_constant = p.deactivation_time_constant;
  activation_.smoothing = p.activation_smoothing;
  activation_.validate();
  height_ = p.optimal_fiber_length * std::sin(p.pennation_at_optimal);
  vmax_ = p.max_contraction_velocity * p.optimal_fiber_length;
}

double HillMuscle::calcIsometricEquilibriumNormTendonForce(double a, double lmt) const {
  const double fv0 = forceVelocityMultiplier(0.0);
  auto residual = [&](double ft) {
    MuscleOutputs<double> o;
    calcLengths(ft, lmt, o);
    return (a * o.active_force_length_multiplier * fv0 + o.passive_force_multiplier) *
               o.cos_pennation -
           ft;
  };
  double lo = tendon_.minNormForce() + 1e-9;
  double hi = 1.0;
  if (!(residual(lo) > 0.0))
    throw InputError("muscle: musculotendon length " + std::to_string(lmt) +
                     " m is too short for an isometric equilibrium");
  while (residual(hi) > 0.0) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e6) throw InputError("muscle: no isometric equilibrium below 1e6 F0");
  }
  for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? lo : hi) = mid;
  }
  const double ft = 0.5 * (lo + hi);
  MuscleOutputs<double> o;
  calcLengths(ft, lmt, o);
  if (!(o.fiber_length * o.cos_pennation > 0.0))
    throw InputError("muscle: musculotendon length " + std::to_string(lmt) +
                     " m is too short for an isometric equilibrium (fibre length <= 0)");
  return ft;
}

namespace detail {

double solveNormFiberVelocity(double A, double P, double beta, double R) {
  using C = DeGroote2016Coefficients;
  // g and g' share sqrt(x^2 + 1), x = d2 v + d3 (same formulas as forceVelocityMultiplier*);
  // g' = (A d1 d2 + beta root) / root is kept as numerator and denominator, so that a Newton
  // step costs one division (divisions are a large part of this solver's latency)
  constexpr double d1d2 = C::d1 * C::d2;
  double slope_num = 0.0, root = 1.0;  // g' = slope_num / root
  auto g = [&](double v) {
    const double x = C::d2 * v + C::d3;
    root = std::sqrt(x * x + 1.0);
    const double asinh_x = (x >= 0.0) ? std::log(x + root) : -std::log(-x + root);
    slope_num = A * d1d2 + beta * root;
    return A * (C::d1 * asinh_x + C::d4) + P + beta * v - R;
  };

  // Initial guess: the undamped inverse of f_V (target clamped to f_V over v in [-1.5, 2]),
  // else the linear damping-only solution.
  double v = 0.0;
  if (A > 1e-12) {
    static const double f_lo = forceVelocityMultiplier(-1.5);
    static const double f_hi = forceVelocityMultiplier(2.0);
    const double unclamped = (R - P) / A;
    const double target = std::fmin(std::fmax(unclamped, f_lo), f_hi);
    // f_V^-1(target) = (sinh(u) - d3) / d2 with u = (target - d4) / d1 (as in
    // forceVelocityMultiplierInverse), sinh u and cosh u = sqrt(x^2 + 1) from one exp (|u| < 4
    // here; a guess only)
    constexpr double inv_d1 = 1.0 / C::d1, inv_d2 = 1.0 / C::d2;
    const double eu = std::exp((target - C::d4) * inv_d1);
    const double emu = 1.0 / eu;
    const double sinh_u = 0.5 * (eu - emu), cosh_u = 0.5 * (eu + emu);
    v = (sinh_u - C::d3) * inv_d2;
    // Unclamped, A f_V(v) = R - P there, so g(v) = beta v and a first Halley step needs no
    // evaluation of g: with c = cosh u, s = sinh u, g' = (A d1 d2 + beta c) / c and
    // g'' = A f_V'' = -A d1 d2^2 s / c^3, the step 2 g g' / (2 g'^2 - g g'') is
    // 2 g N c^2 / (2 N^2 c + g A d1 d2^2 s) with N = A d1 d2 + beta c. Its cubic convergence
    // usually leaves one evaluation of g (the convergence test below) instead of two.
    if (beta > 0.0 && target == unclamped) {
      const double g0 = beta * v;
      const double N = A * d1d2 + beta * cosh_u;
      const double newton = 2.0 * N * N * cosh_u;
      const double den = newton + g0 * A * (d1d2 * C::d2) * sinh_u;
      // far from the root (Halley's correction above half of Newton's) take the Newton step
      v -= 2.0 * g0 * N * cosh_u * cosh_u / (den > 0.5 * newton ? den : newton);
    }
  } else if (beta > 0.0) {
    v = (R - P) / beta;
  }

  // Newton on the increasing function g, keeping the bracket [lo, hi] of the root found so
  // far: a step that leaves a finite bracket is replaced by bisection, which rules out the
  // cycling Newton can show on the asinh's inflection. Typically 2-3 evaluations.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf, hi = kInf;
  for (int it = 0; it < 200; ++it) {
    const double gv = g(v);
    if (gv == 0.0 || !std::isfinite(gv)) return v;
    (gv < 0.0 ? lo : hi) = v;
    double next = (slope_num > 0.0) ? v - gv * root / slope_num : (gv < 0.0 ? v + 1.0 : v - 1.0);
    // Converged: after a Newton step of size d the error is O(d^2) (~1e-18 here).
    if (std::fabs(next - v) <= 1e-9 * (1.0 + std::fabs(v))) return next;
    if (!(next > lo && next < hi)) {
      if (std::isfinite(lo) && std::isfinite(hi)) {
        next = 0.5 * (lo + hi);
      } else {  // the step overshot an open side: expand instead
        next = std::isfinite(lo) ? lo + 2.0 * std::fmax(1.0, std::fabs(lo))
                                 : hi - 2.0 * std::fmax(1.0, std::fabs(hi));
      }
    }
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::fabs(v)))
      return next;
    v = next;
  }
  return v;  // not converged: only when beta = 0 and A f_L = 0 (no root)
}

}  // namespace detail

// --- explicit instantiations ---------------------------------------------------------------------

#define DYNOPT_MUSCLE_INSTANTIATE(T)                                                          \
  template T activeForceLengthMultiplier<T>(const T&);                                       \
  template T passiveForceLengthMultiplier<T>(const T&);                                      \
  template T PassiveForceLengthCurve::force<T>(const T&) const;                              \
  template T forceVelocityMultiplier<T>(const T&);                                           \
  template T forceVelocityMultiplierDerivative<T>(const T&);                                 \
  template T forceVelocityMultiplierInverse<T>(const T&);                                    \
  template T TendonForceLengthCurve::force<T>(const T&) const;                               \
  template T TendonForceLengthCurve::normLength<T>(const T&) const;                          \
  template T TendonForceLengthCurve::stiffnessAtForce<T>(const T&) const;                    \
  template T ActivationDynamics::calcActivationRate<T>(const T&, const T&) const;            \
  template MuscleOutputs<T> HillMuscle::calcExplicit<T>(const T&, const T&, const T&,        \
                                                        const T&) const;                     \
  template MuscleOutputs<T> HillMuscle::calcImplicit<T>(const T&, const T&, const T&,        \
                                                        const T&, const T&) const;           \
  template T HillMuscle::calcNormTendonForceDerivative<T>(const T&, const T&, const T&,      \
                                                          const T&) const;                   \
  template T HillMuscle::calcImplicitResidual<T>(const T&, const T&, const T&, const T&,     \
                                                 const T&) const;                            \
  template MuscleOutputs<T> HillMuscle::calcRigid<T>(const T&, const T&, const T&, bool) const; \
  template T HillMuscle::calcRigidTendonForce<T>(const T&, const T&, const T&) const;
DYNOPT_MUSCLE_INSTANTIATE(double)
DYNOPT_MUSCLE_INSTANTIATE(Dual)
DYNOPT_MUSCLE_INSTANTIATE(Dual2)
#undef DYNOPT_MUSCLE_INSTANTIATE

}  // namespace dynopt::bodies
