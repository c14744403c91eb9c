#include "bodies/models/musculoskeletal_plant.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "bodies/metabolics/bhargava2004_metabolics.hpp"
#include "bodies/metabolics/umberger2003_metabolics.hpp"
#include "bodies/models/surrogate_path_model.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "engine/core/names.hpp"

namespace dynopt::bodies {

namespace {
VariableInfo var(std::string name, std::string unit, double lo, double hi, double scale) {
  VariableInfo v;
  v.name = std::move(name);
  v.unit = std::move(unit);
  v.bounds = {lo, hi};
  v.scale = scale;
  return v;
}

inline double der(const Dual& d, int k) { return d.derivatives().size() ? d.derivatives()(k) : 0.0; }
}  // namespace

void MusclePathModel::lengthGradientHessian(const double* q, double& length, double* grad,
                                            double* hess) const {
  const int k = static_cast<int>(spannedCoordinates().size());
  Dual qd[16], L, g[16];
  for (int cst = 0; cst == 0 || cst < k; cst += kChunk) {
    for (int i = 0; i < k; ++i) {
      qd[i] = Dual(q[i]);
      if (i >= cst && i < cst + kChunk) qd[i].derivatives()(i - cst) = 1.0;
    }
    lengthAndGradient(qd, L, g);
    length = L.value();
    for (int j = 0; j < k; ++j) {
      grad[j] = g[j].value();
      for (int d = 0; d < kChunk && cst + d < k; ++d) hess[j * k + cst + d] = g[j].derivatives()(d);
    }
  }
}

// ------------------------------------------------------------------------------------------
// Core: model data and the templated pieces of the dynamics
// ------------------------------------------------------------------------------------------
struct MusculoskeletalPlant::Core {
  SkeletonModel skel;
  int nq = 0, nm = 0, nc = 0, nr = 0;
  bool implicit = false;
  std::vector<std::string> coord_names, muscle_names;
  std::vector<HillMuscle> muscles;
  std::vector<MusclePathPtr> paths;
  std::vector<GroundContact> contacts;
  std::vector<int> contact_body;
  std::vector<Eigen::Vector3d> contact_loc;
  std::vector<std::string> groups;  // contact groups (right, left, or body names)
  std::vector<int> contact_group;
  std::vector<int> reserve_coord;
  double reserve_scale = 1.0;
  std::vector<std::string> marker_names;
  std::vector<int> marker_body;
  std::vector<Eigen::Vector3d> marker_loc;
  struct Limit {
    int coord;
    CoordinateLimitSpec s;
  };
  std::vector<Limit> limits;
  std::vector<MetabolicMuscleParameters> met;
  bool umberger = false;
  Bhargava2004Metabolics bhargava;
  Umberger2003Metabolics umberger_model;
  double basal = 0.0;  // W
  /// Offset of muscle m's tendon-rate row in DynWs::muscle_jac (2 + 2 k values; none for a
  /// rigid tendon: muscle_row[m + 1] == muscle_row[m]).
  std::vector<int> muscle_row;
  std::vector<char> rigid;   // per muscle: rigid tendon (no ft/ state)
  std::vector<int> ft_slot;  // per muscle: index among the tendon-force states, -1 if rigid
  int ne = 0;                // number of tendon-force states (elastic tendons)
  /// Muscles whose paths are polynomial surrogates over the same coordinates and box: the
  /// value path evaluates each group with one set of Chebyshev tables
  /// (PathSurrogate::lengthDerivativesShared; same values as one by one).
  struct PathGroup {
    std::vector<int> muscles;
    std::vector<const PathSurrogate*> surrogates;
  };
  std::vector<PathGroup> path_groups;
  std::vector<char> in_path_group;  // per muscle

  /// dF~T/dt (1/s) of muscle m and its derivatives d/d(a, F~T, l^MT, v^MT) (into d[0..3]), by
  /// forward AD over those four inputs.
  double muscleRateDerivatives(int m, double a, double ft, double L, double Ldot,
                               double* d) const {
    const double in[4] = {a, ft, L, Ldot};
    double r = 0.0;
    for (int cst = 0; cst < 4; cst += kChunk) {
      Dual x[4];
      for (int i = 0; i < 4; ++i) {
        x[i] = Dual(in[i]);
        if (i >= cst && i < cst + kChunk) x[i].derivatives()(i - cst) = 1.0;
      }
      const Dual f = muscles[m].calcNormTendonForceDerivative(x[0], x[1], x[2], x[3]);
      r = f.value();
      for (int i = cst; i < 4 && i < cst + kChunk; ++i) d[i] = f.derivatives()(i - cst);
    }
    return r;
  }

  /// Rigid tendon: F^T (N) of muscle m and its derivatives d/d(a, l^MT, v^MT) (into d[0..2]).
  double rigidForceDerivatives(int m, double a, double L, double Ldot, double* d) const {
    static_assert(kChunk >= 3);
    Dual x[3] = {Dual(a), Dual(L), Dual(Ldot)};
    for (int i = 0; i < 3; ++i) {
      x[i].derivatives().setZero();
      x[i].derivatives()(i) = 1.0;
    }
    const Dual f = muscles[m].calcRigidTendonForce(x[0], x[1], x[2]);
    for (int i = 0; i < 3; ++i) d[i] = f.derivatives()(i);
    return f.value();
  }

  int nx() const { return 2 * nq + nm + ne; }
  int nu() const { return nm + nr + (implicit ? nq : 0); }
  int nw() const { return 1 + nx() + nu(); }
  int iq(int i) const { return 1 + i; }
  int iv(int i) const { return 1 + nq + i; }
  int ia(int m) const { return 1 + 2 * nq + m; }
  int ift(int m) const { return 1 + 2 * nq + nm + ft_slot[m]; }  // elastic tendons only
  /// The variable the muscle's tendon force depends on besides (q, v): F~T, or a (rigid).
  int fcol(int m) const { return rigid[m] ? ia(m) : ift(m); }
  int ie(int m) const { return 1 + nx() + m; }
  int ir(int k) const { return 1 + nx() + nm + k; }
  int iqdd(int i) const { return 1 + nx() + nm + nr + i; }

  /// Passive joint moments (N m) added to tau.
  template <class T>
  void addPassive(const T* w, T* tau) const {
    using std::exp;
    for (const auto& l : limits) {
      const T& q = w[iq(l.coord)];
      const T& v = w[iv(l.coord)];
      T t = -l.s.stiffness * (q - l.s.rest) - l.s.damping * v;
      if (l.s.limit_stiffness > 0.0)
        t += l.s.limit_stiffness * (exp((l.s.limit_lower - q) / l.s.limit_scale) -
                                    exp((q - l.s.limit_upper) / l.s.limit_scale));
      tau[l.coord] += t;
    }
  }

  /// Muscle m (paths without a shared surrogate group), in double: returns dF~T/dt (0 for a
  /// rigid tendon) and sets tau_s = r F^T (spanned coordinates, local order); `ft` is not used
  /// for a rigid tendon.
  double muscleLocal(int m, double a, double ft, const double* qs, const double* vs,
                     double* tau_s) const {
    const auto& sp = paths[m]->spannedCoordinates();
    const int k = static_cast<int>(sp.size());
    double L, grad[16], Ldot = 0.0;
    paths[m]->lengthAndGradient(qs, L, grad);
    for (int j = 0; j < k; ++j) Ldot += grad[j] * vs[j];
    if (rigid[m]) {
      const double F = muscles[m].calcRigidTendonForce(a, L, Ldot);
      for (int j = 0; j < k; ++j) tau_s[j] = -grad[j] * F;
      return 0.0;
    }
    const double F0 = muscles[m].parameters().max_isometric_force;
    for (int j = 0; j < k; ++j) tau_s[j] = -grad[j] * (F0 * ft);
    return muscles[m].calcNormTendonForceDerivative(a, ft, L, Ldot);
  }

  /// Contact forces at the current kinematics (level 2), added to tau as J^T F; optionally
  /// returns each contact's world force and point.
  template <class T>
  void addContacts(const SkeletonWorkspace<T>& ws, VectorX<T>& tau,
                   std::vector<Vector3<T>>* forces = nullptr,
                   std::vector<Vector3<T>>* points = nullptr) const {
    for (int c = 0; c < nc; ++c) {
      const Vector3<T> lp = contact_loc[c].cast<T>();
      const Vector3<T> p = pointPosition(ws, contact_body[c], InPoint<T>(lp));
      const Vector3<T> v = pointVelocity(ws, contact_body[c], InPoint<T>(lp));
      const Vector3<T> F = contacts[c].calcForce(p, v);
      generalizedForceFromPointForce(skel, ws, contact_body[c], InPoint<T>(p), InPoint<T>(F),
                                     OutVector<T>(tau));
      if (forces) (*forces)[c] = F;
      if (points) (*points)[c] = contacts[c].calc(p, v).contact_point;
    }
  }

  template <class T>
  MetabolicRates<T> metabolicRates(int m, const T& e, const T& a,
                                   const MuscleOutputs<T>& mo) const {
    const MetabolicInputs<T> in = metabolicInputs(e, a, mo);
    return umberger ? umberger_model.calcRates(met[m], in) : bhargava.calcRates(met[m], in);
  }
};

// ------------------------------------------------------------------------------------------
// Dynamics point function
// ------------------------------------------------------------------------------------------
namespace {

using Core = MusculoskeletalPlant::Core;

struct DynWs final : FunctionWorkspace {
  explicit DynWs(const Core& c)
      : sk(c.skel), skd(c.skel), q(c.nq), v(c.nq), tau(c.nq), qdd(c.nq), id(c.nq), taud(c.nq),
        dtau_dq(c.nq, c.nq), dtau_dv(c.nq, c.nq), dtau_dft(c.nq, c.nm), dR_dq(c.nq, c.nq),
        dR_dv(c.nq, c.nq), Jq(c.nq, c.nq), Jv(c.nq, c.nq), Jft(c.nq, c.nm), Mi(c.nq, c.nq),
        qd_(c.nq), vd_(c.nq), qddd(c.nq), idd(c.nq), ftdot(c.nm),
        muscle_jac(c.muscle_row.back()), path_length(c.nm), path_grad(16 * c.nm) {}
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
  std::vector<double> path_length, path_grad;  // grouped muscles' L and dL/dq_s (16 per muscle)
};

/// tau (generalised forces except the skeleton's own) and the tendon-force rates at w (ftdot,
/// one per ft/ state), in double; leaves the kinematics at (q, v) in ws.sk (for the forward
/// dynamics).
void computeForces(const Core& c, DynWs& ws, const double* w, double* ftdot) {
  for (int i = 0; i < c.nq; ++i) {
    ws.q[i] = w[c.iq(i)];
    ws.v[i] = w[c.iv(i)];
  }
  ws.tau.setZero();
  for (int k = 0; k < c.nr; ++k) ws.tau[c.reserve_coord[k]] += c.reserve_scale * w[c.ir(k)];
  c.addPassive(w, ws.tau.data());
  double qs[16], vs[16], ts[16];
  for (const auto& G : c.path_groups) {
    const auto& sp = c.paths[G.muscles[0]]->spannedCoordinates();
    const int k = static_cast<int>(sp.size()), n = static_cast<int>(G.muscles.size());
    for (int j = 0; j < k; ++j) qs[j] = ws.q[sp[j]];
    double L[64], g[64 * PathSurrogate::kMaxSpanned];
    PathSurrogate::lengthDerivativesShared(G.surrogates.data(), n, qs, L, g);
    for (int i = 0; i < n; ++i) {
      ws.path_length[G.muscles[i]] = L[i];
      std::copy(g + i * k, g + (i + 1) * k, ws.path_grad.data() + 16 * G.muscles[i]);
    }
  }
  for (int m = 0; m < c.nm; ++m) {
    const auto& sp = c.paths[m]->spannedCoordinates();
    if (c.in_path_group[m]) {
      // as muscleLocal, with the group's L and gradient
      const double* grad = ws.path_grad.data() + 16 * m;
      double Ldot = 0.0;
      for (size_t j = 0; j < sp.size(); ++j) Ldot += grad[j] * ws.v[sp[j]];
      if (c.rigid[m]) {
        const double F = c.muscles[m].calcRigidTendonForce(w[c.ia(m)], ws.path_length[m], Ldot);
        for (size_t j = 0; j < sp.size(); ++j) ws.tau[sp[j]] += -grad[j] * F;
        continue;
      }
      const double F0 = c.muscles[m].parameters().max_isometric_force, ft = w[c.ift(m)];
      for (size_t j = 0; j < sp.size(); ++j) ws.tau[sp[j]] += -grad[j] * (F0 * ft);
      ftdot[c.ft_slot[m]] = c.muscles[m].calcNormTendonForceDerivative(
          w[c.ia(m)], ft, ws.path_length[m], Ldot);
      continue;
    }
    for (size_t j = 0; j < sp.size(); ++j) {
      qs[j] = ws.q[sp[j]];
      vs[j] = ws.v[sp[j]];
    }
    const double ft = c.rigid[m] ? 0.0 : w[c.ift(m)];
    const double r = c.muscleLocal(m, w[c.ia(m)], ft, qs, vs, ts);
    if (!c.rigid[m]) ftdot[c.ft_slot[m]] = r;
    for (size_t j = 0; j < sp.size(); ++j) ws.tau[sp[j]] += ts[j];
  }
  forwardKinematics(c.skel, ws.sk, InVector<double>(ws.q), InVector<double>(ws.v));
  if (c.nc > 0) c.addContacts(ws.sk, ws.tau);
}


/// Reserve, passive and muscle generalised forces into ws.tau (overwritten; the contacts are
/// not included) and their derivatives d tau/d(q, v, Core::fcol) into ws.dtau_* (overwritten;
/// column m of dtau_dft is d tau / d F~T_m, or d tau / d a_m for a rigid tendon); tendon-force
/// rates dF~T/dt into ftdot (one per ft/ state) and their rows d(dF~T/dt)/d(a, F~T, q_s, v_s)
/// into ws.muscle_jac. Each muscle: AD over (a, F~T, l, dl/dt) chained with the path's gradient
/// g and Hessian H, d(dl/dt)/dq_s = H v_s, d(dl/dt)/dv_s = g; tau_s = -g F0 F~T (elastic) or
/// -g F^T(a, l, dl/dt) (rigid).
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
  double qs[16], vs[16], g[16], H[256], dm[4];
  for (int m = 0; m < c.nm; ++m) {
    const auto& sp = c.paths[m]->spannedCoordinates();
    const int k = static_cast<int>(sp.size());
    for (int j = 0; j < k; ++j) {
      qs[j] = ws.q[sp[j]];
      vs[j] = ws.v[sp[j]];
    }
    double L;
    c.paths[m]->lengthGradientHessian(qs, L, g, H);
    double Ldot = 0.0;
    for (int j = 0; j < k; ++j) Ldot += g[j] * vs[j];
    if (c.rigid[m]) {
      // tau_j = -g_j F(a, L, Ldot): d/dq_i = -H_ji F - g_j (F_L g_i + F_Ld (H v)_i),
      // d/dv_i = -g_j F_Ld g_i, d/da = -g_j F_a
      const double F = c.rigidForceDerivatives(m, w[c.ia(m)], L, Ldot, dm);
      double Hv[16];
      for (int i = 0; i < k; ++i) {
        Hv[i] = 0.0;
        for (int l = 0; l < k; ++l) Hv[i] += H[i * k + l] * vs[l];
      }
      for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
          ws.dtau_dq(sp[j], sp[i]) -= F * H[j * k + i] + g[j] * (dm[1] * g[i] + dm[2] * Hv[i]);
          ws.dtau_dv(sp[j], sp[i]) -= g[j] * dm[2] * g[i];
        }
        ws.tau[sp[j]] -= g[j] * F;
        ws.dtau_dft(sp[j], m) -= g[j] * dm[0];
      }
      continue;
    }
    const double ft = w[c.ift(m)];
    ftdot[c.ft_slot[m]] = c.muscleRateDerivatives(m, w[c.ia(m)], ft, L, Ldot, dm);
    double* row = ws.muscle_jac.data() + c.muscle_row[m];
    row[0] = dm[0];
    row[1] = dm[1];
    const double F0 = c.muscles[m].parameters().max_isometric_force;
    for (int j = 0; j < k; ++j) {
      double Hv = 0.0;
      for (int i = 0; i < k; ++i) {
        Hv += H[j * k + i] * vs[i];
        ws.dtau_dq(sp[j], sp[i]) -= F0 * ft * H[j * k + i];
      }
      row[2 + j] = dm[2] * g[j] + dm[3] * Hv;
      row[2 + k + j] = dm[3] * g[j];
      ws.tau[sp[j]] -= g[j] * (F0 * ft);
      ws.dtau_dft(sp[j], m) -= g[j] * F0;
    }
  }
}

/// d/d(q, v) of R = ID(q, v, qdd) - tau_contacts(q, v) at fixed qdd and (ws.q, ws.v), by
/// chunked AD (the contacts reuse the kinematics of the inverse dynamics), into ws.dR_dq and
/// ws.dR_dv (overwritten).
void residualJacobians(const Core& c, DynWs& ws, const Eigen::VectorXd& qdd) {
  const int nq = c.nq;
  for (int i = 0; i < nq; ++i) ws.qddd[i] = Dual(qdd[i]);
  for (int cst = 0; cst < 2 * nq; cst += kChunk) {
    for (int i = 0; i < nq; ++i) {
      ws.qd_[i] = Dual(ws.q[i]);
      ws.vd_[i] = Dual(ws.v[i]);
      ws.taud[i] = Dual(0.0);
    }
    for (int d = 0; d < kChunk && cst + d < 2 * nq; ++d) {
      const int i = cst + d;
      if (i < nq) ws.qd_[i].derivatives()(d) = 1.0;
      else ws.vd_[i - nq].derivatives()(d) = 1.0;
    }
    inverseDynamics(c.skel, ws.skd, InVector<Dual>(ws.qd_), InVector<Dual>(ws.vd_),
                    InVector<Dual>(ws.qddd), OutVector<Dual>(ws.idd));
    if (c.nc > 0) c.addContacts(ws.skd, ws.taud);
    for (int d = 0; d < kChunk && cst + d < 2 * nq; ++d) {
      const int i = cst + d;
      for (int r = 0; r < nq; ++r) {
        const double g = der(ws.idd[r], d) - der(ws.taud[r], d);
        if (i < nq) ws.dR_dq(r, i) = g;
        else ws.dR_dv(r, i - nq) = g;
      }
    }
  }
}

class Dynamics final : public PointFunction {
 public:
  explicit Dynamics(std::shared_ptr<const Core> c)
      : PointFunction("musculoskeletal_dynamics", c->nw(), c->nx()), c_(std::move(c)) {
    const Core& c0 = *c_;
    SparsityPattern p;
    for (int i = 0; i < c0.nq; ++i) p.emplace_back(i, c0.implicit ? c0.iv(i) : c0.iv(i));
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
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    return std::make_unique<DynWs>(*c_);
  }

 private:
  void forces(DynWs& ws, const double* w, double* ftdot) const { computeForces(*c_, ws, w, ftdot); }

  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<DynWs&>(*b);
    const Core& c = *c_;
    forces(ws, w, y + 2 * c.nq + c.nm);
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
    // activation dynamics
    for (int m = 0; m < nm; ++m) {
      Dual e(w[c.ie(m)]), a(w[c.ia(m)]);
      e.derivatives().setZero();
      a.derivatives().setZero();
      a.derivatives()(0) = 1.0;
      e.derivatives()(1) = 1.0;
      const Dual r = c.muscles[m].calcActivationRate(e, a);
      y[2 * nq + m] = r.value();
      jac[s++] = der(r, 0);
      jac[s++] = der(r, 1);
    }
    // tendon dynamics rows: (a, ft, q_s, v_s), as in the pattern
    for (double v : ws.muscle_jac) jac[s++] = v;
  }

  std::shared_ptr<const Core> c_;
};


/// Implicit multibody residual ID(q, v, qdd) - tau(q, v, F~T, u) (N m or N), one row per
/// coordinate; imposed as an equality path constraint when qdd are controls.
class ImplicitResidual final : public PointFunction {
 public:
  explicit ImplicitResidual(std::shared_ptr<const Core> c)
      : PointFunction("inverse_dynamics_residual", c->nw(), c->nq), c_(std::move(c)) {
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
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    return std::make_unique<DynWs>(*c_);
  }

 private:
  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<DynWs&>(*b);
    const Core& c = *c_;
    computeForces(c, ws, w, ws.ftdot.data());
    for (int i = 0; i < c.nq; ++i) ws.qdd[i] = w[c.iqdd(i)];
    inverseDynamics(c.skel, ws.sk, InVector<double>(ws.q), InVector<double>(ws.v),
                    InVector<double>(ws.qdd), OutVector<double>(ws.id));
    for (int i = 0; i < c.nq; ++i) y[i] = ws.id[i] - ws.tau[i];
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
    size_t s = 0;
    for (int i = 0; i < nq; ++i) {
      for (int j = 0; j < nq; ++j) jac[s++] = dR_dq(i, j);
      for (int j = 0; j < nq; ++j) jac[s++] = dR_dv(i, j);
      for (int m = 0; m < c.nm; ++m) jac[s++] = -ws.dtau_dft(i, m);
      for (int r = 0; r < c.nr; ++r) jac[s++] = c.reserve_coord[r] == i ? -c.reserve_scale : 0.0;
      for (int j = 0; j < nq; ++j) jac[s++] = M(i, j);
    }
  }
  std::shared_ptr<const Core> c_;
};
}  // namespace

// ------------------------------------------------------------------------------------------
// Plant
// ------------------------------------------------------------------------------------------
MusculoskeletalPlant::~MusculoskeletalPlant() = default;

MusculoskeletalPlant::MusculoskeletalPlant(const ModelDescription& model,
                                           std::vector<MusclePathPtr> paths,
                                           const MusculoskeletalPlantOptions& opt) {
  auto c = std::make_shared<Core>();
  c->skel = model.buildSkeleton();
  c->nq = c->skel.numCoordinates();
  c->nm = static_cast<int>(model.muscles.size());
  c->nc = static_cast<int>(model.contacts.size());
  c->implicit = opt.implicit_multibody;
  c->coord_names = c->skel.coordinateNames();
  if (static_cast<int>(paths.size()) != c->nm)
    throw InputError("musculoskeletal plant: " + std::to_string(paths.size()) +
                     " muscle paths for " + std::to_string(c->nm) + " muscles");
  for (int m = 0; m < c->nm; ++m) {
    const auto& ms = model.muscles[m];
    c->muscle_names.push_back(ms.name);
    c->muscles.emplace_back(ms.parameters);
    if (paths[m]->spannedCoordinates().size() > 16)
      throw InputError("muscle '" + ms.name + "' spans more than 16 coordinates");
    c->met.push_back(MetabolicMuscleParameters::fromMuscle(
        ms.parameters, ms.slow_twitch_fraction, ms.specific_tension,
        model.metabolics.muscle_density));
  }
  c->paths = std::move(paths);
  c->in_path_group.assign(c->nm, 0);
  for (int m = 0; m < c->nm; ++m) {
    const auto* sp = dynamic_cast<const SurrogatePathModel*>(c->paths[m].get());
    if (!sp) continue;
    const PathSurrogate* s = &sp->surrogate();
    auto it = std::find_if(c->path_groups.begin(), c->path_groups.end(), [&](const auto& G) {
      return G.surrogates.size() < 64 && G.surrogates[0]->sameBox(*s);
    });
    if (it == c->path_groups.end()) it = c->path_groups.insert(it, Core::PathGroup{});
    it->muscles.push_back(m);
    it->surrogates.push_back(s);
    c->in_path_group[m] = 1;
  }
  c->rigid.assign(c->nm, 0);
  c->ft_slot.assign(c->nm, -1);
  for (size_t k = 0; k < opt.rigid_tendons.size(); ++k) {
    const std::string& pat = opt.rigid_tendons[k];
    bool any = false;
    for (int m = 0; m < c->nm; ++m)
      if (globMatch(pat, c->muscle_names[m])) c->rigid[m] = 1, any = true;
    if (!any)  // "rigid_tendons[k]: " prefix: the task reader reports it at that key
      throw InputError("rigid_tendons[" + std::to_string(k) + "]: no muscle matches '" + pat +
                       "'" + didYouMean(pat, c->muscle_names));
  }
  for (int m = 0; m < c->nm; ++m)
    if (!c->rigid[m]) c->ft_slot[m] = c->ne++;
  c->muscle_row.assign(1, 0);
  for (int m = 0; m < c->nm; ++m)
    c->muscle_row.push_back(
        c->muscle_row.back() +
        (c->rigid[m] ? 0 : 2 + 2 * static_cast<int>(c->paths[m]->spannedCoordinates().size())));
  std::map<std::string, int> group_index;
  for (const auto& cs : model.contacts) {
    c->contacts.emplace_back(cs.parameters);
    c->contact_body.push_back(c->skel.bodyIndex(cs.body));
    c->contact_loc.push_back(cs.location);
    std::string g = cs.body;
    if (g.size() > 2 && g.compare(g.size() - 2, 2, "_r") == 0) g = "right";
    else if (g.size() > 2 && g.compare(g.size() - 2, 2, "_l") == 0) g = "left";
    if (!group_index.count(g)) {
      group_index[g] = static_cast<int>(c->groups.size());
      c->groups.push_back(g);
    }
    c->contact_group.push_back(group_index[g]);
  }
  for (const auto& mk : model.markers) {
    c->marker_names.push_back(mk.name);
    c->marker_body.push_back(c->skel.bodyIndex(mk.body));
    c->marker_loc.push_back(mk.location);
  }
  for (const auto& l : model.coordinate_limits)
    c->limits.push_back({c->skel.coordinateIndex(l.coordinate), l});
  for (int j = 0; j < c->nq; ++j)
    for (const auto& pat : opt.reserve_coordinates)
      if (globMatch(pat, c->coord_names[j])) {
        c->reserve_coord.push_back(j);
        break;
      }
  c->nr = static_cast<int>(c->reserve_coord.size());
  c->reserve_scale = opt.reserve_optimal_force;
  const MetabolicModel mm = opt.metabolic_model != MetabolicModel::ModelFile
                                ? opt.metabolic_model
                                : metabolicModelNamed(model.metabolics.model);
  c->umberger = mm == MetabolicModel::Umberger2003;
  c->basal = model.metabolics.basal_rate * c->skel.totalMass();

  // variables
  for (int j = 0; j < c->nq; ++j) {
    const auto& co = c->skel.coordinate(j);
    const bool finite = std::isfinite(co.min_value) && std::isfinite(co.max_value);
    VariableInfo v = var("q/" + co.name, "rad|m", co.min_value, co.max_value, 1.0);
    v.guess = co.default_value;
    states_.push_back(v);
    (void)finite;
  }
  for (int j = 0; j < c->nq; ++j)
    states_.push_back(var("v/" + c->coord_names[j], "rad/s|m/s", -50.0, 50.0, 10.0));
  for (int m = 0; m < c->nm; ++m)
    states_.push_back(var("a/" + c->muscle_names[m], "-", opt.min_excitation, 1.0, 1.0));
  for (int m = 0; m < c->nm; ++m)
    if (!c->rigid[m]) states_.push_back(var("ft/" + c->muscle_names[m], "-", 0.0, 5.0, 1.0));
  for (int m = 0; m < c->nm; ++m)
    controls_.push_back(var("e/" + c->muscle_names[m], "-", opt.min_excitation, 1.0, 1.0));
  for (int k = 0; k < c->nr; ++k)
    controls_.push_back(var("tau/" + c->coord_names[c->reserve_coord[k]], "-",
                            -opt.reserve_bound, opt.reserve_bound, 1.0));
  if (c->implicit)
    for (int j = 0; j < c->nq; ++j)
      controls_.push_back(var("qdd/" + c->coord_names[j], "rad/s^2|m/s^2",
                              -opt.acceleration_bound, opt.acceleration_bound, 100.0));
  core_ = c;
  dynamics_ = std::make_shared<Dynamics>(c);

  // output names
  for (const char* ax : {"x", "y", "z"}) output_names_.push_back(std::string("com/") + ax);
  for (const char* ax : {"x", "y", "z"}) output_names_.push_back(std::string("com_velocity/") + ax);
  for (const auto& g : c->groups)
    for (const char* ax : {"x", "y", "z"}) output_names_.push_back("grf/" + g + "/" + ax);
  for (const char* ax : {"x", "y", "z"}) output_names_.push_back(std::string("grf/total/") + ax);
  for (const auto& mk : c->marker_names)
    for (const char* ax : {"x", "y", "z"}) {
      output_names_.push_back("marker/" + mk + "/" + ax);
      output_names_.push_back("marker_velocity/" + mk + "/" + ax);
    }
  output_names_.push_back("metabolic_rate");
  output_names_.push_back("metabolic_rate_with_basal");
  for (const char* t : {"activation_heat", "maintenance_heat", "shortening_heat", "mechanical_work"})
    output_names_.push_back(std::string("metabolic/") + t);
  for (const auto& m : c->muscle_names) {
    output_names_.push_back("muscle_force/" + m);
    output_names_.push_back("metabolic_rate/" + m);
  }
}

const SkeletonModel& MusculoskeletalPlant::skeleton() const { return core_->skel; }
int MusculoskeletalPlant::numCoordinates() const { return core_->nq; }
int MusculoskeletalPlant::numMuscles() const { return core_->nm; }
int MusculoskeletalPlant::numContacts() const { return core_->nc; }
bool MusculoskeletalPlant::rigidTendon(int m) const { return core_->rigid.at(m) != 0; }
int MusculoskeletalPlant::tendonStateIndex(int m) const {
  return core_->rigid.at(m) ? -1 : core_->ift(m) - 1;
}
double MusculoskeletalPlant::totalMass() const { return core_->skel.totalMass(); }

std::vector<std::string> MusculoskeletalPlant::outputNames() const { return output_names_; }

std::string MusculoskeletalPlant::outputUnit(const std::string& n) const {
  if (n.rfind("com/", 0) == 0 || n.rfind("marker/", 0) == 0) return "m";
  if (n.rfind("marker_velocity/", 0) == 0) return "m/s";
  if (n.rfind("com_velocity/", 0) == 0) return "m/s";
  if (n.rfind("grf/", 0) == 0 || n.rfind("muscle_force/", 0) == 0) return "N";
  if (n.rfind("metabolic", 0) == 0) return "W";
  return "";
}

std::string MusculoskeletalPlant::summary() const {
  std::ostringstream os;
  os << "musculoskeletal plant: " << core_->nq << " coordinates, " << core_->nm << " muscles, "
     << core_->nc << " contacts, " << core_->nr << " reserve actuators, mass "
     << core_->skel.totalMass() << " kg, metabolics "
     << enumName(core_->umberger ? MetabolicModel::Umberger2003 : MetabolicModel::Bhargava2004)
     << (core_->implicit ? ", implicit multibody dynamics" : "");
  if (core_->ne < core_->nm) os << ", " << core_->nm - core_->ne << " rigid tendons";
  return os.str();
}

// ------------------------------------------------------------------------------------------
// Outputs
// ------------------------------------------------------------------------------------------
namespace {

struct OutSpec {
  enum Kind { Com, ComVel, Grf, Marker, MarkerVel, MuscleForce, Metabolic, MetabolicBasal, MetabolicTerm, MetabolicMuscle };
  Kind kind;
  int axis = 0;   // 0..2 or metabolic term index
  int index = -1; // group (-1 = total) or muscle
};

class Outputs final : public PointFunction {
 public:
  Outputs(std::shared_ptr<const Core> c, std::vector<OutSpec> specs, std::string name)
      : PointFunction(std::move(name), c->nw(), static_cast<int>(specs.size())),
        c_(std::move(c)), specs_(std::move(specs)) {
    const Core& k = *c_;
    SparsityPattern p;
    for (size_t r = 0; r < specs_.size(); ++r) {
      std::set<int> cols;
      const auto& s = specs_[r];
      auto muscleCols = [&](int m) {
        cols.insert(k.ie(m));
        cols.insert(k.ia(m));
        if (!k.rigid[m]) cols.insert(k.ift(m));
        for (int j : k.paths[m]->spannedCoordinates()) {
          cols.insert(k.iq(j));
          cols.insert(k.iv(j));
        }
      };
      switch (s.kind) {
        case OutSpec::Com:
          for (int j = 0; j < k.nq; ++j) cols.insert(k.iq(j));
          break;
        case OutSpec::Marker:
          for (int j = 0; j < k.nq; ++j) cols.insert(k.iq(j));
          break;
        case OutSpec::ComVel:
        case OutSpec::MarkerVel:
        case OutSpec::Grf:
          for (int j = 0; j < k.nq; ++j) {
            cols.insert(k.iq(j));
            cols.insert(k.iv(j));
          }
          break;
        case OutSpec::MuscleForce:
          if (!k.rigid[s.index]) {
            cols.insert(k.ift(s.index));
          } else {
            cols.insert(k.ia(s.index));
            for (int j : k.paths[s.index]->spannedCoordinates()) {
              cols.insert(k.iq(j));
              cols.insert(k.iv(j));
            }
          }
          break;
        case OutSpec::MetabolicMuscle: muscleCols(s.index); break;
        default:
          for (int m = 0; m < k.nm; ++m) muscleCols(m);
      }
      for (int cidx : cols) p.emplace_back(static_cast<int>(r), cidx);
      kin_ = kin_ || s.kind <= OutSpec::MarkerVel;
      met_ = met_ || (s.kind >= OutSpec::Metabolic) ||
             (s.kind == OutSpec::MuscleForce && k.rigid[s.index]);
    }
    setJacobianSparsity(std::move(p));
  }
  struct Ws final : FunctionWorkspace {
    Ws(const Core& c) : sk(c.skel), skd(c.skel), q(c.nq), v(c.nq), qd(c.nq), vd(c.nq), tau(c.nq), taud(c.nq) {}
    SkeletonWorkspace<double> sk;
    SkeletonWorkspace<Dual> skd;
    VectorX<double> q, v;
    VectorX<Dual> qd, vd;
    VectorX<double> tau;
    VectorX<Dual> taud;
    std::vector<double> dense;  // dense scratch rows of the Jacobian (outputs x inputs)
    std::vector<double> local;  // one muscle's rows' derivatives by its local inputs
  };
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    return std::make_unique<Ws>(*c_);
  }

 private:
  template <class T>
  void kinematic(const Core& k, SkeletonWorkspace<T>& sk, const VectorX<T>& q,
                 const VectorX<T>& v, VectorX<T>& tau, T* y) const {
    forwardKinematics(k.skel, sk, InVector<T>(q), InVector<T>(v));
    std::vector<Vector3<T>> F(k.nc);
    if (k.nc) k.addContacts(sk, tau, &F);
    const Vector3<T> com = centerOfMassPosition(k.skel, sk);
    const Vector3<T> comv = centerOfMassVelocity(k.skel, sk);
    for (size_t r = 0; r < specs_.size(); ++r) {
      const auto& s = specs_[r];
      if (s.kind == OutSpec::Com) y[r] = com[s.axis];
      else if (s.kind == OutSpec::ComVel) y[r] = comv[s.axis];
      else if (s.kind == OutSpec::Marker || s.kind == OutSpec::MarkerVel) {
        const Vector3<T> lp = k.marker_loc[s.index].cast<T>();
        y[r] = s.kind == OutSpec::Marker ? pointPosition(sk, k.marker_body[s.index], InPoint<T>(lp))[s.axis]
                                         : pointVelocity(sk, k.marker_body[s.index], InPoint<T>(lp))[s.axis];
      } else if (s.kind == OutSpec::Grf) {
        T sum = T(0.0);
        for (int c = 0; c < k.nc; ++c)
          if (s.index < 0 || k.contact_group[c] == s.index) sum += F[c][s.axis];
        y[r] = sum;
      }
    }
  }
  /// Muscle-local rows of muscle m added into y, from its musculotendon length L (m) and
  /// lengthening velocity Ldot (m/s) (T = double or Dual on local inputs; `ft` is not used for
  /// a rigid tendon).
  template <class T>
  void muscleRows(const Core& k, int m, const T& e, const T& a, const T& ft, const T& L,
                  const T& Ldot, T* y) const {
    const MuscleOutputs<T> mo =
        k.rigid[m] ? k.muscles[m].calcRigid(a, L, Ldot) : k.muscles[m].calcExplicit(a, ft, L, Ldot);
    const MetabolicRates<T> rates = k.metabolicRates(m, e, a, mo);
    for (size_t r = 0; r < specs_.size(); ++r) {
      const auto& s = specs_[r];
      switch (s.kind) {
        case OutSpec::Metabolic:
        case OutSpec::MetabolicBasal: y[r] += rates.total; break;
        case OutSpec::MetabolicMuscle:
          if (s.index == m) y[r] += rates.total;
          break;
        case OutSpec::MuscleForce:  // rigid tendons (elastic: F0 F~T, set by initRows)
          if (s.index == m && k.rigid[m]) y[r] += mo.tendon_force;
          break;
        case OutSpec::MetabolicTerm:
          y[r] += s.axis == 0 ? rates.activation_heat
                  : s.axis == 1 ? rates.maintenance_heat
                  : s.axis == 2 ? rates.shortening_heat
                                : rates.mechanical_work;
          break;
        default: break;
      }
    }
  }
  bool needsMuscle(int m) const {
    for (const auto& s : specs_)
      if (s.kind == OutSpec::Metabolic || s.kind == OutSpec::MetabolicBasal ||
          s.kind == OutSpec::MetabolicTerm || (s.kind == OutSpec::MetabolicMuscle && s.index == m) ||
          (s.kind == OutSpec::MuscleForce && s.index == m && c_->rigid[m]))
        return true;
    return false;
  }
  /// Rows computed by muscleRows (metabolic rows and rigid-tendon muscle forces).
  bool muscleRow(const OutSpec& s) const {
    return s.kind >= OutSpec::Metabolic || (s.kind == OutSpec::MuscleForce && c_->rigid[s.index]);
  }
  /// Constant and state-only rows (basal rate, elastic muscle forces F0 F~T); zero elsewhere.
  void initRows(const double* w, double* y) const {
    const Core& k = *c_;
    for (size_t r = 0; r < specs_.size(); ++r) {
      y[r] = 0.0;
      if (specs_[r].kind == OutSpec::MetabolicBasal) y[r] = k.basal;
      if (specs_[r].kind == OutSpec::MuscleForce && !k.rigid[specs_[r].index])
        y[r] = k.muscles[specs_[r].index].parameters().max_isometric_force * w[k.ift(specs_[r].index)];
    }
  }
  /// Kinematic rows (com, markers, ground forces) in double.
  void kinematicRows(Ws& ws, const double* w, double* y) const {
    const Core& k = *c_;
    for (int j = 0; j < k.nq; ++j) ws.q[j] = w[k.iq(j)], ws.v[j] = w[k.iv(j)];
    ws.tau.setZero();
    std::vector<double> tmp(specs_.size(), 0.0);
    kinematic(k, ws.sk, ws.q, ws.v, ws.tau, tmp.data());
    for (size_t r = 0; r < specs_.size(); ++r)
      if (specs_[r].kind <= OutSpec::MarkerVel) y[r] = tmp[r];
  }
  void doEval(FunctionWorkspace* b, const double* w, double* y) const override {
    auto& ws = static_cast<Ws&>(*b);
    const Core& k = *c_;
    initRows(w, y);
    if (kin_) kinematicRows(ws, w, y);
    if (met_) {
      double qs[16], g[16];
      for (int m = 0; m < k.nm; ++m) {
        if (!needsMuscle(m)) continue;
        const auto& sp = k.paths[m]->spannedCoordinates();
        for (size_t j = 0; j < sp.size(); ++j) qs[j] = w[k.iq(sp[j])];
        double L, Ldot = 0.0;
        k.paths[m]->lengthAndGradient(qs, L, g);
        for (size_t j = 0; j < sp.size(); ++j) Ldot += g[j] * w[k.iv(sp[j])];
        muscleRows(k, m, w[k.ie(m)], w[k.ia(m)], k.rigid[m] ? 0.0 : w[k.ift(m)], L, Ldot, y);
      }
    }
  }
  void doEvalJacobian(FunctionWorkspace* b, const double* w, double* y,
                      double* jac) const override {
    auto& ws = static_cast<Ws&>(*b);
    const Core& k = *c_;
    initRows(w, y);
    if (kin_) kinematicRows(ws, w, y);  // the muscle rows' values come with their derivatives
    const int nw = numInputs();
    // dense scratch rows
    ws.dense.assign(specs_.size() * static_cast<size_t>(nw), 0.0);
    for (size_t r = 0; r < specs_.size(); ++r)
      if (specs_[r].kind == OutSpec::MuscleForce && !k.rigid[specs_[r].index])
        ws.dense[r * nw + k.ift(specs_[r].index)] =
            k.muscles[specs_[r].index].parameters().max_isometric_force;
    if (kin_) {
      std::vector<Dual> yd(specs_.size());
      for (int cst = 0; cst < 2 * k.nq; cst += kChunk) {
        for (int j = 0; j < k.nq; ++j) {
          ws.qd[j] = Dual(w[k.iq(j)]);
          ws.qd[j].derivatives().setZero();
          ws.vd[j] = Dual(w[k.iv(j)]);
          ws.vd[j].derivatives().setZero();
          ws.taud[j] = Dual(0.0);
          ws.taud[j].derivatives().setZero();
        }
        for (int d = 0; d < kChunk && cst + d < 2 * k.nq; ++d) {
          const int i = cst + d;
          if (i < k.nq) ws.qd[i].derivatives()(d) = 1.0;
          else ws.vd[i - k.nq].derivatives()(d) = 1.0;
        }
        for (auto& v : yd) v = Dual(0.0), v.derivatives().setZero();
        kinematic(k, ws.skd, ws.qd, ws.vd, ws.taud, yd.data());
        for (size_t r = 0; r < specs_.size(); ++r) {
          if (specs_[r].kind > OutSpec::MarkerVel) continue;
          for (int d = 0; d < kChunk && cst + d < 2 * k.nq; ++d) {
            const int i = cst + d;
            ws.dense[r * nw + (i < k.nq ? k.iq(i) : k.iv(i - k.nq))] = der(yd[r], d);
          }
        }
      }
    }
    if (met_) {
      // Each muscle: AD over its local inputs (e, a, F~T, L, dL/dt) (a rigid tendon has no F~T),
      // chained with the path's gradient g and Hessian H as in the dynamics:
      // dL/dq_s = g, d(dL/dt)/dq_s = H v_s, d(dL/dt)/dv_s = g.
      std::vector<Dual> yd(specs_.size());
      double qs[16], vs[16], g[16], H[256], Hv[16];
      for (int m = 0; m < k.nm; ++m) {
        if (!needsMuscle(m)) continue;
        const auto& sp = k.paths[m]->spannedCoordinates();
        const int ns = static_cast<int>(sp.size());
        for (int j = 0; j < ns; ++j) qs[j] = w[k.iq(sp[j])], vs[j] = w[k.iv(sp[j])];
        double L, Ldot = 0.0;
        k.paths[m]->lengthGradientHessian(qs, L, g, H);
        for (int j = 0; j < ns; ++j) {
          Ldot += g[j] * vs[j];
          Hv[j] = 0.0;
          for (int i = 0; i < ns; ++i) Hv[j] += H[j * ns + i] * vs[i];
        }
        const bool rig = k.rigid[m] != 0;
        // local inputs: e, a, [F~T], L, Ldot
        const double x[5] = {w[k.ie(m)], w[k.ia(m)], rig ? L : w[k.ift(m)], rig ? Ldot : L, Ldot};
        const int n = rig ? 4 : 5;
        ws.local.assign(5 * specs_.size(), 0.0);  // d(row r)/d(local input i) at [i * rows + r]
        auto dy = [&](int i, size_t r) -> double& { return ws.local[i * specs_.size() + r]; };
        for (int cst = 0; cst < n; cst += kChunk) {
          Dual in[5];
          for (int i = 0; i < n; ++i) {
            in[i] = Dual(x[i]);
            in[i].derivatives().setZero();
            if (i >= cst && i < cst + kChunk) in[i].derivatives()(i - cst) = 1.0;
          }
          for (auto& v : yd) v = Dual(0.0), v.derivatives().setZero();
          if (rig) muscleRows(k, m, in[0], in[1], Dual(0.0), in[2], in[3], yd.data());
          else muscleRows(k, m, in[0], in[1], in[2], in[3], in[4], yd.data());
          for (size_t r = 0; r < specs_.size(); ++r) {
            if (!muscleRow(specs_[r])) continue;
            if (cst == 0) y[r] += yd[r].value();
            for (int d = 0; d < kChunk && cst + d < n; ++d) dy(cst + d, r) = der(yd[r], d);
          }
        }
        const int iL = rig ? 2 : 3, iLd = iL + 1;
        for (size_t r = 0; r < specs_.size(); ++r) {
          if (!muscleRow(specs_[r])) continue;
          double* row = ws.dense.data() + r * nw;
          row[k.ie(m)] += dy(0, r);
          row[k.ia(m)] += dy(1, r);
          if (!rig) row[k.ift(m)] += dy(2, r);
          for (int j = 0; j < ns; ++j) {
            row[k.iq(sp[j])] += dy(iL, r) * g[j] + dy(iLd, r) * Hv[j];
            row[k.iv(sp[j])] += dy(iLd, r) * g[j];
          }
        }
      }
    }
    size_t s = 0;
    for (const auto& [r, col] : jacobianSparsity()) jac[s++] = ws.dense[r * nw + col];
  }
  std::shared_ptr<const Core> c_;
  std::vector<OutSpec> specs_;
  bool kin_ = false, met_ = false;
};

}  // namespace

PointFunctionPtr MusculoskeletalPlant::outputs(const std::vector<std::string>& names) const {
  std::vector<OutSpec> specs;
  const Core& c = *core_;
  auto axisOf = [](char ch) { return ch == 'x' ? 0 : ch == 'y' ? 1 : 2; };
  for (const auto& n : names) {
    if (indexOf(output_names_, n) < 0)
      throw InputError("plant has no output '" + n + "'" + didYouMean(n, output_names_));
    OutSpec s{OutSpec::Com};
    if (n.rfind("com/", 0) == 0) {
      s = {OutSpec::Com, axisOf(n.back())};
    } else if (n.rfind("com_velocity/", 0) == 0) {
      s = {OutSpec::ComVel, axisOf(n.back())};
    } else if (n.rfind("grf/", 0) == 0) {
      const std::string g = n.substr(4, n.size() - 6);
      s = {OutSpec::Grf, axisOf(n.back()), g == "total" ? -1 : indexOf(c.groups, g)};
    } else if (n.rfind("marker/", 0) == 0) {
      s = {OutSpec::Marker, axisOf(n.back()), indexOf(c.marker_names, n.substr(7, n.size() - 9))};
    } else if (n.rfind("marker_velocity/", 0) == 0) {
      s = {OutSpec::MarkerVel, axisOf(n.back()),
           indexOf(c.marker_names, n.substr(16, n.size() - 18))};
    } else if (n == "metabolic_rate") {
      s = {OutSpec::Metabolic};
    } else if (n == "metabolic_rate_with_basal") {
      s = {OutSpec::MetabolicBasal};
    } else if (n.rfind("metabolic/", 0) == 0) {
      const std::string t = n.substr(10);
      s = {OutSpec::MetabolicTerm, t == "activation_heat" ? 0 : t == "maintenance_heat" ? 1
                                                        : t == "shortening_heat"    ? 2 : 3};
    } else if (n.rfind("muscle_force/", 0) == 0) {
      s = {OutSpec::MuscleForce, 0, indexOf(c.muscle_names, n.substr(13))};
    } else if (n.rfind("metabolic_rate/", 0) == 0) {
      s = {OutSpec::MetabolicMuscle, 0, indexOf(c.muscle_names, n.substr(15))};
    }
    specs.push_back(s);
  }
  std::string nm = names.size() == 1 ? names[0] : "outputs";
  return std::make_shared<Outputs>(core_, std::move(specs), nm);
}

std::vector<PathConstraint> MusculoskeletalPlant::pathConstraints() const {
  if (!core_->implicit) return {};
  const int nq = core_->nq;
  return {PathConstraint{"inverse_dynamics_residual", std::make_shared<ImplicitResidual>(core_),
                         std::vector<double>(nq, 0.0), std::vector<double>(nq, 0.0)}};
}

}  // namespace dynopt::bodies
