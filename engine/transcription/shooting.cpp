#include "engine/transcription/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <thread>

#include "engine/core/names.hpp"
#include "engine/transcription/scaling.hpp"

namespace dynopt {

namespace {

CvodesOptions cvodesOptions(const ShootingOptions& o) {
  CvodesOptions co;
  co.rtol = o.rtol;
  co.atol = o.atol;
  co.sensitivity_error_control = o.sensitivity_error_control;
  co.staggered = o.staggered_corrector;
  co.restart_at_nodes = o.restart_at_nodes;
  return co;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTauEps = 1e-12;
constexpr double kIpoptInf = 1e20;

double ipoptBound(double v) { return std::isfinite(v) ? v : (v > 0 ? kIpoptInf : -kIpoptInf); }

/// d(input)/dz per input of a point or endpoint function: (column, coefficient) lists.
using DerivList = std::vector<std::vector<std::pair<int, double>>>;

/// A point function with its own workspace and output / Jacobian scratch.
struct FnUse {
  PointFunctionPtr fn;
  std::unique_ptr<FunctionWorkspace> ws;
  std::vector<double> y, jac;
  std::vector<std::vector<std::pair<int, int>>> by_row;  // per output: (input, Jacobian slot)
  explicit FnUse(PointFunctionPtr f)
      : fn(std::move(f)), ws(fn->createWorkspace()), y(fn->numOutputs()),
        jac(fn->jacobianSparsity().size()) {
    by_row.resize(fn->numOutputs());
    const auto& sp = fn->jacobianSparsity();
    for (size_t s = 0; s < sp.size(); ++s)
      by_row[sp[s].first].emplace_back(sp[s].second, static_cast<int>(s));
  }
  void evaluate(const std::vector<double>& w) { fn->evalJacobian(ws.get(), w.data(), y.data(), jac.data()); }
  /// Calls add(col, d y_r / d z_col) for output r, given the input derivatives dw.
  template <class Add>
  void rowDerivatives(int r, const DerivList& dw, Add&& add) const {
    for (const auto& [in, slot] : by_row[r])
      for (const auto& [col, coef] : dw[in]) add(col, jac[slot] * coef);
  }
};

}  // namespace

class ShootingTranscription::Impl final : public Nlp {
 public:
  Impl(const Problem& problem, const ShootingOptions& opt);

  // ---- Nlp --------------------------------------------------------------------------------
  int numVariables() const override { return static_cast<int>(vars_.size()); }
  int numConstraints() const override { return static_cast<int>(rows_.size()); }
  void bounds(double* zl, double* zu, double* gl, double* gu) const override {
    for (int j = 0; j < numVariables(); ++j) {
      zl[j] = vars_[j].lo;
      zu[j] = vars_[j].hi;
    }
    for (int i = 0; i < numConstraints(); ++i) {
      gl[i] = rows_[i].lo;
      gu[i] = rows_[i].hi;
    }
  }
  void startPoint(double* z) const override {
    for (int j = 0; j < numVariables(); ++j) z[j] = vars_[j].start;
  }
  double objective(const double* z) override {
    evaluate(z);
    return cache_.f;
  }
  void gradient(const double* z, double* grad) override {
    evaluate(z);
    std::copy(cache_.grad.begin(), cache_.grad.end(), grad);
  }
  void constraints(const double* z, double* g) override {
    evaluate(z);
    std::copy(cache_.g.begin(), cache_.g.end(), g);
  }
  const SparsityPattern& jacobianStructure() const override { return jac_structure_; }
  void jacobianValues(const double* z, double* values) override {
    evaluate(z);
    std::copy(cache_.jac.begin(), cache_.jac.end(), values);
  }
  bool hasHessian() const override { return false; }
  std::string variableName(int j) const override { return vars_[j].name; }
  std::string constraintName(int i) const override { return rows_[i].name; }

  // ---- transcription services -------------------------------------------------------------
  Trajectory unpack(const double* z) const;
  void setGuess(const Trajectory& g);
  /// Overwrites the start values of the interior shooting-node states s with mask[s] by a
  /// forward simulation of the start controls, interval by interval, each interval from its own
  /// (already seeded) start node; values are clamped to the bounds. Stops at the first interval
  /// whose integration fails (the remaining nodes keep their values).
  void seedFromSimulation(std::vector<double>& z, const std::vector<bool>& mask) const;
  std::string layoutSummary() const;
  double maxViolation(const double* z);
  std::vector<std::pair<std::string, double>> costTerms(const double* z);
  double finalTime(const double* z) const {
    return tf_var_ >= 0 ? physical(z, tf_var_) : prob_.time.final.lower;
  }

  Problem prob_;
  ShootingOptions opt_;
  std::vector<double> shoot_tau_, node_tau_;
  long evaluations_ = 0, failed_ = 0;
  std::string last_failure_;
  std::unique_ptr<CvodesIntegrator> integ_;
  /// integrators of worker threads 1..threads-1 (thread 0 uses integ_); each has its own CVODES
  /// memory and plant workspaces
  std::vector<std::unique_ptr<CvodesIntegrator>> workers_;

 private:
  static constexpr int kNodeVariable = -1;  // state is the shooting-node variable x_k
  static constexpr int kIntervalEnd = -2;   // state is Phi_k at the end of interval k
  struct Var {
    std::string name;
    double lo, hi, scale, offset, start;
  };
  struct Row {
    std::string name;
    double lo, hi;
    std::vector<int> cols;  // sorted
    int off = 0;            // first Jacobian slot
  };
  struct StateSource {
    int interval;
    int output;  // kNodeVariable, kIntervalEnd or an index into the interval's outputs
  };
  struct CheckPoint {
    double tau;
    StateSource src;
  };
  struct ThetaCol {
    int col;
    double coef;  // d theta_j / d z_col
  };
  struct CostRec {
    std::string name;
    double weight;
    CostKind kind;
    int quad = -1;  // quadrature index (Integral)
    std::unique_ptr<FnUse> fn;  // endpoint function (Endpoint)
    Normalisation norm;
    std::unique_ptr<FnUse> disp;
  };
  struct Cache {
    std::vector<double> z;
    bool valid = false, ok = false;
    double f = kNaN;
    std::vector<double> grad, g, jac, terms;
  };

  int addVariable(const std::string& name, const Bounds& b, double guess, double scale,
                  double offset) {
    Var v;
    v.name = name;
    v.scale = scale;
    v.offset = offset;
    v.lo = std::isfinite(b.lower) ? (b.lower - offset) / scale : -kIpoptInf;
    v.hi = std::isfinite(b.upper) ? (b.upper - offset) / scale : kIpoptInf;
    const double g = std::clamp(std::isfinite(guess) ? guess : 0.0, b.lower, b.upper);
    v.start = (g - offset) / scale;
    vars_.push_back(v);
    return static_cast<int>(vars_.size()) - 1;
  }
  double physical(const double* z, int j) const { return vars_[j].scale * z[j] + vars_[j].offset; }
  double scaledFromPhysical(int j, double v) const { return (v - vars_[j].offset) / vars_[j].scale; }
  void addRow(const std::string& name, double lo, double hi, const std::set<int>& cols) {
    Row r;
    r.name = name;
    r.lo = ipoptBound(lo);
    r.hi = ipoptBound(hi);
    r.cols.assign(cols.begin(), cols.end());
    rows_.push_back(std::move(r));
  }

  /// Segment m and weight a of the control interpolation at tau: u = (1-a) U_m + a U_{m+1}.
  std::pair<int, double> controlSegment(double tau) const {
    const int M = static_cast<int>(node_tau_.size());
    int m = 0;
    for (int i = 0; i <= M - 2; ++i)
      if (node_tau_[i] <= tau + kTauEps) m = i;
    double a = (tau - node_tau_[m]) / (node_tau_[m + 1] - node_tau_[m]);
    if (std::abs(a) < 1e-13) a = 0.0;
    if (std::abs(1.0 - a) < 1e-13) a = 1.0;
    return {m, a};
  }

  // Input values and derivatives. With `values` false only the structure is produced
  // (coefficients 1) and no integration result is read.
  void stateInput(const StateSource& src, int s, bool values, double& v,
                  std::vector<std::pair<int, double>>& d) const;
  void controlInput(double tau, int j, bool values, double& v,
                    std::vector<std::pair<int, double>>& d) const;
  void pointSite(const CheckPoint& c, bool values, std::vector<double>& w, DerivList& dw) const;
  void endpointSite(bool values, std::vector<double>& e, DerivList& de) const;

  void evaluate(const double* z);
  /// Integrates all intervals and fills the cache; sets cache_.ok. CVODES failures propagate.
  void compute();
  /// Marks the cached point as failed: NaN objective, constraints and derivatives.
  void markFailed(const std::string& why);
  void clearAccumulator();
  void add(int col, double v) {
    if (!mark_[col]) {
      mark_[col] = 1;
      touched_.push_back(col);
    }
    acc_[col] += v;
  }
  void flushRow(int row);

  // dimensions
  int nx_, nu_, np_, K_, M_;
  double t0_;
  // variables
  std::vector<Var> vars_;
  int tf_var_ = -1;
  std::vector<std::vector<int>> xv_;  // per shooting node k < K
  std::vector<std::vector<int>> uv_;  // per control node
  std::vector<int> pv_;
  std::vector<double> state_scale_;
  // per interval
  std::vector<std::vector<ThetaCol>> theta_;
  std::vector<std::vector<double>> out_tau_;
  std::vector<CheckPoint> checks_;  // path-constraint sites, then one per point constraint
  int num_path_sites_ = 0;
  // constraints
  std::vector<int> final_states_;
  std::vector<Row> rows_;
  SparsityPattern jac_structure_;
  std::vector<std::unique_ptr<FnUse>> path_fns_, point_fns_, endpoint_fns_;
  std::vector<CostRec> costs_;
  std::vector<PointFunctionPtr> integrands_;  // integral-cost integrands, one quadrature each
  // evaluation state
  Cache cache_;
  PiecewiseLinearControl ctrl_;
  std::vector<IntegrationResult> res_;
  std::vector<Eigen::VectorXd> X_;
  Eigen::VectorXd P_;
  double tf_ = 0.0;
  std::vector<double> acc_;
  std::vector<char> mark_;
  std::vector<int> touched_;
};

// ============================================================================================
// construction

ShootingTranscription::Impl::Impl(const Problem& problem, const ShootingOptions& opt)
    : prob_(problem), opt_(opt) {
  prob_.validate();
  if (opt_.intervals < 1) throw InputError("shooting.intervals must be >= 1");
  if (opt_.control_nodes < 2) throw InputError("shooting.control_nodes must be >= 2");
  if (opt_.path_points_per_interval < 1)
    throw InputError("shooting.path_points_per_interval must be >= 1");
  if (!(opt_.rtol > 0.0) || !(opt_.atol > 0.0))
    throw InputError("shooting tolerances rtol and atol must be positive");
  nx_ = prob_.nx();
  nu_ = prob_.nu();
  np_ = prob_.np();
  K_ = opt_.intervals;
  M_ = opt_.control_nodes;
  t0_ = prob_.time.initial;
  const PointFunctionPtr dyn = prob_.plant->dynamics();
  DYNOPT_ASSERT(dyn->numInputs() == prob_.pointLayout().size() && dyn->numOutputs() == nx_,
                "plant dynamics has the wrong size");

  for (int k = 0; k <= K_; ++k) shoot_tau_.push_back(static_cast<double>(k) / K_);
  for (int m = 0; m < M_; ++m) node_tau_.push_back(static_cast<double>(m) / (M_ - 1));
  shoot_tau_.back() = 1.0;
  node_tau_.back() = 1.0;

  // ---- variables -------------------------------------------------------------------------
  if (prob_.time.isFree()) {
    double s, o;
    scaleFromBounds(prob_.time.final, 1.0, s, o);
    tf_var_ = addVariable("time/final", prob_.time.final, prob_.time.guess(), s, o);
  }
  state_scale_.resize(nx_);
  xv_.assign(K_, std::vector<int>(nx_));
  for (int k = 0; k < K_; ++k)
    for (int s = 0; s < nx_; ++s) {
      const auto& v = prob_.states[s];
      Bounds b = v.bounds;
      if (k == 0) b = b.intersect(v.initial);
      double sc, of;
      scaleFromBounds(v.bounds, v.scale, sc, of);
      state_scale_[s] = sc;
      xv_[k][s] = addVariable(v.name + "@shoot" + std::to_string(k), b,
                              midpointGuess(v, shoot_tau_[k]), sc, of);
    }
  uv_.assign(M_, std::vector<int>(nu_));
  for (int m = 0; m < M_; ++m)
    for (int j = 0; j < nu_; ++j) {
      const auto& v = prob_.controls[j];
      Bounds b = v.bounds;
      if (m == 0) b = b.intersect(v.initial);
      if (m == M_ - 1) b = b.intersect(v.final);
      double sc, of;
      scaleFromBounds(v.bounds, v.scale, sc, of);
      uv_[m][j] = addVariable(v.name + "#node" + std::to_string(m), b,
                              midpointGuess(v, node_tau_[m]), sc, of);
    }
  for (int l = 0; l < np_; ++l) {
    const auto& v = prob_.parameters[l];
    double sc, of;
    scaleFromBounds(v.bounds, v.scale, sc, of);
    pv_.push_back(addVariable(v.name, v.bounds, midpointGuess(v, 0.0), sc, of));
  }

  // ---- theta -> z maps per interval --------------------------------------------------------
  theta_.resize(K_);
  for (int k = 0; k < K_; ++k) {
    const auto [first, count] =
        CvodesIntegrator::nodeRange(node_tau_, shoot_tau_[k], shoot_tau_[k + 1]);
    auto& th = theta_[k];
    for (int s = 0; s < nx_; ++s) th.push_back({xv_[k][s], vars_[xv_[k][s]].scale});
    for (int m = first; m < first + count; ++m)
      for (int j = 0; j < nu_; ++j) th.push_back({uv_[m][j], vars_[uv_[m][j]].scale});
    for (int l = 0; l < np_; ++l) th.push_back({pv_[l], vars_[pv_[l]].scale});
    if (tf_var_ >= 0) th.push_back({tf_var_, vars_[tf_var_].scale});  // dT/dtf = 1
  }

  // ---- sites: path-constraint check points, then point-constraint instants ---------------
  out_tau_.assign(K_, {});
  std::vector<double> site_tau;
  if (!prob_.path_constraints.empty()) {
    const int P = opt_.path_points_per_interval;
    for (int k = 0; k < K_; ++k)
      for (int i = 0; i < P; ++i)
        site_tau.push_back(shoot_tau_[k] + (shoot_tau_[k + 1] - shoot_tau_[k]) * i / P);
    site_tau.push_back(1.0);
  }
  num_path_sites_ = static_cast<int>(site_tau.size());
  for (const auto& pc : prob_.point_constraints) site_tau.push_back(pc.tau);  // any tau
  // a site on a shooting node reads that node's state variable, tau = 1 the end of the last
  // interval, anything else an interpolated output of the interval that contains it
  auto intervalOf = [&](double tau) {
    int k = 0;
    for (int i = 0; i < K_; ++i)
      if (shoot_tau_[i] <= tau + kTauEps) k = i;
    return k;
  };
  for (double tau : site_tau) {
    const int k = intervalOf(tau);
    if (tau < 1.0 - kTauEps && std::abs(tau - shoot_tau_[k]) > kTauEps) out_tau_[k].push_back(tau);
  }
  for (auto& o : out_tau_) {
    std::sort(o.begin(), o.end());
    o.erase(std::unique(o.begin(), o.end(),
                        [](double a, double b) { return std::abs(a - b) <= kTauEps; }),
            o.end());
  }
  for (double tau : site_tau) {
    const int k = intervalOf(tau);
    if (tau >= 1.0 - kTauEps) {
      checks_.push_back({1.0, {K_ - 1, kIntervalEnd}});
    } else if (std::abs(tau - shoot_tau_[k]) <= kTauEps) {
      checks_.push_back({shoot_tau_[k], {k, kNodeVariable}});
    } else {
      const auto& o = out_tau_[k];
      const auto it = std::lower_bound(o.begin(), o.end(), tau - kTauEps);
      checks_.push_back({tau, {k, static_cast<int>(it - o.begin())}});
    }
  }

  // ---- integrator: one quadrature per integral cost --------------------------------------
  std::vector<PointFunctionPtr> integrands;
  for (const auto& c : prob_.costs) {
    CostRec r;
    r.name = c.name;
    r.weight = c.weight;
    r.kind = c.kind;
    r.norm = c.normalise;
    if (c.kind == CostKind::Integral) {
      r.quad = static_cast<int>(integrands.size());
      integrands.push_back(c.fn);
    } else {
      r.fn = std::make_unique<FnUse>(c.fn);
    }
    if (c.normalise == Normalisation::Displacement) r.disp = std::make_unique<FnUse>(c.displacement);
    costs_.push_back(std::move(r));
  }
  const CvodesOptions co = cvodesOptions(opt_);
  integ_ = std::make_unique<CvodesIntegrator>(dyn, integrands, nx_, nu_, np_, co);
  for (int t = 1; t < std::min(opt_.threads, K_); ++t)
    workers_.push_back(std::make_unique<CvodesIntegrator>(dyn, integrands, nx_, nu_, np_, co));
  integrands_ = integrands;

  // ---- evaluation state ------------------------------------------------------------------
  ctrl_.tau = node_tau_;
  ctrl_.values.setZero(M_, nu_);
  res_.resize(K_);
  X_.assign(K_, Eigen::VectorXd::Zero(nx_));
  P_.setZero(np_);
  acc_.assign(numVariables(), 0.0);
  mark_.assign(numVariables(), 0);

  // ---- constraint rows and Jacobian structure ---------------------------------------------
  auto thetaCols = [&](int k, std::set<int>& cols) {
    for (const auto& t : theta_[k]) cols.insert(t.col);
  };
  for (int k = 0; k + 1 < K_; ++k)
    for (int s = 0; s < nx_; ++s) {
      std::set<int> cols{xv_[k + 1][s]};
      thetaCols(k, cols);
      addRow("defect/" + prob_.states[s].name + "@" + std::to_string(k), 0.0, 0.0, cols);
    }
  for (int s = 0; s < nx_; ++s) {
    const auto& v = prob_.states[s];
    const Bounds b = v.bounds.intersect(v.final);
    if (!(b.lower > -kInf) && !(b.upper < kInf)) continue;
    final_states_.push_back(s);
    std::set<int> cols;
    thetaCols(K_ - 1, cols);
    addRow("final/" + v.name, b.lower / state_scale_[s], b.upper / state_scale_[s], cols);
  }
  {
    std::vector<double> w;
    DerivList dw;
    for (const auto& pc : prob_.path_constraints) {
      path_fns_.push_back(std::make_unique<FnUse>(pc.fn));
      const FnUse& use = *path_fns_.back();
      for (int c = 0; c < num_path_sites_; ++c) {
        pointSite(checks_[c], false, w, dw);
        for (int r = 0; r < pc.fn->numOutputs(); ++r) {
          std::set<int> cols;
          use.rowDerivatives(r, dw, [&](int col, double) { cols.insert(col); });
          addRow("path/" + pc.name + "[" + std::to_string(r) + "]@" + std::to_string(c),
                 pc.lower[r], pc.upper[r], cols);
        }
      }
    }
    for (size_t i = 0; i < prob_.point_constraints.size(); ++i) {
      const auto& pc = prob_.point_constraints[i];
      point_fns_.push_back(std::make_unique<FnUse>(pc.fn));
      const FnUse& use = *point_fns_.back();
      pointSite(checks_[num_path_sites_ + i], false, w, dw);
      for (int r = 0; r < pc.fn->numOutputs(); ++r) {
        std::set<int> cols;
        use.rowDerivatives(r, dw, [&](int col, double) { cols.insert(col); });
        addRow("point/" + pc.name + "[" + std::to_string(r) + "]", pc.lower[r], pc.upper[r],
               cols);
      }
    }
    endpointSite(false, w, dw);
    for (const auto& ec : prob_.endpoint_constraints) {
      endpoint_fns_.push_back(std::make_unique<FnUse>(ec.fn));
      const FnUse& use = *endpoint_fns_.back();
      for (int r = 0; r < ec.fn->numOutputs(); ++r) {
        std::set<int> cols;
        use.rowDerivatives(r, dw, [&](int col, double) { cols.insert(col); });
        addRow("endpoint/" + ec.name + "[" + std::to_string(r) + "]", ec.lower[r], ec.upper[r],
               cols);
      }
    }
  }
  int off = 0;
  for (int i = 0; i < numConstraints(); ++i) {
    rows_[i].off = off;
    for (int c : rows_[i].cols) jac_structure_.emplace_back(i, c);
    off += static_cast<int>(rows_[i].cols.size());
  }

  // ---- start point: interior shooting nodes from a simulation of the start controls -----
  if (K_ > 1) {
    std::vector<double> z(numVariables());
    startPoint(z.data());
    seedFromSimulation(z, std::vector<bool>(nx_, true));
    for (int j = 0; j < numVariables(); ++j) vars_[j].start = z[j];
  }

}

// ============================================================================================
// inputs

void ShootingTranscription::Impl::stateInput(const StateSource& src, int s, bool values,
                                             double& v,
                                             std::vector<std::pair<int, double>>& d) const {
  d.clear();
  if (src.output == kNodeVariable) {
    const int col = xv_[src.interval][s];
    v = values ? X_[src.interval](s) : 0.0;
    d.emplace_back(col, vars_[col].scale);
    return;
  }
  const auto& th = theta_[src.interval];
  if (!values) {
    v = 0.0;
    for (const auto& t : th) d.emplace_back(t.col, 1.0);
    return;
  }
  const IntegrationResult& r = res_[src.interval];
  const bool end = src.output == kIntervalEnd;
  const Eigen::MatrixXd& S = end ? r.S_x : r.S_out[src.output];
  v = end ? r.x_b(s) : r.x_out[src.output](s);
  for (size_t j = 0; j < th.size(); ++j) d.emplace_back(th[j].col, S(s, j) * th[j].coef);
}

void ShootingTranscription::Impl::controlInput(double tau, int j, bool values, double& v,
                                               std::vector<std::pair<int, double>>& d) const {
  d.clear();
  const auto [m, a] = controlSegment(tau);
  v = values ? (1.0 - a) * ctrl_.values(m, j) + a * ctrl_.values(m + 1, j) : 0.0;
  if (a < 1.0) d.emplace_back(uv_[m][j], (1.0 - a) * vars_[uv_[m][j]].scale);
  if (a > 0.0) d.emplace_back(uv_[m + 1][j], a * vars_[uv_[m + 1][j]].scale);
}

void ShootingTranscription::Impl::pointSite(const CheckPoint& c, bool values,
                                            std::vector<double>& w, DerivList& dw) const {
  const PointLayout pl = prob_.pointLayout();
  w.assign(pl.size(), 0.0);
  dw.assign(pl.size(), {});
  w[pl.t()] = t0_ + c.tau * (tf_ - t0_);
  if (tf_var_ >= 0) dw[pl.t()].emplace_back(tf_var_, c.tau * vars_[tf_var_].scale);
  for (int s = 0; s < nx_; ++s) stateInput(c.src, s, values, w[pl.x(s)], dw[pl.x(s)]);
  for (int j = 0; j < nu_; ++j) controlInput(c.tau, j, values, w[pl.u(j)], dw[pl.u(j)]);
  for (int l = 0; l < np_; ++l) {
    w[pl.p(l)] = values ? P_(l) : 0.0;
    dw[pl.p(l)].emplace_back(pv_[l], vars_[pv_[l]].scale);
  }
}

void ShootingTranscription::Impl::endpointSite(bool values, std::vector<double>& e,
                                               DerivList& de) const {
  const EndpointLayout el = prob_.endpointLayout();
  e.assign(el.size(), 0.0);
  de.assign(el.size(), {});
  e[el.t0()] = t0_;
  e[el.tf()] = tf_;
  if (tf_var_ >= 0) de[el.tf()].emplace_back(tf_var_, vars_[tf_var_].scale);
  for (int s = 0; s < nx_; ++s) {
    stateInput({0, kNodeVariable}, s, values, e[el.x0(s)], de[el.x0(s)]);
    stateInput({K_ - 1, kIntervalEnd}, s, values, e[el.xf(s)], de[el.xf(s)]);
  }
  for (int j = 0; j < nu_; ++j) {
    controlInput(0.0, j, values, e[el.u0(j)], de[el.u0(j)]);
    controlInput(1.0, j, values, e[el.uf(j)], de[el.uf(j)]);
  }
  for (int l = 0; l < np_; ++l) {
    e[el.p(l)] = values ? P_(l) : 0.0;
    de[el.p(l)].emplace_back(pv_[l], vars_[pv_[l]].scale);
  }
}

// ============================================================================================
// evaluation

void ShootingTranscription::Impl::flushRow(int row) {
  const Row& R = rows_[row];
  double* jac = cache_.jac.data() + R.off;
  for (size_t k = 0; k < R.cols.size(); ++k) jac[k] = acc_[R.cols[k]];
  for (int c : touched_) {
    if (acc_[c] != 0.0 && !std::binary_search(R.cols.begin(), R.cols.end(), c))
      throw InternalError("shooting: Jacobian entry (" + R.name + ", " + vars_[c].name +
                          ") outside the declared structure");
    acc_[c] = 0.0;
    mark_[c] = 0;
  }
  touched_.clear();
}

void ShootingTranscription::Impl::evaluate(const double* z) {
  const int n = numVariables();
  if (cache_.valid && std::equal(z, z + n, cache_.z.begin())) return;
  cache_.z.assign(z, z + n);
  cache_.valid = true;
  cache_.grad.assign(n, 0.0);
  cache_.g.assign(numConstraints(), 0.0);
  cache_.jac.assign(jac_structure_.size(), 0.0);
  cache_.terms.assign(costs_.size(), 0.0);
  ++evaluations_;
  try {
    cache_.ok = true;
    compute();
  } catch (const CvodesError& e) {
    markFailed(e.what());
  } catch (...) {  // model or internal errors are not solver-recoverable: rethrow, cache nothing
    clearAccumulator();
    cache_.valid = false;
    throw;
  }
}

void ShootingTranscription::Impl::clearAccumulator() {
  for (int c : touched_) {
    acc_[c] = 0.0;
    mark_[c] = 0;
  }
  touched_.clear();
}

void ShootingTranscription::Impl::markFailed(const std::string& why) {
  cache_.ok = false;
  ++failed_;
  last_failure_ = why;
  clearAccumulator();
  cache_.f = kNaN;
  std::fill(cache_.grad.begin(), cache_.grad.end(), kNaN);
  std::fill(cache_.g.begin(), cache_.g.end(), kNaN);
  std::fill(cache_.jac.begin(), cache_.jac.end(), kNaN);
  std::fill(cache_.terms.begin(), cache_.terms.end(), kNaN);
}

void ShootingTranscription::Impl::compute() {
  const double* z = cache_.z.data();
  tf_ = finalTime(z);
  const double T = tf_ - t0_;
  for (int k = 0; k < K_; ++k)
    for (int s = 0; s < nx_; ++s) X_[k](s) = physical(z, xv_[k][s]);
  for (int m = 0; m < M_; ++m)
    for (int j = 0; j < nu_; ++j) ctrl_.values(m, j) = physical(z, uv_[m][j]);
  for (int l = 0; l < np_; ++l) P_(l) = physical(z, pv_[l]);
  if (!(T > 0.0)) {  // only reachable outside the variable bounds (tf >= lower bound > t0)
    markFailed("shooting: non-positive duration tf - t0 = " + std::to_string(T) + " s");
    return;
  }

  // ---- integrate every interval with sensitivities ---------------------------------------
  // Intervals are independent given the node states and controls: thread t integrates
  // intervals t, t + T, ... with its own integrator (the results do not depend on T).
  const int T_threads = 1 + static_cast<int>(workers_.size());
  auto integrateInterval = [&](int k, CvodesIntegrator& integ) {
    IntegrationRequest rq;
    rq.t0 = t0_;
    rq.duration = T;
    rq.tau_a = shoot_tau_[k];
    rq.tau_b = shoot_tau_[k + 1];
    rq.x_a = X_[k];
    rq.p = P_;
    rq.output_tau = out_tau_[k];
    rq.sensitivities = true;
    rq.duration_sensitivity = tf_var_ >= 0;
    res_[k] = integ.integrate(rq, ctrl_);
    DYNOPT_ASSERT(res_[k].numTheta() == static_cast<int>(theta_[k].size()),
                  "shooting: sensitivity layout mismatch");
  };
  if (T_threads == 1) {
    for (int k = 0; k < K_; ++k) integrateInterval(k, *integ_);
  } else {
    // the first exception (in interval order) is rethrown after every thread has joined
    std::vector<std::exception_ptr> errors(K_);
    auto work = [&](int t) {
      CvodesIntegrator& integ = t == 0 ? *integ_ : *workers_[t - 1];
      for (int k = t; k < K_; k += T_threads) {
        try {
          integrateInterval(k, integ);
        } catch (...) {
          errors[k] = std::current_exception();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < T_threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& th : pool) th.join();
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
  }

  // ---- constraints -----------------------------------------------------------------------
  auto& g = cache_.g;
  int row = 0;
  for (int k = 0; k + 1 < K_; ++k) {
    const auto& r = res_[k];
    for (int s = 0; s < nx_; ++s) {
      const double rs = 1.0 / state_scale_[s];
      g[row] = rs * (X_[k + 1](s) - r.x_b(s));
      add(xv_[k + 1][s], rs * vars_[xv_[k + 1][s]].scale);
      for (size_t j = 0; j < theta_[k].size(); ++j)
        add(theta_[k][j].col, -rs * r.S_x(s, j) * theta_[k][j].coef);
      flushRow(row++);
    }
  }
  {
    const auto& r = res_[K_ - 1];
    for (int s : final_states_) {
      const double rs = 1.0 / state_scale_[s];
      g[row] = rs * r.x_b(s);
      for (size_t j = 0; j < theta_[K_ - 1].size(); ++j)
        add(theta_[K_ - 1][j].col, rs * r.S_x(s, j) * theta_[K_ - 1][j].coef);
      flushRow(row++);
    }
  }
  std::vector<double> w;
  DerivList dw;
  if (!checks_.empty()) {
    std::vector<std::vector<double>> ws(checks_.size());
    std::vector<DerivList> dws(checks_.size());
    for (size_t c = 0; c < checks_.size(); ++c) pointSite(checks_[c], true, ws[c], dws[c]);
    auto rowsOf = [&](FnUse& use, int c) {
      use.evaluate(ws[c]);
      for (int r = 0; r < use.fn->numOutputs(); ++r) {
        g[row] = use.y[r];
        use.rowDerivatives(r, dws[c], [&](int col, double v) { add(col, v); });
        flushRow(row++);
      }
    };
    for (auto& use : path_fns_)
      for (int c = 0; c < num_path_sites_; ++c) rowsOf(*use, c);
    for (size_t i = 0; i < point_fns_.size(); ++i) rowsOf(*point_fns_[i], num_path_sites_ + i);
  }
  endpointSite(true, w, dw);
  for (auto& use : endpoint_fns_) {
    use->evaluate(w);
    for (int r = 0; r < use->fn->numOutputs(); ++r) {
      g[row] = use->y[r];
      use->rowDerivatives(r, dw, [&](int col, double v) { add(col, v); });
      flushRow(row++);
    }
  }
  DYNOPT_ASSERT(row == numConstraints(), "shooting: row count mismatch");

  // ---- objective sum_k w_k N_k / D_k ------------------------------------------------------
  const int n = numVariables();
  std::vector<double> gN(n), gD(n);
  cache_.f = 0.0;
  for (size_t c = 0; c < costs_.size(); ++c) {
    CostRec& cr = costs_[c];
    std::fill(gN.begin(), gN.end(), 0.0);
    std::fill(gD.begin(), gD.end(), 0.0);
    double N = 0.0, D = 1.0;
    if (cr.kind == CostKind::Integral) {
      for (int k = 0; k < K_; ++k) {
        const auto& r = res_[k];
        N += r.q(cr.quad);
        for (size_t j = 0; j < theta_[k].size(); ++j)
          gN[theta_[k][j].col] += r.S_q(cr.quad, j) * theta_[k][j].coef;
      }
    } else {
      cr.fn->evaluate(w);
      N = cr.fn->y[0];
      cr.fn->rowDerivatives(0, dw, [&](int col, double v) { gN[col] += v; });
    }
    if (cr.norm == Normalisation::Duration) {
      D = T;
      if (tf_var_ >= 0) gD[tf_var_] = vars_[tf_var_].scale;
    } else if (cr.norm == Normalisation::Displacement) {
      cr.disp->evaluate(w);
      D = cr.disp->y[0];
      cr.disp->rowDerivatives(0, dw, [&](int col, double v) { gD[col] += v; });
    }
    const double term = cr.weight * N / D;
    cache_.terms[c] = term;
    cache_.f += term;
    for (int j = 0; j < n; ++j)
      cache_.grad[j] += cr.weight * (gN[j] / D - N * gD[j] / (D * D));
  }
}

// ============================================================================================
// transcription services

Trajectory ShootingTranscription::Impl::unpack(const double* z) const {
  Trajectory tr;
  for (const auto& v : prob_.states) tr.state_names.push_back(v.name);
  for (const auto& v : prob_.controls) tr.control_names.push_back(v.name);
  for (const auto& v : prob_.parameters) tr.parameter_names.push_back(v.name);
  const double t1 = finalTime(z);
  // grid: the shooting nodes plus 10 points per control-node interval strictly between them
  std::vector<double> fine;
  for (int m = 0; m + 1 < M_; ++m)
    for (int i = 0; i < 10; ++i)
      fine.push_back(node_tau_[m] + (node_tau_[m + 1] - node_tau_[m]) * i / 10.0);
  std::vector<double> grid;
  for (int k = 0; k < K_; ++k) {
    grid.push_back(shoot_tau_[k]);
    for (double t : fine)
      if (t > shoot_tau_[k] + 1e-9 && t < shoot_tau_[k + 1] - 1e-9) grid.push_back(t);
  }
  grid.push_back(1.0);
  const int npts = static_cast<int>(grid.size());

  PiecewiseLinearControl ctrl;
  ctrl.tau = node_tau_;
  ctrl.values.resize(M_, nu_);
  for (int m = 0; m < M_; ++m)
    for (int j = 0; j < nu_; ++j) ctrl.values(m, j) = physical(z, uv_[m][j]);
  Eigen::VectorXd p(np_);
  for (int l = 0; l < np_; ++l) p(l) = physical(z, pv_[l]);
  tr.parameters = p;
  tr.time.resize(npts);
  tr.states.setConstant(npts, nx_, kNaN);
  tr.controls.resize(npts, nu_);
  for (int i = 0; i < npts; ++i) {
    tr.time[i] = t0_ + grid[i] * (t1 - t0_);
    const auto [m, a] = controlSegment(grid[i]);
    for (int j = 0; j < nu_; ++j)
      tr.controls(i, j) = (1.0 - a) * ctrl.values(m, j) + a * ctrl.values(m + 1, j);
  }
  const CvodesOptions co = cvodesOptions(opt_);
  // Same integrands, sensitivities and tolerances as the NLP evaluation: the step sequence is
  // then identical (outputs are interpolated and never change the steps), so the states at the
  // shooting nodes and the final time are bit-identical to those the optimiser saw.
  CvodesIntegrator integ(prob_.plant->dynamics(), integrands_, nx_, nu_, np_, co);
  int i = 0;
  for (int k = 0; k < K_; ++k) {
    IntegrationRequest rq;
    rq.t0 = t0_;
    rq.duration = t1 - t0_;
    rq.tau_a = shoot_tau_[k];
    rq.tau_b = shoot_tau_[k + 1];
    rq.x_a.resize(nx_);
    for (int s = 0; s < nx_; ++s) rq.x_a(s) = physical(z, xv_[k][s]);
    rq.p = p;
    rq.sensitivities = true;
    rq.duration_sensitivity = tf_var_ >= 0;
    // the point at the interval start is the shooting-node state itself
    tr.states.row(i++) = rq.x_a.transpose();
    const int begin = i;
    const bool last = k == K_ - 1;
    while (i < npts && (last ? true : grid[i] < shoot_tau_[k + 1] - kTauEps))
      rq.output_tau.push_back(std::min(grid[i++], rq.tau_b));
    if (rq.output_tau.empty()) continue;
    try {
      if (!(rq.duration > 0.0)) continue;
      const auto r = integ.integrate(rq, ctrl);
      for (size_t o = 0; o < r.x_out.size(); ++o) tr.states.row(begin + o) = r.x_out[o].transpose();
    } catch (const CvodesError&) {
      // states of this interval stay NaN
    }
  }
  return tr;
}

void ShootingTranscription::Impl::setGuess(const Trajectory& g) {
  std::vector<double> z(numVariables());
  startPoint(z.data());
  if (!g.time.empty() && tf_var_ >= 0) {
    const double t1 = std::clamp(g.time.back(), prob_.time.final.lower, prob_.time.final.upper);
    z[tf_var_] = scaledFromPhysical(tf_var_, t1);
  }
  const double g0 = g.time.empty() ? 0.0 : g.time.front();
  const double g1 = g.time.empty() ? 1.0 : g.time.back();
  auto put = [&](int var, double v) {
    z[var] = std::clamp(scaledFromPhysical(var, v), vars_[var].lo, vars_[var].hi);
  };
  for (int s = 0; s < nx_; ++s) {
    const int c = indexOf(g.state_names, prob_.states[s].name);
    if (c < 0) continue;
    for (int k = 0; k < K_; ++k)
      put(xv_[k][s], Trajectory::interpolate(g.time, g.states, c, g0 + shoot_tau_[k] * (g1 - g0)));
  }
  for (int j = 0; j < nu_; ++j) {
    const int c = indexOf(g.control_names, prob_.controls[j].name);
    if (c < 0) continue;
    for (int m = 0; m < M_; ++m)
      put(uv_[m][j], Trajectory::interpolate(g.time, g.controls, c, g0 + node_tau_[m] * (g1 - g0)));
  }
  for (int l = 0; l < np_; ++l) {
    const int c = indexOf(g.parameter_names, prob_.parameters[l].name);
    if (c >= 0 && c < g.parameters.size()) put(pv_[l], g.parameters(c));
  }
  std::vector<bool> unnamed(nx_);
  for (int s = 0; s < nx_; ++s) unnamed[s] = indexOf(g.state_names, prob_.states[s].name) < 0;
  seedFromSimulation(z, unnamed);
  for (int j = 0; j < numVariables(); ++j) vars_[j].start = z[j];
}

void ShootingTranscription::Impl::seedFromSimulation(std::vector<double>& z,
                                                     const std::vector<bool>& mask) const {
  if (K_ < 2 || std::none_of(mask.begin(), mask.end(), [](bool b) { return b; })) return;
  PiecewiseLinearControl ctrl;
  ctrl.tau = node_tau_;
  ctrl.values.resize(M_, nu_);
  for (int m = 0; m < M_; ++m)
    for (int j = 0; j < nu_; ++j) ctrl.values(m, j) = physical(z.data(), uv_[m][j]);
  IntegrationRequest rq;
  rq.t0 = t0_;
  rq.duration = finalTime(z.data()) - t0_;
  rq.p.resize(np_);
  for (int l = 0; l < np_; ++l) rq.p(l) = physical(z.data(), pv_[l]);
  if (!(rq.duration > 0.0)) return;
  const CvodesOptions co = cvodesOptions(opt_);
  CvodesIntegrator integ(prob_.plant->dynamics(), {}, nx_, nu_, np_, co);
  for (int k = 0; k + 1 < K_; ++k) {
    rq.tau_a = shoot_tau_[k];
    rq.tau_b = shoot_tau_[k + 1];
    rq.x_a.resize(nx_);
    for (int s = 0; s < nx_; ++s) rq.x_a(s) = physical(z.data(), xv_[k][s]);
    IntegrationResult r;
    try {
      r = integ.integrate(rq, ctrl);
    } catch (const CvodesError&) {
      return;
    }
    for (int s = 0; s < nx_; ++s) {
      if (!mask[s]) continue;
      const int v = xv_[k + 1][s];
      z[v] = std::clamp(scaledFromPhysical(v, r.x_b(s)), vars_[v].lo, vars_[v].hi);
    }
  }
}

std::string ShootingTranscription::Impl::layoutSummary() const {
  std::ostringstream os;
  os << (K_ == 1 ? "single shooting" : "multiple shooting, " + std::to_string(K_) + " intervals")
     << ", " << M_ << " piecewise-linear control nodes, CVODES BDF (rtol " << opt_.rtol
     << ", atol " << opt_.atol << ")\n";
  os << "  variables:   " << numVariables() << " (states " << nx_ << " x " << K_
     << " shooting nodes, controls " << nu_ << " x " << M_ << " nodes, parameters " << np_
     << (tf_var_ >= 0 ? ", final time 1" : "") << ")\n";
  os << "  constraints: " << numConstraints() << " (continuity " << nx_ * (K_ - 1)
     << ", final state " << final_states_.size() << ", path at " << num_path_sites_
     << " points, " << prob_.point_constraints.size() << " point constraints, endpoint)\n";
  os << "  Jacobian non-zeros: " << jac_structure_.size() << "\n";
  os << "  Hessian: none (limited-memory only; exact needs second-order sensitivities)\n";
  return os.str();
}

double ShootingTranscription::Impl::maxViolation(const double* z) {
  const int n = numVariables(), m = numConstraints();
  std::vector<double> g(m);
  constraints(z, g.data());
  if (!cache_.ok) return std::numeric_limits<double>::infinity();
  double v = 0.0;
  for (int i = 0; i < m; ++i) v = std::max({v, rows_[i].lo - g[i], g[i] - rows_[i].hi});
  for (int j = 0; j < n; ++j) v = std::max({v, vars_[j].lo - z[j], z[j] - vars_[j].hi});
  return v;
}

std::vector<std::pair<std::string, double>> ShootingTranscription::Impl::costTerms(
    const double* z) {
  evaluate(z);
  std::vector<std::pair<std::string, double>> out;
  for (size_t c = 0; c < costs_.size(); ++c) out.emplace_back(costs_[c].name, cache_.terms[c]);
  return out;
}

// ============================================================================================
// public wrapper

ShootingTranscription::ShootingTranscription(const Problem& problem,
                                             const ShootingOptions& options)
    : impl_(std::make_unique<Impl>(problem, options)) {}
ShootingTranscription::~ShootingTranscription() = default;
Nlp& ShootingTranscription::nlp() { return *impl_; }
Trajectory ShootingTranscription::unpack(const double* z) const { return impl_->unpack(z); }
void ShootingTranscription::setGuess(const Trajectory& guess) { impl_->setGuess(guess); }
std::string ShootingTranscription::layoutSummary() const { return impl_->layoutSummary(); }
double ShootingTranscription::maxViolation(const double* z) { return impl_->maxViolation(z); }
std::vector<std::pair<std::string, double>> ShootingTranscription::costTerms(const double* z) {
  return impl_->costTerms(z);
}
double ShootingTranscription::finalTime(const double* z) const { return impl_->finalTime(z); }
const Problem& ShootingTranscription::problem() const { return impl_->prob_; }
const ShootingOptions& ShootingTranscription::options() const { return impl_->opt_; }
const std::vector<double>& ShootingTranscription::shootingTau() const { return impl_->shoot_tau_; }
const std::vector<double>& ShootingTranscription::nodeTau() const { return impl_->node_tau_; }
ShootingStats ShootingTranscription::stats() const {
  ShootingStats s;
  s.evaluations = impl_->evaluations_;
  s.failed_evaluations = impl_->failed_;
  s.integrator = impl_->integ_->stats();
  for (const auto& w : impl_->workers_) s.integrator += w->stats();  // thread times summed
  return s;
}
const std::string& ShootingTranscription::lastFailure() const { return impl_->last_failure_; }
std::vector<std::pair<std::string, double>> ShootingTranscription::counters() const {
  const ShootingStats st = stats();
  return {{"nlp_evaluations", static_cast<double>(st.evaluations)},
          {"failed_evaluations", static_cast<double>(st.failed_evaluations)},
          {"cvodes_integrations", static_cast<double>(st.integrator.integrations)},
          {"cvodes_steps", static_cast<double>(st.integrator.steps)},
          {"cvodes_rhs_evaluations", static_cast<double>(st.integrator.rhs_evals)},
          {"cvodes_seconds", st.integrator.seconds}};
}

}  // namespace dynopt
