#pragma once
/// \file musculoskeletal_dynamics.hpp
/// Internal to the musculoskeletal plant: the generalised forces and their derivatives shared
/// by the explicit dynamics (musculoskeletal_dynamics.cpp) and the implicit inverse-dynamics
/// residual (musculoskeletal_implicit.cpp), and their workspace.
#include <memory>
#include <string>
#include <vector>

#include "bodies/models/musculoskeletal_core.hpp"

namespace dynopt::bodies::detail {

/// Scratch of the dynamics and the implicit residual (one per thread, as every workspace).
struct DynWs final : FunctionWorkspace {
  explicit DynWs(const Core& c)
      : sk(c.skel), skd(c.skel), q(c.nq), v(c.nq), tau(c.nq), qdd(c.nq), id(c.nq), taud(c.nq),
        dtau_dq(c.nq, c.nq), dtau_dv(c.nq, c.nq), dtau_dft(c.nq, c.nm), dR_dq(c.nq, c.nq),
        dR_dv(c.nq, c.nq), Jq(c.nq, c.nq), Jv(c.nq, c.nq), Jft(c.nq, c.nm), Mi(c.nq, c.nq),
        qd_(c.nq), vd_(c.nq), qddd(c.nq), idd(c.nq), ftdot(c.nm),
        muscle_jac(c.muscle_row.back()), path_length(c.nm), path_grad(kMaxSpan * c.nm) {}
  SkeletonWorkspace<double> sk;
  SkeletonWorkspace<Dual> skd;
  Eigen::VectorXd q, v, tau, qdd, id;
  VectorX<Dual> taud;
  Eigen::MatrixXd dtau_dq, dtau_dv, dtau_dft;  // of tau without the contacts
  Eigen::MatrixXd dR_dq, dR_dv;  // of ID - tau_contacts (then of the implicit residual)
  Eigen::MatrixXd Jq, Jv, Jft, Mi;  // d qdd / d(q, v, F~T); M^-1 (M in the implicit form)
  VectorX<Dual> qd_, vd_, qddd, idd;
  std::vector<double> ftdot;
  std::vector<double> muscle_jac;  // rows d(dF~T/dt)/d(a, F~T, q_s, v_s), at Core::muscle_row
  /// grouped muscles' L and dL/dq_s (kMaxSpan per muscle)
  std::vector<double> path_length, path_grad;
};

/// Base of the dynamics and the implicit residual: the shared core and a DynWs workspace.
class CoreFunction : public PointFunction {
 public:
  CoreFunction(std::string name, std::shared_ptr<const Core> c, int outputs)
      : PointFunction(std::move(name), c->nw(), outputs), c_(std::move(c)) {}
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    return std::make_unique<DynWs>(*c_);
  }

 protected:
  std::shared_ptr<const Core> c_;
};

/// tau (generalised forces except the skeleton's own) and the tendon-force rates at w (ftdot,
/// one per ft/ state), in double; leaves the kinematics at (q, v) in ws.sk (for the forward
/// dynamics).
void computeForces(const Core& c, DynWs& ws, const double* w, double* ftdot);

/// Reserve, passive and muscle generalised forces into ws.tau (overwritten; the contacts are
/// not included) and their derivatives d tau/d(q, v, Core::fcol) into ws.dtau_* (overwritten;
/// column m of dtau_dft is d tau / d F~T_m, or d tau / d a_m for a rigid tendon); tendon-force
/// rates dF~T/dt into ftdot (one per ft/ state) and their rows d(dF~T/dt)/d(a, F~T, q_s, v_s)
/// into ws.muscle_jac. Each muscle: AD over (a, F~T, l, dl/dt) chained with the path's
/// gradient and Hessian (MusclePathJet); tau_s = -g F0 F~T (elastic) or -g F^T(a, l, dl/dt)
/// (rigid).
void forcesAndJacobians(const Core& c, DynWs& ws, const double* w, double* ftdot);

/// d/d(q, v) of R = ID(q, v, qdd) - tau_contacts(q, v) at fixed qdd and (ws.q, ws.v), by
/// chunked AD (the contacts reuse the kinematics of the inverse dynamics), into ws.dR_dq and
/// ws.dR_dv (overwritten).
void residualJacobians(const Core& c, DynWs& ws, const Eigen::VectorXd& qdd);

}  // namespace dynopt::bodies::detail
