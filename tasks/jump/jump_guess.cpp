/// \file jump_guess.cpp
#include "tasks/jump/jump_guess.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/integration/cvodes_integrator.hpp"
#include "engine/io/atomic_file.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"

namespace dynopt::tasks {

namespace fs = std::filesystem;

namespace {

/// Extension direction sigma_j of a coordinate (0: not an extension joint of the jump).
double extensionSign(const std::string& coordinate) {
  if (globMatch("hip_flexion*", coordinate)) return -1.0;
  if (globMatch("knee_angle*", coordinate)) return 1.0;
  if (globMatch("ankle_angle*", coordinate)) return -1.0;
  if (coordinate == "lumbar_extension") return 1.0;
  return 0.0;
}

/// Net extensor moment arm s = sum_j sigma_j r_j (m) of every muscle at q.
Eigen::VectorXd extensorMomentArms(const MusculoskeletalSetup& setup, const Eigen::VectorXd& q,
                                   const std::vector<std::string>& coordinates) {
  const int nm = setup.plant->numMuscles();
  Eigen::VectorXd s = Eigen::VectorXd::Zero(nm);
  const double h = 1e-6;  // rad
  for (size_t j = 0; j < coordinates.size(); ++j) {
    const double sigma = extensionSign(coordinates[j]);
    if (sigma == 0.0) continue;
    Eigen::VectorXd qp = q, qm = q;
    qp[static_cast<int>(j)] += h;
    qm[static_cast<int>(j)] -= h;
    const Eigen::VectorXd r =
        -(musculotendonLengths(setup, qp) - musculotendonLengths(setup, qm)) / (2.0 * h);
    s += sigma * r;
  }
  return s;
}

/// Value of the last NamedList entry whose glob matches `name`, if any.
template <class T>
const T* lastMatch(const NamedList<T>& list, const std::string& name) {
  const T* hit = nullptr;
  for (const auto& [pattern, value] : list.items)
    if (globMatch(pattern, name)) hit = &value;
  return hit;
}

}  // namespace

JumpGuess makeJumpGuess(const LoadedTask& task, const RegistrySet& reg,
                        const JumpGuessOptions& opt,
                        const std::function<void(const std::string&)>& log) {
  (void)reg;
  const TaskConfig& c = task.config;
  const SourceMap& marks = task.marks;
  if (c.plant.type != "musculoskeletal")
    marks.fail("plant.type", "jump guess: expected a musculoskeletal plant, not '" +
                                 c.plant.type + "'");
  if (!(opt.ramp_s > 0.0 && opt.max_duration > opt.ramp_s && opt.output_step > 0.0))
    throw InputError("jump guess: need 0 < ramp < max duration and a positive output step");
  // the explicit plant of the task's model and options (its controls: e/ and tau/)
  MusculoskeletalPlantConfig pc = c.plant.as<MusculoskeletalPlantConfig>();
  pc.implicit_multibody = false;
  PlantContext ctx;
  ctx.marks = &marks;
  ctx.path = "plant";
  ctx.base_dir = task.file.parent_path();
  const MusculoskeletalSetup setup = buildMusculoskeletalSetup(pc, ctx);
  const auto& plant = *setup.plant;
  const int nq = plant.numCoordinates(), nm = plant.numMuscles();
  const int nx = plant.numStates(), nu = plant.numControls();
  const auto sn = plant.stateNames(), cn = plant.controlNames();
  std::vector<std::string> coords(sn.begin(), sn.begin() + nq);
  for (auto& q : coords) q = q.substr(2);  // "q/<coordinate>"

  // start state: the task's fixed initial values over the default resting state
  const double e_min = pc.min_excitation;
  const Eigen::VectorXd q_default = Eigen::VectorXd::Zero(nq);
  Eigen::VectorXd x = restingState(setup, q_default, Eigen::VectorXd::Constant(nm, e_min));
  std::vector<bool> fixed(nx, false);
  for (int i = 0; i < nx; ++i)
    if (const Interval* iv = lastMatch(c.problem.initial, sn[i]);
        iv && iv->lower == iv->upper) {
      x[i] = iv->lower;
      fixed[i] = true;
    }
  for (int i = 0; i < nq; ++i)
    if (!fixed[i])
      marks.fail("problem.initial", "jump guess: the start state must fix every coordinate (" +
                                        sn[i] + " is free)");

  // the excitation pattern
  const Eigen::VectorXd s = extensorMomentArms(setup, x.head(nq), coords);
  JumpGuess g;
  PiecewiseLinearControl u;
  const double T = opt.max_duration;
  u.tau = {0.0, opt.ramp_s / T, 1.0};
  u.values = Eigen::MatrixXd::Zero(3, nu);
  for (int j = 0; j < nu; ++j) {
    const std::string& name = cn[j];
    if (j < nm) {
      const double a0 = x[2 * nq + j];
      const bool ext = s[j] > 0.0;
      if (ext) g.extensors.push_back(name.substr(2));
      u.values(0, j) = std::clamp(a0, e_min, 1.0);
      u.values(1, j) = u.values(2, j) = ext ? 1.0 : e_min;
    } else {
      const double* v = lastMatch(c.problem.guess.values, name);
      u.values.col(j).setConstant(v ? *v : 0.0);
    }
  }
  {
    std::ostringstream os;
    os << "jump guess: " << g.extensors.size() << " of " << nm
       << " muscles are extensors at the start pose (ramp to 1 in " << opt.ramp_s << " s):";
    for (const auto& e : g.extensors) os << ' ' << e;
    log(os.str());
  }

  // outputs watched during the rollout
  std::vector<std::string> watch;
  for (const auto& o : plant.outputNames())
    if (o.rfind("contact_clearance/", 0) == 0) watch.push_back(o);
  if (watch.empty())
    marks.fail("plant.model", "jump guess: the model has no ground contacts");
  const std::vector<std::string> com = {"com/y", "com_velocity/y"};
  const auto out_fn = plant.outputs(watch);
  const auto com_fn = plant.outputs(com);
  const auto dyn = plant.dynamics();
  auto out_ws = out_fn->createWorkspace();
  auto com_ws = com_fn->createWorkspace();
  auto dyn_ws = dyn->createWorkspace();

  CvodesOptions co;
  co.rtol = 1e-6;
  co.atol = 1e-8;
  CvodesIntegrator integ(dyn, {}, nx, nu, 0, co);
  const auto controlAt = [&](double t) {
    Eigen::VectorXd uu(nu);
    const double tau = t / T;
    for (int j = 0; j < nu; ++j)
      uu[j] = tau <= u.tau[1]
                  ? u.values(0, j) + (u.values(1, j) - u.values(0, j)) * tau / u.tau[1]
                  : u.values(1, j);
    return uu;
  };
  const auto pointInput = [&](double t, const Eigen::VectorXd& xx, const Eigen::VectorXd& uu) {
    std::vector<double> w(1 + nx + nu);
    w[0] = t;
    for (int i = 0; i < nx; ++i) w[1 + i] = xx[i];
    for (int j = 0; j < nu; ++j) w[1 + nx + j] = uu[j];
    return w;
  };

  std::vector<std::string> cols = {"time"};
  cols.insert(cols.end(), sn.begin(), sn.end());
  cols.insert(cols.end(), cn.begin(), cn.end());
  for (const auto& q : coords) cols.push_back("qdd/" + q);
  std::vector<Eigen::VectorXd> rows;
  double t = 0.0;
  bool lifted = false;
  std::vector<double> clear(watch.size()), xdot(nx), cv(2);
  while (true) {
    const Eigen::VectorXd uu = controlAt(t);
    const auto w = pointInput(t, x, uu);
    dyn->eval(dyn_ws.get(), w.data(), xdot.data());
    out_fn->eval(out_ws.get(), w.data(), clear.data());
    com_fn->eval(com_ws.get(), w.data(), cv.data());
    Eigen::VectorXd row(cols.size());
    row[0] = t;
    row.segment(1, nx) = x;
    row.segment(1 + nx, nu) = uu;
    for (int i = 0; i < nq; ++i) row[1 + nx + nu + i] = xdot[nq + i];
    rows.push_back(row);
    if (rows.size() == 1) g.com_height_start = cv[0];
    g.com_velocity_liftoff = cv[1];
    if (t > 0.0 && *std::min_element(clear.begin(), clear.end()) > 0.0) {
      lifted = true;
      break;
    }
    if (t + 0.5 * opt.output_step > T) break;
    IntegrationRequest req;
    req.duration = T;
    req.tau_a = t / T;
    req.tau_b = std::min(1.0, (t + opt.output_step) / T);
    req.x_a = x;
    req.p = Eigen::VectorXd(0);
    try {
      x = integ.integrate(req, u).x_b;
    } catch (const CvodesError& e) {
      throw InputError("jump guess: the rollout failed at t = " + formatNumber(t) + " s: " +
                       e.what());
    }
    t = req.tau_b * T;
  }
  g.lifted_off = lifted;
  g.liftoff_time = t;
  g.table.columns = cols;
  g.table.data.resize(static_cast<int>(rows.size()), static_cast<int>(cols.size()));
  for (size_t r = 0; r < rows.size(); ++r) g.table.data.row(static_cast<int>(r)) = rows[r];
  std::ostringstream os;
  os << "jump guess: " << (lifted ? "lift-off at " : "NO lift-off by ") << g.liftoff_time << " s, COM height " << g.com_height_start
     << " m at the start, vertical COM velocity " << g.com_velocity_liftoff
     << " m/s at lift-off";
  log(os.str());
  return g;
}

void writeJumpGuess(const JumpGuess& guess, const fs::path& file, const std::string& task_name,
                    bool force) {
  std::error_code ec;
  if (!force && fs::exists(file, ec))
    throw InputError("jump guess: '" + file.string() + "' exists (use --force to replace it)");
  std::ostringstream os;
  writeSto(os, guess.table, task_name + "_guess");
  writeFileAtomically(file, os.str());
}

}  // namespace dynopt::tasks
