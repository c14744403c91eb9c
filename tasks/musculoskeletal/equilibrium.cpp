/// \file equilibrium.cpp
#include "tasks/musculoskeletal/equilibrium.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/table_io.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"

namespace dynopt::tasks {

namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

}  // namespace

EquilibriumFragment solveEquilibriumFragment(const EquilibriumRequest& req) {
  const std::string& model_file = req.model_file;
  const double reserve_force = req.reserve_force, min_act = req.min_activation;
  const double hold = req.hold_weight;
  const auto& reserves = req.reserves;
  const auto& free = req.free;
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
  auto setQ = [&](std::string name, double v) {
    if (name.rfind("q/", 0) == 0) name = name.substr(2);
    const int j = indexOf(names, name);
    if (j < 0) return false;
    q[j] = v;
    given[j] = true;
    return true;
  };
  if (!req.pose_file.empty()) {
    const Table t = readTable(req.pose_file);
    if (t.rows() < 1) throw InputError(req.pose_file + ": no data rows");
    int used = 0;
    for (size_t c = 1; c < t.columns.size(); ++c) used += setQ(t.columns[c], t.data(0, static_cast<int>(c)));
    if (used == 0) throw InputError(req.pose_file + ": no column names a coordinate of the model");
  }
  for (const auto& [n, v] : req.q)
    if (!setQ(n, v))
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
  o.pose_weights = Eigen::VectorXd::Constant(nq, req.free_weight);
  o.fixed_coordinates.assign(nq, false);
  for (int j = 0; j < nq; ++j)
    if (!is_free[j]) {
      o.pose_weights[j] = hold;
      o.fixed_coordinates[j] = hold <= 0.0;
    }
  o.ipopt.max_iterations = 3000;
  o.reserve_weight = req.reserve_weight;
  o.start_activation = req.start_activation;
  StaticEquilibriumOptions o1 = o;
  o1.reserve_weight = std::max(req.reserve_weight, 1e5);
  const StaticEquilibriumResult r1 = solveStaticEquilibrium(s1, o1);
  EquilibriumFragment out;
  std::ostringstream stage1;
  stage1 << "stage 1 (reserves on every coordinate): "
         << (r1.converged ? "converged" : "not converged: " + r1.status) << ", " << r1.iterations
         << " iterations";
  {
    const auto cn1 = s1.plant->controlNames();
    const int nm1 = s1.plant->numMuscles();
    std::string big;
    for (int j = nm1; j < s1.plant->numControls(); ++j)
      if (std::abs(r1.u[j] * reserve_force) > 0.1)
        big += " " + cn1[j] + " " + num(r1.u[j] * reserve_force);
    stage1 << (big.empty() ? "; every reserve below 0.1 N m or N" : "; reserves (N m or N):" + big);
  }
  out.stage1 = stage1.str();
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
     << ", written by\n#   " << req.command_line;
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
  std::ostringstream summary;
  summary << (r.converged ? "converged" : "not converged: " + r.status) << ", " << r.iterations
          << " iterations, ground force " << y[0] << " N of " << weight
          << " N, largest activation " << r.max_activation << ", max |M0 qdd| "
          << r.max_generalised_residual;
  out.converged = r.converged;
  out.text = os.str();
  out.summary = summary.str();
  return out;
}

}  // namespace dynopt::tasks
