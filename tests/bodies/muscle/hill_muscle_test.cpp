/// Tests of the De Groote 2016 Hill muscle, its curves and activation dynamics.
#include "bodies/muscle/hill_muscle.hpp"

#include <cmath>
#include <numbers>
#include <cstdio>

#include <gtest/gtest.h>

#include "bodies/muscle/activation_dynamics.hpp"
#include "bodies/muscle/muscle_curves.hpp"
#include "engine/core/error.hpp"
#include "tests/bodies/muscle/ad_check.hpp"

namespace dynopt::bodies {
namespace {

using Eigen::VectorXd;
using testing::checkDerivatives;
using testing::DerivativeCheck;

constexpr double kDerivTol = 1e-6;  // relative, Dual vs FD and Dual2 vs FD of Dual

/// A vastus-like muscle with pennation (Gait2354 vas_int numbers, 3 degrees).
HillMuscleParameters vastiParameters() {
  HillMuscleParameters p;
  p.max_isometric_force = 5000.0;
  p.optimal_fiber_length = 0.107;
  p.tendon_slack_length = 0.116;
  p.pennation_at_optimal = 3.0 * std::numbers::pi / 180.0;
  return p;
}

/// Soleus-like: strongly pennated (25 degrees), long tendon.
HillMuscleParameters soleusParameters() {
  HillMuscleParameters p;
  p.max_isometric_force = 4000.0;
  p.optimal_fiber_length = 0.05;
  p.tendon_slack_length = 0.25;
  p.pennation_at_optimal = 25.0 * std::numbers::pi / 180.0;
  return p;
}

/// Musculotendon length that puts the fibre at normalised length `lm_norm` when the tendon
/// carries normalised force ft.
double mtLengthFor(const HillMuscle& m, double ft, double lm_norm) {
  const auto& p = m.parameters();
  const double lm = lm_norm * p.optimal_fiber_length;
  const double h = m.fiberHeight();
  return p.tendon_slack_length * m.tendonCurve().normLength(ft) + std::sqrt(lm * lm - h * h);
}

void printCheck(const char* name, const DerivativeCheck& r) {
  std::printf("  [%s] jac %.2e  hess %.2e  value %.2e  dual2-grad %.2e\n", name,
              r.jacobian_error, r.hessian_error, r.value_error, r.gradient_error);
}

void expectCheck(const char* name, const DerivativeCheck& r) {
  printCheck(name, r);
  EXPECT_LE(r.jacobian_error, kDerivTol) << name;
  EXPECT_LE(r.hessian_error, kDerivTol) << name;
  EXPECT_LE(r.value_error, 1e-14) << name;
  EXPECT_LE(r.gradient_error, 1e-12) << name;
}

// --- curves at their defining points ------------------------------------------------------------

TEST(MuscleCurves, ActiveForceLengthIsOneAtOptimalLength) {
  // Fit tolerance of the published coefficients: f_L(1) = 0.99933.
  EXPECT_NEAR(activeForceLengthMultiplier(1.0), 1.0, 1e-3);
  EXPECT_NEAR(activeForceLengthMultiplier(1.0), 0.9993335, 1e-6);
  // The maximum is within 0.1 % of 1 and close to optimal length.
  double best = 0.0, at = 0.0;
  for (double l = 0.8; l <= 1.2; l += 1e-4) {
    const double f = activeForceLengthMultiplier(l);
    if (f > best) best = f, at = l;
  }
  std::printf("  f_L max %.6f at %.4f\n", best, at);
  EXPECT_NEAR(best, 1.0, 1e-3);
  EXPECT_NEAR(at, 1.0, 0.03);
  // Falls off on both limbs.
  EXPECT_LT(activeForceLengthMultiplier(0.5), 0.25);
  EXPECT_LT(activeForceLengthMultiplier(1.6), 0.25);
}

TEST(MuscleCurves, ForceVelocityThroughDefiningPoints) {
  // (0, 1): fit tolerance 2.4e-3 (f_V(0) = 1.00232); (-1, 0): 1.3e-2 (f_V(-1) = 0.01208).
  EXPECT_NEAR(forceVelocityMultiplier(0.0), 1.0, 3e-3);
  EXPECT_NEAR(forceVelocityMultiplier(-1.0), 0.0, 1.3e-2);
  // eccentric plateau about 1.8 F0 ... strictly increasing everywhere.
  EXPECT_GT(forceVelocityMultiplier(1.0), 1.5);
  double prev = forceVelocityMultiplier(-3.0);
  for (double v = -3.0 + 1e-3; v < 3.0; v += 1e-3) {
    const double f = forceVelocityMultiplier(v);
    EXPECT_GT(f, prev);
    prev = f;
  }
  for (double v : {-1.0, -0.3, 0.0, 0.2, 1.0, 5.0})
    EXPECT_NEAR(forceVelocityMultiplierInverse(forceVelocityMultiplier(v)), v, 1e-12);
}

TEST(MuscleCurves, PassiveForceNearZeroBelowOptimalLength) {
  EXPECT_NEAR(passiveForceLengthMultiplier(1.0), 0.0, 1e-15);
  EXPECT_NEAR(passiveForceLengthMultiplier(1.6), 1.0, 1e-12);
  const double bound = 1.0 / (std::exp(4.0) - 1.0);  // 0.0187
  for (double l = 0.2; l <= 1.0; l += 0.01) {
    const double f = passiveForceLengthMultiplier(l);
    EXPECT_LE(f, 1e-15);
    EXPECT_GE(f, -bound);
  }
}

TEST(MuscleCurves, TendonCurveStiffnessAndShift) {
  const auto paper = TendonForceLengthCurve::fromStrainAtMaxForce(0.04736, false);
  EXPECT_NEAR(paper.stiffness, 35.0, 0.01);
  const auto c = TendonForceLengthCurve::fromStrainAtMaxForce(0.049, true);
  EXPECT_NEAR(c.stiffness, std::log(1.25 / 0.2) / (1.049 - 0.995), 1e-12);
  // shift makes f(1) equal to the kT = 35 curve at slack length
  EXPECT_NEAR(c.force(1.0), 0.2 * std::exp(35.0 * 0.005) - 0.25, 1e-14);
  EXPECT_NEAR(c.force(1.049), 1.0 + c.shift, 1e-12);
  EXPECT_NEAR(c.force(1.049), 1.0, 1.5e-3);
  const auto u = TendonForceLengthCurve::fromStrainAtMaxForce(0.049, false);
  EXPECT_NEAR(u.force(1.049), 1.0, 1e-12);
  for (double l : {0.99, 1.0, 1.02, 1.05, 1.1})
    EXPECT_NEAR(c.normLength(c.force(l)), l, 1e-13);
}

// --- isometric muscle ----------------------------------------------------------------------------

TEST(HillMuscle, MaxIsometricForceAtOptimalLengthFullActivation) {
  for (const auto& params : {vastiParameters(), soleusParameters()}) {
    const HillMuscle m(params);
    const double cos0 = std::cos(params.pennation_at_optimal);
    // At l~M = 1, v = 0, a = 1: F^M / F0 = f_L(1) f_V(0) = 1.00165 (fit tolerance 2e-3).
    const double fm = activeForceLengthMultiplier(1.0) * forceVelocityMultiplier(0.0);
    const double ft = fm * cos0;
    const double lmt = mtLengthFor(m, ft, 1.0);
    const auto imp = m.calcImplicit(1.0, ft, 0.0, lmt, 0.0);
    EXPECT_NEAR(imp.norm_fiber_length, 1.0, 1e-12);
    EXPECT_NEAR(imp.cos_pennation, cos0, 1e-12);
    EXPECT_NEAR(imp.fiber_velocity, 0.0, 1e-15);
    EXPECT_NEAR(imp.equilibrium_residual, 0.0, 1e-12);
    EXPECT_NEAR(imp.fiber_force / params.max_isometric_force, 1.0, 2e-3);
    EXPECT_NEAR(imp.active_fiber_force / params.max_isometric_force, 1.0, 2e-3);
    EXPECT_NEAR(imp.passive_fiber_force, 0.0, 1e-9);
    EXPECT_NEAR(imp.tendon_force, params.max_isometric_force * fm * cos0, 1e-9);
    // The explicit form at the same state is in equilibrium: no fibre motion, no force rate.
    const auto exp = m.calcExplicit(1.0, ft, lmt, 0.0);
    EXPECT_NEAR(exp.fiber_velocity, 0.0, 1e-12);
    EXPECT_NEAR(exp.norm_tendon_force_derivative, 0.0, 1e-9);
    EXPECT_NEAR(exp.fiber_force / params.max_isometric_force, 1.0, 2e-3);
    std::printf("  isometric F^M/F0 = %.6f (alpha0 = %.3f rad)\n",
                exp.fiber_force / params.max_isometric_force, params.pennation_at_optimal);
  }
}

TEST(HillMuscle, ZeroActiveForceAtZeroActivation) {
  const HillMuscle m(soleusParameters());
  for (double lm : {0.7, 1.0, 1.3}) {
    for (double vmt : {-0.3, 0.0, 0.4}) {
      const double ft = 0.05;
      const double lmt = mtLengthFor(m, ft, lm);
      const auto e = m.calcExplicit(0.0, ft, lmt, vmt);
      EXPECT_EQ(e.active_fiber_force, 0.0);
      EXPECT_EQ(e.isometric_active_fiber_force, 0.0);
      EXPECT_TRUE(std::isfinite(e.norm_tendon_force_derivative));
      EXPECT_NEAR(e.equilibrium_residual, 0.0, 1e-12);  // damping-only inversion
      const auto i = m.calcImplicit(0.0, ft, 0.3, lmt, vmt);
      EXPECT_EQ(i.active_fiber_force, 0.0);
    }
  }
}

TEST(HillMuscle, EquilibriumFiberLengthReproducesTendonForce) {
  for (const auto& params : {vastiParameters(), soleusParameters()}) {
    const HillMuscle m(params);
    const double lmt0 = params.tendon_slack_length + params.optimal_fiber_length;
    for (double a : {0.0, 0.1, 0.5, 1.0}) {
      for (double stretch : {0.9, 1.0, 1.05, 1.15}) {
        const double lmt = stretch * lmt0;
        const double ft = m.calcIsometricEquilibriumNormTendonForce(a, lmt);
        const auto o = m.calcExplicit(a, ft, lmt, 0.0);
        // geometry closes: l^MT = l^T + l^M cos(alpha)
        EXPECT_NEAR(o.tendon_length + o.fiber_length * o.cos_pennation, lmt, 1e-14);
        // the fibre force along the tendon equals the tendon force
        EXPECT_NEAR(o.fiber_force_along_tendon, o.tendon_force,
                    1e-10 * params.max_isometric_force);
        EXPECT_NEAR((a * o.active_force_length_multiplier * forceVelocityMultiplier(0.0) +
                     o.passive_force_multiplier) *
                        o.cos_pennation,
                    ft, 1e-12);
        // and the explicit dynamics are at rest there
        EXPECT_NEAR(o.fiber_velocity, 0.0, 1e-10);
        EXPECT_NEAR(o.norm_tendon_force_derivative, 0.0, 1e-8);
      }
    }
  }
}

TEST(HillMuscle, ExplicitAndImplicitFormsAgree) {
  const HillMuscle m(soleusParameters());
  int n = 0;
  for (double a : {0.0, 0.3, 1.0}) {
    for (double ft : {0.02, 0.4, 1.1}) {
      for (double lm : {0.8, 1.0, 1.2}) {
        for (double vmt : {-0.5, -0.05, 0.0, 0.3}) {
          const double lmt = mtLengthFor(m, ft, lm);
          const auto e = m.calcExplicit(a, ft, lmt, vmt);
          const auto i = m.calcImplicit(a, ft, e.norm_tendon_force_derivative, lmt, vmt);
          EXPECT_NEAR(i.equilibrium_residual, 0.0, 1e-11);
          EXPECT_NEAR(i.fiber_velocity, e.fiber_velocity, 1e-10 * (1 + std::fabs(e.fiber_velocity)));
          EXPECT_NEAR(i.fiber_force, e.fiber_force, 1e-8);
          ++n;
        }
      }
    }
  }
  EXPECT_EQ(n, 108);
}

TEST(HillMuscle, ShorteningAndLengtheningSigns) {
  const HillMuscle m(vastiParameters());
  const double lmt = 0.116 * 1.02 + 0.107;
  const double ft = m.calcIsometricEquilibriumNormTendonForce(1.0, lmt);
  const auto iso = m.calcImplicit(1.0, ft, 0.0, lmt, 0.0);
  // a tendon held at constant length: musculotendon shortening = fibre shortening
  const auto con = m.calcImplicit(1.0, ft, 0.0, lmt, -0.2);
  const auto ecc = m.calcImplicit(1.0, ft, 0.0, lmt, +0.2);
  EXPECT_LT(con.fiber_velocity, 0.0);
  EXPECT_GT(ecc.fiber_velocity, 0.0);
  EXPECT_LT(con.active_fiber_force, iso.active_fiber_force);
  EXPECT_GT(ecc.active_fiber_force, iso.active_fiber_force);
  EXPECT_GT(con.active_fiber_power, 0.0);  // shortening under tension delivers work
  EXPECT_LT(ecc.active_fiber_power, 0.0);
  // explicit: stretching the musculotendon unit raises tendon force
  EXPECT_GT(m.calcExplicit(1.0, ft, lmt, 0.2).norm_tendon_force_derivative, 0.0);
  EXPECT_LT(m.calcExplicit(1.0, ft, lmt, -0.2).norm_tendon_force_derivative, 0.0);
}

TEST(HillMuscle, ForwardIntegrationConvergesToIsometricEquilibrium) {
  const HillMuscle m(soleusParameters());
  const double lmt = 0.25 * 1.03 + 0.05 * std::cos(25.0 * std::numbers::pi / 180.0);
  const double a = 0.6;
  const double target = m.calcIsometricEquilibriumNormTendonForce(a, lmt);
  double ft = 0.05;  // far from equilibrium
  const double dt = 1e-4;
  auto f = [&](double x) { return m.calcNormTendonForceDerivative(a, x, lmt, 0.0); };
  for (int k = 0; k < 5000; ++k) {  // 0.5 s, classical RK4
    const double k1 = f(ft), k2 = f(ft + 0.5 * dt * k1), k3 = f(ft + 0.5 * dt * k2),
                 k4 = f(ft + dt * k3);
    ft += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  std::printf("  integrated Ft = %.10f, equilibrium %.10f\n", ft, target);
  EXPECT_NEAR(ft, target, 1e-8);
}

TEST(HillMuscle, RejectsInvalidParameters) {
  HillMuscleParameters p;
  p.max_isometric_force = 0.0;
  EXPECT_THROW(HillMuscle{p}, InputError);
  p = {};
  p.pennation_at_optimal = 1.6;
  EXPECT_THROW(HillMuscle{p}, InputError);
  p = {};
  p.fiber_damping = -0.1;
  EXPECT_THROW(HillMuscle{p}, InputError);
  p = {};
  p.activation_time_constant = 0.0;
  EXPECT_THROW(HillMuscle{p}, InputError);
  const HillMuscle ok{};
  EXPECT_THROW(ok.calcIsometricEquilibriumNormTendonForce(1.0, 0.05), InputError);
}

// --- activation dynamics ----------------------------------------------------------------------

TEST(ActivationDynamics, MatchesDeGroote2016Equation) {
  const ActivationDynamics act;  // 15 ms / 60 ms, b = 10
  auto hand = [](double e, double a) {
    const double f = 0.5 * std::tanh(10.0 * (e - a));
    return ((f + 0.5) / (0.015 * (0.5 + 1.5 * a)) + (0.5 + 1.5 * a) * (0.5 - f) / 0.060) *
           (e - a);
  };
  for (double e : {0.0, 0.2, 1.0})
    for (double a : {0.0, 0.2, 0.7, 1.0})
      EXPECT_NEAR(act.calcActivationRate(e, a), hand(e, a), 1e-12 * (1 + std::fabs(hand(e, a))));
  EXPECT_EQ(act.calcActivationRate(0.4, 0.4), 0.0);
  // full excitation from rest ~ 1/(tau_a * 0.5); full relaxation from 1 ~ -2/tau_d
  EXPECT_NEAR(act.calcActivationRate(1.0, 0.0), 1.0 / (0.015 * 0.5), 1e-3);
  EXPECT_NEAR(act.calcActivationRate(0.0, 1.0), -2.0 / 0.060, 1e-3);
}

// --- derivatives -------------------------------------------------------------------------------

/// Explicit dynamics outputs as a function of x = (a, Ft, l^MT, v^MT).
struct ExplicitKernel {
  const HillMuscle* m;
  template <class T>
  VectorX<T> operator()(const VectorX<T>& x) const {
    const MuscleOutputs<T> o = m->calcExplicit(x(0), x(1), x(2), x(3));
    VectorX<T> y(8);
    y << o.norm_tendon_force_derivative, o.fiber_length, o.fiber_velocity, o.active_fiber_force,
        o.passive_fiber_force, o.pennation_angle, o.active_fiber_power, o.musculotendon_power;
    return y;
  }
};

/// Rigid-tendon outputs as functions of x = (a, l^MT, v^MT).
struct RigidKernel {
  const HillMuscle* m;
  template <class T>
  VectorX<T> operator()(const VectorX<T>& x) const {
    const MuscleOutputs<T> o = m->calcRigid(x(0), x(1), x(2));
    VectorX<T> y(7);
    y << o.tendon_force, m->calcRigidTendonForce(x(0), x(1), x(2)), o.fiber_length,
        o.fiber_velocity, o.active_fiber_force, o.pennation_angle, o.musculotendon_power;
    return y;
  }
};

/// Implicit residual and fibre velocity as functions of x = (a, Ft, dFt/dt, l^MT, v^MT).
struct ImplicitKernel {
  const HillMuscle* m;
  template <class T>
  VectorX<T> operator()(const VectorX<T>& x) const {
    const MuscleOutputs<T> o = m->calcImplicit(x(0), x(1), x(2), x(3), x(4));
    VectorX<T> y(4);
    y << o.equilibrium_residual, o.fiber_velocity, o.fiber_force, o.tendon_power;
    return y;
  }
};

TEST(HillMuscleDerivatives, ExplicitDynamicsDualAndDual2MatchFiniteDifferences) {
  for (const auto& params : {vastiParameters(), soleusParameters(), HillMuscleParameters{}}) {
    const HillMuscle m(params);
    const ExplicitKernel k{&m};
    for (double a : {0.0, 0.05, 0.8}) {
      for (double vmt : {-0.4, 0.0, 0.25}) {
        const double ft = 0.3;
        VectorXd x(4);
        x << a, ft, mtLengthFor(m, ft, 1.1), vmt;
        VectorXd h(4);
        h << 1e-4, 1e-4, 1e-5, 1e-4;
        const auto r = checkDerivatives(k, x, h);
        char name[96];
        std::snprintf(name, sizeof name, "explicit F0=%g a=%g vmt=%g",
                      params.max_isometric_force, a, vmt);
        expectCheck(name, r);
      }
    }
  }
}

TEST(HillMuscleDerivatives, RigidTendonDualAndDual2MatchFiniteDifferences) {
  for (const auto& params : {vastiParameters(), soleusParameters(), HillMuscleParameters{}}) {
    const HillMuscle m(params);
    const RigidKernel k{&m};
    for (double a : {0.0, 0.05, 0.8}) {
      for (double vmt : {-0.4, 0.0, 0.25}) {
        VectorXd x(3);
        x << a, mtLengthFor(m, 0.0, 1.1), vmt;
        VectorXd h(3);
        h << 1e-4, 1e-5, 1e-4;
        char name[96];
        std::snprintf(name, sizeof name, "rigid F0=%g a=%g vmt=%g", params.max_isometric_force,
                      a, vmt);
        expectCheck(name, checkDerivatives(k, x, h));
      }
    }
  }
}

TEST(HillMuscle, RigidTendonGeometryAndEquilibrium) {
  for (const auto& params : {vastiParameters(), soleusParameters()}) {
    const HillMuscle m(params);
    const double lts = params.tendon_slack_length, F0 = params.max_isometric_force;
    const double lmt = lts + 0.9 * params.optimal_fiber_length, vmt = -0.3, a = 0.6;
    const MuscleOutputs<double> o = m.calcRigid(a, lmt, vmt);
    const double h = m.fiberHeight();
    EXPECT_NEAR(o.fiber_length * o.fiber_length, h * h + (lmt - lts) * (lmt - lts), 1e-15);
    EXPECT_NEAR(o.fiber_velocity, vmt * o.cos_pennation, 1e-15);
    EXPECT_DOUBLE_EQ(o.tendon_length, lts);
    EXPECT_NEAR(o.tendon_force, o.fiber_force * o.cos_pennation, 1e-9 * F0);
    EXPECT_NEAR(o.norm_tendon_force * F0, o.tendon_force, 1e-9 * F0);
    EXPECT_DOUBLE_EQ(o.musculotendon_power, -o.tendon_force * vmt);
    EXPECT_GT(o.musculotendon_power, 0.0);  // shortening under tension delivers work
    // identity with the elastic form: an elastic tendon carrying the rigid tendon force, at the
    // musculotendon length that gives the same fibre geometry and not stretching (dF~T/dt = 0),
    // is in equilibrium (implicit residual 0) with the same fibre state
    const double lmt_e = lmt + lts * (m.tendonCurve().normLength(o.norm_tendon_force) - 1.0);
    const MuscleOutputs<double> e = m.calcImplicit(a, o.norm_tendon_force, 0.0, lmt_e, vmt);
    EXPECT_NEAR(e.equilibrium_residual, 0.0, 1e-12);
    EXPECT_NEAR(e.fiber_length, o.fiber_length, 1e-14);
    EXPECT_NEAR(e.fiber_velocity, o.fiber_velocity, 1e-14);
    EXPECT_NEAR(e.active_fiber_power, o.active_fiber_power, 1e-9 * F0);
  }
}

TEST(HillMuscleDerivatives, ImplicitResidualDualAndDual2MatchFiniteDifferences) {
  for (const auto& params : {vastiParameters(), soleusParameters()}) {
    const HillMuscle m(params);
    const ImplicitKernel k{&m};
    for (double dft : {-2.0, 0.0, 3.0}) {
      VectorXd x(5);
      x << 0.7, 0.5, dft, mtLengthFor(m, 0.5, 0.95), -0.1;
      VectorXd h(5);
      h << 1e-4, 1e-4, 1e-3, 1e-5, 1e-4;
      char name[64];
      std::snprintf(name, sizeof name, "implicit F0=%g dFt=%g", params.max_isometric_force, dft);
      expectCheck(name, checkDerivatives(k, x, h));
    }
  }
}

TEST(HillMuscleDerivatives, CurvesAndActivationDualAndDual2MatchFiniteDifferences) {
  const auto tendon = TendonForceLengthCurve::fromStrainAtMaxForce(0.049, true);
  auto curves = [&](const auto& x) {
    using T = typename std::decay_t<decltype(x)>::Scalar;
    VectorX<T> y(6);
    y << activeForceLengthMultiplier(x(0)), passiveForceLengthMultiplier(x(0)),
        forceVelocityMultiplier(x(1)), forceVelocityMultiplierInverse(x(2)),
        tendon.force(x(3)), tendon.normLength(x(2));
    return y;
  };
  for (double l : {0.6, 1.0, 1.4}) {
    for (double v : {-0.8, 0.0, 0.6}) {
      VectorXd x(4);
      x << l, v, 0.9, 1.03;
      VectorXd h = VectorXd::Constant(4, 1e-4);
      expectCheck("curves", checkDerivatives(curves, x, h));
    }
  }
  const ActivationDynamics act;
  auto rate = [&](const auto& x) {
    using T = typename std::decay_t<decltype(x)>::Scalar;
    VectorX<T> y(1);
    y << act.calcActivationRate(x(0), x(1));
    return y;
  };
  for (double e : {0.0, 0.5, 1.0})
    for (double a : {0.01, 0.45, 0.9}) {
      VectorXd x(2);
      x << e, a;
      expectCheck("activation", checkDerivatives(rate, x, VectorXd::Constant(2, 1e-4)));
    }
}

}  // namespace
}  // namespace dynopt::bodies

// --- passive-stiffness parameters (passive_strain_at_max_force, passive_force_scale) ----------

namespace dynopt::bodies {
namespace {

TEST(PassiveCurve, DefaultsAreTheDeGrooteCurveBitForBit) {
  const PassiveForceLengthCurve def{};
  const auto made = PassiveForceLengthCurve::make(0.6, 1.0);
  for (double l = 0.3; l <= 1.9; l += 0.0137) {
    EXPECT_EQ(def.force(l), passiveForceLengthMultiplier(l)) << l;
    EXPECT_EQ(made.force(l), passiveForceLengthMultiplier(l)) << l;
  }
  // a muscle with the default parameters uses that curve
  const HillMuscle m(vastiParameters());
  const double lmt = mtLengthFor(m, 0.0, 1.3);
  const auto o = m.calcRigid(0.2, lmt, 0.05);
  EXPECT_EQ(o.passive_force_multiplier, passiveForceLengthMultiplier(o.norm_fiber_length));
}

TEST(PassiveCurve, StrainAtMaxForceAndScale) {
  for (double e0 : {0.2, 0.6, 1.5})
    for (double s : {0.0, 0.1, 0.25, 1.0, 3.0}) {
      const auto c = PassiveForceLengthCurve::make(e0, s);
      EXPECT_EQ(c.force(1.0), 0.0);
      EXPECT_NEAR(c.force(1.0 + e0), s, 1e-12 * (1.0 + s)) << e0 << " " << s;
      // the scale multiplies the whole curve; e0 stretches it along the length axis
      for (double l : {0.7, 1.1, 1.4})
        EXPECT_NEAR(c.force(l), s * PassiveForceLengthCurve::make(e0, 1.0).force(l), 1e-14);
      for (double l : {0.9, 1.05, 1.2})
        EXPECT_NEAR(PassiveForceLengthCurve::make(e0, 1.0).force(1.0 + (l - 1.0) * e0 / 0.6),
                    passiveForceLengthMultiplier(l), 1e-12);
    }
  EXPECT_THROW(PassiveForceLengthCurve::make(0.0, 1.0), InputError);
  EXPECT_THROW(PassiveForceLengthCurve::make(0.6, -0.1), InputError);
  HillMuscleParameters p;
  p.passive_strain_at_max_force = -1.0;
  EXPECT_THROW(HillMuscle{p}, InputError);
  p = {};
  p.passive_force_scale = -1.0;
  EXPECT_THROW(HillMuscle{p}, InputError);
  // a muscle's passive fibre force follows its parameters
  p = vastiParameters();
  p.passive_strain_at_max_force = 0.3;
  p.passive_force_scale = 0.25;
  const HillMuscle m(p);
  const double lm = 1.3 * p.optimal_fiber_length, h = m.fiberHeight();
  const double lmt = p.tendon_slack_length + std::sqrt(lm * lm - h * h);  // rigid: l^M = 1.3
  const auto o = m.calcRigid(0.0, lmt, 0.0);
  EXPECT_NEAR(o.norm_fiber_length, 1.3, 1e-12);
  EXPECT_NEAR(o.passive_fiber_force, p.max_isometric_force * 0.25, 1e-9 * p.max_isometric_force);
}

TEST(PassiveCurveDerivatives, NonDefaultCurvesAndMusclesMatchFiniteDifferences) {
  for (const auto& [e0, s] : {std::pair{0.3, 0.5}, std::pair{1.2, 2.0}, std::pair{0.6, 0.1}}) {
    const auto c = PassiveForceLengthCurve::make(e0, s);
    auto curve = [&](const auto& x) {
      using T = typename std::decay_t<decltype(x)>::Scalar;
      VectorX<T> y(1);
      y << c.force(x(0));
      return y;
    };
    for (double l : {0.6, 1.0, 1.25, 1.5}) {
      VectorXd x(1);
      x << l;
      char name[64];
      std::snprintf(name, sizeof name, "passive e0=%g s=%g l=%g", e0, s, l);
      expectCheck(name, checkDerivatives(curve, x, VectorXd::Constant(1, 1e-4)));
    }
    // the muscle kernels with that curve (rigid and elastic tendon)
    HillMuscleParameters p = soleusParameters();
    p.passive_strain_at_max_force = e0;
    p.passive_force_scale = s;
    const HillMuscle m(p);
    for (double a : {0.0, 0.6}) {
      VectorXd xr(3);
      xr << a, mtLengthFor(m, 0.0, 1.25), 0.1;
      VectorXd hr(3);
      hr << 1e-4, 1e-5, 1e-4;
      char name[64];
      std::snprintf(name, sizeof name, "rigid e0=%g s=%g a=%g", e0, s, a);
      expectCheck(name, checkDerivatives(RigidKernel{&m}, xr, hr));
      VectorXd xe(4);
      xe << a, 0.3, mtLengthFor(m, 0.3, 1.2), -0.2;
      VectorXd he(4);
      he << 1e-4, 1e-4, 1e-5, 1e-4;
      std::snprintf(name, sizeof name, "explicit e0=%g s=%g a=%g", e0, s, a);
      expectCheck(name, checkDerivatives(ExplicitKernel{&m}, xe, he));
    }
  }
}

}  // namespace
}  // namespace dynopt::bodies
