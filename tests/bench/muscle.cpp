/// \file muscle.cpp
/// Benchmark of the per-muscle kernels (plain main, prints medians over repeats):
///  - explicit contraction dynamics dFt/dt = f(a, Ft, l^MT, v^MT) in double, and its 1 x 4
///    Jacobian by one `Dual` pass (chunk 4);
///  - the full explicit output struct, the implicit residual and its 1 x 5 Jacobian (2 passes);
///  - the Dual2 Hessian of dFt/dt (4 x 4, one pass);
///  - activation dynamics, Bhargava metabolics and ground contact for comparison.
/// Each sample times `kCalls` evaluations over `kStates` varied states; the median of
/// `kRepeats` samples is reported in microseconds per call.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bodies/contact/ground_contact.hpp"
#include "bodies/metabolics/bhargava2004_metabolics.hpp"
#include "bodies/muscle/hill_muscle.hpp"

namespace {

using namespace dynopt;
using namespace dynopt::bodies;

constexpr int kStates = 64;
constexpr int kCalls = 20000;
constexpr int kRepeats = 15;

volatile double g_sink = 0.0;

template <class F>
double medianMicroseconds(F&& body) {
  std::vector<double> samples;
  for (int r = 0; r < kRepeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    double acc = 0.0;
    for (int i = 0; i < kCalls; ++i) acc += body(i % kStates);
    const auto t1 = std::chrono::steady_clock::now();
    g_sink = g_sink + acc;
    samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / kCalls);
  }
  std::nth_element(samples.begin(), samples.begin() + kRepeats / 2, samples.end());
  return samples[kRepeats / 2];
}

Dual seed(double v, int k) {
  Dual d(v);
  if (k >= 0) d.derivatives()(k) = 1.0;
  return d;
}

Dual2 seed2(double v, int k) {
  Dual inner(v);
  if (k >= 0) inner.derivatives()(k) = 1.0;
  Dual2 d(inner);
  if (k >= 0) d.derivatives()(k) = Dual(1.0);
  return d;
}

}  // namespace

int main() {
  HillMuscleParameters p;  // soleus-like, pennated
  p.max_isometric_force = 4000.0;
  p.optimal_fiber_length = 0.05;
  p.tendon_slack_length = 0.25;
  p.pennation_at_optimal = 0.436;
  const HillMuscle muscle(p);

  struct State { double a, ft, dft, lmt, vmt; };
  std::vector<State> states;
  for (int i = 0; i < kStates; ++i) {
    const double a = 0.02 + 0.96 * ((i * 37) % kStates) / double(kStates);
    const double ft = 0.05 + 1.0 * ((i * 11) % kStates) / double(kStates);
    const double lm = 0.7 + 0.6 * ((i * 23) % kStates) / double(kStates);
    const double lmt = p.tendon_slack_length * muscle.tendonCurve().normLength(ft) +
                       std::sqrt(lm * lm * 0.0025 - muscle.fiberHeight() * muscle.fiberHeight());
    const double vmt = -0.5 + 1.0 * ((i * 5) % kStates) / double(kStates);
    states.push_back({a, ft, 2.0 * (vmt), lmt, vmt});
  }

  std::printf("dynopt bench_muscle: median of %d samples x %d calls (us per call, per muscle)\n",
              kRepeats, kCalls);

  const double t_explicit = medianMicroseconds([&](int i) {
    const State& s = states[i];
    return muscle.calcNormTendonForceDerivative(s.a, s.ft, s.lmt, s.vmt);
  });
  std::printf("  explicit dFt/dt                      double  %8.3f us\n", t_explicit);

  const double t_explicit_jac = medianMicroseconds([&](int i) {
    const State& s = states[i];
    const Dual d = muscle.calcNormTendonForceDerivative(seed(s.a, 0), seed(s.ft, 1),
                                                        seed(s.lmt, 2), seed(s.vmt, 3));
    return d.derivatives().sum();
  });
  std::printf("  explicit dFt/dt + 1x4 Jacobian       Dual    %8.3f us  (%.1fx double)\n",
              t_explicit_jac, t_explicit_jac / t_explicit);

  const double t_outputs = medianMicroseconds([&](int i) {
    const State& s = states[i];
    return muscle.calcExplicit(s.a, s.ft, s.lmt, s.vmt).tendon_force;
  });
  std::printf("  explicit, all outputs                double  %8.3f us\n", t_outputs);

  const double t_outputs_jac = medianMicroseconds([&](int i) {
    const State& s = states[i];
    const MuscleOutputs<Dual> o =
        muscle.calcExplicit(seed(s.a, 0), seed(s.ft, 1), seed(s.lmt, 2), seed(s.vmt, 3));
    return o.norm_tendon_force_derivative.derivatives().sum() +
           o.tendon_force.derivatives().sum();
  });
  std::printf("  explicit, all outputs + Jacobians    Dual    %8.3f us\n", t_outputs_jac);

  const double t_implicit = medianMicroseconds([&](int i) {
    const State& s = states[i];
    return muscle.calcImplicitResidual(s.a, s.ft, s.dft, s.lmt, s.vmt);
  });
  std::printf("  implicit residual                    double  %8.3f us\n", t_implicit);

  const double t_implicit_jac = medianMicroseconds([&](int i) {
    const State& s = states[i];
    // 5 inputs: two chunk-4 passes (a, Ft, dFt, l^MT) then (v^MT)
    const Dual r1 = muscle.calcImplicitResidual(seed(s.a, 0), seed(s.ft, 1), seed(s.dft, 2),
                                                seed(s.lmt, 3), seed(s.vmt, -1));
    const Dual r2 = muscle.calcImplicitResidual(seed(s.a, -1), seed(s.ft, -1), seed(s.dft, -1),
                                                seed(s.lmt, -1), seed(s.vmt, 0));
    return r1.derivatives().sum() + r2.derivatives()(0);
  });
  std::printf("  implicit residual + 1x5 Jacobian     Dual    %8.3f us  (2 passes)\n",
              t_implicit_jac);

  const double t_hessian = medianMicroseconds([&](int i) {
    const State& s = states[i];
    const Dual2 d = muscle.calcNormTendonForceDerivative(seed2(s.a, 0), seed2(s.ft, 1),
                                                         seed2(s.lmt, 2), seed2(s.vmt, 3));
    return d.derivatives()(1).derivatives()(2);
  });
  std::printf("  explicit dFt/dt + 4x4 Hessian        Dual2   %8.3f us\n", t_hessian);

  const double t_act = medianMicroseconds([&](int i) {
    const State& s = states[i];
    return muscle.calcActivationRate(s.a + 0.1, s.a);
  });
  std::printf("  activation rate                      double  %8.3f us\n", t_act);

  const MetabolicMuscleParameters mp = MetabolicMuscleParameters::fromMuscle(p, 0.8);
  const Bhargava2004Metabolics bhargava;
  const double t_met = medianMicroseconds([&](int i) {
    const State& s = states[i];
    const MuscleOutputs<double> o = muscle.calcImplicit(s.a, s.ft, s.dft, s.lmt, s.vmt);
    return bhargava.calcRates(mp, metabolicInputs(s.a, s.a, o)).total;
  });
  std::printf("  implicit outputs + Bhargava rates    double  %8.3f us\n", t_met);

  const GroundContact contact;
  const double t_contact = medianMicroseconds([&](int i) {
    const State& s = states[i];
    const Vector3<double> pos(0.1, -1e-4 * s.a, 0.0), vel(s.vmt, 0.1 * s.vmt, 0.02);
    return contact.calcForce(pos, vel)(1);
  });
  std::printf("  ground contact force                 double  %8.3f us\n", t_contact);

  const double t_contact_jac = medianMicroseconds([&](int i) {
    const State& s = states[i];
    // 6 inputs: (p_x, p_y, p_z, v_x) then (v_y, v_z)
    const Vector3<Dual> p1(seed(0.1, 0), seed(-1e-4 * s.a, 1), seed(0.0, 2));
    const Vector3<Dual> v1(seed(s.vmt, 3), seed(0.1 * s.vmt, -1), seed(0.02, -1));
    const Vector3<Dual> p2(seed(0.1, -1), seed(-1e-4 * s.a, -1), seed(0.0, -1));
    const Vector3<Dual> v2(seed(s.vmt, -1), seed(0.1 * s.vmt, 0), seed(0.02, 1));
    return contact.calcForce(p1, v1)(1).derivatives().sum() +
           contact.calcForce(p2, v2)(0).derivatives().sum();
  });
  std::printf("  ground contact force + 3x6 Jacobian  Dual    %8.3f us  (2 passes)\n",
              t_contact_jac);
  return 0;
}
