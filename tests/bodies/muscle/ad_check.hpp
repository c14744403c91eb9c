#pragma once
/// \file ad_check.hpp
/// Test helpers: Jacobians with `Dual` (chunks of kChunk directions), Hessians with `Dual2`, and
/// Richardson-extrapolated central finite differences as the oracle. Shared by the muscle,
/// metabolic and contact kernel tests.
///
/// A test function is a generic callable `f(const VectorX<T>& x) -> VectorX<T>` that compiles for
/// double, Dual and Dual2.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "engine/core/scalar.hpp"

namespace dynopt::testing {

using Eigen::MatrixXd;
using Eigen::VectorXd;

template <class F>
VectorXd evalDouble(const F& f, const VectorXd& x) {
  return f(VectorX<double>(x));
}

/// Jacobian (m x n) by forward AD with `Dual`, kChunk input directions per pass.
template <class F>
MatrixXd jacobianDual(const F& f, const VectorXd& x) {
  const int n = static_cast<int>(x.size());
  MatrixXd J;
  VectorX<Dual> xd(n);
  for (int c = 0; c < n; c += kChunk) {
    for (int j = 0; j < n; ++j) {
      xd(j) = Dual(x(j));
      if (j >= c && j < c + kChunk) xd(j).derivatives()(j - c) = 1.0;
    }
    const VectorX<Dual> y = f(xd);
    if (J.size() == 0) J = MatrixXd::Zero(y.size(), n);
    for (int i = 0; i < y.size(); ++i)
      for (int k = 0; k < kChunk && c + k < n; ++k) J(i, c + k) = y(i).derivatives()(k);
  }
  return J;
}

/// Values of f evaluated with Dual (derivative parts dropped), for double = AD value checks.
template <class F>
VectorXd valueDual(const F& f, const VectorXd& x) {
  VectorX<Dual> xd(x.size());
  for (int j = 0; j < x.size(); ++j) xd(j) = Dual(x(j));
  const VectorX<Dual> y = f(xd);
  VectorXd v(y.size());
  for (int i = 0; i < y.size(); ++i) v(i) = y(i).value();
  return v;
}

/// Hessians of every output (vector of m matrices n x n) by forward-over-forward AD with Dual2.
/// Also returns the Dual2 gradient (outer seeds) in `gradient` (m x n) if non-null.
template <class F>
std::vector<MatrixXd> hessianDual2(const F& f, const VectorXd& x, MatrixXd* gradient = nullptr,
                                   VectorXd* values = nullptr) {
  const int n = static_cast<int>(x.size());
  std::vector<MatrixXd> H;
  VectorX<Dual2> xd(n);
  for (int co = 0; co < n; co += kChunk) {
    for (int ci = 0; ci < n; ci += kChunk) {
      for (int j = 0; j < n; ++j) {
        Dual inner(x(j));
        if (j >= ci && j < ci + kChunk) inner.derivatives()(j - ci) = 1.0;
        xd(j) = Dual2(inner);
        if (j >= co && j < co + kChunk) xd(j).derivatives()(j - co) = Dual(1.0);
      }
      const VectorX<Dual2> y = f(xd);
      if (H.empty()) {
        H.assign(y.size(), MatrixXd::Zero(n, n));
        if (gradient) *gradient = MatrixXd::Zero(y.size(), n);
        if (values) *values = VectorXd::Zero(y.size());
      }
      for (int i = 0; i < y.size(); ++i) {
        if (values) (*values)(i) = y(i).value().value();
        for (int k = 0; k < kChunk && co + k < n; ++k) {
          if (gradient) (*gradient)(i, co + k) = y(i).derivatives()(k).value();
          for (int l = 0; l < kChunk && ci + l < n; ++l)
            H[i](co + k, ci + l) = y(i).derivatives()(k).derivatives()(l);
        }
      }
    }
  }
  return H;
}

/// Richardson-extrapolated central difference of a vector function g: R^n -> R^m (double):
/// column j = (4 D(h_j/2) - D(h_j)) / 3 with D(h) = (g(x + h e_j) - g(x - h e_j)) / (2h);
/// truncation error O(h^4).
template <class G>
MatrixXd jacobianFd(const G& g, const VectorXd& x, const VectorXd& h) {
  const int n = static_cast<int>(x.size());
  MatrixXd J;
  for (int j = 0; j < n; ++j) {
    auto central = [&](double step) {
      VectorXd xp = x, xm = x;
      xp(j) += step;
      xm(j) -= step;
      return VectorXd((g(xp) - g(xm)) / (2.0 * step));
    };
    const VectorXd d1 = central(h(j));
    const VectorXd d2 = central(0.5 * h(j));
    if (J.size() == 0) J = MatrixXd::Zero(d1.size(), n);
    J.col(j) = (4.0 * d2 - d1) / 3.0;
  }
  return J;
}

/// Largest row-wise relative difference: max_i max_j |A_ij - B_ij| / scale_i with
/// scale_i = max(max_j |B_ij|, 1e-5 max_ij |B_ij|, floor): rows that vanish up to rounding are
/// measured against the whole matrix instead of their own (meaningless) magnitude.
inline double maxRowRelativeError(const MatrixXd& A, const MatrixXd& B, double floor = 1e-12) {
  double worst = 0.0;
  const double global = B.cwiseAbs().maxCoeff();
  for (int i = 0; i < A.rows(); ++i) {
    const double scale = std::max({B.row(i).cwiseAbs().maxCoeff(), 1e-5 * global, floor});
    worst = std::max(worst, (A.row(i) - B.row(i)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

/// Largest relative difference of two matrices: max |A - B| / max(max |B|, floor).
inline double maxRelativeError(const MatrixXd& A, const MatrixXd& B, double floor = 1e-12) {
  return (A - B).cwiseAbs().maxCoeff() / std::max(B.cwiseAbs().maxCoeff(), floor);
}

/// Result of a full derivative check of f at x.
struct DerivativeCheck {
  double jacobian_error = 0.0;  ///< Dual Jacobian vs FD of double values (row-relative)
  double hessian_error = 0.0;   ///< Dual2 Hessians vs FD of Dual gradients (relative, worst)
  double value_error = 0.0;     ///< |double - Dual value| and |double - Dual2 value| (relative)
  double gradient_error = 0.0;  ///< Dual2 outer gradient vs Dual Jacobian (row-relative)
};

/// Runs all four comparisons with FD steps h (one per input, in the input's units).
template <class F>
DerivativeCheck checkDerivatives(const F& f, const VectorXd& x, const VectorXd& h) {
  DerivativeCheck r;
  const VectorXd y = evalDouble(f, x);
  const MatrixXd J = jacobianDual(f, x);
  const MatrixXd Jfd = jacobianFd([&](const VectorXd& z) { return evalDouble(f, z); }, x, h);
  r.jacobian_error = maxRowRelativeError(J, Jfd);

  MatrixXd G2;
  VectorXd y2;
  const std::vector<MatrixXd> H = hessianDual2(f, x, &G2, &y2);
  r.gradient_error = maxRowRelativeError(G2, J);
  const double yscale = std::max(y.cwiseAbs().maxCoeff(), 1e-300);
  r.value_error = std::max((valueDual(f, x) - y).cwiseAbs().maxCoeff(),
                           (y2 - y).cwiseAbs().maxCoeff()) /
                  yscale;
  // FD of the Dual Jacobian, output by output: d/dx_j of row i gives column j of H_i. Outputs
  // whose Hessian vanishes up to rounding are measured against the largest Hessian entry.
  std::vector<MatrixXd> Hfd(H.size());
  double global = 1e-300;
  for (int i = 0; i < static_cast<int>(H.size()); ++i) {
    Hfd[i] = jacobianFd(
        [&](const VectorXd& z) { return VectorXd(jacobianDual(f, z).row(i).transpose()); }, x, h);
    global = std::max(global, Hfd[i].cwiseAbs().maxCoeff());
  }
  for (int i = 0; i < static_cast<int>(H.size()); ++i)
    r.hessian_error = std::max(r.hessian_error, maxRelativeError(H[i], Hfd[i], 1e-6 * global));
  return r;
}

}  // namespace dynopt::testing
