#pragma once
/// \file path_surrogate.hpp
/// Smooth polynomial surrogate of a muscle path length for optimisation, templated on the
/// scalar (double, Dual, Dual2; explicit instantiation in path_surrogate.cpp).
///
/// With the spanned coordinates \f$q_s\f$ (size \f$n_s\f$, rad or m) mapped to
/// \f$x_i = (q_{s,i} - c_i)/h_i \in [-1, 1]\f$ over the fitting box (centre c, half-width h),
/// \f[ L(q_s) = \sum_{|\alpha| \le d} a_\alpha \prod_{i=1}^{n_s} T_{\alpha_i}(x_i), \f]
/// a total-degree-d polynomial in a tensor Chebyshev basis (\f$T_k\f$ Chebyshev polynomials of
/// the first kind; coefficients \f$a_\alpha\f$ in m). The lengthening speed and the moment arms
/// are the exact derivatives of the same polynomial,
/// \f$\dot L = \nabla L \cdot \dot q_s\f$ (m/s) and \f$r_i = -\partial L/\partial q_{s,i}\f$ (m per
/// rad, or dimensionless for translational coordinates), so they are exactly consistent with L
/// (Pandy-style polynomial path fits; cf. Menegaldo et al. 2004, Sobinov et al. 2020).
///
/// Terms are ordered by total degree, then lexicographically with the first variable's
/// exponent descending (polynomialExponents), so the terms of degree <= d' < d form a prefix.
/// Evaluation in double uses a second, nested order instead (first variable's exponent
/// outermost, ascending; coefficients permuted once at construction):
/// \f$L = \sum_{\alpha_1} T_{\alpha_1}(x_1) \sum_{\alpha_2} T_{\alpha_2}(x_2) \cdots\f$, so each
/// coefficient costs one multiply-add per output (value, gradient and Hessian entries of the
/// innermost variable) and the outer products are shared by all terms below them. Dual
/// evaluation applies the chain rule to that double result (L, gradient, Hessian); Dual2 uses
/// the term-by-term product form.
/// Outside the box the polynomial extrapolates (and quickly loses accuracy): keep the
/// optimiser's bounds inside the fitted ranges.
#include <cstdint>
#include <string>
#include <vector>

#include "bodies/skeleton/skeleton_model.hpp"
#include "engine/core/scalar.hpp"

namespace dynopt::bodies {

/// Plain-data form of a fitted surrogate (stored in the model YAML as a cache).
struct PathSurrogateSpec {
  std::string muscle;                    ///< muscle name
  std::vector<std::string> coordinates;  ///< spanned coordinates, in variable order
  std::vector<double> center;            ///< c, rad or m, one per coordinate
  std::vector<double> half_width;        ///< h > 0, rad or m, one per coordinate
  int degree = 0;                        ///< total degree d
  std::vector<double> coefficients;      ///< a_alpha, m, numPolynomialTerms(n_s, d) values
  std::string geometry_hash;             ///< hash of the geometry and fit settings it was fitted to
  double max_error = 0.0;         ///< m, max |L_surrogate - L_exact| on the test sample (outside
                                  ///< the conditional-point blend bands, see path_fitting.hpp)
  double rms_error = 0.0;         ///< m, RMS error on the test sample (outside the bands)
  double switch_max_error = 0.0;  ///< m, max error inside the blend bands (0: no switches)
  int test_samples = 0;                  ///< size of the independent test sample
};

/// Number of monomials of total degree <= d in n variables, C(n + d, n).
int numPolynomialTerms(int n, int d);
/// Exponents of the terms in canonical order, row-major (numPolynomialTerms(n, d) x n).
std::vector<std::uint8_t> polynomialExponents(int n, int d);

class PathSurrogate {
 public:
  static constexpr int kMaxSpanned = 6;
  static constexpr int kMaxDegree = 16;

  PathSurrogate() = default;
  /// Resolves the coordinate names against `model`. \throws InputError on unknown names, size
  /// mismatches, non-positive half-widths or n_s / degree above the limits.
  PathSurrogate(const PathSurrogateSpec& spec, const SkeletonModel& model);
  /// Same with the global coordinate indices given directly.
  PathSurrogate(const PathSurrogateSpec& spec, std::vector<int> coordinate_indices);

  const PathSurrogateSpec& spec() const { return spec_; }
  int numSpanned() const { return static_cast<int>(coordinates_.size()); }
  /// Global coordinate index of each spanned variable.
  const std::vector<int>& coordinates() const { return coordinates_; }

  /// Core evaluation. q_s (and qd_s) hold n_s values; outputs may be null when not wanted:
  /// `length` L (m), `speed` dL/dt (m/s, needs qd_s), `moment_arms` r (n_s values).
  template <class T>
  void calc(const T* q_s, const T* qd_s, T* length, T* speed, T* moment_arms) const;

  /// L (m), its gradient dL/dq_s (n_s values) and, if `hess` is not null, its Hessian
  /// d2L/dq_s2 (n_s x n_s, row-major), in double by the nested scheme. `grad` may be null when
  /// `hess` is too.
  void lengthDerivatives(const double* q_s, double& length, double* grad, double* hess) const;

  /// Whether `other` spans the same coordinates over the same fitting box (centre and
  /// half-width): then lengthDerivativesShared can evaluate both from one set of tables.
  bool sameBox(const PathSurrogate& other) const;
  /// lengthDerivatives (no Hessian) of n surrogates with the same box (sameBox), at the same
  /// q_s: length[k] and grad[k * n_s ...]. The Chebyshev tables are built once, up to the
  /// largest degree; results equal the individual evaluations bit for bit.
  static void lengthDerivativesShared(const PathSurrogate* const* surrogates, int n,
                                      const double* q_s, double* length, double* grad);

  /// L(q_s), m.
  template <class T>
  T length(const VectorX<T>& q_s) const;
  /// dL/dt = grad L . qd_s, m/s.
  template <class T>
  T lengtheningSpeed(const VectorX<T>& q_s, const VectorX<T>& qd_s) const;
  /// r = -dL/dq_s (resized to n_s).
  template <class T>
  void momentArms(const VectorX<T>& q_s, VectorX<T>& r) const;

  /// Gathers the spanned coordinates from a full coordinate vector (size nq).
  Eigen::VectorXd gather(const Eigen::VectorXd& q) const;

 private:
  void init();
  /// Term-by-term evaluation with prefix/suffix products (any scalar; used for Dual2).
  template <class T>
  void calcTerms(const T* q_s, const T* qd_s, T* length, T* speed, T* moment_arms) const;
  PathSurrogateSpec spec_;
  std::vector<int> coordinates_;
  std::vector<std::uint8_t> exponents_;
  std::vector<double> nested_coefficients_;  ///< a_alpha in the nested order (see file doc)
  int num_terms_ = 0;
};

#define DYNOPT_PATH_SURROGATE_INSTANTIATE(PREFIX, T)                                          \
  PREFIX template void PathSurrogate::calc<T>(const T*, const T*, T*, T*, T*) const;          \
  PREFIX template T PathSurrogate::length<T>(const VectorX<T>&) const;                        \
  PREFIX template T PathSurrogate::lengtheningSpeed<T>(const VectorX<T>&, const VectorX<T>&)  \
      const;                                                                                  \
  PREFIX template void PathSurrogate::momentArms<T>(const VectorX<T>&, VectorX<T>&) const;

DYNOPT_PATH_SURROGATE_INSTANTIATE(extern, double)
DYNOPT_PATH_SURROGATE_INSTANTIATE(extern, Dual)
DYNOPT_PATH_SURROGATE_INSTANTIATE(extern, Dual2)

}  // namespace dynopt::bodies
