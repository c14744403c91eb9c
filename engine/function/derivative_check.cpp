#include "engine/function/derivative_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace dynopt {

namespace {
void compare(DerivativeReport& r, double analytic, double fd, const std::string& where) {
  const double e = std::abs(analytic - fd) / std::max(1.0, std::abs(fd));
  ++r.checked;
  if (e > r.max_error || std::isnan(e)) {
    r.max_error = std::isnan(e) ? 1e300 : e;
    r.worst = where + ": analytic " + std::to_string(analytic) + " vs FD " + std::to_string(fd);
  }
}
}  // namespace

DerivativeReport checkPointFunction(const PointFunction& f, const std::vector<double>& w0,
                                    double step, double tol) {
  DerivativeReport r;
  const int n = f.numInputs(), m = f.numOutputs();
  auto ws = f.createWorkspace();
  const auto& js = f.jacobianSparsity();
  std::vector<double> y(m), jac(js.size());
  f.evalJacobian(ws.get(), w0.data(), y.data(), jac.data());
  std::map<std::pair<int, int>, double> J;
  for (size_t s = 0; s < js.size(); ++s) J[js[s]] += jac[s];
  std::vector<double> w = w0, yp(m), ym(m);
  std::vector<std::vector<double>> fdJ(m, std::vector<double>(n));
  for (int j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(w0[j]));
    w[j] = w0[j] + h;
    f.eval(ws.get(), w.data(), yp.data());
    w[j] = w0[j] - h;
    f.eval(ws.get(), w.data(), ym.data());
    w[j] = w0[j];
    for (int i = 0; i < m; ++i) {
      const double fd = (yp[i] - ym[i]) / (2 * h);
      fdJ[i][j] = fd;
      const auto it = J.find({i, j});
      if (it == J.end()) {
        if (std::abs(fd) > tol * std::max(1.0, std::abs(y[i]))) ++r.missing;
      } else {
        compare(r, it->second, fd,
                f.name() + " dy" + std::to_string(i) + "/dw" + std::to_string(j));
      }
    }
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
  auto grad = [&](const std::vector<double>& at) {
    std::vector<double> g(n, 0.0), jv(js.size()), yy(m);
    f.evalJacobian(ws.get(), at.data(), yy.data(), jv.data());
    for (size_t s = 0; s < js.size(); ++s) g[js[s].second] += lam[js[s].first] * jv[s];
    return g;
  };
  for (int j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(w0[j]));
    w[j] = w0[j] + h;
    const auto gp = grad(w);
    w[j] = w0[j] - h;
    const auto gm = grad(w);
    w[j] = w0[j];
    for (int i = j; i < n; ++i) {
      const double fd = (gp[i] - gm[i]) / (2 * h);
      const auto it = H.find({i, j});
      if (it == H.end()) {
        if (std::abs(fd) > tol) ++r.missing;
      } else {
        compare(r, it->second, fd,
                f.name() + " d2/dw" + std::to_string(i) + "dw" + std::to_string(j));
      }
    }
  }
  return r;
}

DerivativeReport checkNlp(Nlp& nlp, const std::vector<double>& z0, double step, double tol) {
  DerivativeReport r;
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> grad(n), g(m), gp(m), gm(m);
  nlp.gradient(z0.data(), grad.data());
  const auto& js = nlp.jacobianStructure();
  std::vector<double> jv(js.size());
  nlp.jacobianValues(z0.data(), jv.data());
  // column-wise map of the analytic Jacobian
  std::vector<std::vector<std::pair<int, double>>> cols(n);
  for (size_t s = 0; s < js.size(); ++s) cols[js[s].second].emplace_back(js[s].first, jv[s]);
  std::vector<double> z = z0;
  std::vector<double> dense(m);
  for (int j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(z0[j]));
    z[j] = z0[j] + h;
    const double fp = nlp.objective(z.data());
    nlp.constraints(z.data(), gp.data());
    z[j] = z0[j] - h;
    const double fm = nlp.objective(z.data());
    nlp.constraints(z.data(), gm.data());
    z[j] = z0[j];
    compare(r, grad[j], (fp - fm) / (2 * h), "df/d" + nlp.variableName(j));
    std::fill(dense.begin(), dense.end(), 0.0);
    std::vector<char> declared(m, 0);
    for (const auto& [i, v] : cols[j]) {
      dense[i] += v;
      declared[i] = 1;
    }
    for (int i = 0; i < m; ++i) {
      const double fd = (gp[i] - gm[i]) / (2 * h);
      if (!declared[i]) {
        if (std::abs(fd) > tol) ++r.missing;
        continue;
      }
      compare(r, dense[i], fd, "d" + nlp.constraintName(i) + "/d" + nlp.variableName(j));
    }
  }
  if (!nlp.hasHessian()) return r;
  // Hessian of the Lagrangian vs FD of its gradient
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<double> lam(m);
  for (auto& l : lam) l = U(rng);
  const double sigma = 0.7;
  auto lagGrad = [&](const std::vector<double>& at) {
    std::vector<double> gg(n), v(js.size());
    nlp.gradient(at.data(), gg.data());
    for (auto& x : gg) x *= sigma;
    nlp.jacobianValues(at.data(), v.data());
    for (size_t s = 0; s < js.size(); ++s) gg[js[s].second] += lam[js[s].first] * v[s];
    return gg;
  };
  const auto& hs = nlp.hessianStructure();
  std::vector<double> hv(hs.size());
  nlp.hessianValues(z0.data(), sigma, lam.data(), hv.data());
  std::map<std::pair<int, int>, double> H;
  for (size_t s = 0; s < hs.size(); ++s) H[hs[s]] += hv[s];
  for (int j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(z0[j]));
    z[j] = z0[j] + h;
    const auto a = lagGrad(z);
    z[j] = z0[j] - h;
    const auto b = lagGrad(z);
    z[j] = z0[j];
    for (int i = j; i < n; ++i) {
      const double fd = (a[i] - b[i]) / (2 * h);
      const auto it = H.find({i, j});
      if (it == H.end()) {
        if (std::abs(fd) > tol) ++r.missing;
        continue;
      }
      compare(r, it->second, fd, "d2L/d" + nlp.variableName(i) + "d" + nlp.variableName(j));
    }
  }
  return r;
}

}  // namespace dynopt
