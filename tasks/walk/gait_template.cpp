#include "tasks/walk/gait_template.hpp"

#include <cmath>
#include <numbers>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "tasks/results/run_folder.hpp"

namespace dynopt::tasks {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRad = kPi / 180.0;

/// Periodic distance of phase p from c, in [-1/2, 1/2).
double dist(double p, double c) { return std::fmod(p - c + 10.5, 1.0) - 0.5; }

/// Value (deg) and slope (deg per unit phase) of a pattern.
struct Deg {
  double v = 0.0, dv = 0.0;
  Deg operator+(const Deg& o) const { return {v + o.v, dv + o.dv}; }
  Deg operator*(double s) const { return {s * v, s * dv}; }
};
Deg constant(double c) { return {c, 0.0}; }
Deg bump(double p, double c, double w) {
  const double d = dist(p, c), b = std::exp(-(d / w) * (d / w));
  return {b, -2.0 * d / (w * w) * b};
}
Deg cosine(double p) { return {std::cos(2 * kPi * p), -2 * kPi * std::sin(2 * kPi * p)}; }
Deg sine(double p) { return {std::sin(2 * kPi * p), 2 * kPi * std::cos(2 * kPi * p)}; }

Deg hipFlexion(double p) { return constant(10.0) + cosine(p) * 25.0; }
Deg kneeFlexion(double p) {
  return constant(5.0) + bump(p, 0.15, 0.12) * 15.0 + bump(p, 0.72, 0.16) * 55.0;
}
Deg ankleAngle(double p) { return sine(p) * 5.0 + bump(p, 0.62, 0.08) * -15.0; }

}  // namespace

Trajectory gaitTemplate(const MusculoskeletalSetup& setup, const GaitTemplateOptions& o) {
  if (o.rows < 3) throw InputError("walk template: need at least 3 rows");
  if (!(o.half_cycle > 0.0) || !(o.speed > 0.0))
    throw InputError("walk template: the half cycle and the speed must be positive");
  if (!(o.support_fraction >= 0.0 && o.support_fraction <= 5.0))
    throw InputError("walk template: the support fraction must be in [0, 5] body weights");
  const auto& plant = *setup.plant;
  Trajectory tr;
  tr.state_names = plant.stateNames();
  tr.control_names = plant.controlNames();
  const int n = o.rows, nx = plant.numStates();
  const double T = o.half_cycle;
  for (int k = 0; k < n; ++k) tr.time.push_back(T * k / (n - 1));
  tr.states = Eigen::MatrixXd::Zero(n, nx);
  tr.controls = Eigen::MatrixXd::Zero(n, plant.numControls());
  const auto state = [&](const std::string& name, bool required) {
    const int i = indexOf(tr.state_names, name);
    if (i < 0 && required)
      throw InputError("walk template: the model has no state '" + name + "'" +
                       didYouMean(name, tr.state_names));
    return i;
  };
  for (int i = 0; i < nx; ++i) {
    const std::string& s = tr.state_names[i];
    if (s.rfind("a/", 0) == 0 || s.rfind("ft/", 0) == 0) tr.states.col(i).setConstant(o.activation);
  }
  for (int j = 0; j < plant.numControls(); ++j)
    if (tr.control_names[j].rfind("e/", 0) == 0) tr.controls.col(j).setConstant(o.activation);

  const int tx = state("q/pelvis_tx", true), vtx = state("v/pelvis_tx", true);
  const int ty = state("q/pelvis_ty", true), vty = state("v/pelvis_ty", true);
  const double rate = 1.0 / (2.0 * T);  // stride phase per second
  for (int k = 0; k < n; ++k) {
    const double t = tr.time[k];
    tr.states(k, tx) = o.speed * t;
    tr.states(k, vtx) = o.speed;
    for (const auto& [side, shift] : {std::pair{"_r", 0.0}, std::pair{"_l", 0.5}}) {
      const double p = std::fmod(t * rate + shift, 1.0);
      const std::pair<const char*, Deg> joints[] = {{"hip_flexion", hipFlexion(p)},
                                                    {"knee_angle", kneeFlexion(p) * -1.0},
                                                    {"ankle_angle", ankleAngle(p)}};
      for (const auto& [name, d] : joints) {
        const int q = state(std::string("q/") + name + side, true);
        const int v = state(std::string("v/") + name + side, true);
        tr.states(k, q) = d.v * kRad;
        tr.states(k, v) = d.dv * kRad * rate;
      }
    }
  }
  // first the pelvis height that puts the lowest sphere `penetration` below the ground
  std::vector<std::string> clear;
  for (const auto& name : plant.outputNames())
    if (name.rfind("contact_clearance/", 0) == 0) clear.push_back(name);
  if (clear.empty()) throw InputError("walk template: the model has no contact spheres");
  const auto c = evaluateOutputs(plant, tr, clear);  // at pelvis height 0
  std::vector<double> touch(n);
  for (int k = 0; k < n; ++k) {
    double lowest = c[0][k];
    for (const auto& s : c) lowest = std::min(lowest, s[k]);
    touch[k] = -lowest;
    tr.states(k, ty) = touch[k] - o.penetration;
  }
  const double h = T / (n - 1);
  const auto heightSpeed = [&] {
    for (int k = 0; k < n; ++k) {  // periodic: rows 0 and n-1 are the same instant
      const int a = k == 0 ? n - 2 : k - 1, b = k == n - 1 ? 1 : k + 1;
      tr.states(k, vty) = (tr.states(b, ty) - tr.states(a, ty)) / (2.0 * h);
    }
  };
  heightSpeed();
  if (o.support_fraction > 0.0) {
    // then, per row, the height at which the feet carry support_fraction of the body weight:
    // a bisection between 'just touching' and 50 mm into the ground (the vertical force falls
    // as the pelvis rises) at the current height speeds, relaxed by 1/2 and repeated, as the
    // contact damping depends on those speeds (the central differences of the heights), until
    // the force is within 1e-6 of the target at every row (or 50 passes)
    const double weight =
        o.support_fraction * plant.totalMass() * setup.skeleton.gravity().norm();
    std::vector<double> lo(n), hi(n), old(n);
    for (int pass = 0; pass < 50; ++pass) {
      for (int k = 0; k < n; ++k)
        lo[k] = touch[k] - 0.05, hi[k] = touch[k] + 1e-3, old[k] = tr.states(k, ty);
      for (int it = 0; it < 60; ++it) {
        for (int k = 0; k < n; ++k) tr.states(k, ty) = 0.5 * (lo[k] + hi[k]);
        const auto f = evaluateOutputs(plant, tr, {"grf/total/y"});
        for (int k = 0; k < n; ++k) (f[0][k] > weight ? lo[k] : hi[k]) = tr.states(k, ty);
      }
      if (pass > 0)
        for (int k = 0; k < n; ++k) tr.states(k, ty) = 0.5 * (old[k] + tr.states(k, ty));
      heightSpeed();
      const auto f = evaluateOutputs(plant, tr, {"grf/total/y"});
      double worst = 0.0;
      for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(f[0][k] - weight));
      if (worst <= 1e-6 * weight) break;
    }
  }
  return tr;
}

}  // namespace dynopt::tasks
