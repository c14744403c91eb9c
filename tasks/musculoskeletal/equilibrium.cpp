/// \file equilibrium.cpp
#include "tasks/musculoskeletal/equilibrium.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/table_io.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"

namespace dynopt::tasks {

namespace {

constexpr const char* kUsage =
    "usage: dynopt model equilibrium MODEL.yaml [--pose FILE] [--q NAME=VALUE]... [--free GLOB]...\n"
    "                                [--min-activation A] [--hold-weight W] [--reserve GLOB]...\n"
    "                                [--reserve-force F] [--reserve-weight W] [--free-weight W]\n"
    "                                [--start-activation A] [-o FRAGMENT.yaml] [--force]\n"
    "\n"
    "The static start state of a musculoskeletal task. The pose (the first row of a CSV / .sto\n"
    "file with coordinate columns, named with or without q/, and/or --q values; other\n"
    "coordinates keep the model's default) is lowered until the contacts carry the body\n"
    "weight, then the static equilibrium with free activations is solved: velocities zero,\n"
    "every generalised force balanced, every elastic tendon at its isometric equilibrium,\n"
    "minimising sum a^2 + sum_j w_j (q_j - pose_j)^2 with the activations (= excitations) in\n"
    "[A, 1].\n"
    "\n"
    "  --pose FILE          coordinate values (rad or m), first row\n"
    "  --q NAME=VALUE       one coordinate value (rad or m); overrides the file\n"
    "  --free GLOB          coordinates that may move freely (weight 1e-2 per rad^2 or m^2);\n"
    "                       default: the root joint's coordinates\n"
    "  --hold-weight W      weight of the other coordinates (per rad^2 or m^2); default 0:\n"
    "                       they are held exactly at the pose\n"
    "  --free-weight W      weight of the free coordinates (per rad^2 or m^2, default 1e-2)\n"
    "  --min-activation A   lower bound of activations and excitations (default 0.01)\n"
    "  --start-activation A activations the solve starts from (default: the lower bound)\n"
    "  --reserve GLOB       coordinates with an ideal moment actuator tau/<coordinate> (the\n"
    "                       task's plant must have the same, e.g. a trunk without muscles);\n"
    "                       cost W sum tau^2 in units of --reserve-force (N m or N, default\n"
    "                       100); --reserve-weight W (default 1)\n"
    "  -o FILE              write the fragment there (default: standard output); an existing\n"
    "                       file is kept unless --force\n"
    "\n"
    "The solve has two stages: first with a reserve on every coordinate (weight 1e5, always\n"
    "feasible), then as asked from that point.\n"
    "\n"
    "The fragment is a map {initial: {q/..., v/..., a/..., ft/...}} to include under a task's\n"
    "problem: map (problem: {include: FRAGMENT.yaml}); its header records the command and the\n"
    "ground force. Exit codes: 0 done, 2 bad input, 3 no equilibrium found.\n";

double parseNumber(const std::string& s, const std::string& what) {
  size_t pos = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != s.size() || !std::isfinite(v))
    throw InputError(what + ": '" + s + "' is not a finite number");
  return v;
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

}  // namespace

int equilibriumMain(const std::vector<std::string>& args) {
  std::string model_file, pose_file, out_file;
  std::vector<std::pair<std::string, double>> qset;
  std::vector<std::string> free, reserves;
  double reserve_force = 100.0, reserve_weight = 1.0, start_act = -1.0, free_weight = 1e-2;
  double min_act = 0.01, hold = 0.0;
  bool force = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError("equilibrium: " + a + " needs a value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--pose") {
      pose_file = value();
    } else if (a == "--q") {
      const std::string& kv = value();
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("equilibrium: --q expects NAME=VALUE, got '" + kv + "'");
      qset.emplace_back(kv.substr(0, eq), parseNumber(kv.substr(eq + 1), "--q " + kv));
    } else if (a == "--free") {
      free.push_back(value());
    } else if (a == "--min-activation") {
      min_act = parseNumber(value(), "--min-activation");
      if (min_act < 0.0 || min_act >= 1.0)
        throw InputError("equilibrium: --min-activation must be in [0, 1)");
    } else if (a == "--hold-weight") {
      hold = parseNumber(value(), "--hold-weight");
      if (hold < 0.0) throw InputError("equilibrium: --hold-weight must be >= 0");
    } else if (a == "--reserve-weight") {
      reserve_weight = parseNumber(value(), "--reserve-weight");
      if (reserve_weight < 0.0) throw InputError("equilibrium: --reserve-weight must be >= 0");
    } else if (a == "--free-weight") {
      free_weight = parseNumber(value(), "--free-weight");
      if (free_weight < 0.0) throw InputError("equilibrium: --free-weight must be >= 0");
    } else if (a == "--start-activation") {
      start_act = parseNumber(value(), "--start-activation");
    } else if (a == "--reserve") {
      reserves.push_back(value());
    } else if (a == "--reserve-force") {
      reserve_force = parseNumber(value(), "--reserve-force");
      if (reserve_force <= 0.0) throw InputError("equilibrium: --reserve-force must be > 0");
    } else if (a == "-o" || a == "--output") {
      out_file = value();
    } else if (a == "--force") {
      force = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("equilibrium: unknown option '" + a + "'" +
                       didYouMean(a, {"--pose", "--q", "--free", "--min-activation",
                                      "--hold-weight", "--reserve", "--reserve-force", "--output",
                                      "--force"}));
    } else if (model_file.empty()) {
      model_file = a;
    } else {
      throw InputError("equilibrium: give one model file (got '" + model_file + "' and '" + a +
                       "')");
    }
  }
  if (model_file.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (!out_file.empty() && !force && std::filesystem::exists(out_file))
    throw InputError("equilibrium: '" + out_file + "' exists (use --force to replace it)");

  bodies::MusculoskeletalPlantOptions po;
  po.min_excitation = min_act;
  po.reserve_coordinates = reserves;
  po.reserve_optimal_force = reserve_force;
  po.reserve_bound = 1e3;
  const MusculoskeletalSetup s = loadMusculoskeletalSetup(model_file, po);
  // stage 1 (always feasible): every coordinate has a reserve, heavily weighted
  bodies::MusculoskeletalPlantOptions po1 = po;
  po1.reserve_coordinates = {"*"};
  const MusculoskeletalSetup s1 = makeMusculoskeletalSetup(s.model, po1);
  const auto names = s.skeleton.coordinateNames();
  const int nq = static_cast<int>(names.size());
  Eigen::VectorXd q = s.skeleton.defaultCoordinates();
  std::vector<bool> given(nq, false);
  auto setQ = [&](std::string name, double v, const std::string& where) {
    if (name.rfind("q/", 0) == 0) name = name.substr(2);
    const int j = indexOf(names, name);
    if (j < 0) return false;
    q[j] = v;
    given[j] = true;
    return true;
  };
  if (!pose_file.empty()) {
    const Table t = readTable(pose_file);
    if (t.rows() < 1) throw InputError(pose_file + ": no data rows");
    int used = 0;
    for (size_t c = 1; c < t.columns.size(); ++c)
      used += setQ(t.columns[c], t.data(0, static_cast<int>(c)), pose_file);
    if (used == 0) throw InputError(pose_file + ": no column names a coordinate of the model");
  }
  for (const auto& [n, v] : qset)
    if (!setQ(n, v, "--q"))
      throw InputError("equilibrium: --q: the model has no coordinate '" + n + "'" +
                       didYouMean(n, names));
  // free coordinates: --free globs, default the root joint's
  std::vector<bool> is_free(nq, false);
  if (free.empty()) {
    for (int j = 0; j < nq; ++j) is_free[j] = s.skeleton.body(s.skeleton.coordinateBody(j)).parent < 0;
  } else {
    for (const auto& g : free) {
      bool any = false;
      for (int j = 0; j < nq; ++j)
        if (globMatch(g, names[j]) || globMatch(g, "q/" + names[j])) is_free[j] = any = true;
      if (!any)
        throw InputError("equilibrium: --free '" + g + "' matches no coordinate" +
                         didYouMean(g, names));
    }
  }
  StaticEquilibriumOptions o;
  o.free_activations = true;
  o.activation = min_act;
  o.q_start = lowerToCarryWeight(s, q);
  o.pose_weights = Eigen::VectorXd::Constant(nq, free_weight);
  o.fixed_coordinates.assign(nq, false);
  for (int j = 0; j < nq; ++j)
    if (!is_free[j]) {
      o.pose_weights[j] = hold;
      o.fixed_coordinates[j] = hold <= 0.0;
    }
  o.ipopt.max_iterations = 3000;
  o.reserve_weight = reserve_weight;
  o.start_activation = start_act;
  StaticEquilibriumOptions o1 = o;
  o1.reserve_weight = std::max(reserve_weight, 1e5);
  const StaticEquilibriumResult r1 = solveStaticEquilibrium(s1, o1);
  std::cerr << "equilibrium: stage 1 (reserves on every coordinate): "
            << (r1.converged ? "converged" : "not converged: " + r1.status) << ", "
            << r1.iterations << " iterations";
  {
    const auto cn1 = s1.plant->controlNames();
    const int nm1 = s1.plant->numMuscles();
    std::string big;
    for (int j = nm1; j < s1.plant->numControls(); ++j)
      if (std::abs(r1.u[j] * reserve_force) > 0.1)
        big += " " + cn1[j] + " " + num(r1.u[j] * reserve_force);
    std::cerr << (big.empty() ? "; every reserve below 0.1 N m or N" : "; reserves (N m or N):" + big);
  }
  std::cerr << "\n";
  o.x_start = r1.x;
  const StaticEquilibriumResult r = solveStaticEquilibrium(s, o);

  const auto& p = *s.plant;
  const auto pl = p.pointLayout();
  std::vector<double> w(pl.size(), 0.0);
  for (int i = 0; i < pl.nx; ++i) w[pl.x(i)] = r.x[i];
  for (int j = 0; j < pl.nu; ++j) w[pl.u(j)] = r.u[j];
  const auto f = p.outputs({"grf/total/y", "com/y"});
  double y[2] = {0.0, 0.0};
  auto ws = f->createWorkspace();
  f->eval(ws.get(), w.data(), y);
  const double weight = p.totalMass() * s.model.gravity.norm();
  std::ostringstream os;
  os << "# Static start state of " << std::filesystem::path(model_file).filename().string()
     << ", written by\n#   dynopt model equilibrium";
  for (const auto& a : args) os << " " << a;
  os << "\n# " << (r.converged ? "converged" : "NOT converged (" + r.status + ")") << " in "
     << r.iterations << " iterations: vertical ground force " << num(y[0]) << " N (body weight "
     << num(weight) << " N), centre of mass height " << num(y[1]) << " m, largest activation "
     << num(r.max_activation) << ", max |M0 qdd| " << num(r.max_generalised_residual)
     << " N m or N, max |dF~T/dt| " << num(r.max_tendon_rate) << " 1/s.\n";
  os << "# Pose held " << (hold > 0.0 ? "(weight " + num(hold) + ")" : std::string("exactly")) << ":";
  for (int j = 0; j < nq; ++j)
    if (!is_free[j]) os << " " << names[j];
  os << "; free:";
  for (int j = 0; j < nq; ++j)
    if (is_free[j]) os << " " << names[j];
  os << "\n# Largest pose change from the requested pose:";
  double dq = 0.0;
  int jw = 0;
  for (int j = 0; j < nq; ++j)
    if (!is_free[j] && std::abs(r.x[j] - o.q_start[j]) > dq) dq = std::abs(r.x[j] - o.q_start[j]), jw = j;
  os << " " << num(dq) << " (" << names[jw] << ").\n";
  {
    // where the body stands: centre of mass and contact spheres (x forward, z lateral)
    bodies::SkeletonWorkspace<double> kws(s.skeleton);
    const Eigen::VectorXd qs = r.x.head(nq);
    bodies::forwardKinematics(s.skeleton, kws, bodies::InVector<double>(qs));
    const Eigen::Vector3d com = bodies::centerOfMassPosition(s.skeleton, kws);
    os << "# centre of mass (x, y, z) = (" << num(com.x()) << ", " << num(com.y()) << ", "
       << num(com.z()) << ") m; contact spheres (x, clearance, z) in m:";
    for (const auto& cs : s.model.contacts) {
      const Eigen::Vector3d c = bodies::pointPosition(kws, s.skeleton.bodyIndex(cs.body), cs.location);
      os << " " << cs.name << " (" << num(c.x()) << ", "
         << num(c.y() - cs.parameters.radius - cs.parameters.ground_height) << ", " << num(c.z())
         << ")";
    }
    os << "\n";
  }
  const auto cn = p.controlNames();
  for (int j = p.numMuscles(); j < pl.nu; ++j)
    os << "# reserve " << cn[j] << ": " << formatValue(r.u[j] * reserve_force) << " N m or N\n";
  os << "initial:\n";
  const auto sn = p.stateNames();
  for (int i = 0; i < pl.nx; ++i) os << "  " << sn[i] << ": " << formatValue(r.x[i]) << "\n";
  if (out_file.empty()) {
    std::cout << os.str();
  } else if (r.converged) {
    writeFileAtomically(out_file, os.str());
  } else {
    // a failed solve never replaces a file (an earlier good fragment stays as it was)
    std::cerr << "equilibrium: nothing written to '" << out_file
              << "' (no equilibrium found; without -o the closest point is printed)\n";
  }
  std::cerr << "equilibrium: " << (r.converged ? "converged" : "not converged: " + r.status)
            << ", " << r.iterations << " iterations, ground force " << y[0] << " N of " << weight
            << " N, largest activation " << r.max_activation << ", max |M0 qdd| "
            << r.max_generalised_residual << "\n";
  return r.converged ? 0 : 3;
}

}  // namespace dynopt::tasks
