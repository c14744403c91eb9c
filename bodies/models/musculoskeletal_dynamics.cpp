/// \file musculoskeletal_dynamics.cpp
/// The musculoskeletal plant's generalised forces with their derivatives, and its explicit
/// dynamics \f$\dot x = f(x, u)\f$ with the exact Jacobian (see musculoskeletal_plant.hpp).
#include "bodies/models/musculoskeletal_dynamics.hpp"

namespace dynopt::bodies::detail {

void computeForces(const Core& c, DynWs& ws, const double* w, double* ftdot) {
  for (int i = 0; i < c.nq; ++i) {
    ws.q[i] = w[c.iq(i)];
    ws.v[i] = w[c.iv(i)];
  }
  ws.tau.setZero();
  for (int k = 0; k < c.nr; ++k) ws.tau[c.reserve_coord[k]] += c.reserve_scale * w[c.ir(k)];
  c.addPassive(w, ws.tau.data());
  double qs[kMaxSpan], vs[kMaxSpan], g[kMaxSpan];
  for (const auto& G : c.path_groups) {
    const auto& sp = c.paths[G.muscles[0]]->spannedCoordinates();
    const int k = static_cast<int>(sp.size()), n = static_cast<int>(G.muscles.size());
    for (int j = 0; j < k; ++j) qs[j] = ws.q[sp[j]];
    double L[64], gs[64 * PathSurrogate::kMaxSpanned];
    PathSurrogate::lengthDerivativesShared(G.surrogates.data(), n, qs, L, gs);
    for (int i = 0; i < n; ++i) {
      ws.path_length[G.muscles[i]] = L[i];
      std::copy(gs + i * k, gs + (i + 1) * k, ws.path_grad.data() + kMaxSpan * G.muscles[i]);
    }
  }
  for (int m = 0; m < c.nm; ++m) {
    const auto& sp = c.paths[m]->spannedCoordinates();
    const int k = static_cast<int>(sp.size());
    for (int j = 0; j < k; ++j) {
      qs[j] = ws.q[sp[j]];
      vs[j] = ws.v[sp[j]];
    }
    double L;
    const double* grad = g;
    if (c.in_path_group[m]) {  // the group's L and gradient
      L = ws.path_length[m];
      grad = ws.path_grad.data() + kMaxSpan * m;
    } else {
      c.paths[m]->lengthAndGradient(qs, L, g);
    }
    const double ft = c.rigid[m] ? 0.0 : w[c.ift(m)];
    const double r = c.addMuscleForce(m, w[c.ia(m)], ft, L, grad, vs, ws.tau.data());
    if (!c.rigid[m]) ftdot[c.ft_slot[m]] = r;
  }
  forwardKinematics(c.skel, ws.sk, InVector<double>(ws.q), InVector<double>(ws.v));
  if (c.nc > 0) c.addContacts(ws.sk, ws.tau);
}

void forcesAndJacobians(const Core& c, DynWs& ws, const double* w, double* ftdot) {
  for (int i = 0; i < c.nq; ++i) {
    ws.q[i] = w[c.iq(i)];
    ws.v[i] = w[c.iv(i)];
  }
  ws.tau.setZero();
  ws.dtau_dq.setZero();
  ws.dtau_dv.setZero();
  ws.dtau_dft.setZero();
  for (int k = 0; k < c.nr; ++k) ws.tau[c.reserve_coord[k]] += c.reserve_scale * w[c.ir(k)];
  // passive moments: analytic
  c.addPassive(w, ws.tau.data());
  for (const auto& l : c.limits) {
    const double q = w[c.iq(l.coord)];
    double dq = -l.s.stiffness;
    if (l.s.limit_stiffness > 0.0)
      dq += -l.s.limit_stiffness / l.s.limit_scale *
            (std::exp((l.s.limit_lower - q) / l.s.limit_scale) +
             std::exp((q - l.s.limit_upper) / l.s.limit_scale));
    ws.dtau_dq(l.coord, l.coord) += dq;
    ws.dtau_dv(l.coord, l.coord) += -l.s.damping;
  }
  MusclePathJet p;
  double dm[4];
  for (int m = 0; m < c.nm; ++m) {
    const auto& sp = c.paths[m]->spannedCoordinates();
    c.pathJet(m, w, p);
    const int k = p.k;
    const double* g = p.g;
    const double* H = p.H;
    if (c.rigid[m]) {
      // tau_j = -g_j F(a, L, Ldot): d/dq_i = -H_ji F - g_j dF/dq_i, d/dv_i = -g_j F_Ld g_i,
      // d/da = -g_j F_a
      const double F = c.rigidForceDerivatives(m, w[c.ia(m)], p.L, p.Ldot, dm);
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
          ws.dtau_dq(sp[j], sp[i]) -= F * H[j * k + i] + g[j] * p.dq(i, dm[1], dm[2]);
          ws.dtau_dv(sp[j], sp[i]) -= g[j] * dm[2] * g[i];
        }
        ws.tau[sp[j]] -= g[j] * F;
        ws.dtau_dft(sp[j], m) -= g[j] * dm[0];
      }
      continue;
    }
    const double ft = w[c.ift(m)];
    ftdot[c.ft_slot[m]] = c.muscleRateDerivatives(m, w[c.ia(m)], ft, p.L, p.Ldot, dm);
    double* row = ws.muscle_jac.data() + c.muscle_row[m];
    row[0] = dm[0];
    row[1] = dm[1];
    const double F0 = c.muscles[m].parameters().max_isometric_force;
    for (int j = 0; j < k; ++j) {
      for (int i = 0; i < k; ++i) ws.dtau_dq(sp[j], sp[i]) -= F0 * ft * H[j * k + i];
      row[2 + j] = p.dq(j, dm[2], dm[3]);
      row[2 + k + j] = p.dv(j, dm[3]);
      ws.tau[sp[j]] -= g[j] * (F0 * ft);
      ws.dtau_dft(sp[j], m) -= g[j] * F0;
    }
  }
}

void residualJacobians(const Core& c, DynWs& ws, const Eigen::VectorXd& qdd) {
  const int nq = c.nq;
  for (int i = 0; i < nq; ++i) ws.qddd[i] = Dual(qdd[i]);
  for (int cst = 0; cst < 2 * nq; cst += kChunk) {
    const int nd = seedChunk(
        2 * nq, cst, [&](int i) { return i < nq ? ws.q[i] : ws.v[i - nq]; },
        [&](int i) -> Dual& { return i < nq ? ws.qd_[i] : ws.vd_[i - nq]; });
    for (int i = 0; i < nq; ++i) ws.taud[i] = Dual(0.0);
    inverseDynamics(c.skel, ws.skd, InVector<Dual>(ws.qd_), InVector<Dual>(ws.vd_),
                    InVector<Dual>(ws.qddd), OutVector<Dual>(ws.idd));
    if (c.nc > 0) c.addContacts(ws.skd, ws.taud);
    for (int d = 0; d < nd; ++d) {
      const int i = cst + d;
      for (int r = 0; r < nq; ++r) {
        const double g = der(ws.idd[r], d) - der(ws.taud[r], d);
        if (i < nq) ws.dR_dq(r, i) = g;
        else ws.dR_dv(r, i - nq) = g;
      }
    }
  }
}

namespace {

class Dynamics final : public CoreFunction {
 public:
  explicit Dynamics(std::shared_ptr<const Core> c)
      : CoreFunction("musculoskeletal_dynamics", c, c->nx()) {
    const Core& c0 = *c_;
    SparsityPattern p;
    for (int i = 0; i < c0.nq; ++i) p.emplace_back(i, c0.iv(i));
    if (!c0.implicit) {
      for (int i = 0; i < c0.nq; ++i) {
        for (int j = 0; j < c0.nq; ++j) p.emplace_back(c0.nq + i, c0.iq(j));
        for (int j = 0; j < c0.nq; ++j) p.emplace_back(c0.nq + i, c0.iv(j));
        for (int m = 0; m < c0.nm; ++m) p.emplace_back(c0.nq + i, c0.fcol(m));
        for (int k = 0; k < c0.nr; ++k) p.emplace_back(c0.nq + i, c0.ir(k));
      }
    } else {
      for (int i = 0; i < c0.nq; ++i) p.emplace_back(c0.nq + i, c0.iqdd(i));
    }
    for (int m = 0; m < c0.nm; ++m) {
      p.emplace_back(2 * c0.nq + m, c0.ia(m));
      p.emplace_back(2 * c0.nq + m, c0.ie(m));
    }
    for (int m = 0; m < c0.nm; ++m) {
      if (c0.rigid[m]) continue;
      const int row = 2 * c0.nq + c0.nm + c0.ft_slot[m];
      p.emplace_back(row, c0.ia(m));
      p.emplace_back(row, c0.ift(m));
      for (int j : c0.paths[m]->spannedCoordinates()) p.emplace_back(row, c0.iq(j));
      for (int j : c0.paths[m]->spannedCoordinates()) p.emplace_back(row, c0.iv(j));
    }
    setJacobianSparsity(std::move(p));
  }

 private:
  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<DynWs&>(*b);
    const Core& c = *c_;
    computeForces(c, ws, w, y + 2 * c.nq + c.nm);
    for (int i = 0; i < c.nq; ++i) y[i] = w[c.iv(i)];
    if (!c.implicit) {
      // at the kinematics computeForces left in ws.sk
      forwardDynamics(c.skel, ws.sk, InVector<double>(ws.tau), OutVector<double>(ws.qdd));
      for (int i = 0; i < c.nq; ++i) y[c.nq + i] = ws.qdd[i];
    } else {
      for (int i = 0; i < c.nq; ++i) y[c.nq + i] = w[c.iqdd(i)];
    }
    for (int m = 0; m < c.nm; ++m)
      y[2 * c.nq + m] = c.muscles[m].calcActivationRate(w[c.ie(m)], w[c.ia(m)]);
  }

  void doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                      double* jac) const override {
    auto& ws = static_cast<DynWs&>(*b);
    const Core& c = *c_;
    const int nq = c.nq, nm = c.nm;
    forcesAndJacobians(c, ws, w, y + 2 * nq + nm);
    for (int i = 0; i < nq; ++i) y[i] = w[c.iv(i)];
    size_t s = 0;
    for (int i = 0; i < nq; ++i) jac[s++] = 1.0;  // dq/dt = v
    if (!c.implicit) {
      // qdd = M^-1 (tau - h): d qdd/dx = M^-1 (d tau/dx - dR/dx) with R = ID - tau_contacts at
      // the fixed qdd
      forwardKinematics(c.skel, ws.sk, InVector<double>(ws.q), InVector<double>(ws.v));
      if (c.nc > 0) c.addContacts(ws.sk, ws.tau);
      forwardDynamics(c.skel, ws.sk, InVector<double>(ws.tau), OutVector<double>(ws.qdd));
      residualJacobians(c, ws, ws.qdd);
      ws.Mi.setIdentity();
      for (int j = 0; j < nq; ++j) solveMassMatrix(c.skel, ws.sk, OutVector<double>(ws.Mi.col(j)));
      ws.Jq.noalias() = ws.Mi * (ws.dtau_dq - ws.dR_dq);
      ws.Jv.noalias() = ws.Mi * (ws.dtau_dv - ws.dR_dv);
      // d tau/d F~T is non-zero on the spanned coordinates only
      ws.Jft.setZero();
      for (int m = 0; m < nm; ++m)
        for (int j : c.paths[m]->spannedCoordinates())
          ws.Jft.col(m) += ws.Mi.col(j) * ws.dtau_dft(j, m);
      for (int i = 0; i < nq; ++i) {
        y[nq + i] = ws.qdd[i];
        for (int j = 0; j < nq; ++j) jac[s++] = ws.Jq(i, j);
        for (int j = 0; j < nq; ++j) jac[s++] = ws.Jv(i, j);
        for (int m = 0; m < nm; ++m) jac[s++] = ws.Jft(i, m);
        for (int k = 0; k < c.nr; ++k) jac[s++] = ws.Mi(i, c.reserve_coord[k]) * c.reserve_scale;
      }
    } else {
      for (int i = 0; i < nq; ++i) {
        y[nq + i] = w[c.iqdd(i)];
        jac[s++] = 1.0;
      }
    }
    // activation dynamics: AD over (a, e), the pattern's column order
    Dual ae[2];
    for (int m = 0; m < nm; ++m) {
      const double in[2] = {w[c.ia(m)], w[c.ie(m)]};
      seedChunk(in, 2, 0, ae);
      const Dual r = c.muscles[m].calcActivationRate(ae[1], ae[0]);
      y[2 * nq + m] = r.value();
      jac[s++] = der(r, 0);
      jac[s++] = der(r, 1);
    }
    // tendon dynamics rows: (a, ft, q_s, v_s), as in the pattern
    for (double v : ws.muscle_jac) jac[s++] = v;
  }
};

}  // namespace

PointFunctionPtr makeDynamics(std::shared_ptr<const Core> c) {
  return std::make_shared<Dynamics>(std::move(c));
}

}  // namespace dynopt::bodies::detail
