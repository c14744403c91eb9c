#pragma once
/// \file autodiff_function.hpp
/// `AutoDiffFunction<K>` turns a templated kernel into a `PointFunction` with exact first
/// derivatives (chunked forward AD, `Dual`) and exact second derivatives (forward-over-forward,
/// `Dual2`), both seeded on the kernel's own small input vector only.
///
/// A kernel is a copyable struct with
///   `int numInputs() const; int numOutputs() const;`
///   `template <class T> void operator()(const T* w, T* y) const;`
/// and optionally `std::string name() const`. It must be pure (no I/O, no global state).
///
/// Sparsity is detected once, at construction, by probing the AD Jacobian and Hessian at a few
/// pseudo-random points (fixed seed, so reproducible); an entry that is non-zero at any probe is
/// kept. Kernels whose structure depends on branches may declare their own pattern with
/// `SparsityPattern jacobianPattern() const` / `hessianPattern() const` (detected by concept).
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "engine/core/scalar.hpp"
#include "engine/function/point_function.hpp"

namespace dynopt {

template <class K>
concept HasNameFn = requires(const K& k) { k.name(); };
template <class K>
concept HasJacobianPattern = requires(const K& k) { k.jacobianPattern(); };
template <class K>
concept HasHessianPattern = requires(const K& k) { k.hessianPattern(); };

namespace detail {
/// Dense AD Jacobian of kernel k at w (numOutputs x numInputs, row-major into J).
template <class K>
void adJacobian(const K& k, const double* w, double* y, std::vector<double>& J,
                std::vector<Dual>& wd, std::vector<Dual>& yd) {
  const int n = k.numInputs(), m = k.numOutputs();
  for (int c = 0; c < std::max(n, 1); c += kChunk) {
    for (int j = 0; j < n; ++j) {
      wd[j].value() = w[j];
      wd[j].derivatives().setZero();
      if (j >= c && j < c + kChunk) wd[j].derivatives()(j - c) = 1.0;
    }
    k(wd.data(), yd.data());
    for (int i = 0; i < m; ++i) {
      if (c == 0 && y) y[i] = yd[i].value();
      for (int q = 0; q < kChunk && c + q < n; ++q)
        J[static_cast<size_t>(i) * n + c + q] =
            yd[i].derivatives().size() ? yd[i].derivatives()(q) : 0.0;
    }
  }
}

/// Dense lower-triangular Hessian of lambda^T k(w) (n x n, row-major into H, full storage).
template <class K>
void adHessian(const K& k, const double* w, const double* lambda, std::vector<double>& H,
               std::vector<Dual2>& wd, std::vector<Dual2>& yd) {
  const int n = k.numInputs(), m = k.numOutputs();
  for (int bi = 0; bi < n; bi += kChunk) {
    for (int bj = 0; bj <= bi; bj += kChunk) {
      for (int j = 0; j < n; ++j) {
        Dual inner(w[j]);
        inner.derivatives().setZero();
        if (j >= bj && j < bj + kChunk) inner.derivatives()(j - bj) = 1.0;
        wd[j].value() = inner;
        for (int q = 0; q < kChunk; ++q) {
          wd[j].derivatives()(q).value() = (j >= bi && j - bi == q) ? 1.0 : 0.0;
          wd[j].derivatives()(q).derivatives().setZero();
        }
      }
      k(wd.data(), yd.data());
      for (int p = 0; p < kChunk && bi + p < n; ++p)
        for (int q = 0; q < kChunk && bj + q < n; ++q) {
          double s = 0.0;
          for (int i = 0; i < m; ++i) {
            if (lambda[i] == 0.0 || yd[i].derivatives().size() == 0) continue;
            const Dual& d = yd[i].derivatives()(p);
            if (d.derivatives().size()) s += lambda[i] * d.derivatives()(q);
          }
          H[static_cast<size_t>(bi + p) * n + bj + q] = s;
        }
    }
  }
}
}  // namespace detail

template <class K>
class AutoDiffFunction final : public PointFunction {
 public:
  explicit AutoDiffFunction(K kernel, std::string name = "")
      : PointFunction(name.empty() ? defaultName(kernel) : name, kernel.numInputs(),
                      kernel.numOutputs()),
        k_(std::move(kernel)) {
    detectSparsity();
  }
  bool hasHessian() const override { return true; }
  const K& kernel() const { return k_; }

  struct Workspace final : FunctionWorkspace {
    std::vector<Dual> wd, yd;
    std::vector<Dual2> wd2, yd2;
    std::vector<double> J, H;
  };
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override {
    auto ws = std::make_unique<Workspace>();
    const int n = numInputs(), m = numOutputs();
    ws->wd.resize(n);
    ws->yd.resize(m);
    ws->wd2.resize(n);
    ws->yd2.resize(m);
    ws->J.assign(static_cast<size_t>(n) * m, 0.0);
    ws->H.assign(static_cast<size_t>(n) * n, 0.0);
    return ws;
  }

 private:
  static std::string defaultName(const K& k) {
    if constexpr (HasNameFn<K>) return k.name();
    return "kernel";
  }
  Workspace& wsOf(FunctionWorkspace* ws) const {
    DYNOPT_ASSERT(ws != nullptr, "AutoDiffFunction needs its workspace");
    return static_cast<Workspace&>(*ws);
  }
  void doEval(FunctionWorkspace*, const double* w, double* y) const override { k_(w, y); }
  void doEvalJacobian(FunctionWorkspace* wsb, const double* w, double* y,
                      double* jac) const override {
    auto& ws = wsOf(wsb);
    detail::adJacobian(k_, w, y, ws.J, ws.wd, ws.yd);
    const int n = numInputs();
    size_t s = 0;
    for (const auto& [i, j] : jacobianSparsity()) jac[s++] = ws.J[static_cast<size_t>(i) * n + j];
  }
  void doEvalHessian(FunctionWorkspace* wsb, const double* w, const double* lambda,
                     double* hess) const override {
    auto& ws = wsOf(wsb);
    detail::adHessian(k_, w, lambda, ws.H, ws.wd2, ws.yd2);
    const int n = numInputs();
    size_t s = 0;
    for (const auto& [i, j] : hessianSparsity()) hess[s++] = ws.H[static_cast<size_t>(i) * n + j];
  }

  void detectSparsity() {
    const int n = numInputs(), m = numOutputs();
    if constexpr (HasJacobianPattern<K>) {
      setJacobianSparsity(k_.jacobianPattern());
    } else {
      std::set<std::pair<int, int>> jp;
      probe([&](const std::vector<double>& J, const std::vector<double>&) {
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < n; ++j)
            if (J[static_cast<size_t>(i) * n + j] != 0.0) jp.emplace(i, j);
      });
      setJacobianSparsity(SparsityPattern(jp.begin(), jp.end()));
    }
    if constexpr (HasHessianPattern<K>) {
      setHessianSparsity(k_.hessianPattern());
    } else {
      std::set<std::pair<int, int>> hp;
      probe([&](const std::vector<double>&, const std::vector<double>& H) {
        for (int i = 0; i < n; ++i)
          for (int j = 0; j <= i; ++j)
            if (H[static_cast<size_t>(i) * n + j] != 0.0) hp.emplace(i, j);
      });
      setHessianSparsity(SparsityPattern(hp.begin(), hp.end()));
    }
  }
  template <class F>
  void probe(F&& collect) const {
    const int n = numInputs(), m = numOutputs();
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    auto ws = createWorkspace();
    auto& w_s = static_cast<Workspace&>(*ws);
    std::vector<double> w(n), lam(m), y(m);
    for (int trial = 0; trial < 3; ++trial) {
      for (auto& v : w) v = 0.3 + 0.7 * U(rng);  // mostly positive: sqrt/log-friendly
      for (auto& v : lam) v = U(rng) + 1.5;
      detail::adJacobian(k_, w.data(), y.data(), w_s.J, w_s.wd, w_s.yd);
      detail::adHessian(k_, w.data(), lam.data(), w_s.H, w_s.wd2, w_s.yd2);
      bool finite = true;
      for (double v : w_s.J) finite = finite && std::isfinite(v);
      if (!finite) {
        // Fall back to the dense pattern when a probe leaves the kernel's domain.
        std::fill(w_s.J.begin(), w_s.J.end(), 1.0);
        std::fill(w_s.H.begin(), w_s.H.end(), 1.0);
      }
      collect(w_s.J, w_s.H);
    }
  }

  K k_;
};

template <class K>
PointFunctionPtr makeAutoDiff(K kernel, std::string name = "") {
  return std::make_shared<AutoDiffFunction<K>>(std::move(kernel), std::move(name));
}

}  // namespace dynopt
