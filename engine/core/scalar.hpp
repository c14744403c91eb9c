#pragma once
/// \file scalar.hpp
/// Scalar types shared by every templated kernel in dynopt.
///
/// Kernels are templated on the scalar `T`; the engine trunk is plain `double`. Two derivative
/// types are instantiated:
///  - `Dual`  = first-order forward AD with a fixed chunk of `kChunk` directions
///              (chunks of 2-4 were measured fastest on this platform, see toolchain notes);
///  - `Dual2` = forward-over-forward AD (a `Dual` of `Dual`s) that yields a `kChunk x kChunk`
///              block of second derivatives per pass, used for exact Hessians.
/// Call maths functions unqualified after `using std::sin;` etc. so that ADL finds the AD
/// overloads.
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace dynopt {

inline constexpr int kChunk = 4;

template <class T>
using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T>
using MatrixX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, kChunk, 1>>;
using Dual2 = Eigen::AutoDiffScalar<Eigen::Matrix<Dual, kChunk, 1>>;

/// Plain value of any supported scalar.
inline double value(double x) { return x; }
inline double value(const Dual& x) { return x.value(); }
inline double value(const Dual2& x) { return x.value().value(); }

/// Smooth helpers used throughout the models (all SI-agnostic).
/// smoothMax(a, b, eps) ~ max(a, b) with a C-infinity blend of width eps.
template <class T>
T smoothMax(const T& a, const T& b, double eps) {
  using std::sqrt;
  const T d = a - b;
  return 0.5 * (a + b + sqrt(d * d + eps * eps));
}

}  // namespace dynopt
