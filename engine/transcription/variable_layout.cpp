#include "engine/transcription/variable_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/names.hpp"

namespace dynopt {

std::vector<bool> applyGuess(const Trajectory& g, const Problem& problem,
                             const VariableLayout& layout, const Nlp& nlp,
                             const ScaledFromPhysical& scaled, std::vector<double>& z) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> zl(n), zu(n), gl(m), gu(m);
  nlp.bounds(zl.data(), zu.data(), gl.data(), gu.data());
  auto put = [&](int var, double v) { z[var] = std::clamp(scaled(var, v), zl[var], zu[var]); };
  if (!g.time.empty() && layout.tf >= 0) {
    const Bounds& tf = problem.time.final;
    z[layout.tf] = scaled(layout.tf, std::clamp(g.time.back(), tf.lower, tf.upper));
  }
  // guess times are mapped by normalised time so that guesses of another duration still fit
  const double g0 = g.time.empty() ? 0.0 : g.time.front();
  const double g1 = g.time.empty() ? 1.0 : g.time.back();
  auto at = [&](const Eigen::MatrixXd& values, int col, double tau) {
    return Trajectory::interpolate(g.time, values, col, g0 + tau * (g1 - g0));
  };
  std::vector<bool> named(problem.nx(), false);
  for (int s = 0; s < problem.nx(); ++s) {
    const int c = indexOf(g.state_names, problem.states[s].name);
    if (c < 0) continue;
    named[s] = true;
    for (size_t i = 0; i < layout.states.size(); ++i)
      put(layout.states[i][s], at(g.states, c, layout.state_tau[i]));
  }
  const ControlLayout& cl = layout.controls;
  for (int i = 0; i < cl.numFree(); ++i) {
    const int u = cl.plantControl(i);
    int c = indexOf(g.control_names, problem.controls[u].name);
    double sign = 1.0;
    for (const auto& t : problem.control_ties)  // else a control tied to it (u = sign * u_to)
      if (c < 0 && t.from == u) {
        c = indexOf(g.control_names, problem.controls[t.to].name);
        sign = t.sign;
      }
    if (c < 0) continue;
    for (int k = 0; k < cl.numSlots(i); ++k)
      put(cl.var(k, i), sign * at(g.controls, c, cl.slotTau(i)[k]));
  }
  for (int l = 0; l < problem.np(); ++l) {
    const int c = indexOf(g.parameter_names, problem.parameters[l].name);
    if (c >= 0 && c < g.parameters.size()) put(layout.parameters[l], g.parameters(c));
  }
  return named;
}

double maxViolation(Nlp& nlp, const double* z) {
  const std::vector<double> d = distancesOutsideBounds(nlp, z);
  return d.empty() ? 0.0 : *std::max_element(d.begin(), d.end());
}

}  // namespace dynopt
