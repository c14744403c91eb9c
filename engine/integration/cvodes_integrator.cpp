/// \file cvodes_integrator.cpp
/// CvodesIntegrator (see cvodes_integrator.hpp): one CVODES session per sensitivity count, the
/// C callbacks (right-hand side, dense Jacobian, forward-sensitivity right-hand side,
/// quadratures and their sensitivities) and the integration over the control-node intervals.
/// About 650 lines in one file on purpose: every part works on the private `Impl` (its
/// buffers, counters and sessions), which a split would have to expose in a header.
#include "engine/integration/cvodes_integrator.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <map>

#include "engine/core/error.hpp"
#include "engine/core/timer.hpp"

namespace dynopt {

namespace {

constexpr double kTauEps = 1e-12;

std::string flagNameOf(int flag) {
  char* s = CVodeGetReturnFlagName(flag);  // malloc'd by CVODES
  std::string out = s ? s : ("CVODES flag " + std::to_string(flag));
  std::free(s);
  return out;
}

/// Which block of w = [t, x, u, p] a Jacobian column belongs to.
struct JacEntry {
  int row;
  int kind;  // 0 t, 1 x, 2 u, 3 p
  int index;
};

std::vector<JacEntry> classify(const SparsityPattern& sp, int nx, int nu) {
  std::vector<JacEntry> out;
  out.reserve(sp.size());
  for (const auto& [r, c] : sp) {
    JacEntry e{r, 0, 0};
    if (c == 0) {
      e.kind = 0;
    } else if (c <= nx) {
      e.kind = 1;
      e.index = c - 1;
    } else if (c <= nx + nu) {
      e.kind = 2;
      e.index = c - 1 - nx;
    } else {
      e.kind = 3;
      e.index = c - 1 - nx - nu;
    }
    out.push_back(e);
  }
  return out;
}

/// Dense blocks of a point function's Jacobian: outputs x {t, x, u, p}; jv = ju du/dv, the
/// block of the free controls when the control has sources.
struct DenseJacobian {
  Eigen::VectorXd value, jt;
  Eigen::MatrixXd jx, ju, jp, jv;
  void resize(int m, int nx, int nu, int np) {
    value.setZero(m);
    jt.setZero(m);
    jx.setZero(m, nx);
    ju.setZero(m, nu);
    jp.setZero(m, np);
  }
  void setZero() {
    jt.setZero();
    jx.setZero();
    ju.setZero();
    jp.setZero();
  }
};

}  // namespace

CvodesError::CvodesError(int flag, const std::string& call, const std::string& detail)
    : std::runtime_error(call + " failed with " + flagNameOf(flag) +
                         (detail.empty() ? std::string() : ": " + detail)),
      flag_(flag),
      flag_name_(flagNameOf(flag)) {}

/// One CVODES memory block with its vectors, matrix and linear solver for a fixed number of
/// sensitivity parameters. Freed in reverse order of creation.
struct CvodesSession {
  void* cv = nullptr;
  N_Vector y = nullptr, q = nullptr;
  N_Vector* yS = nullptr;
  N_Vector* qS = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver LS = nullptr;
  int ns = 0, nq = 0;
  CvodesSession() = default;
  CvodesSession(const CvodesSession&) = delete;
  CvodesSession& operator=(const CvodesSession&) = delete;
  ~CvodesSession() {
    if (qS) N_VDestroyVectorArray(qS, ns);
    if (yS) N_VDestroyVectorArray(yS, ns);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (q) N_VDestroy(q);
    if (y) N_VDestroy(y);
    if (cv) CVodeFree(&cv);
  }
};

struct CvodesIntegrator::Impl {
  SUNContext ctx = nullptr;
  PointFunctionPtr f;
  std::vector<PointFunctionPtr> L;
  int nx, nu, np, nq = 0;
  CvodesOptions opt;
  IntegratorStats stats;
  std::map<int, std::unique_ptr<CvodesSession>> sessions;

  // model evaluation
  std::unique_ptr<FunctionWorkspace> f_ws;
  std::vector<std::unique_ptr<FunctionWorkspace>> L_ws;
  std::vector<JacEntry> f_entries;
  std::vector<std::vector<JacEntry>> L_entries;
  std::vector<int> L_offset;  // first quadrature of integrand c
  std::vector<double> w, jac_buf;

  // state of the current integration, read by the callbacks
  const IntegrationRequest* req = nullptr;
  const PiecewiseLinearControl* ctrl = nullptr;
  int seg = 0;         // current node sub-interval
  int first_node = 0;  // first node in theta
  int num_nodes = 0;   // nodes in theta
  int nv = 0;          // control values per node in theta
  bool mapped = false;  // ctrl->sources in use
  int ns = 0;
  bool has_T = false;
  std::exception_ptr pending;
  std::string last_message;

  // Jacobian caches keyed on (tau, y) within a sub-interval
  DenseJacobian fj, lj;
  bool fj_ok = false, lj_ok = false;
  double fj_tau = 0.0, lj_tau = 0.0;
  Eigen::VectorXd fj_y, lj_y;

  Impl(PointFunctionPtr dyn, std::vector<PointFunctionPtr> integrands, int nx_, int nu_, int np_,
       CvodesOptions o)
      : f(std::move(dyn)), L(std::move(integrands)), nx(nx_), nu(nu_), np(np_), opt(o) {
    if (!f) throw InputError("CvodesIntegrator: no dynamics");
    const int nw = 1 + nx + nu + np;
    if (f->numInputs() != nw || f->numOutputs() != nx)
      throw InputError("CvodesIntegrator: dynamics '" + f->name() + "' has " +
                       std::to_string(f->numInputs()) + " inputs and " +
                       std::to_string(f->numOutputs()) + " outputs; expected " +
                       std::to_string(nw) + " and " + std::to_string(nx));
    if (!(opt.rtol > 0.0) || !(opt.atol > 0.0))
      throw InputError("CvodesIntegrator: tolerances must be positive");
    if (opt.max_order < 1 || opt.max_order > 5)
      throw InputError("CvodesIntegrator: BDF max order must be 1..5");
    if (nx < 1) throw InputError("CvodesIntegrator: the plant has no states");
    f_ws = f->createWorkspace();
    f_entries = classify(f->jacobianSparsity(), nx, nu);
    for (const auto& l : L) {
      if (!l || l->numInputs() != nw)
        throw InputError("CvodesIntegrator: integrand has the wrong number of inputs");
      L_offset.push_back(nq);
      nq += l->numOutputs();
      L_ws.push_back(l->createWorkspace());
      L_entries.push_back(classify(l->jacobianSparsity(), nx, nu));
    }
    w.resize(nw);
    fj.resize(nx, nx, nu, np);
    lj.resize(nq, nx, nu, np);
    fj_y.resize(nx);
    lj_y.resize(nx);
    if (SUNContext_Create(nullptr, &ctx) != 0 || !ctx)
      throw InternalError("SUNContext_Create failed");
  }
  ~Impl() {
    sessions.clear();  // every SUNDIALS object before its context
    if (ctx) SUNContext_Free(&ctx);
  }

  // ---- model evaluation ------------------------------------------------------------------
  double T() const { return req->duration; }
  /// Fills w = [t, x, u(tau), p]; returns the interpolation weight a of node seg + 1.
  double fillInput(double tau, const double* x) {
    const auto& nt = ctrl->tau;
    const double a = (tau - nt[seg]) / (nt[seg + 1] - nt[seg]);
    w[0] = req->t0 + tau * req->duration;
    for (int i = 0; i < nx; ++i) w[1 + i] = x[i];
    if (!mapped) {
      for (int j = 0; j < nu; ++j)
        w[1 + nx + j] = (1.0 - a) * ctrl->values(seg, j) + a * ctrl->values(seg + 1, j);
    } else {
      for (int j = 0; j < nu; ++j) {
        const auto& src = ctrl->sources[j];
        w[1 + nx + j] = src.coef * ((1.0 - a) * ctrl->values(seg, src.column) +
                                    a * ctrl->values(seg + 1, src.column));
      }
    }
    for (int l = 0; l < np; ++l) w[1 + nx + nu + l] = req->p[l];
    return a;
  }
  bool rhs(double tau, const double* x, double* xdot) {
    fillInput(tau, x);
    f->eval(f_ws.get(), w.data(), xdot);
    const double Tm = T();
    bool finite = true;
    for (int i = 0; i < nx; ++i) {
      xdot[i] *= Tm;
      finite = finite && std::isfinite(xdot[i]);
    }
    return finite;
  }
  static void scatter(const std::vector<JacEntry>& entries, const double* vals, DenseJacobian& d,
                      int row_offset) {
    for (size_t s = 0; s < entries.size(); ++s) {
      const auto& e = entries[s];
      const int r = row_offset + e.row;
      switch (e.kind) {
        case 0: d.jt(r) += vals[s]; break;
        case 1: d.jx(r, e.index) += vals[s]; break;
        case 2: d.ju(r, e.index) += vals[s]; break;
        default: d.jp(r, e.index) += vals[s]; break;
      }
    }
  }
  /// d.jv = d.ju du/dv (free-control columns), when the control has sources.
  void mapControls(DenseJacobian& d) const {
    if (!mapped) return;
    d.jv.setZero(d.ju.rows(), nv);
    for (int j = 0; j < nu; ++j) {
      const auto& src = ctrl->sources[j];
      d.jv.col(src.column) += src.coef * d.ju.col(j);
    }
  }
  static bool allFinite(const DenseJacobian& d) {
    return d.value.allFinite() && d.jt.allFinite() && d.jx.allFinite() && d.ju.allFinite() &&
           d.jp.allFinite();
  }
  /// Dynamics Jacobian blocks at (tau, x), cached within a sub-interval.
  bool dynamicsJacobian(double tau, const double* x) {
    const Eigen::Map<const Eigen::VectorXd> xv(x, nx);
    if (fj_ok && tau == fj_tau && xv == fj_y) return true;
    fillInput(tau, x);
    jac_buf.resize(f->jacobianSparsity().size());
    f->evalJacobian(f_ws.get(), w.data(), fj.value.data(), jac_buf.data());
    fj.setZero();
    scatter(f_entries, jac_buf.data(), fj, 0);
    mapControls(fj);
    fj_ok = allFinite(fj);
    fj_tau = tau;
    fj_y = xv;
    return fj_ok;
  }
  bool integrandJacobian(double tau, const double* x) {
    const Eigen::Map<const Eigen::VectorXd> xv(x, nx);
    if (lj_ok && tau == lj_tau && xv == lj_y) return true;
    fillInput(tau, x);
    lj.setZero();
    for (size_t c = 0; c < L.size(); ++c) {
      jac_buf.resize(L[c]->jacobianSparsity().size());
      L[c]->evalJacobian(L_ws[c].get(), w.data(), lj.value.data() + L_offset[c], jac_buf.data());
      scatter(L_entries[c], jac_buf.data(), lj, L_offset[c]);
    }
    mapControls(lj);
    lj_ok = allFinite(lj);
    lj_tau = tau;
    lj_y = xv;
    return lj_ok;
  }
  bool quadRhs(double tau, const double* x, double* qdot) {
    fillInput(tau, x);
    bool finite = true;
    for (size_t c = 0; c < L.size(); ++c) L[c]->eval(L_ws[c].get(), w.data(), qdot + L_offset[c]);
    for (int c = 0; c < nq; ++c) {
      qdot[c] *= T();
      finite = finite && std::isfinite(qdot[c]);
    }
    return finite;
  }
  /// out_j = T (J_x s_j + J_u du/dtheta_j + J_p dp/dtheta_j) + [j = T] (g + T tau g_t) for the
  /// Jacobian blocks d of g (dynamics or integrands).
  void sensitivityProduct(double tau, const DenseJacobian& d, N_Vector* yS, N_Vector* out,
                          int rows) {
    const double Tm = T();
    const auto& nt = ctrl->tau;
    const double a = (tau - nt[seg]) / (nt[seg + 1] - nt[seg]);
    const int node0 = nx + (seg - first_node) * nv;  // theta index of node seg
    const int node_end = nx + num_nodes * nv, par_end = node_end + np;
    const Eigen::MatrixXd& jc = mapped ? d.jv : d.ju;  // d g / d(node values)
    for (int j = 0; j < ns; ++j) {
      Eigen::Map<const Eigen::VectorXd> s(N_VGetArrayPointer(yS[j]), nx);
      Eigen::Map<Eigen::VectorXd> o(N_VGetArrayPointer(out[j]), rows);
      o.noalias() = d.jx * s;  // GEMV straight into CVODES's vector, no temporary
      o *= Tm;
      if (j < nx) continue;                  // initial-state column
      if (j < node_end) {                    // control-node column: du/dU = hat weight
        const int jj = j - node0;
        if (jj >= 0 && jj < nv) {
          o.noalias() += (Tm * (1.0 - a)) * jc.col(jj);
        } else if (jj >= nv && jj < 2 * nv) {
          o.noalias() += (Tm * a) * jc.col(jj - nv);
        }
      } else if (j < par_end) {              // parameter column
        o.noalias() += Tm * d.jp.col(j - node_end);
      } else {  // duration column: d/dT [T g(t0 + tau T, ...)] = g + T tau g_t
        o.noalias() += d.value + (Tm * tau) * d.jt;
      }
    }
  }

  // ---- C callbacks -----------------------------------------------------------------------
  template <class Fn>
  int guarded(Fn&& fn) {
    try {
      return fn() ? 0 : 1;  // 1 = recoverable: CVODES retries with a smaller step
    } catch (...) {
      pending = std::current_exception();
      return -1;
    }
  }
  static int cbRhs(sunrealtype tau, N_Vector y, N_Vector ydot, void* ud) {
    auto* im = static_cast<Impl*>(ud);
    return im->guarded(
        [&] { return im->rhs(tau, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)); });
  }
  static int cbJac(sunrealtype tau, N_Vector y, N_Vector, SUNMatrix J, void* ud, N_Vector,
                   N_Vector, N_Vector) {
    auto* im = static_cast<Impl*>(ud);
    return im->guarded([&] {
      if (!im->dynamicsJacobian(tau, N_VGetArrayPointer(y))) return false;
      const double Tm = im->T();
      for (int c = 0; c < im->nx; ++c) {
        sunrealtype* col = SUNDenseMatrix_Column(J, c);
        for (int r = 0; r < im->nx; ++r) col[r] = Tm * im->fj.jx(r, c);
      }
      return true;
    });
  }
  static int cbSens(int Ns, sunrealtype tau, N_Vector y, N_Vector, N_Vector* yS,
                    N_Vector* ySdot, void* ud, N_Vector, N_Vector) {
    auto* im = static_cast<Impl*>(ud);
    return im->guarded([&] {
      if (!im->dynamicsJacobian(tau, N_VGetArrayPointer(y))) return false;
      im->sensitivityProduct(tau, im->fj, yS, ySdot, im->nx);
      return true;
    });
  }
  static int cbQuad(sunrealtype tau, N_Vector y, N_Vector qdot, void* ud) {
    auto* im = static_cast<Impl*>(ud);
    return im->guarded(
        [&] { return im->quadRhs(tau, N_VGetArrayPointer(y), N_VGetArrayPointer(qdot)); });
  }
  static int cbQuadSens(int Ns, sunrealtype tau, N_Vector y, N_Vector* yS, N_Vector,
                        N_Vector* yQSdot, void* ud, N_Vector, N_Vector) {
    auto* im = static_cast<Impl*>(ud);
    return im->guarded([&] {
      if (!im->integrandJacobian(tau, N_VGetArrayPointer(y))) return false;
      im->sensitivityProduct(tau, im->lj, yS, yQSdot, im->nq);
      return true;
    });
  }
  static void cbError(int code, const char* module, const char* function, char* msg, void* ud) {
    auto* im = static_cast<Impl*>(ud);
    if (code == CV_WARNING) return;
    im->last_message = std::string(function ? function : "") + ": " + (msg ? msg : "");
  }

  // ---- sessions --------------------------------------------------------------------------
  void check(int flag, const char* call) {
    if (pending) {
      auto e = pending;
      pending = nullptr;
      std::rethrow_exception(e);
    }
    if (flag < 0) {
      std::string msg = last_message;
      last_message.clear();
      throw CvodesError(flag, call, msg);
    }
  }
  CvodesSession& session(int nsens) {
    auto it = sessions.find(nsens);
    if (it != sessions.end()) return *it->second;
    auto s = std::make_unique<CvodesSession>();
    s->ns = nsens;
    s->nq = nq;
    s->y = N_VNew_Serial(nx, ctx);
    if (!s->y) throw InternalError("N_VNew_Serial failed");
    // Fused vector operations (one call per sensitivity array instead of one per vector):
    // CVODES's time on small plants is dominated by N_Vector call overhead.
    N_VEnableFusedOps_Serial(s->y, SUNTRUE);
    N_VConst(0.0, s->y);
    s->cv = CVodeCreate(CV_BDF, ctx);
    if (!s->cv) throw InternalError("CVodeCreate failed");
    check(CVodeSetErrHandlerFn(s->cv, cbError, this), "CVodeSetErrHandlerFn");
    check(CVodeInit(s->cv, cbRhs, 0.0, s->y), "CVodeInit");
    check(CVodeSetUserData(s->cv, this), "CVodeSetUserData");
    check(CVodeSStolerances(s->cv, opt.rtol, opt.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(s->cv, opt.max_steps), "CVodeSetMaxNumSteps");
    check(CVodeSetMaxOrd(s->cv, opt.max_order), "CVodeSetMaxOrd");
    if (opt.min_step > 0.0) check(CVodeSetMinStep(s->cv, opt.min_step), "CVodeSetMinStep");
    s->J = SUNDenseMatrix(nx, nx, ctx);
    s->LS = SUNLinSol_Dense(s->y, s->J, ctx);
    if (!s->J || !s->LS) throw InternalError("dense matrix / linear solver creation failed");
    check(CVodeSetLinearSolver(s->cv, s->LS, s->J), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(s->cv, cbJac), "CVodeSetJacFn");
    if (nq > 0) {
      s->q = N_VNew_Serial(nq, ctx);
      N_VEnableFusedOps_Serial(s->q, SUNTRUE);
      N_VConst(0.0, s->q);
      check(CVodeQuadInit(s->cv, cbQuad, s->q), "CVodeQuadInit");
      check(CVodeQuadSStolerances(s->cv, opt.rtol, opt.atol), "CVodeQuadSStolerances");
      check(CVodeSetQuadErrCon(s->cv, SUNTRUE), "CVodeSetQuadErrCon");
    }
    if (nsens > 0) {
      s->yS = N_VCloneVectorArray(nsens, s->y);
      for (int j = 0; j < nsens; ++j) N_VConst(0.0, s->yS[j]);
      check(CVodeSensInit(s->cv, nsens, opt.staggered ? CV_STAGGERED : CV_SIMULTANEOUS, cbSens,
                          s->yS),
            "CVodeSensInit");
      check(CVodeSensEEtolerances(s->cv), "CVodeSensEEtolerances");
      check(CVodeSetSensErrCon(s->cv, opt.sensitivity_error_control ? SUNTRUE : SUNFALSE),
            "CVodeSetSensErrCon");
      if (nq > 0) {
        s->qS = N_VCloneVectorArray(nsens, s->q);
        for (int j = 0; j < nsens; ++j) N_VConst(0.0, s->qS[j]);
        check(CVodeQuadSensInit(s->cv, cbQuadSens, s->qS), "CVodeQuadSensInit");
        check(CVodeQuadSensEEtolerances(s->cv), "CVodeQuadSensEEtolerances");
        check(CVodeSetQuadSensErrCon(s->cv, opt.sensitivity_error_control ? SUNTRUE : SUNFALSE),
              "CVodeSetQuadSensErrCon");
      }
    }
    auto& ref = *s;
    sessions.emplace(nsens, std::move(s));
    return ref;
  }
};

CvodesIntegrator::CvodesIntegrator(PointFunctionPtr dynamics,
                                   std::vector<PointFunctionPtr> integrands, int nx, int nu,
                                   int np, CvodesOptions options)
    : impl_(std::make_unique<Impl>(std::move(dynamics), std::move(integrands), nx, nu, np,
                                   options)) {}

CvodesIntegrator::~CvodesIntegrator() = default;

int CvodesIntegrator::numQuadratures() const { return impl_->nq; }
const CvodesOptions& CvodesIntegrator::options() const { return impl_->opt; }
const IntegratorStats& CvodesIntegrator::stats() const { return impl_->stats; }

std::pair<int, int> CvodesIntegrator::nodeRange(const std::vector<double>& nt, double tau_a,
                                                double tau_b) {
  const int M = static_cast<int>(nt.size());
  DYNOPT_ASSERT(M >= 2, "need at least two control nodes");
  int lo = 0;
  for (int m = 0; m <= M - 2; ++m)
    if (nt[m] <= tau_a + kTauEps) lo = m;
  int hi = M - 2;
  for (int m = M - 2; m >= lo; --m)
    if (nt[m + 1] >= tau_b - kTauEps) hi = m;
  return {lo, hi - lo + 2};
}

IntegrationResult CvodesIntegrator::integrate(const IntegrationRequest& rq,
                                              const PiecewiseLinearControl& u) {
  Impl& im = *impl_;
  const int nx = im.nx, nu = im.nu, np = im.np, nq = im.nq;
  if (rq.x_a.size() != nx || rq.p.size() != np)
    throw InputError("CvodesIntegrator: x_a or p has the wrong size");
  const int M = static_cast<int>(u.tau.size());
  const bool mapped = !u.sources.empty();
  const int nv = static_cast<int>(u.values.cols());
  if (M < 2 || u.values.rows() != M || (!mapped && nv != nu) ||
      (mapped && static_cast<int>(u.sources.size()) != nu))
    throw InputError("CvodesIntegrator: control nodes have the wrong size");
  for (const auto& src : u.sources)
    if (src.column < 0 || src.column >= nv || !std::isfinite(src.coef))
      throw InputError("CvodesIntegrator: control source out of range");
  if (!(rq.tau_b > rq.tau_a) || !(rq.duration > 0.0))
    throw InputError("CvodesIntegrator: need tau_b > tau_a and a positive duration");
  for (size_t o = 0; o < rq.output_tau.size(); ++o)
    if (rq.output_tau[o] <= rq.tau_a || rq.output_tau[o] > rq.tau_b + kTauEps ||
        (o > 0 && rq.output_tau[o] < rq.output_tau[o - 1]))
      throw InputError("CvodesIntegrator: output times must be sorted and in (tau_a, tau_b]");

  Stopwatch clock;
  ++im.stats.integrations;
  struct Finally {  // counters and state reset on every exit path
    Impl& im;
    Stopwatch& clock;
    ~Finally() {
      im.stats.seconds += clock.seconds();
      im.req = nullptr;
      im.ctrl = nullptr;
    }
  } finally{im, clock};

  const auto [first, count] = nodeRange(u.tau, rq.tau_a, rq.tau_b);
  IntegrationResult res;
  res.nx = nx;
  res.nu = nu;
  res.nv = nv;
  res.np = np;
  res.first_node = first;
  res.num_nodes = count;
  res.has_duration = rq.sensitivities && rq.duration_sensitivity;
  const int ns = rq.sensitivities ? res.numTheta() : 0;

  im.req = &rq;
  im.ctrl = &u;
  im.first_node = first;
  im.num_nodes = count;
  im.nv = nv;
  im.mapped = mapped;
  im.ns = ns;
  im.has_T = res.has_duration;
  im.pending = nullptr;
  im.last_message.clear();

  try {
    CvodesSession& s = im.session(ns);
    void* cv = s.cv;
    // initial values
    for (int i = 0; i < nx; ++i) NV_Ith_S(s.y, i) = rq.x_a[i];
    if (nq > 0) N_VConst(0.0, s.q);
    for (int j = 0; j < ns; ++j) {
      N_VConst(0.0, s.yS[j]);
      if (j < nx) NV_Ith_S(s.yS[j], j) = 1.0;
      if (nq > 0) N_VConst(0.0, s.qS[j]);
    }
    const size_t nout = rq.output_tau.size();
    res.x_out.resize(nout);
    if (ns > 0) res.S_out.resize(nout);
    auto copyState = [&](Eigen::VectorXd& x) {
      x.resize(nx);
      for (int i = 0; i < nx; ++i) x[i] = NV_Ith_S(s.y, i);
    };
    auto copySens = [&](N_Vector* v, int rows, Eigen::MatrixXd& S) {
      S.resize(rows, ns);
      for (int j = 0; j < ns; ++j)
        for (int i = 0; i < rows; ++i) S(i, j) = NV_Ith_S(v[j], i);
    };
    size_t next_out = 0;
    sunrealtype t_ret = rq.tau_a;
    const int seg_lo = first, seg_hi = first + count - 2;
    bool started = false;
    for (int seg = seg_lo; seg <= seg_hi; ++seg) {
      const double s0 = seg == seg_lo ? rq.tau_a : u.tau[seg];
      const double s1 = seg == seg_hi ? rq.tau_b : u.tau[seg + 1];
      if (s1 - s0 <= kTauEps) continue;
      im.seg = seg;
      im.fj_ok = im.lj_ok = false;
      // restart the BDF history at the kink with the current values
      if (!started || im.opt.restart_at_nodes) {
        started = true;
        im.check(CVodeReInit(cv, s0, s.y), "CVodeReInit");
        if (nq > 0) im.check(CVodeQuadReInit(cv, s.q), "CVodeQuadReInit");
        if (ns > 0) {
          im.check(CVodeSensReInit(cv, im.opt.staggered ? CV_STAGGERED : CV_SIMULTANEOUS, s.yS),
                   "CVodeSensReInit");
          if (nq > 0) im.check(CVodeQuadSensReInit(cv, s.qS), "CVodeQuadSensReInit");
        }
      }
      im.check(CVodeSetStopTime(cv, s1), "CVodeSetStopTime");
      ++res.segments;
      // Step to the end of the sub-interval one step at a time (CV_ONE_STEP up to the stop
      // time). Outputs inside a completed step come from the Nordsieck interpolant
      // (CVodeGetDky / CVodeGetSensDky), so output times never change the step sequence: an
      // integration with or without outputs produces bit-identical end values.
      // CVODES's mxstep only counts steps within one CV_NORMAL call, so the step limit is
      // enforced here.
      int flag = CV_SUCCESS;
      long seg_steps = 0;
      t_ret = s0;
      while (flag != CV_TSTOP_RETURN && t_ret < s1) {
        if (++seg_steps > im.opt.max_steps)
          throw CvodesError(CV_TOO_MUCH_WORK, "CVode",
                            "at tau = " + std::to_string(t_ret) + ", " +
                                std::to_string(im.opt.max_steps) +
                                " steps taken before reaching the next control node at tau = " +
                                std::to_string(s1));
        flag = CVode(cv, s1, s.y, &t_ret, CV_ONE_STEP);
        im.check(flag, "CVode");
        while (next_out < nout && rq.output_tau[next_out] <= t_ret + kTauEps) {
          const double to = std::min(rq.output_tau[next_out], static_cast<double>(t_ret));
          im.check(CVodeGetDky(cv, to, 0, s.y), "CVodeGetDky");
          copyState(res.x_out[next_out]);
          if (ns > 0) {
            im.check(CVodeGetSensDky(cv, to, 0, s.yS), "CVodeGetSensDky");
            copySens(s.yS, nx, res.S_out[next_out]);
          }
          ++next_out;
        }
      }
      im.check(CVodeGetDky(cv, t_ret, 0, s.y), "CVodeGetDky");  // y at the stop time
      if (ns > 0) im.check(CVodeGetSens(cv, &t_ret, s.yS), "CVodeGetSens");
      if (nq > 0) im.check(CVodeGetQuad(cv, &t_ret, s.q), "CVodeGetQuad");
      if (nq > 0 && ns > 0) im.check(CVodeGetQuadSens(cv, &t_ret, s.qS), "CVodeGetQuadSens");
      // counters are cumulative since the last (re)initialisation
      const bool restarts_next = seg == seg_hi || im.opt.restart_at_nodes;
      if (restarts_next) {
        long nst = 0, nfe = 0, nfeS = 0;
        CVodeGetNumSteps(cv, &nst);
        CVodeGetNumRhsEvals(cv, &nfe);
        if (ns > 0) CVodeGetNumRhsEvalsSens(cv, &nfeS);
        res.steps += nst;
        res.rhs_evals += nfe + nfeS;
      }
    }
    copyState(res.x_b);
    // outputs at tau_b itself
    while (next_out < nout) {
      res.x_out[next_out] = res.x_b;
      if (ns > 0) copySens(s.yS, nx, res.S_out[next_out]);
      ++next_out;
    }
    res.q.setZero(nq);
    for (int c = 0; c < nq; ++c) res.q[c] = NV_Ith_S(s.q, c);
    if (ns > 0) {
      copySens(s.yS, nx, res.S_x);
      if (nq > 0) copySens(s.qS, nq, res.S_q);
      else res.S_q.resize(0, ns);
    }
    if (!res.x_b.allFinite() || !res.q.allFinite())
      throw CvodesError(CV_UNRECOGNIZED_ERR, "CVode", "non-finite result");
  } catch (...) {
    ++im.stats.failures;
    throw;
  }
  im.stats.steps += res.steps;
  im.stats.rhs_evals += res.rhs_evals;
  return res;
}

}  // namespace dynopt
