/// \file explicit_rollout.cpp
#include "tasks/jump/explicit_rollout.hpp"

#include <algorithm>

#include "engine/core/error.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"

namespace dynopt::tasks {

MusculoskeletalSetup explicitTaskSetup(const LoadedTask& task,
                                       const std::filesystem::path& base_dir) {
  const auto& c = task.config;
  if (c.plant.type != "musculoskeletal")
    task.marks.fail("plant.type", "expected a musculoskeletal plant, not '" + c.plant.type + "'");
  MusculoskeletalPlantConfig pc = c.plant.as<MusculoskeletalPlantConfig>();
  pc.implicit_multibody = false;
  PlantContext ctx;
  ctx.marks = &task.marks;
  ctx.path = "plant";
  ctx.base_dir = base_dir;
  return buildMusculoskeletalSetup(pc, ctx);
}

Eigen::VectorXd controlAt(const PiecewiseLinearControl& u, double tau) {
  const auto& t = u.tau;
  const int nu = static_cast<int>(u.values.cols());
  if (tau <= t.front()) return u.values.row(0).transpose();
  if (tau >= t.back()) return u.values.row(u.values.rows() - 1).transpose();
  const size_t k = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), tau) - t.begin()) - 1;
  const double s = (tau - t[k]) / (t[k + 1] - t[k]);
  Eigen::VectorXd v(nu);
  for (int j = 0; j < nu; ++j)
    v[j] = (1.0 - s) * u.values(static_cast<int>(k), j) + s * u.values(static_cast<int>(k) + 1, j);
  return v;
}

Rollout rollout(const bodies::MusculoskeletalPlant& plant, const Eigen::VectorXd& x0,
                const PiecewiseLinearControl& u, double T, double step, const RolloutStop& stop) {
  const int nx = plant.numStates(), nu = plant.numControls();
  if (x0.size() != nx || u.values.cols() != nu) throw InternalError("rollout: sizes");
  if (!(T > 0.0 && step > 0.0)) throw InputError("rollout: the duration and step must be > 0");
  const auto dyn = plant.dynamics();
  auto ws = dyn->createWorkspace();
  CvodesOptions co;
  co.rtol = 1e-6;
  co.atol = 1e-8;
  CvodesIntegrator integ(dyn, {}, nx, nu, 0, co);
  Rollout r;
  Eigen::VectorXd x = x0;
  std::vector<double> w(1 + nx + nu);
  double t = 0.0;
  while (true) {
    const Eigen::VectorXd uu = controlAt(u, t / T);
    w[0] = t;
    for (int i = 0; i < nx; ++i) w[1 + i] = x[i];
    for (int j = 0; j < nu; ++j) w[1 + nx + j] = uu[j];
    Eigen::VectorXd xd(nx);
    dyn->eval(ws.get(), w.data(), xd.data());
    r.time.push_back(t);
    r.x.push_back(x);
    r.u.push_back(uu);
    r.xdot.push_back(xd);
    if (stop && t > 0.0 && stop(t, w)) {
      r.stopped = true;
      break;
    }
    if (t >= T * (1.0 - 1e-12)) break;
    IntegrationRequest req;
    req.duration = T;
    req.tau_a = t / T;
    req.tau_b = std::min(1.0, (t + step) / T);
    if (req.tau_b > 1.0 - 1e-9 * step / T) req.tau_b = 1.0;
    req.x_a = x;
    req.p = Eigen::VectorXd(0);
    try {
      x = integ.integrate(req, u).x_b;
    } catch (const CvodesError& e) {
      r.failed = true;
      r.failure = "CVODES failed after t = " + std::to_string(t) + " s: " + e.what();
      break;
    }
    t = req.tau_b * T;
  }
  return r;
}

}  // namespace dynopt::tasks
