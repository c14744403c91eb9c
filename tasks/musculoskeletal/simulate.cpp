/// \file simulate.cpp
#include "tasks/musculoskeletal/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "bodies/models/model_summary.hpp"
#include "engine/config/config_io.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/io/result_writer.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"

namespace dynopt::tasks {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

int columnOf(const Table& t, const std::vector<std::string>& candidates) {
  for (const auto& c : candidates)
    for (size_t k = 1; k < t.columns.size(); ++k)
      if (t.columns[k] == c) return static_cast<int>(k);
  return -1;
}

std::string listSome(const std::vector<std::string>& v, size_t n = 8) {
  std::string s;
  for (size_t i = 0; i < v.size() && i < n; ++i) s += (i ? ", " : "") + v[i];
  if (v.size() > n) s += ", ... (" + std::to_string(v.size()) + " in all)";
  return s;
}

}  // namespace

PiecewiseLinearControl constantExcitation(int num_muscles, double value) {
  if (!(value >= 0.0 && value <= 1.0))
    throw InputError("excitation " + formatNumber(value) + " is outside [0, 1]");
  PiecewiseLinearControl u;
  u.tau = {0.0, 1.0};
  u.values = Eigen::MatrixXd::Constant(2, num_muscles, value);
  return u;
}

PiecewiseLinearControl excitationFromTable(const Table& table, const std::string& file,
                                           const std::vector<std::string>& muscle_names,
                                           double duration,
                                           std::vector<std::string>* ignored_columns) {
  if (table.rows() < 1) throw InputError(file + ": no data rows");
  const int nm = static_cast<int>(muscle_names.size());
  std::vector<int> col(nm);
  std::vector<std::string> missing;
  std::vector<bool> used(table.columns.size(), false);
  for (int m = 0; m < nm; ++m) {
    const std::string& n = muscle_names[m];
    col[m] = columnOf(table, {"e/" + n, n, "/forceset/" + n});
    if (col[m] < 0) missing.push_back(n);
    else used[col[m]] = true;
  }
  if (!missing.empty())
    throw InputError(file + ": no excitation column for " + std::to_string(missing.size()) +
                     " muscle(s): " + listSome(missing) +
                     " (name columns e/<muscle>, <muscle> or /forceset/<muscle>)");
  if (ignored_columns)
    for (size_t k = 1; k < table.columns.size(); ++k)
      if (!used[k]) ignored_columns->push_back(table.columns[k]);
  std::vector<double> time(table.rows());
  for (int r = 0; r < table.rows(); ++r) time[r] = table.data(r, 0);
  for (int m = 0; m < nm; ++m)
    for (int r = 0; r < table.rows(); ++r) {
      const double v = table.data(r, col[m]);
      if (!(v >= 0.0 && v <= 1.0))
        throw InputError(file + ": column '" + table.columns[col[m]] + "' at time " +
                         formatNumber(time[r]) + " s: excitation " + formatNumber(v) +
                         " is outside [0, 1]");
    }
  std::vector<double> node_t = {0.0};
  for (double t : time)
    if (t > 1e-12 * duration && t < duration * (1.0 - 1e-12)) node_t.push_back(t);
  node_t.push_back(duration);
  PiecewiseLinearControl u;
  u.values.resize(static_cast<int>(node_t.size()), nm);
  for (size_t k = 0; k < node_t.size(); ++k) {
    u.tau.push_back(node_t[k] / duration);
    for (int m = 0; m < nm; ++m)
      u.values(static_cast<int>(k), m) =
          Trajectory::interpolate(time, table.data, col[m], node_t[k]);
  }
  u.tau.front() = 0.0;
  u.tau.back() = 1.0;
  return u;
}

Eigen::VectorXd initialStateFromTable(const MusculoskeletalSetup& setup, const Table& table,
                                      const std::string& file, Eigen::VectorXd x,
                                      std::vector<std::string>* ignored_columns) {
  if (table.rows() < 1) throw InputError(file + ": no data rows");
  const auto names = setup.plant->stateNames();
  const int nq = setup.plant->numCoordinates();
  const int nm = setup.plant->numMuscles();
  std::vector<bool> given(names.size(), false);
  int matched = 0;
  for (size_t k = 1; k < table.columns.size(); ++k) {
    const int i = indexOf(names, table.columns[k]);
    if (i < 0) {
      if (ignored_columns) ignored_columns->push_back(table.columns[k]);
      continue;
    }
    x[i] = table.data(0, static_cast<int>(k));
    given[i] = true;
    ++matched;
  }
  if (matched == 0)
    throw InputError(file + ": no column names a state of the model (expected names such as " +
                     names.front() + ", " + names[nq] + ")");
  // tendon-force states (elastic tendons) not in the table: isometric equilibrium
  const int nx = static_cast<int>(names.size());
  bool all_ft = true;
  for (int i = 2 * nq + nm; i < nx; ++i) all_ft = all_ft && given[i];
  if (!all_ft) {
    const Eigen::VectorXd rest = restingState(setup, x.head(nq), x.segment(2 * nq, nm));
    for (int i = 2 * nq + nm; i < nx; ++i)
      if (!given[i]) x[i] = rest[i];
  }
  return x;
}

SimulationResult simulate(const MusculoskeletalSetup& setup, const Eigen::VectorXd& x0,
                          const PiecewiseLinearControl& u, const SimulationSettings& s) {
  const auto& plant = *setup.plant;
  const int nx = plant.numStates(), nu = plant.numControls();
  if (!(s.duration > 0.0)) throw InputError("the duration must be positive");
  if (!(s.output_step > 0.0)) throw InputError("the output step must be positive");
  if (x0.size() != nx) throw InternalError("simulate: initial state size");
  if (u.values.cols() != nu) throw InternalError("simulate: excitation size");
  const double T = s.duration;

  // output times (normalised), including 0 and 1
  std::vector<double> out_tau = {0.0};
  const long n_out = static_cast<long>(std::floor(T / s.output_step * (1.0 + 1e-12)));
  for (long k = 1; k <= n_out; ++k) {
    const double tau = static_cast<double>(k) * s.output_step / T;
    if (tau < 1.0 - 1e-12) out_tau.push_back(tau);
  }
  out_tau.push_back(1.0);

  SimulationResult r;
  std::vector<Eigen::VectorXd> xs = {x0};
  CvodesIntegrator integ(plant.dynamics(), {}, nx, nu, 0, s.cvodes);
  const auto t_start = std::chrono::steady_clock::now();
  // integrate in about 20 chunks (for progress), each ending on an output time
  const int chunks = std::min<int>(20, static_cast<int>(out_tau.size()) - 1);
  size_t next = 1;
  Eigen::VectorXd x = x0;
  r.completed = true;
  for (int c = 1; c <= chunks; ++c) {
    const size_t last = c == chunks ? out_tau.size() - 1
                                    : std::max(next, (out_tau.size() - 1) * c / chunks);
    IntegrationRequest req;
    req.t0 = 0.0;
    req.duration = T;
    req.tau_a = out_tau[next - 1];
    req.tau_b = out_tau[last];
    req.x_a = x;
    req.p = Eigen::VectorXd(0);
    for (size_t k = next; k < last; ++k) req.output_tau.push_back(out_tau[k]);
    try {
      const IntegrationResult ir = integ.integrate(req, u);
      for (const auto& xo : ir.x_out) xs.push_back(xo);
      xs.push_back(ir.x_b);
      x = ir.x_b;
      r.steps += ir.steps;
      r.rhs_evals += ir.rhs_evals;
    } catch (const CvodesError& e) {
      r.completed = false;
      r.failed_at = req.tau_a * T;
      r.failure = e.what();
      break;
    }
    next = last + 1;
    if (stopRequested().load() && c < chunks) {
      r.completed = false;
      r.interrupted = true;
      r.failed_at = req.tau_b * T;
      r.failure = "interrupted";
      break;
    }
    if (s.progress) {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      s.progress("simulate: t = " + fmt("%.4g", req.tau_b * T) + " of " + fmt("%.4g", T) +
                 " s (" + fmt("%.0f", 100.0 * req.tau_b) + " %), " + std::to_string(r.steps) +
                 " steps, " + fmt("%.2f", el) + " s");
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  // trajectory
  const int rows = static_cast<int>(xs.size());
  Trajectory& tr = r.trajectory;
  tr.state_names = plant.stateNames();
  tr.control_names = plant.controlNames();
  tr.states.resize(rows, nx);
  tr.controls.resize(rows, nu);
  tr.parameters = Eigen::VectorXd(0);
  for (int k = 0; k < rows; ++k) {
    tr.time.push_back(out_tau[k] * T);
    tr.states.row(k) = xs[k].transpose();
    for (int j = 0; j < nu; ++j)
      tr.controls(k, j) = Trajectory::interpolate(u.tau, u.values, j, out_tau[k]);
  }

  // outputs: ground reaction forces and muscle forces
  std::vector<std::string> grf, mf;
  for (const auto& n : plant.outputNames()) {
    if (n.rfind("grf/", 0) == 0) grf.push_back(n);
    if (n.rfind("muscle_force/", 0) == 0) mf.push_back(n);
  }
  const auto table = [&](const std::vector<std::string>& names) {
    Table t;
    t.columns = {"time"};
    t.columns.insert(t.columns.end(), names.begin(), names.end());
    t.data.resize(rows, static_cast<int>(names.size()) + 1);
    if (names.empty()) {
      for (int k = 0; k < rows; ++k) t.data(k, 0) = tr.time[k];
      return t;
    }
    const PointFunctionPtr f = plant.outputs(names);
    auto ws = f->createWorkspace();
    std::vector<double> w(1 + nx + nu), y(names.size());
    for (int k = 0; k < rows; ++k) {
      w[0] = tr.time[k];
      for (int i = 0; i < nx; ++i) w[1 + i] = tr.states(k, i);
      for (int j = 0; j < nu; ++j) w[1 + nx + j] = tr.controls(k, j);
      f->eval(ws.get(), w.data(), y.data());
      t.data(k, 0) = tr.time[k];
      for (size_t c = 0; c < names.size(); ++c) t.data(k, static_cast<int>(c) + 1) = y[c];
    }
    return t;
  };
  r.grf = table(grf);
  r.muscle_forces = table(mf);
  return r;
}

SimulationRun simulateModelFile(const SimulationRequest& q,
                                const std::function<void(const std::string&)>& log) {
  std::error_code ec;  // (a name the system refuses is bad input too, not a throw)
  if (!fs::exists(q.model_file, ec)) throw InputError(q.model_file + ": no such model file");
  if (!isModelFile(q.model_file))
    throw InputError(q.model_file + ": not a model file (no top-level 'bodies' key)");
  SimulationRun run;
  run.dir = q.out_dir.empty() ? "results/simulate_" + fs::path(q.model_file).stem().string()
                              : q.out_dir;
  checkResultFolder(run.dir, q.force);  // fail before the work

  const auto t_setup = std::chrono::steady_clock::now();
  const MusculoskeletalSetup setup = loadMusculoskeletalSetup(q.model_file, {});
  const auto& plant = *setup.plant;
  const int nm = plant.numMuscles();
  const int nq = plant.numCoordinates();
  std::vector<std::string> muscles;
  for (const auto& m : setup.model.muscles) muscles.push_back(m.name);

  PiecewiseLinearControl u;
  if (q.constant) {
    u = constantExcitation(nm, *q.constant);
  } else {
    std::vector<std::string> ignored;
    u = excitationFromTable(readTable(q.controls_file), q.controls_file, muscles, q.duration,
                            &ignored);
    if (!ignored.empty())
      log("dynopt: note: " + q.controls_file + ": ignored " + std::to_string(ignored.size()) +
          " column(s) that name no muscle: " + listSome(ignored));
  }
  Eigen::VectorXd x0 =
      restingState(setup, setup.skeleton.defaultCoordinates(), u.values.row(0).transpose());
  if (!q.initial_file.empty()) {
    std::vector<std::string> ignored;
    x0 = initialStateFromTable(setup, readTable(q.initial_file), q.initial_file, x0, &ignored);
    if (!ignored.empty())
      log("dynopt: note: " + q.initial_file + ": ignored " + std::to_string(ignored.size()) +
          " column(s) that name no state: " + listSome(ignored));
  }
  if (q.on_ground) {
    // the pose given (the file's, else the default), moved along the vertical coordinate until
    // the contacts carry the body weight; the root's vertical translation does not change any
    // muscle length, so the tendon states stay as they are
    const Eigen::VectorXd q_given = x0.head(nq);
    x0.head(nq) = lowerToCarryWeight(setup, q_given);
    const int j = verticalCoordinate(setup, q_given);
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "simulate: --on-ground: %s %.4f -> %.4f m (moved by %+.4f m) so that the "
                  "contacts carry the body weight",
                  setup.skeleton.coordinate(j).name.c_str(), q_given[j], x0[j],
                  x0[j] - q_given[j]);
    log(buf);
  }
  const double setup_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_setup).count();
  log("simulate: " + plant.summary());
  log("simulate: " + formatNumber(q.duration) + " s, " + std::to_string(u.tau.size()) +
      " excitation nodes, " + std::to_string(nq) + " coordinates, " + std::to_string(nm) +
      " muscles, rtol " + formatNumber(q.cvodes.rtol) + ", atol " + formatNumber(q.cvodes.atol));

  SimulationSettings settings;
  settings.cvodes = q.cvodes;
  settings.duration = q.duration;
  settings.output_step = q.output_step;
  settings.progress = log;
  run.result = simulate(setup, x0, u, settings);
  const SimulationResult& r = run.result;

  Solution sol;
  sol.name = "simulate_" + fs::path(q.model_file).stem().string();
  sol.status = r.completed ? "simulated" : r.interrupted ? "interrupted" : "integration_failed";
  sol.converged = r.completed;
  sol.ipopt_status_name = r.completed ? "" : r.failure;
  sol.final_time = r.trajectory.time.empty() ? 0.0 : r.trajectory.time.back();
  sol.iterations = static_cast<int>(std::min<long>(r.steps, 2147483647L));
  sol.solve_seconds = r.seconds;
  sol.eval_seconds = r.seconds;
  sol.setup_seconds = setup_s;
  sol.size.variables = plant.numStates();
  sol.plant = plant.summary();
  sol.transcription = "forward simulation (CVODES BDF, analytic Jacobian, rtol " +
                      formatNumber(q.cvodes.rtol) + ", atol " + formatNumber(q.cvodes.atol) +
                      ", " + std::to_string(r.steps) + " steps, " + std::to_string(r.rhs_evals) +
                      " right-hand sides)";
  sol.hessian = "none";
  sol.task_file = fs::absolute(q.model_file).string();
  sol.trajectory = r.trajectory;

  std::ostringstream yaml;
  yaml << "# dynopt simulate settings (not a task file); rerun with the command below\n"
       << "# dynopt simulate " << q.model_file
       << (q.constant ? " --constant " + formatNumber(*q.constant)
                      : " --controls " + q.controls_file)
       << " --duration " << formatNumber(q.duration)
       << (q.initial_file.empty() ? "" : " --initial " + q.initial_file)
       << (q.on_ground ? " --on-ground" : "") << " --step " << formatNumber(q.output_step)
       << "\n"
       << "model: \"" << fs::absolute(q.model_file).string() << "\"\n"
       << "controls: \""
       << (q.controls_file.empty() ? "" : fs::absolute(q.controls_file).string()) << "\"\n"
       << "constant: " << (q.constant ? formatNumber(*q.constant) : "null") << "\n"
       << "duration: " << formatNumber(q.duration) << "  # s\n"
       << "initial: \"" << (q.initial_file.empty() ? "" : fs::absolute(q.initial_file).string())
       << "\"\n"
       << "on_ground: " << (q.on_ground ? "true" : "false") << "\n"
       << "step: " << formatNumber(q.output_step) << "  # s\n"
       << "rtol: " << formatNumber(q.cvodes.rtol) << "\n"
       << "atol: " << formatNumber(q.cvodes.atol) << "\n";

  const auto csv = [](const Table& t) {
    std::ostringstream os;
    writeCsv(os, t);
    return os.str();
  };
  ResultOptions ro;
  ro.force = q.force;
  ro.write_sto = true;
  ro.extra_files = {{"grf.csv", csv(r.grf)}, {"muscle_forces.csv", csv(r.muscle_forces)}};
  writeResultFolder(run.dir, sol, yaml.str(), ro);
  return run;
}

}  // namespace dynopt::tasks
