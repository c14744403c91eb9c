/// \file jump_resimulation.cpp
#include "tasks/jump/jump_resimulation.hpp"

#include <cmath>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "tasks/jump/explicit_rollout.hpp"
#include "tasks/results/run_folder.hpp"

namespace dynopt::tasks {

JumpResimulation resimulateJump(const std::filesystem::path& dir, const RegistrySet& reg) {
  RunFolder run = readRunFolder(dir, reg);
  const Trajectory& tr = run.trajectory;
  if (tr.size() < 2) throw InputError(dir.string() + ": the solution has fewer than two rows");
  const MusculoskeletalSetup setup = explicitTaskSetup(run.task, dir);
  const auto& plant = *setup.plant;
  const auto sn = plant.stateNames(), cn = plant.controlNames();
  const int nx = plant.numStates(), nu = plant.numControls(), nq = plant.numCoordinates();

  // the solution's controls on its own grid (normalised time), by name
  const double t0 = tr.time.front(), T = tr.time.back() - t0;
  PiecewiseLinearControl u;
  u.values.resize(tr.size(), nu);
  for (int k = 0; k < tr.size(); ++k) u.tau.push_back((tr.time[k] - t0) / T);
  for (int j = 0; j < nu; ++j) {
    const int c = indexOf(tr.control_names, cn[j]);
    if (c < 0) throw InputError(dir.string() + ": controls.csv has no column " + cn[j]);
    u.values.col(j) = tr.controls.col(c);
  }
  std::vector<int> state_col(nx);
  Eigen::VectorXd x0(nx);
  for (int i = 0; i < nx; ++i) {
    state_col[i] = indexOf(tr.state_names, sn[i]);
    if (state_col[i] < 0) throw InputError(dir.string() + ": states.csv has no column " + sn[i]);
    x0[i] = tr.states(0, state_col[i]);
  }
  // rows at the solution's grid times: the step is the smallest grid spacing
  double step = T;
  for (int k = 1; k < tr.size(); ++k) step = std::min(step, tr.time[k] - tr.time[k - 1]);
  const Rollout r = rollout(plant, x0, u, T, step);

  JumpResimulation out;
  out.final_time = tr.time.back();
  out.completed = !r.failed;
  out.failure = r.failure;
  const auto apex = plant.outputs({"com/apex_height"});
  auto ws = apex->createWorkspace();
  const auto apexAt = [&](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& uu) {
    std::vector<double> w(1 + nx + nu);
    w[0] = t;
    for (int i = 0; i < nx; ++i) w[1 + i] = x[i];
    for (int j = 0; j < nu; ++j) w[1 + nx + j] = uu[j];
    double y = 0.0;
    apex->eval(ws.get(), w.data(), &y);
    return y;
  };
  const int last = tr.size() - 1;
  Eigen::VectorXd x_sol(nx);
  for (int i = 0; i < nx; ++i) x_sol[i] = tr.states(last, state_col[i]);
  out.apex_solution = apexAt(tr.time[last], x_sol, u.values.row(last).transpose());
  out.apex_resimulated = apexAt(r.time.back(), r.x.back(), r.u.back());
  out.apex_difference = out.apex_resimulated - out.apex_solution;
  for (size_t k = 0; k < r.time.size(); ++k)
    for (int i = 0; i < nq; ++i) {
      const double d =
          std::abs(r.x[k][i] - tr.stateAt(state_col[i], t0 + r.time[k]));
      if (d > out.max_coordinate_difference) {
        out.max_coordinate_difference = d;
        out.worst_coordinate = sn[i];
      }
    }
  return out;
}

}  // namespace dynopt::tasks
