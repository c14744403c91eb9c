/// \file musculoskeletal_implicit.cpp
/// The implicit multibody form's path constraint (Falisse et al. 2019): the inverse-dynamics
/// residual \f$ID(q, v, \ddot q) - \tau(q, v, \tilde F^T, u)\f$ with the accelerations as
/// controls qdd/<coordinate>, and its exact Jacobian.
#include "bodies/models/musculoskeletal_dynamics.hpp"

namespace dynopt::bodies::detail {

namespace {

/// Implicit multibody residual (ID(q, v, qdd) - tau(q, v, F~T, u)) / residual_scale (N m or N
/// over the scale's unit), one row per coordinate; imposed as an equality path constraint when
/// qdd are controls.
class ImplicitResidual final : public CoreFunction {
 public:
  explicit ImplicitResidual(std::shared_ptr<const Core> c)
      : CoreFunction("inverse_dynamics_residual", c, c->nq) {
    const Core& k = *c_;
    SparsityPattern p;
    for (int i = 0; i < k.nq; ++i) {
      for (int j = 0; j < k.nq; ++j) p.emplace_back(i, k.iq(j));
      for (int j = 0; j < k.nq; ++j) p.emplace_back(i, k.iv(j));
      for (int m = 0; m < k.nm; ++m) p.emplace_back(i, k.fcol(m));
      for (int r = 0; r < k.nr; ++r) p.emplace_back(i, k.ir(r));
      for (int j = 0; j < k.nq; ++j) p.emplace_back(i, k.iqdd(j));
    }
    setJacobianSparsity(std::move(p));
  }

 private:
  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<DynWs&>(*b);
    const Core& c = *c_;
    computeForces(c, ws, w, ws.ftdot.data());
    for (int i = 0; i < c.nq; ++i) ws.qdd[i] = w[c.iqdd(i)];
    inverseDynamics(c.skel, ws.sk, InVector<double>(ws.q), InVector<double>(ws.v),
                    InVector<double>(ws.qdd), OutVector<double>(ws.id));
    const double inv = 1.0 / c.residual_scale;
    for (int i = 0; i < c.nq; ++i) y[i] = (ws.id[i] - ws.tau[i]) * inv;
  }
  void doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                      double* jac) const override {
    auto& ws = static_cast<DynWs&>(*b);
    const Core& c = *c_;
    const int nq = c.nq;
    doEval(b, w, y);
    forcesAndJacobians(c, ws, w, ws.ftdot.data());
    for (int i = 0; i < nq; ++i) ws.qdd[i] = w[c.iqdd(i)];
    residualJacobians(c, ws, ws.qdd);
    Eigen::MatrixXd& dR_dq = ws.dR_dq;
    Eigen::MatrixXd& dR_dv = ws.dR_dv;
    dR_dq -= ws.dtau_dq;
    dR_dv -= ws.dtau_dv;
    Eigen::MatrixXd& M = ws.Mi;
    massMatrix(c.skel, ws.sk, InVector<double>(ws.q), OutMatrix<double>(M));
    const double inv = 1.0 / c.residual_scale;
    size_t s = 0;
    for (int i = 0; i < nq; ++i) {
      for (int j = 0; j < nq; ++j) jac[s++] = dR_dq(i, j) * inv;
      for (int j = 0; j < nq; ++j) jac[s++] = dR_dv(i, j) * inv;
      for (int m = 0; m < c.nm; ++m) jac[s++] = -ws.dtau_dft(i, m) * inv;
      for (int r = 0; r < c.nr; ++r)
        jac[s++] = c.reserve_coord[r] == i ? -c.reserve_scale * inv : 0.0;
      for (int j = 0; j < nq; ++j) jac[s++] = M(i, j) * inv;
    }
  }
};

}  // namespace

PointFunctionPtr makeImplicitResidual(std::shared_ptr<const Core> c) {
  return std::make_shared<ImplicitResidual>(std::move(c));
}

}  // namespace dynopt::bodies::detail
