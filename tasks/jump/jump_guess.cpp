/// \file jump_guess.cpp
#include "tasks/jump/jump_guess.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/io/atomic_file.hpp"
#include "tasks/musculoskeletal/simulate.hpp"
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

JumpGuess makeJumpGuess(const LoadedTask& task, const JumpGuessOptions& opt,
                        const std::function<void(const std::string&)>& log) {
  const TaskConfig& c = task.config;
  const SourceMap& marks = task.marks;
  if (!(opt.ramp_s > 0.0 && opt.max_duration > opt.ramp_s && opt.output_step > 0.0))
    throw InputError("jump guess: need 0 < ramp < max duration and a positive output step");
  // the task's plant with forward dynamics (an implicit task's qdd/ controls are an NLP device)
  if (c.plant.type != "musculoskeletal")
    marks.fail("plant.type", "jump guess: expected a musculoskeletal plant, not '" +
                                 c.plant.type + "'");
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
  Eigen::VectorXd x =
      restingState(setup, Eigen::VectorXd::Zero(nq), Eigen::VectorXd::Constant(nm, e_min));
  for (int i = 0; i < nx; ++i) {
    const Interval* iv = lastMatch(c.problem.initial, sn[i]);
    if (iv && iv->lower == iv->upper) x[i] = iv->lower;
    else if (i < nq)
      marks.fail("problem.initial", "jump guess: the start state must fix every coordinate (" +
                                        sn[i] + " is free)");
  }

  // the excitation pattern
  const Eigen::VectorXd s = extensorMomentArms(setup, x.head(nq), coords);
  JumpGuess g;
  PiecewiseLinearControl u;
  const double T = opt.max_duration;
  u.tau = {0.0, opt.ramp_s / T, 1.0};
  u.values = Eigen::MatrixXd::Zero(3, nu);
  for (int j = 0; j < nu; ++j) {
    if (j < nm) {
      const bool ext = s[j] > 0.0;
      if (ext) g.extensors.push_back(cn[j].substr(2));
      u.values(0, j) = std::clamp(x[2 * nq + j], e_min, 1.0);
      u.values(1, j) = u.values(2, j) = ext ? 1.0 : e_min;
    } else {
      const double* v = lastMatch(c.problem.guess.values, cn[j]);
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

  // lift-off: every contact sphere above the ground
  std::vector<std::string> watch;
  for (const auto& o : plant.outputNames())
    if (o.rfind("contact_clearance/", 0) == 0) watch.push_back(o);
  if (watch.empty()) marks.fail("plant.model", "jump guess: the model has no ground contacts");
  SimulationSettings ss;
  ss.duration = T;
  ss.output_step = opt.output_step;
  const SimulationResult sim = simulate(setup, x, u, ss);
  if (!sim.completed && sim.trajectory.size() < 2)
    throw InputError("jump guess: the rollout failed: " + sim.failure);
  // rows up to the first one (after t0) with every contact sphere above the ground
  const Trajectory& tr = sim.trajectory;
  const auto clear_fn = plant.outputs(watch);
  const auto dyn = plant.dynamics();
  auto clear_ws = clear_fn->createWorkspace();
  auto dyn_ws = dyn->createWorkspace();
  std::vector<double> clear(watch.size()), w(1 + nx + nu);
  std::vector<Eigen::VectorXd> xdot;
  int rows = 0;
  for (int k = 0; k < tr.size(); ++k) {
    w[0] = tr.time[k];
    for (int i = 0; i < nx; ++i) w[1 + i] = tr.states(k, i);
    for (int j = 0; j < nu; ++j) w[1 + nx + j] = tr.controls(k, j);
    Eigen::VectorXd xd(nx);
    dyn->eval(dyn_ws.get(), w.data(), xd.data());
    xdot.push_back(xd);
    rows = k + 1;
    clear_fn->eval(clear_ws.get(), w.data(), clear.data());
    if (k > 0 && *std::min_element(clear.begin(), clear.end()) > 0.0) {
      g.lifted_off = true;
      break;
    }
  }

  std::vector<std::string> cols = {"time"};
  cols.insert(cols.end(), sn.begin(), sn.end());
  cols.insert(cols.end(), cn.begin(), cn.end());
  for (const auto& q : coords) cols.push_back("qdd/" + q);
  g.table.columns = cols;
  g.table.data.resize(rows, static_cast<int>(cols.size()));
  for (int k = 0; k < rows; ++k) {
    g.table.data(k, 0) = tr.time[k];
    g.table.data.row(k).segment(1, nx) = tr.states.row(k);
    g.table.data.row(k).segment(1 + nx, nu) = tr.controls.row(k);
    g.table.data.row(k).segment(1 + nx + nu, nq) = xdot[k].segment(nq, nq).transpose();
  }
  const auto com_fn = plant.outputs({"com/y", "com_velocity/y"});
  auto com_ws = com_fn->createWorkspace();
  std::vector<double> cv(2);
  for (int k : {0, rows - 1}) {
    w[0] = tr.time[k];
    for (int i = 0; i < nx; ++i) w[1 + i] = tr.states(k, i);
    for (int j = 0; j < nu; ++j) w[1 + nx + j] = tr.controls(k, j);
    com_fn->eval(com_ws.get(), w.data(), cv.data());
    if (k == 0) g.com_height_start = cv[0];
    else g.com_velocity_liftoff = cv[1];
  }
  g.liftoff_time = tr.time[rows - 1];
  std::ostringstream os;
  os << "jump guess: " << (g.lifted_off ? "lift-off at " : "NO lift-off by ") << g.liftoff_time
     << " s, COM height " << g.com_height_start
     << " m at the start, vertical COM velocity " << g.com_velocity_liftoff << " m/s at the end";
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
