/// \file shooting.cpp
/// The shooting NLP (shooting_impl.hpp): construction of the variables, sensitivity maps, check
/// sites and constraint rows; the transcription services (unpack, guess, start-point
/// simulation, summary); the public wrapper. Inputs and evaluation: shooting_evaluation.cpp.
#include "engine/transcription/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "engine/transcription/scaling.hpp"
#include "engine/transcription/shooting_impl.hpp"

namespace dynopt {

using namespace shooting_detail;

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
  shoot_tau_.back() = 1.0;

  // ---- variables: [tf] [x_0 .. x_{K-1}] [control nodes] [p] --------------------------------
  VariableLayout& L = vars_;
  if (prob_.time.isFree()) {
    VariableSpec t{"time/final", prob_.time.final, prob_.time.guess()};
    scaleFromBounds(prob_.time.final, 1.0, t.scale, t.offset);
    L.tf = addVariable(t);
  }
  state_scale_.resize(nx_);
  L.state_tau.assign(shoot_tau_.begin(), shoot_tau_.end() - 1);
  L.states.assign(K_, std::vector<int>(nx_));
  for (int k = 0; k < K_; ++k)
    for (int s = 0; s < nx_; ++s) {
      const auto& v = prob_.states[s];
      VariableSpec x{v.name + "@shoot" + std::to_string(k), v.bounds,
                     midpointGuess(v, shoot_tau_[k])};
      if (k == 0) x.bounds = x.bounds.intersect(v.initial);
      scaleFromBounds(v.bounds, v.scale, x.scale, x.offset);
      state_scale_[s] = x.scale;
      L.states[k][s] = addVariable(x);
    }
  L.controls = ControlLayout(prob_, ControlLayout::Kind::Nodes, M_);
  for (int m = 0; m < M_; ++m)
    L.controls.addSlot(m, [&](const VariableSpec& v) { return addVariable(v); });
  for (int l = 0; l < np_; ++l) {
    const auto& v = prob_.parameters[l];
    VariableSpec p{v.name, v.bounds, midpointGuess(v, 0.0)};
    scaleFromBounds(v.bounds, v.scale, p.scale, p.offset);
    L.parameters.push_back(addVariable(p));
  }
  const ControlLayout& cl = L.controls;

  // ---- theta -> z maps per interval --------------------------------------------------------
  theta_.resize(K_);
  auto thetaCol = [&](int col) { return ThetaCol{col, var_[col].scale}; };
  for (int k = 0; k < K_; ++k) {
    const auto [first, count] =
        CvodesIntegrator::nodeRange(nodeTau(), shoot_tau_[k], shoot_tau_[k + 1]);
    auto& th = theta_[k];
    for (int s = 0; s < nx_; ++s) th.push_back(thetaCol(L.states[k][s]));
    for (int m = first; m < first + count; ++m)  // the free controls' node values
      for (int i = 0; i < cl.numFree(); ++i) th.push_back(thetaCol(cl.var(m, i)));
    for (int l = 0; l < np_; ++l) th.push_back(thetaCol(L.parameters[l]));
    if (L.tf >= 0) th.push_back(thetaCol(L.tf));  // dT/dtf = 1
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
    if (c.normalise == Normalisation::Displacement)
      r.disp = std::make_unique<FnUse>(c.displacement);
    costs_.push_back(std::move(r));
  }
  const CvodesOptions co = cvodesOptions(opt_);
  integ_ = std::make_unique<CvodesIntegrator>(dyn, integrands, nx_, nu_, np_, co);
  for (int t = 1; t < std::min(opt_.threads, K_); ++t)
    workers_.push_back(std::make_unique<CvodesIntegrator>(dyn, integrands, nx_, nu_, np_, co));
  integrands_ = integrands;

  // ---- evaluation state ------------------------------------------------------------------
  nodeControl(nullptr, ctrl_);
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
      std::set<int> cols{L.states[k + 1][s]};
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
        // the last site is tf: without at_final its rows stay, unbounded (same row layout)
        const bool free_row = !pc.at_final && c == num_path_sites_ - 1;
        for (int r = 0; r < pc.fn->numOutputs(); ++r) {
          std::set<int> cols;
          use.rowDerivatives(r, dw, [&](int col, double) { cols.insert(col); });
          addRow("path/" + pc.name + "[" + std::to_string(r) + "]@" + std::to_string(c),
                 free_row ? -kInf : pc.lower[r], free_row ? kInf : pc.upper[r], cols);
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
    for (int j = 0; j < numVariables(); ++j) var_[j].start = z[j];
  }
}

int ShootingTranscription::Impl::addVariable(const VariableSpec& s) {
  const Bounds& b = s.bounds;
  Var v;
  v.name = s.name;
  v.scale = s.scale;
  v.offset = s.offset;
  v.lo = std::isfinite(b.lower) ? (b.lower - s.offset) / s.scale : -kIpoptInf;
  v.hi = std::isfinite(b.upper) ? (b.upper - s.offset) / s.scale : kIpoptInf;
  const double g = std::clamp(std::isfinite(s.guess) ? s.guess : 0.0, b.lower, b.upper);
  v.start = (g - s.offset) / s.scale;
  var_.push_back(v);
  return static_cast<int>(var_.size()) - 1;
}

void ShootingTranscription::Impl::addRow(const std::string& name, double lo, double hi,
                                         const std::set<int>& cols) {
  Row r;
  r.name = name;
  r.lo = ipoptBound(lo);
  r.hi = ipoptBound(hi);
  r.cols.assign(cols.begin(), cols.end());
  rows_.push_back(std::move(r));
}

void ShootingTranscription::Impl::nodeControl(const double* z, PiecewiseLinearControl& u) const {
  const ControlLayout& cl = vars_.controls;
  u.tau = cl.slotTau();
  u.values.resize(M_, cl.numFree());
  for (int m = 0; m < M_; ++m)
    for (int i = 0; i < cl.numFree(); ++i) u.values(m, i) = z ? physical(z, cl.var(m, i)) : 0.0;
  u.sources.clear();
  if (cl.numTied() > 0)
    for (int c = 0; c < nu_; ++c) u.sources.push_back({cl.freeIndex(c), cl.sign(c)});
}

double ShootingTranscription::Impl::controlValue(const double* z, int j, double tau) const {
  double v = 0.0;
  for (const auto& t : vars_.controls.terms(j, tau)) v += t.weight * physical(z, t.var);
  return v;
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
  const std::vector<double>& node_tau = nodeTau();
  std::vector<double> fine;
  for (int m = 0; m + 1 < M_; ++m)
    for (int i = 0; i < 10; ++i)
      fine.push_back(node_tau[m] + (node_tau[m + 1] - node_tau[m]) * i / 10.0);
  std::vector<double> grid;
  for (int k = 0; k < K_; ++k) {
    grid.push_back(shoot_tau_[k]);
    for (double t : fine)
      if (t > shoot_tau_[k] + 1e-9 && t < shoot_tau_[k + 1] - 1e-9) grid.push_back(t);
  }
  grid.push_back(1.0);
  const int npts = static_cast<int>(grid.size());

  PiecewiseLinearControl ctrl;
  nodeControl(z, ctrl);
  Eigen::VectorXd p(np_);
  for (int l = 0; l < np_; ++l) p(l) = physical(z, vars_.parameters[l]);
  tr.parameters = p;
  tr.time.resize(npts);
  tr.states.setConstant(npts, nx_, kNaN);
  tr.controls.resize(npts, nu_);
  for (int i = 0; i < npts; ++i) {
    tr.time[i] = t0_ + grid[i] * (t1 - t0_);
    for (int j = 0; j < nu_; ++j) tr.controls(i, j) = controlValue(z, j, grid[i]);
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
    for (int s = 0; s < nx_; ++s) rq.x_a(s) = physical(z, vars_.states[k][s]);
    rq.p = p;
    rq.sensitivities = true;
    rq.duration_sensitivity = vars_.tf >= 0;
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
  std::vector<bool> unnamed = applyGuess(
      g, prob_, vars_, *this, [&](int j, double v) { return scaledFromPhysical(j, v); }, z);
  unnamed.flip();
  seedFromSimulation(z, unnamed);
  for (int j = 0; j < numVariables(); ++j) var_[j].start = z[j];
}

void ShootingTranscription::Impl::seedFromSimulation(std::vector<double>& z,
                                                     const std::vector<bool>& mask) const {
  if (K_ < 2 || std::none_of(mask.begin(), mask.end(), [](bool b) { return b; })) return;
  PiecewiseLinearControl ctrl;
  nodeControl(z.data(), ctrl);
  IntegrationRequest rq;
  rq.t0 = t0_;
  rq.duration = finalTime(z.data()) - t0_;
  rq.p.resize(np_);
  for (int l = 0; l < np_; ++l) rq.p(l) = physical(z.data(), vars_.parameters[l]);
  if (!(rq.duration > 0.0)) return;
  const CvodesOptions co = cvodesOptions(opt_);
  CvodesIntegrator integ(prob_.plant->dynamics(), {}, nx_, nu_, np_, co);
  for (int k = 0; k + 1 < K_; ++k) {
    rq.tau_a = shoot_tau_[k];
    rq.tau_b = shoot_tau_[k + 1];
    rq.x_a.resize(nx_);
    for (int s = 0; s < nx_; ++s) rq.x_a(s) = physical(z.data(), vars_.states[k][s]);
    IntegrationResult r;
    try {
      r = integ.integrate(rq, ctrl);
    } catch (const CvodesError&) {
      return;
    }
    for (int s = 0; s < nx_; ++s) {
      if (!mask[s]) continue;
      const int v = vars_.states[k + 1][s];
      z[v] = std::clamp(scaledFromPhysical(v, r.x_b(s)), var_[v].lo, var_[v].hi);
    }
  }
}

std::string ShootingTranscription::Impl::layoutSummary() const {
  std::ostringstream os;
  os << (K_ == 1 ? "single shooting" : "multiple shooting, " + std::to_string(K_) + " intervals")
     << ", " << M_ << " piecewise-linear control nodes, CVODES BDF (rtol " << opt_.rtol
     << ", atol " << opt_.atol << ")\n";
  os << "  variables:   " << numVariables() << " (states " << nx_ << " x " << K_
     << " shooting nodes, " << vars_.controls.summary() << ", parameters " << np_
     << (vars_.tf >= 0 ? ", final time 1" : "") << ")\n";
  os << "  constraints: " << numConstraints() << " (continuity " << nx_ * (K_ - 1)
     << ", final state " << final_states_.size() << ", path at " << num_path_sites_
     << " points, " << prob_.point_constraints.size() << " point constraints, endpoint)\n";
  os << "  Jacobian non-zeros: " << jac_structure_.size() << "\n";
  os << "  Hessian: none (limited-memory only; exact needs second-order sensitivities)\n";
  return os.str();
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
double ShootingTranscription::maxViolation(const double* z) {
  return dynopt::maxViolation(*impl_, z);
}
std::vector<std::pair<std::string, double>> ShootingTranscription::costTerms(const double* z) {
  return impl_->costTerms(z);
}
double ShootingTranscription::finalTime(const double* z) const { return impl_->finalTime(z); }
const Problem& ShootingTranscription::problem() const { return impl_->prob_; }
const ShootingOptions& ShootingTranscription::options() const { return impl_->opt_; }
const std::vector<double>& ShootingTranscription::shootingTau() const { return impl_->shoot_tau_; }
const std::vector<double>& ShootingTranscription::nodeTau() const { return impl_->nodeTau(); }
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
