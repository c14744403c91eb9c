#include "tasks/musculoskeletal/resimulate.hpp"

#include <cmath>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"

namespace dynopt::tasks {

Resimulation resimulateSolution(const MusculoskeletalSetup& run,
                                const bodies::MusculoskeletalPlantOptions& options,
                                const Trajectory& tr, int rows) {
  if (tr.size() < 2) throw InternalError("resimulateSolution: fewer than two rows");
  Resimulation out;
  out.setup = &run;
  if (options.implicit_multibody) {
    bodies::MusculoskeletalPlantOptions o = options;
    o.implicit_multibody = false;
    out.explicit_setup =
        std::make_shared<const MusculoskeletalSetup>(makeMusculoskeletalSetup(run.model, o));
    out.setup = out.explicit_setup.get();
  }
  const auto& plant = out.plant();
  const int n = tr.size();
  const double t0 = tr.time.front(), T = tr.time.back() - t0;
  const auto sn = plant.stateNames(), cn = plant.controlNames();
  Eigen::VectorXd x0(plant.numStates());
  for (int i = 0; i < plant.numStates(); ++i) {
    const int r = indexOf(tr.state_names, sn[i]);
    if (r < 0) throw InternalError("resimulation: no state " + sn[i] + " in the solution");
    x0[i] = tr.states(0, r);
  }
  PiecewiseLinearControl u;
  u.values.resize(n, plant.numControls());
  for (int c = 0; c < plant.numControls(); ++c) {
    const int r = indexOf(tr.control_names, cn[c]);
    if (r < 0) throw InternalError("resimulation: no control " + cn[c] + " in the solution");
    u.values.col(c) = tr.controls.col(r);
  }
  for (int k = 0; k < n; ++k) u.tau.push_back((tr.time[k] - t0) / T);
  u.tau.front() = 0.0;
  u.tau.back() = 1.0;
  SimulationSettings ss;
  ss.duration = T;
  ss.output_step = T / rows;
  out.result = simulate(*out.setup, x0, u, ss);
  for (double& t : out.result.trajectory.time) t += t0;
  out.method = "CVODES BDF (tasks::simulate, rtol 1e-6, atol 1e-8) of the solution's controls "
               "(linear through its rows) from its state at t0 over [t0, tf]";
  if (out.explicit_setup)
    out.method += "; the explicit forward dynamics of the implicit-multibody plant (its qdd/* "
                  "controls unused)";
  return out;
}

nlohmann::ordered_json resimulationHeader(const Resimulation& rs) {
  const SimulationResult& r = rs.result;
  nlohmann::ordered_json j;
  j["method"] = rs.method;
  j["completed"] = r.completed;
  if (!r.completed) j["failure"] = r.failure;
  j["seconds"] = r.seconds;
  j["steps"] = r.steps;
  j["rows"] = r.trajectory.size();
  return j;
}

StateDifference largestDifference(const Trajectory& simulated, const Trajectory& solution,
                                  const std::vector<std::string>& names, bool euclidean) {
  StateDifference d;
  if (simulated.size() < 1 || names.empty()) return d;
  std::vector<int> is, js;
  for (const auto& name : names) {
    const int i = indexOf(simulated.state_names, name), j = indexOf(solution.state_names, name);
    if (i < 0 || j < 0) throw InternalError("largestDifference: no state " + name);
    is.push_back(i);
    js.push_back(j);
  }
  const double t_end = simulated.time.back();
  for (int k = 0; k < solution.size() && solution.time[k] <= t_end + 1e-12; ++k) {
    double sq = 0.0;
    for (size_t m = 0; m < is.size(); ++m) {
      const double e = std::abs(simulated.stateAt(is[m], solution.time[k]) -
                                solution.states(k, js[m]));
      if (euclidean) {
        sq += e * e;
      } else if (e > d.value) {
        d = {e, names[m], solution.time[k]};
      }
    }
    if (euclidean && std::sqrt(sq) > d.value) d = {std::sqrt(sq), names[0], solution.time[k]};
  }
  return d;
}

}  // namespace dynopt::tasks
