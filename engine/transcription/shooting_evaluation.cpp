/// \file shooting_evaluation.cpp
/// The shooting NLP's evaluation (shooting_impl.hpp): input values and derivatives at the check
/// sites and the endpoints, the integration of every interval with sensitivities (threads),
/// constraints, Jacobian and objective into the cache.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>

#include "engine/transcription/shooting_impl.hpp"

namespace dynopt {

using namespace shooting_detail;

namespace {
std::string fmtTime(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", t);
  return b;
}
}  // namespace

// ============================================================================================
// inputs

void ShootingTranscription::Impl::stateInput(const StateSource& src, int s, bool values,
                                             double& v,
                                             std::vector<std::pair<int, double>>& d) const {
  d.clear();
  if (src.output == kNodeVariable) {
    const int col = vars_.states[src.interval][s];
    v = values ? X_[src.interval](s) : 0.0;
    d.emplace_back(col, var_[col].scale);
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
  v = values ? controlValue(cache_.z.data(), j, tau) : 0.0;
  for (const auto& t : vars_.controls.terms(j, tau))
    d.emplace_back(t.var, t.weight * var_[t.var].scale);
}

void ShootingTranscription::Impl::pointSite(const CheckPoint& c, bool values,
                                            std::vector<double>& w, DerivList& dw) const {
  const PointLayout pl = prob_.pointLayout();
  w.assign(pl.size(), 0.0);
  dw.assign(pl.size(), {});
  w[pl.t()] = t0_ + c.tau * (tf_ - t0_);
  if (vars_.tf >= 0) dw[pl.t()].emplace_back(vars_.tf, c.tau * var_[vars_.tf].scale);
  for (int s = 0; s < nx_; ++s) stateInput(c.src, s, values, w[pl.x(s)], dw[pl.x(s)]);
  for (int j = 0; j < nu_; ++j) controlInput(c.tau, j, values, w[pl.u(j)], dw[pl.u(j)]);
  for (int l = 0; l < np_; ++l) {
    w[pl.p(l)] = values ? P_(l) : 0.0;
    dw[pl.p(l)].emplace_back(vars_.parameters[l], var_[vars_.parameters[l]].scale);
  }
}

void ShootingTranscription::Impl::endpointSite(bool values, std::vector<double>& e,
                                               DerivList& de) const {
  const EndpointLayout el = prob_.endpointLayout();
  e.assign(el.size(), 0.0);
  de.assign(el.size(), {});
  e[el.t0()] = t0_;
  e[el.tf()] = tf_;
  if (vars_.tf >= 0) de[el.tf()].emplace_back(vars_.tf, var_[vars_.tf].scale);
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
    de[el.p(l)].emplace_back(vars_.parameters[l], var_[vars_.parameters[l]].scale);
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
      throw InternalError("shooting: Jacobian entry (" + R.name + ", " + var_[c].name +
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
    for (int s = 0; s < nx_; ++s) X_[k](s) = physical(z, vars_.states[k][s]);
  nodeControl(z, ctrl_);
  for (int l = 0; l < np_; ++l) P_(l) = physical(z, vars_.parameters[l]);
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
    rq.duration_sensitivity = vars_.tf >= 0;
    try {
      res_[k] = integ.integrate(rq, ctrl_);
    } catch (const CvodesError& e) {  // say where: interval and its time span
      const double ta = t0_ + rq.tau_a * T, tb = t0_ + rq.tau_b * T;
      throw CvodesError(e.flag(), "integrating shooting interval " + std::to_string(k + 1) +
                                      " of " + std::to_string(K_) + " (t = " + fmtTime(ta) +
                                      " .. " + fmtTime(tb) + " s)",
                        e.what());
    }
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
      const int col = vars_.states[k + 1][s];
      add(col, rs * var_[col].scale);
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
      if (vars_.tf >= 0) gD[vars_.tf] = var_[vars_.tf].scale;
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

}  // namespace dynopt
