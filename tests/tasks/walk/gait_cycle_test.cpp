// The gait measures of a half cycle (tasks/walk/gait_cycle.hpp) on analytic curves whose
// answers are known: a right-leg stride given as functions of % of the stride from heel
// strike, cut into the half cycle (right side on the first half, left = the stride's second
// half) with heel strike 0.08 s after t0, so the rebuilding, the rotation to heel strike and
// every measure are checked against the functions they came from.
#include "tasks/walk/gait_cycle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>

#include "engine/core/error.hpp"

using namespace dynopt;
using namespace dynopt::tasks;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kT = 0.55, kT0 = 0.1, kHs = 0.08, kV = 1.35, kMass = 70.0, kG = 9.81;
constexpr double kBw = kMass * kG, kStance = 62.0;
constexpr int kRows = 221;

/// Phase in % of the stride from heel strike of half-cycle time t (first half) plus `shift` %.
double percentAt(double t, double shift) {
  const double p = 100.0 * (t - kT0 - kHs) / (2.0 * kT) + shift;
  return std::fmod(std::fmod(p, 100.0) + 100.0, 100.0);
}

double stanceU(double p) { return p / kStance; }
/// Right vertical force (N) at p: 30 N + a double hump over stance, 0 in swing.
double vertical(double p) {
  if (p >= kStance) return 0.0;
  const double u = stanceU(p);
  return 30.0 + kBw * (0.9 * std::sin(kPi * u) + 0.25 * std::sin(3 * kPi * u));
}
double foreAft(double p) { return p < kStance ? -0.2 * kBw * std::sin(2 * kPi * stanceU(p)) : 0; }
double lateral(double p) { return p < kStance ? 0.05 * kBw * std::sin(kPi * stanceU(p)) : 0.0; }
/// Knee flexion (deg): 5 + a 15 deg bump at 15 % and a 60 deg bump at 72 %.
double kneeFlexion(double p) {
  const auto bump = [&](double c, double w) {
    double d = std::fmod(p - c + 150.0, 100.0) - 50.0;  // periodic distance
    return std::exp(-(d / w) * (d / w));
  };
  return 5.0 + 15.0 * bump(15.0, 6.0) + 60.0 * bump(72.0, 10.0);
}
double hip(double p) { return 25.0 * std::cos(2 * kPi * p / 100.0); }
double ankle(double p) { return 10.0 * std::sin(2 * kPi * p / 100.0); }
/// 0.05 + 0.5 w(p), w a trapezoid rising over [a - 1, a + 1] and falling over [b - 1, b + 1]
/// (periodic: b < a wraps), crossing the 25 % level at a - 0.5 and b + 0.5.
double pulse(double p, double a, double b) {
  const double L = std::fmod(b - a + 100.0, 100.0), g = std::fmod(p - a + 101.0, 100.0);
  const double w = g < 2.0 ? g / 2.0 : g <= L ? 1.0 : g < L + 2.0 ? 1.0 - (g - L) / 2.0 : 0.0;
  return 0.05 + 0.5 * w;
}

/// The half cycle cut from the stride functions.
HalfCycle halfCycle() {
  HalfCycle h;
  h.mass = kMass;
  h.gravity = kG;
  for (int k = 0; k < kRows; ++k) {
    const double t = kT0 + kT * k / (kRows - 1);
    h.time.push_back(t);
    h.pelvis_forward.push_back(0.2 + kV * (t - kT0));
    h.pelvis_lateral.push_back(0.02 * std::sin(kPi * (t - kT0) / kT));
    h.metabolic_rate.push_back(300.0 + 100.0 * std::sin(2 * kPi * (t - kT0) / kT));
    for (auto [leg, shift] : {std::pair{&h.right, 0.0}, std::pair{&h.left, 50.0}}) {
      const double p = percentAt(t, shift), mirror = shift == 0.0 ? 1.0 : -1.0;
      leg->grf[0].push_back(foreAft(p));
      leg->grf[1].push_back(vertical(p));
      leg->grf[2].push_back(mirror * lateral(p));
      leg->hip_flexion.push_back(hip(p) * kPi / 180);
      leg->knee_angle.push_back(-kneeFlexion(p) * kPi / 180);
      leg->ankle_angle.push_back(ankle(p) * kPi / 180);
    }
  }
  MuscleSeries sol{"e/soleus_r", {}, {}}, ta{"e/tib_ant_r", {}, {}}, back{"e/ercspn", {}, {}};
  for (double t : h.time) {
    sol.first.push_back(pulse(percentAt(t, 0.0), 10.0, 50.0));
    sol.second.push_back(pulse(percentAt(t, 50.0), 10.0, 50.0));
    ta.first.push_back(pulse(percentAt(t, 0.0), 85.0, 15.0));
    ta.second.push_back(pulse(percentAt(t, 50.0), 85.0, 15.0));
    back.first.push_back(0.02);
    back.second.push_back(0.02);
  }
  h.muscles = {sol, ta, back};
  return h;
}

/// max of f over [a, b] by dense sampling.
double maxOver(const std::function<double(double)>& f, double a, double b) {
  double m = -1e300;
  for (int i = 0; i <= 200000; ++i) m = std::max(m, f(a + (b - a) * i / 200000));
  return m;
}

}  // namespace

TEST(GaitCycle, PulseHelperCrossesWhereItSays) {
  // the test's own pulse: 25 % level (0.05 + 0.125) at a - 0.5 and b + 0.5, wrapping too
  EXPECT_NEAR(pulse(9.5, 10, 50), 0.175, 1e-12);
  EXPECT_NEAR(pulse(50.5, 10, 50), 0.175, 1e-12);
  EXPECT_NEAR(pulse(30, 10, 50), 0.55, 1e-12);
  EXPECT_NEAR(pulse(70, 10, 50), 0.05, 1e-12);
  EXPECT_NEAR(pulse(84.5, 85, 15), 0.175, 1e-12);
  EXPECT_NEAR(pulse(15.5, 85, 15), 0.175, 1e-12);
  EXPECT_NEAR(pulse(99, 85, 15), 0.55, 1e-12);
  EXPECT_NEAR(pulse(50, 85, 15), 0.05, 1e-12);
}

TEST(GaitCycle, MeasuresOfAnAnalyticStride) {
  const GaitResult r = analyseGait(halfCycle());
  const auto& j = r.metrics;
  const double travel = kV * kT;
  EXPECT_NEAR(j["speed_m_per_min"].get<double>(), 60.0 * kV, 1e-9);
  EXPECT_NEAR(j["stride_length_m"].get<double>(), 2.0 * travel, 1e-12);
  EXPECT_NEAR(j["cadence_steps_per_min"].get<double>(), 60.0 / kT, 1e-9);
  // heel strike and stance: the jump from 0 to 30 N is blurred over one row (1.1 s / 440)
  const double row = 2.0 * kT / (2 * (kRows - 1));
  EXPECT_NEAR(j["heel_strike_time_s"].get<double>(), kT0 + kHs, row);
  EXPECT_NEAR(j["stance_fraction"].get<double>(), kStance / 100.0, 2.0 * row / (2.0 * kT));
  // metabolic rate: the sine integrates to zero over the half cycle (trapezoid exact here)
  EXPECT_NEAR(j["metabolic_rate_W_per_kg"].get<double>(), 300.0 / kMass, 1e-9);
  EXPECT_NEAR(j["cost_of_transport_J_per_kg_m"].get<double>(), 300.0 * kT / (kMass * travel),
              1e-9);
  // ground-force peaks (in the first and second half of stance) and the valley at mid-stance
  const auto g = [](double p) { return vertical(p) / kBw; };
  const double p1 = maxOver(g, 0.0, 0.5 * kStance), p2 = maxOver(g, 0.5 * kStance, kStance);
  EXPECT_NEAR(j["peak_vertical_grf_bw"][0].get<double>(), p1, 2e-3);
  EXPECT_NEAR(j["peak_vertical_grf_bw"][1].get<double>(), p2, 2e-3);
  EXPECT_NEAR(j["valley_vertical_grf_bw"].get<double>(), g(0.5 * kStance), 2e-3);
  EXPECT_NEAR(j["valley_vertical_grf_percent"].get<double>(), 0.5 * kStance, 0.5);
  EXPECT_GT(p1, g(0.5 * kStance) + 0.1);
  // knee flexion peaks: the 15 deg bump at 15 % (+5) in stance, the 60 deg bump in swing
  EXPECT_NEAR(j["knee_flexion_stance_peak_deg"].get<double>(), 20.0, 0.05);
  EXPECT_NEAR(j["knee_flexion_swing_peak_deg"].get<double>(), 65.0, 0.05);
  EXPECT_NEAR(j["pelvis_lateral_excursion_m"].get<double>(), 0.04, 1e-4);
  // excitation intervals, one wrapping through 0 %; the constant midline muscle is quiet
  const auto& ex = j["excitations"];
  ASSERT_EQ(ex["soleus_r"]["on_off_percent"].size(), 1u);
  EXPECT_NEAR(ex["soleus_r"]["on_off_percent"][0][0].get<double>(), 9.5, 0.25);
  EXPECT_NEAR(ex["soleus_r"]["on_off_percent"][0][1].get<double>(), 50.5, 0.25);
  ASSERT_EQ(ex["tib_ant_r"]["on_off_percent"].size(), 1u);
  EXPECT_NEAR(ex["tib_ant_r"]["on_off_percent"][0][0].get<double>(), 84.5, 0.25);
  EXPECT_NEAR(ex["tib_ant_r"]["on_off_percent"][0][1].get<double>(), 15.5, 0.25);
  EXPECT_TRUE(ex["ercspn"]["on_off_percent"].empty());
  EXPECT_NEAR(ex["soleus_r"]["max"].get<double>(), 0.55, 1e-9);
}

TEST(GaitCycle, CurvesAreTheStrideFromHeelStrike) {
  const GaitResult r = analyseGait(halfCycle());
  const std::vector<std::string> want = {"percent",          "grf_vertical_bw", "grf_fore_aft_bw",
                                         "grf_lateral_bw",   "hip_flexion_deg", "knee_flexion_deg",
                                         "ankle_angle_deg",  "e/soleus_r",      "e/tib_ant_r",
                                         "e/ercspn"};
  EXPECT_EQ(r.columns, want);
  ASSERT_EQ(r.curves[0].size(), 101u);
  // the detected heel strike is within a row of the true one: compare away from the jumps
  const double shift = 100.0 * (r.metrics["heel_strike_time_s"].get<double>() - kT0 - kHs) /
                       (2.0 * kT);
  for (int i = 0; i <= 100; ++i) {
    const double p = i + shift;
    EXPECT_EQ(r.curves[0][i], i);
    if (i > 1 && i < kStance - 1) {
      EXPECT_NEAR(r.curves[1][i], vertical(p) / kBw, 3e-3) << i;
      EXPECT_NEAR(r.curves[2][i], foreAft(p) / kBw, 3e-3) << i;
      EXPECT_NEAR(r.curves[3][i], lateral(p) / kBw, 1e-3) << i;  // the left side mirrored
    }
    EXPECT_NEAR(r.curves[4][i], hip(p), 0.05) << i;
    EXPECT_NEAR(r.curves[5][i], kneeFlexion(p), 0.1) << i;
    EXPECT_NEAR(r.curves[6][i], ankle(p), 0.05) << i;
  }
  // the CSV: header and 101 rows
  std::istringstream in(r.curves_csv);
  std::string line;
  int lines = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "percent,grf_vertical_bw,grf_fore_aft_bw,grf_lateral_bw,hip_flexion_deg,"
                  "knee_flexion_deg,ankle_angle_deg,e/soleus_r,e/tib_ant_r,e/ercspn");
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 101);
}

TEST(GaitCycle, FeetThatNeverLiftOrNeverLandAreErrors) {
  HalfCycle h = halfCycle();
  for (auto* leg : {&h.right, &h.left}) std::fill(leg->grf[1].begin(), leg->grf[1].end(), 500.0);
  EXPECT_THROW(
      {
        try {
          analyseGait(h);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("never leaves the ground"), std::string::npos);
          throw;
        }
      },
      InputError);
  for (auto* leg : {&h.right, &h.left}) std::fill(leg->grf[1].begin(), leg->grf[1].end(), 0.0);
  EXPECT_THROW(analyseGait(h), InputError);
  h = halfCycle();
  h.mass = 0.0;
  EXPECT_THROW(analyseGait(h), InputError);
}
