/// Tests of the smooth Bhargava (2004) and Umberger (2003) metabolic models against hand
/// computations from the published equations (written out here independently of the kernels).
#include <cmath>
#include <numbers>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "bodies/metabolics/bhargava2004_metabolics.hpp"
#include "bodies/metabolics/muscle_metabolics.hpp"
#include "bodies/metabolics/umberger2003_metabolics.hpp"
#include "bodies/muscle/hill_muscle.hpp"
#include "bodies/muscle/muscle_curves.hpp"
#include "engine/core/error.hpp"
#include "tests/bodies/muscle/ad_check.hpp"

namespace dynopt::bodies {
namespace {

using Eigen::VectorXd;

// A 1000 N, 0.1 m muscle: m = 1000 / 0.25e6 * 1059.7 * 0.1 = 0.42388 kg.
constexpr double kF0 = 1000.0;
constexpr double kLopt = 0.1;
constexpr double kMass = 1000.0 / 0.25e6 * 1059.7 * 0.1;

MetabolicMuscleParameters muscleParams(double r) {
  MetabolicMuscleParameters p;
  p.mass = kMass;
  p.slow_twitch_fraction = r;
  p.optimal_fiber_length = kLopt;
  p.max_contraction_velocity = 10.0;
  return p;
}

/// Inputs of an isometric, fully excited fibre at normalised length l.
MetabolicInputs<double> isometricFull(double l) {
  const double fl = activeForceLengthMultiplier(l);
  MetabolicInputs<double> in;
  in.excitation = 1.0;
  in.activation = 1.0;
  in.norm_fiber_length = l;
  in.fiber_velocity = 0.0;
  in.active_fiber_force = kF0 * fl * forceVelocityMultiplier(0.0);
  in.isometric_active_fiber_force = kF0 * fl;
  in.passive_fiber_force = kF0 * passiveForceLengthMultiplier(l);
  in.active_force_length_multiplier = fl;
  return in;
}

TEST(MuscleMass, FromPcsaAndDensity) {
  EXPECT_NEAR(muscleMass(kF0, kLopt), 0.42388, 1e-12);
  // Gait2354 soleus: 4000 N, 0.05 m -> 4000 / 0.25e6 * 1059.7 * 0.05 = 0.84776 kg
  EXPECT_NEAR(muscleMass(4000.0, 0.05), 0.84776, 1e-12);
  HillMuscleParameters hp;
  hp.max_isometric_force = 4000.0;
  hp.optimal_fiber_length = 0.05;
  const auto mp = MetabolicMuscleParameters::fromMuscle(hp, 0.8);
  EXPECT_NEAR(mp.mass, 0.84776, 1e-12);
  EXPECT_EQ(mp.slow_twitch_fraction, 0.8);
  EXPECT_THROW(MetabolicMuscleParameters::fromMuscle(hp, 1.2), InputError);
  EXPECT_NEAR(BasalMetabolicRate{}.calc(75.0), 90.0, 1e-12);
}

// --- Bhargava et al. (2004) ------------------------------------------------------------------

TEST(Bhargava2004, FullyExcitedIsometricHeatRateMatchesHandComputation) {
  const Bhargava2004Metabolics model;
  for (double r : {0.0, 0.5, 0.8}) {
    for (double l : {0.8, 1.2}) {
      const auto rates = model.calcRates(muscleParams(r), isometricFull(l));
      // Hand: u = 1 -> sin(pi/2) = 1, 1 - cos(pi/2) = 1.
      const double adot = kMass * (40.0 * r + 133.0 * (1.0 - r));
      const double L = (l <= 1.0) ? l : -2.0 * l + 3.0;  // 0.5 < l < 1.5
      const double mdot = kMass * L * (74.0 * r + 111.0 * (1.0 - r));
      EXPECT_NEAR(rates.activation_heat, adot, 1e-12 * adot);
      EXPECT_NEAR(rates.maintenance_heat, mdot, 1e-8 * mdot);  // smoothing ~e^(-40) here
      EXPECT_NEAR(rates.shortening_heat, 0.0, 1e-12);          // v = 0
      EXPECT_NEAR(rates.mechanical_work, 0.0, 1e-12);
      EXPECT_NEAR(rates.total, adot + mdot, 1e-8 * (adot + mdot));
      if (r == 0.5 && l == 0.8)
        std::printf("  Bhargava isometric u=1 r=0.5 l=0.8: A %.6f M %.6f total %.6f W\n",
                    rates.activation_heat, rates.maintenance_heat, rates.total);
    }
  }
  // At the corner l = 1 the softplus rounding lowers L(1) = 1 by at most 3 w ln 2 = 1.04 %.
  const auto at1 = model.calcRates(muscleParams(0.5), isometricFull(1.0));
  const double mdot1 = kMass * 1.0 * (74.0 * 0.5 + 111.0 * 0.5);
  EXPECT_LT(at1.maintenance_heat, mdot1);
  EXPECT_GT(at1.maintenance_heat, mdot1 * (1.0 - 3.0 * 0.005 * std::log(2.0)) - 1e-12);
}

TEST(Bhargava2004, ShorteningMuscleHeatAndWorkMatchHandComputation) {
  const Bhargava2004Metabolics model;
  const double r = 0.5, u = 0.6, l = 0.9, v = -0.35;  // m/s, shortening
  const double vnorm = v / (10.0 * kLopt);
  MetabolicInputs<double> in;
  in.excitation = u;
  in.activation = 0.55;
  in.norm_fiber_length = l;
  in.fiber_velocity = v;
  in.isometric_active_fiber_force = kF0 * 0.55 * activeForceLengthMultiplier(l);
  in.active_fiber_force = in.isometric_active_fiber_force * forceVelocityMultiplier(vnorm);
  in.passive_fiber_force = 0.0;
  in.active_force_length_multiplier = activeForceLengthMultiplier(l);
  const auto rates = model.calcRates(muscleParams(r), in);

  const double u_st = std::sin(std::numbers::pi / 2 * u), u_ft = 1.0 - std::cos(std::numbers::pi / 2 * u);
  const double adot = kMass * (40.0 * r * u_st + 133.0 * (1 - r) * u_ft);
  const double mdot = kMass * l * (74.0 * r * u_st + 111.0 * (1 - r) * u_ft);
  const double alpha = 0.16 * in.isometric_active_fiber_force + 0.18 * in.active_fiber_force;
  const double sdot = -alpha * v;
  const double wdot = -in.active_fiber_force * v;
  std::printf("  Bhargava shortening: A %.6f M %.6f S %.6f W %.6f (hand W %.6f) W\n",
              rates.activation_heat, rates.maintenance_heat, rates.shortening_heat,
              rates.mechanical_work, wdot);
  EXPECT_GT(wdot, 0.0);
  EXPECT_NEAR(rates.activation_heat, adot, 1e-12 * adot);
  EXPECT_NEAR(rates.maintenance_heat, mdot, 1e-8 * mdot);
  EXPECT_NEAR(rates.shortening_heat, sdot, 1e-10 * sdot);  // tanh(350) blend exact to 1e-300
  EXPECT_NEAR(rates.mechanical_work, wdot, 1e-12 * wdot);
  EXPECT_NEAR(rates.total, adot + mdot + sdot + wdot, 1e-8 * rates.total);
}

TEST(Bhargava2004, LengtheningAndNegativePowerClamp) {
  Bhargava2004Parameters p;
  const double v = 0.5;  // m/s lengthening
  MetabolicInputs<double> in = isometricFull(1.1);
  in.excitation = 0.05;
  in.activation = 0.05;
  in.isometric_active_fiber_force *= 0.05;
  in.active_fiber_force = in.isometric_active_fiber_force * 1.7;
  in.fiber_velocity = v;
  p.forbid_negative_total_power = false;
  const auto raw = Bhargava2004Metabolics(p).calcRates(muscleParams(0.5), in);
  EXPECT_NEAR(raw.shortening_heat, -0.157 * in.active_fiber_force * v, 1e-10);
  EXPECT_NEAR(raw.mechanical_work, -in.active_fiber_force * v, 1e-10);
  EXPECT_LT(raw.total, 0.0);
  const auto clamped = Bhargava2004Metabolics{}.calcRates(muscleParams(0.5), in);
  EXPECT_GE(clamped.total, 0.0);
  EXPECT_LT(clamped.total, 0.01 * kMass);  // softplus width
  p.include_negative_work = false;
  const auto pos = Bhargava2004Metabolics(p).calcRates(muscleParams(0.5), in);
  EXPECT_NEAR(pos.mechanical_work, 0.0, 1e-12);
}

// --- Umberger et al. (2003) --------------------------------------------------------------------

TEST(Umberger2003, FullyExcitedIsometricHeatRateMatchesHandComputation) {
  const Umberger2003Metabolics model;
  for (double r : {0.2, 0.5}) {
    for (double l : {0.9, 1.2}) {
      const auto in = isometricFull(l);
      const auto rates = model.calcRates(muscleParams(r), in);
      // Hand: A = u = 1, A^0.6 = 1, S = 1.5, h_AM = 1.28 %FT + 25 (W/kg)
      const double pct_ft = 100.0 * (1.0 - r);
      double h_am = (1.28 * pct_ft + 25.0) * 1.0 * 1.5;
      if (l > 1.0) h_am = (0.4 * (1.28 * pct_ft + 25.0) +
                           0.6 * (1.28 * pct_ft + 25.0) * activeForceLengthMultiplier(l)) *
                          1.5;
      const double expected = kMass * h_am;
      EXPECT_NEAR(rates.activation_heat, expected, 1e-7 * expected);
      EXPECT_NEAR(rates.shortening_heat, 0.0, 1e-12);
      EXPECT_NEAR(rates.mechanical_work, 0.0, 1e-12);
      EXPECT_NEAR(rates.total, expected, 1e-7 * expected);
    }
  }
}

TEST(Umberger2003, ShorteningMuscleHeatAndWorkMatchHandComputation) {
  const Umberger2003Metabolics model;
  const double r = 0.4, l = 0.95, u = 0.8, a = 0.6;
  const double v = -0.3;  // m/s = -3 l_opt/s
  MetabolicInputs<double> in;
  in.excitation = u;
  in.activation = a;
  in.norm_fiber_length = l;
  in.fiber_velocity = v;
  in.isometric_active_fiber_force = kF0 * a * activeForceLengthMultiplier(l);
  in.active_fiber_force = in.isometric_active_fiber_force * forceVelocityMultiplier(-0.3);
  in.passive_fiber_force = 0.0;
  in.active_force_length_multiplier = activeForceLengthMultiplier(l);
  const auto rates = model.calcRates(muscleParams(r), in);
  // Hand: u > a -> A = u; vbar = v / l_opt; vmax_FT = 10, vmax_ST = 4 l_opt/s
  const double A = u, vbar = v / kLopt;
  const double h_am = (128.0 * (1 - r) + 25.0) * std::pow(A, 0.6) * 1.5;
  const double h_sl = -((100.0 / 4.0) * vbar * r + (153.0 / 10.0) * vbar * (1 - r)) * A * A * 1.5;
  const double w = -in.active_fiber_force * v / kMass;
  EXPECT_NEAR(rates.activation_heat, kMass * h_am, 1e-7 * kMass * h_am);
  EXPECT_NEAR(rates.shortening_heat, kMass * h_sl, 1e-9 * kMass * h_sl);
  EXPECT_NEAR(rates.mechanical_work, kMass * w, 1e-12 * kMass * w);
  EXPECT_NEAR(rates.total, kMass * (h_am + h_sl + w), 1e-7 * rates.total);
  // relaxing (u < a): A = (u + a)/2
  in.excitation = 0.2;
  const auto relax = model.calcRates(muscleParams(r), in);
  const double A2 = 0.5 * (0.2 + a);
  EXPECT_NEAR(relax.activation_heat, kMass * (128.0 * (1 - r) + 25.0) * std::pow(A2, 0.6) * 1.5,
              1e-6 * relax.activation_heat);
}

TEST(Umberger2003, MinimumHeatRateOneWattPerKilogram) {
  const Umberger2003Metabolics model;
  MetabolicInputs<double> in = isometricFull(1.0);
  in.excitation = in.activation = 0.0;
  in.active_fiber_force = in.isometric_active_fiber_force = 0.0;
  const auto rates = model.calcRates(muscleParams(0.5), in);
  EXPECT_NEAR(rates.total, kMass * 1.0, kMass * 0.01 * std::log(2.0) + 1e-12);
}

// --- a muscle driven through the muscle kernel ---------------------------------------------------

TEST(Metabolics, FromMuscleOutputsAndTotals) {
  HillMuscleParameters hp;
  hp.max_isometric_force = kF0;
  hp.optimal_fiber_length = kLopt;
  const HillMuscle muscle(hp);
  const double ft = 0.5;
  const double lmt = hp.tendon_slack_length * muscle.tendonCurve().normLength(ft) + kLopt;
  const auto o = muscle.calcImplicit(0.7, ft, 0.0, lmt, -0.2);  // shortening fibre
  const auto in = metabolicInputs(0.8, 0.7, o);
  const auto mp = MetabolicMuscleParameters::fromMuscle(hp, 0.5);
  const auto rates = Bhargava2004Metabolics{}.calcRates(mp, in);
  EXPECT_NEAR(rates.mechanical_work, o.active_fiber_power, 1e-12 * o.active_fiber_power);
  EXPECT_GT(rates.mechanical_work, 0.0);
  const std::vector<MetabolicRates<double>> all = {rates, rates, rates};
  const auto sum = sumMetabolicRates<double>(all);
  EXPECT_NEAR(sum.total, 3.0 * rates.total, 1e-12 * sum.total);
  EXPECT_NEAR(totalMetabolicRate<double>(all, 90.0), 90.0 + 3.0 * rates.total, 1e-10);
}

// --- derivatives --------------------------------------------------------------------------------

template <class Model>
struct RatesKernel {
  const Model* model;
  MetabolicMuscleParameters muscle;
  template <class T>
  VectorX<T> operator()(const VectorX<T>& x) const {
    MetabolicInputs<T> in{x(0), x(1), x(2), x(3), x(4), x(5), x(6), x(7)};
    const MetabolicRates<T> r = model->calcRates(muscle, in);
    VectorX<T> y(5);
    y << r.activation_heat, r.maintenance_heat, r.shortening_heat, r.mechanical_work, r.total;
    return y;
  }
};

template <class Model>
void checkModelDerivatives(const Model& model, const char* name) {
  const RatesKernel<Model> k{&model, muscleParams(0.6)};
  // (u, a, l, v, F_CE, F_iso, F_PE, f_L): shortening, near-isometric, lengthening; near knots
  const double cases[][8] = {{0.7, 0.6, 0.9, -0.3, 500, 560, 0, 0.95},
                             {0.3, 0.5, 1.003, 2e-4, 480, 470, 2, 0.99},
                             {0.9, 0.8, 1.2, 0.25, 900, 640, 100, 0.8},
                             {0.5, 0.5, 1.49, -5e-4, 100, 110, 300, 0.3}};
  for (const auto& c : cases) {
    const VectorXd x = Eigen::Map<const VectorXd>(c, 8);
    VectorXd h(8);
    // velocity step well below the 1e-3 m/s switch width near v = 0, larger elsewhere (less
    // round-off in outputs that cancel, e.g. a clamped total)
    const double hv = std::fabs(c[3]) < 0.01 ? 1e-6 : 1e-4;
    h << 1e-4, 1e-4, 1e-5, hv, 1e-2, 1e-2, 1e-2, 1e-4;
    const auto r = testing::checkDerivatives(k, x, h);
    std::printf("  [%s v=%g] jac %.2e hess %.2e value %.2e\n", name, c[3], r.jacobian_error,
                r.hessian_error, r.value_error);
    EXPECT_LE(r.jacobian_error, 1e-6) << name;
    EXPECT_LE(r.hessian_error, 1e-6) << name;
    EXPECT_LE(r.value_error, 1e-14) << name;
    EXPECT_LE(r.gradient_error, 1e-12) << name;
  }
}

TEST(MetabolicsDerivatives, BhargavaDualAndDual2MatchFiniteDifferences) {
  checkModelDerivatives(Bhargava2004Metabolics{}, "Bhargava");
  Bhargava2004Parameters p;
  p.force_dependent_shortening = false;
  p.include_negative_work = false;
  p.enforce_minimum_heat_rate = true;
  checkModelDerivatives(Bhargava2004Metabolics{p}, "Bhargava-alt");
}

TEST(MetabolicsDerivatives, UmbergerDualAndDual2MatchFiniteDifferences) {
  checkModelDerivatives(Umberger2003Metabolics{}, "Umberger");
}

}  // namespace
}  // namespace dynopt::bodies
