#include "engine/function/derivative_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <random>

namespace dynopt {

namespace {

/// y = F(w) for the whole column (all outputs at once).
using ColumnFn = std::function<void(const std::vector<double>& w, std::vector<double>& y)>;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

double entryError(double a, double f) {
  return std::abs(a - f) / std::max({1.0, std::abs(a), std::abs(f)});
}

/// One column of an analytic derivative, dense over the outputs.
struct Column {
  std::vector<double> analytic;
  std::vector<char> declared;
  int first_row = 0;                       ///< rows below are not checked (Hessian triangle)
  const std::vector<double>* row_scale = nullptr;  ///< missing threshold tol*max(1, |scale|)
  std::function<std::string(int)> where;
};

/// Column j of a lower-triangle Hessian given as (row, column) -> value: rows j..n-1 checked.
Column lowerHessianColumn(const std::map<std::pair<int, int>, double>& H, int n, int j) {
  Column c;
  c.analytic.assign(n, 0.0);
  c.declared.assign(n, 0);
  c.first_row = j;
  for (int i = j; i < n; ++i) {
    const auto it = H.find({i, j});
    if (it != H.end()) c.analytic[i] = it->second, c.declared[i] = 1;
  }
  return c;
}

struct Estimate {
  std::vector<double> fd, uncertainty, step;
};

void evalSafe(const ColumnFn& F, const std::vector<double>& w, std::vector<double>& y) {
  try {
    F(w, y);
  } catch (const std::exception&) {  // e.g. an integrator failing far from the point
    std::fill(y.begin(), y.end(), std::numeric_limits<double>::quiet_NaN());
  }
}

/// Central difference of every output in column j with step h.
void central(const ColumnFn& F, std::vector<double>& w, int j, double h, std::vector<double>& d) {
  const double w0 = w[j];
  std::vector<double> yp(d.size()), ym(d.size());
  w[j] = w0 + h;
  evalSafe(F, w, yp);
  w[j] = w0 - h;
  evalSafe(F, w, ym);
  w[j] = w0;
  for (size_t i = 0; i < d.size(); ++i) d[i] = (yp[i] - ym[i]) / (2 * h);
}

/// Pass 2: Richardson-extrapolated central differences over a step sweep; per output the most
/// stable estimate and its uncertainty (see the header).
Estimate sweep(const ColumnFn& F, std::vector<double>& w, int j, int m) {
  static constexpr double kSteps[] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  constexpr int K = sizeof kSteps / sizeof kSteps[0];
  const double scale = std::max(1.0, std::abs(w[j]));
  std::vector<std::vector<double>> R(K, std::vector<double>(m));
  std::vector<double> d1(m), d2(m);
  for (int k = 0; k < K; ++k) {
    const double h = kSteps[k] * scale;
    central(F, w, j, h, d1);
    central(F, w, j, h / 2, d2);
    for (int i = 0; i < m; ++i) R[k][i] = (4 * d2[i] - d1[i]) / 3;
  }
  Estimate e;
  e.fd.assign(m, std::numeric_limits<double>::quiet_NaN());
  e.uncertainty.assign(m, std::numeric_limits<double>::infinity());
  e.step.assign(m, 0.0);
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < K; ++k) {
      if (!std::isfinite(R[k][i])) continue;
      double u = -1.0;
      for (int nb : {k - 1, k + 1})
        if (nb >= 0 && nb < K && std::isfinite(R[nb][i]))
          u = std::max(u, std::abs(R[k][i] - R[nb][i]));
      if (u < 0) continue;  // no finite neighbour: no error estimate
      if (u < e.uncertainty[i]) {
        e.uncertainty[i] = u;
        e.fd[i] = R[k][i];
        e.step[i] = kSteps[k] * scale;
      }
    }
  }
  return e;
}

/// Checks one input column j of F against `col` (pass 1, then pass 2 on failures).
void checkColumn(DerivativeReport& r, const ColumnFn& F, std::vector<double>& w, int j,
                 const Column& col, const DerivativeCheckOptions& opt) {
  const int m = static_cast<int>(col.analytic.size());
  const double h = opt.step * std::max(1.0, std::abs(w[j]));
  std::vector<double> d(m);
  central(F, w, j, h, d);
  auto missLimit = [&](int i) {
    return opt.tol * (col.row_scale ? std::max(1.0, std::abs((*col.row_scale)[i])) : 1.0);
  };
  const double trigger = opt.tol * opt.sweep_above;
  auto fails = [&](int i, double fd) {
    return col.declared[i] ? !(entryError(col.analytic[i], fd) <= trigger)
                           : !(std::abs(fd) <= missLimit(i) * opt.sweep_above);
  };
  bool any = false;
  for (int i = col.first_row; i < m && !any; ++i) any = fails(i, d[i]);
  Estimate est;
  const bool swept = any && opt.sweep;
  if (swept) est = sweep(F, w, j, m);
  for (int i = col.first_row; i < m; ++i) {
    double fd = d[i], u = std::numeric_limits<double>::quiet_NaN(), step = h;
    const bool failed1 = fails(i, d[i]);
    if (swept && failed1) {
      ++r.refined;
      fd = est.fd[i];
      u = est.uncertainty[i];
      step = est.step[i];
    }
    if (!col.declared[i]) {
      if (!(std::abs(fd) <= missLimit(i))) ++r.missing;
      continue;
    }
    ++r.checked;
    const double a = col.analytic[i];
    double e = entryError(a, fd);
    if (std::isnan(e)) e = 1e300;
    if (swept && failed1) {
      const double e1 = entryError(a, d[i]);
      auto& top = r.largest_central_errors;
      if (top.size() < 3 || e1 > top.back().first) {
        top.emplace_back(e1, col.where(i) + ": analytic " + num(a) + "; central (step " +
                                 num(h) + ") " + num(d[i]) + ", error " + num(e1) +
                                 "; Richardson (step " + num(step) + ") " + num(fd) +
                                 " +- " + num(u) + ", error " + num(e));
        std::sort(top.begin(), top.end(), [](const auto& x, const auto& y) {
          return x.first > y.first;
        });
        if (top.size() > 3) top.pop_back();
      }
    }
    if (e > opt.tol) {
      const double s = std::max({1.0, std::abs(a), std::abs(fd)});
      if (swept && !(u / s <= opt.tol))
        ++r.unresolved;
      else
        ++r.wrong;
    }
    if (e > r.max_error) {
      r.max_error = e;
      r.worst = col.where(i) + ": analytic " + num(a) + " vs FD " + num(fd) + " (step " +
                num(step) + (std::isnan(u) ? std::string(", central") : ", Richardson, FD "
                                                                         "uncertainty " +
                                                                         num(u)) +
                ")";
    }
  }
}

std::vector<int> columnsToCheck(int n, const DerivativeCheckOptions& opt) {
  std::vector<int> js;
  const int stride = std::max(1, opt.column_stride);
  for (int j = std::max(0, opt.column_offset) % stride; j < n; j += stride) js.push_back(j);
  return js;
}

}  // namespace

std::string DerivativeReport::verdict(double tol) const {
  if (ok(tol)) return "ok";
  std::string s;
  if (wrong > 0)
    s = std::to_string(wrong) + " entries: analytic derivative disagrees with the FD estimate";
  if (missing > 0)
    s += (s.empty() ? "" : "; ") + std::to_string(missing) + " undeclared non-zeros";
  if (unresolved > 0)
    s += (s.empty() ? "" : "; ") + std::to_string(unresolved) +
         " entries the finite differences cannot resolve to " + num(tol);
  return s;
}

DerivativeReport checkPointFunction(const PointFunction& f, const std::vector<double>& w0,
                                    double step, double tol) {
  DerivativeCheckOptions o;
  o.step = step;
  o.tol = tol;
  return checkPointFunction(f, w0, o);
}

DerivativeReport checkPointFunction(const PointFunction& f, const std::vector<double>& w0,
                                    const DerivativeCheckOptions& opt) {
  DerivativeReport r;
  const int n = f.numInputs(), m = f.numOutputs();
  auto ws = f.createWorkspace();
  const auto& js = f.jacobianSparsity();
  std::vector<double> y(m), jac(js.size());
  f.evalJacobian(ws.get(), w0.data(), y.data(), jac.data());
  std::vector<std::vector<std::pair<int, double>>> cols(n);
  for (size_t s = 0; s < js.size(); ++s) cols[js[s].second].emplace_back(js[s].first, jac[s]);
  std::vector<double> w = w0;
  const ColumnFn F = [&](const std::vector<double>& at, std::vector<double>& out) {
    f.eval(ws.get(), at.data(), out.data());
  };
  const auto columns = columnsToCheck(n, opt);
  r.columns = static_cast<int>(columns.size());
  r.total_columns = n;
  for (int j : columns) {
    Column c;
    c.analytic.assign(m, 0.0);
    c.declared.assign(m, 0);
    for (const auto& [i, v] : cols[j]) c.analytic[i] += v, c.declared[i] = 1;
    c.row_scale = &y;
    c.where = [&, j](int i) {
      return f.name() + " dy" + std::to_string(i) + "/dw" + std::to_string(j);
    };
    checkColumn(r, F, w, j, c, opt);
  }
  if (!f.hasHessian()) return r;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.5, 1.5);
  std::vector<double> lam(m);
  for (auto& l : lam) l = U(rng);
  const auto& hs = f.hessianSparsity();
  std::vector<double> hv(hs.size());
  f.evalHessian(ws.get(), w0.data(), lam.data(), hv.data());
  std::map<std::pair<int, int>, double> H;
  for (size_t s = 0; s < hs.size(); ++s) H[hs[s]] += hv[s];
  // FD of the gradient of lambda^T y
  const ColumnFn grad = [&](const std::vector<double>& at, std::vector<double>& g) {
    std::vector<double> jv(js.size()), yy(m);
    std::fill(g.begin(), g.end(), 0.0);
    f.evalJacobian(ws.get(), at.data(), yy.data(), jv.data());
    for (size_t s = 0; s < js.size(); ++s) g[js[s].second] += lam[js[s].first] * jv[s];
  };
  for (int j : columns) {
    Column c = lowerHessianColumn(H, n, j);
    c.where = [&, j](int i) {
      return f.name() + " d2/dw" + std::to_string(i) + "dw" + std::to_string(j);
    };
    checkColumn(r, grad, w, j, c, opt);
  }
  return r;
}

DerivativeReport checkNlp(Nlp& nlp, const std::vector<double>& z0, double step, double tol) {
  DerivativeCheckOptions o;
  o.step = step;
  o.tol = tol;
  return checkNlp(nlp, z0, o);
}

DerivativeReport checkNlp(Nlp& nlp, const std::vector<double>& z0,
                          const DerivativeCheckOptions& opt) {
  DerivativeReport r;
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> grad(n);
  nlp.gradient(z0.data(), grad.data());
  const auto& js = nlp.jacobianStructure();
  std::vector<double> jv(js.size());
  nlp.jacobianValues(z0.data(), jv.data());
  // column-wise map of the analytic Jacobian; output 0 is the objective, 1 + i constraint i
  std::vector<std::vector<std::pair<int, double>>> cols(n);
  for (size_t s = 0; s < js.size(); ++s) cols[js[s].second].emplace_back(js[s].first, jv[s]);
  std::vector<double> z = z0;
  const ColumnFn F = [&](const std::vector<double>& at, std::vector<double>& y) {
    y[0] = nlp.objective(at.data());
    if (m) nlp.constraints(at.data(), y.data() + 1);
  };
  const auto columns = columnsToCheck(n, opt);
  r.columns = static_cast<int>(columns.size());
  r.total_columns = n;
  for (int j : columns) {
    Column c;
    c.analytic.assign(m + 1, 0.0);
    c.declared.assign(m + 1, 0);
    c.analytic[0] = grad[j];
    c.declared[0] = 1;
    for (const auto& [i, v] : cols[j]) c.analytic[1 + i] += v, c.declared[1 + i] = 1;
    c.where = [&, j](int i) {
      return (i == 0 ? std::string("df") : "d" + nlp.constraintName(i - 1)) + "/d" +
             nlp.variableName(j);
    };
    checkColumn(r, F, z, j, c, opt);
  }
  if (!nlp.hasHessian()) return r;
  // Hessian of the Lagrangian vs FD of its gradient
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<double> lam(m);
  for (auto& l : lam) l = U(rng);
  const double sigma = 0.7;
  const ColumnFn lagGrad = [&](const std::vector<double>& at, std::vector<double>& gg) {
    std::vector<double> v(js.size());
    nlp.gradient(at.data(), gg.data());
    for (auto& x : gg) x *= sigma;
    nlp.jacobianValues(at.data(), v.data());
    for (size_t s = 0; s < js.size(); ++s) gg[js[s].second] += lam[js[s].first] * v[s];
  };
  const auto& hs = nlp.hessianStructure();
  std::vector<double> hv(hs.size());
  nlp.hessianValues(z0.data(), sigma, lam.data(), hv.data());
  std::map<std::pair<int, int>, double> H;
  for (size_t s = 0; s < hs.size(); ++s) H[hs[s]] += hv[s];
  for (int j : columns) {
    Column c = lowerHessianColumn(H, n, j);
    c.where = [&, j](int i) {
      return "d2L/d" + nlp.variableName(i) + "d" + nlp.variableName(j);
    };
    checkColumn(r, lagGrad, z, j, c, opt);
  }
  return r;
}

}  // namespace dynopt
