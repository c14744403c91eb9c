/// \file path_surrogate.cpp
/// PathSurrogate construction, the canonical term order, and the only instantiation of the
/// evaluation templates.
// GCC 12 at -O3 (this file is one of the plant kernels built with -O3) reports a bogus
// -Wstringop-overread from inside std::map<std::vector<std::uint8_t>, int>'s key comparisons in
// PathSurrogate::init(); the warning is silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif
#include <algorithm>
#include <cmath>
#include <map>

#include "bodies/paths/path_surrogate_impl.hpp"
#include "engine/core/names.hpp"

namespace dynopt::bodies {

int numPolynomialTerms(int n, int d) {
  // C(n + d, n) computed incrementally (exact in double for the sizes used here)
  double c = 1.0;
  for (int k = 1; k <= n; ++k) c = c * (d + k) / k;
  return static_cast<int>(std::lround(c));
}

namespace {
/// Exponent vectors of n variables with sum <= r in the nested order (variable i's exponent
/// ascending, the variables after it varying faster), appended to out.
void nestedOrder(int n, int r, int i, std::vector<std::uint8_t>& cur,
                 std::vector<std::uint8_t>& out) {
  for (int k = 0; k <= r; ++k) {
    cur[i] = static_cast<std::uint8_t>(k);
    if (i == n - 1) out.insert(out.end(), cur.begin(), cur.end());
    else nestedOrder(n, r - k, i + 1, cur, out);
  }
}

/// Chebyshev values T_k(x) and their first and second x-derivatives, per variable.
struct ChebyshevTables {
  double v[PathSurrogate::kMaxSpanned][PathSurrogate::kMaxDegree + 1];
  double d1[PathSurrogate::kMaxSpanned][PathSurrogate::kMaxDegree + 1];
  double d2[PathSurrogate::kMaxSpanned][PathSurrogate::kMaxDegree + 1];
};

/// The inner sum over variables I..N-1 and its x-derivatives (entries I.. only; Hessian upper
/// triangle).
template <int N>
struct NestedSum {
  double v;
  double g[N];
  double h[N][N];
};

/// Sums the terms below one exponent prefix: variables I..N-1, remaining degree r, coefficients
/// read from c onwards (advanced past them). Compile-time levels, so that the recursion unrolls
/// into N nested loops.
template <int N, int I, bool kHess>
void nestedSum(const ChebyshevTables& t, int r, const double*& c, NestedSum<N>& out) {
  const double* tv = t.v[I];
  const double* t1 = t.d1[I];
  const double* t2 = t.d2[I];
  if constexpr (I == N - 1) {
    double v = 0.0, g = 0.0, h = 0.0;
    for (int k = 0; k <= r; ++k) {
      v += c[k] * tv[k];
      g += c[k] * t1[k];
      if constexpr (kHess) h += c[k] * t2[k];
    }
    c += r + 1;
    out.v = v;
    out.g[I] = g;
    if constexpr (kHess) out.h[I][I] = h;
  } else {
    out.v = 0.0;
    for (int j = I; j < N; ++j) {
      out.g[j] = 0.0;
      if constexpr (kHess)
        for (int l = j; l < N; ++l) out.h[j][l] = 0.0;
    }
    NestedSum<N> in;
    for (int k = 0; k <= r; ++k) {
      nestedSum<N, I + 1, kHess>(t, r - k, c, in);
      const double a = tv[k], b = t1[k];
      out.v += a * in.v;
      out.g[I] += b * in.v;
      if constexpr (kHess) out.h[I][I] += t2[k] * in.v;
      for (int j = I + 1; j < N; ++j) {
        out.g[j] += a * in.g[j];
        if constexpr (kHess) {
          out.h[I][j] += b * in.g[j];
          for (int l = j; l < N; ++l) out.h[j][l] += a * in.h[j][l];
        }
      }
    }
  }
}

/// Value, x-gradient and (kHess) x-Hessian of the whole polynomial in N variables.
template <int N, bool kHess>
void nestedEval(const ChebyshevTables& t, int d, const double* c, double& v, double* g,
                double* h) {
  NestedSum<N> s;
  nestedSum<N, 0, kHess>(t, d, c, s);
  v = s.v;
  for (int i = 0; i < N; ++i) g[i] = s.g[i];
  if constexpr (kHess)
    for (int i = 0; i < N; ++i)
      for (int j = i; j < N; ++j) h[i * N + j] = h[j * N + i] = s.h[i][j];
}

template <bool kHess>
void nestedEval(int n, const ChebyshevTables& t, int d, const double* c, double& v, double* g,
                double* h) {
  static_assert(PathSurrogate::kMaxSpanned == 6, "one case per number of variables");
  switch (n) {
    case 1: return nestedEval<1, kHess>(t, d, c, v, g, h);
    case 2: return nestedEval<2, kHess>(t, d, c, v, g, h);
    case 3: return nestedEval<3, kHess>(t, d, c, v, g, h);
    case 4: return nestedEval<4, kHess>(t, d, c, v, g, h);
    case 5: return nestedEval<5, kHess>(t, d, c, v, g, h);
    default: return nestedEval<6, kHess>(t, d, c, v, g, h);
  }
}

/// All exponent vectors of n variables with sum exactly s, first variable descending.
void withSum(int n, int s, int i, std::vector<std::uint8_t>& cur, std::vector<std::uint8_t>& out) {
  if (i == n - 1) {
    cur[i] = static_cast<std::uint8_t>(s);
    out.insert(out.end(), cur.begin(), cur.end());
    return;
  }
  for (int k = s; k >= 0; --k) {
    cur[i] = static_cast<std::uint8_t>(k);
    withSum(n, s - k, i + 1, cur, out);
  }
}
}  // namespace

std::vector<std::uint8_t> polynomialExponents(int n, int d) {
  std::vector<std::uint8_t> out;
  if (n == 0) return out;
  std::vector<std::uint8_t> cur(n, 0);
  for (int s = 0; s <= d; ++s) withSum(n, s, 0, cur, out);
  return out;
}

PathSurrogate::PathSurrogate(const PathSurrogateSpec& spec, const SkeletonModel& model)
    : spec_(spec) {
  const std::vector<std::string> names = model.coordinateNames();
  for (const std::string& c : spec.coordinates) {
    const int j = indexOf(names, c);
    if (j < 0)
      throw InputError("path surrogate of '" + spec.muscle + "': unknown coordinate '" + c +
                       "'" + didYouMean(c, names));
    coordinates_.push_back(j);
  }
  init();
}

PathSurrogate::PathSurrogate(const PathSurrogateSpec& spec, std::vector<int> coordinate_indices)
    : spec_(spec), coordinates_(std::move(coordinate_indices)) {
  init();
}

void PathSurrogate::init() {
  const std::string where = "path surrogate of '" + spec_.muscle + "'";
  const int ns = static_cast<int>(coordinates_.size());
  if (ns != static_cast<int>(spec_.coordinates.size()) && !spec_.coordinates.empty())
    throw InputError(where + ": coordinate count mismatch");
  if (ns > kMaxSpanned)
    throw InputError(where + ": spans " + std::to_string(ns) + " coordinates, at most " +
                     std::to_string(kMaxSpanned) + " are supported");
  if (spec_.degree < 0 || spec_.degree > kMaxDegree)
    throw InputError(where + ": degree must be in [0, " + std::to_string(kMaxDegree) + "]");
  if (static_cast<int>(spec_.center.size()) != ns ||
      static_cast<int>(spec_.half_width.size()) != ns)
    throw InputError(where + ": center and half_width need one value per coordinate");
  for (double h : spec_.half_width)
    if (!(h > 0.0) || !std::isfinite(h)) throw InputError(where + ": half_width must be > 0");
  num_terms_ = numPolynomialTerms(ns, spec_.degree);
  if (static_cast<int>(spec_.coefficients.size()) != num_terms_)
    throw InputError(where + ": expected " + std::to_string(num_terms_) +
                     " coefficients for " + std::to_string(ns) + " coordinates and degree " +
                     std::to_string(spec_.degree) + ", got " +
                     std::to_string(spec_.coefficients.size()));
  exponents_ = polynomialExponents(ns, spec_.degree);
  // the same coefficients in the nested evaluation order
  nested_coefficients_ = spec_.coefficients;
  if (ns > 0) {
    std::map<std::vector<std::uint8_t>, int> canonical;
    for (int t = 0; t < num_terms_; ++t)
      canonical[std::vector<std::uint8_t>(exponents_.begin() + t * ns,
                                          exponents_.begin() + (t + 1) * ns)] = t;
    std::vector<std::uint8_t> cur(ns, 0), nested;
    nestedOrder(ns, spec_.degree, 0, cur, nested);
    for (int t = 0; t < num_terms_; ++t)
      nested_coefficients_[t] = spec_.coefficients[canonical.at(std::vector<std::uint8_t>(
          nested.begin() + t * ns, nested.begin() + (t + 1) * ns))];
  }
}

namespace {
/// Chebyshev values and x-derivatives (second derivatives if `hess`) of n variables up to
/// degree d.
void chebyshevTables(const double* q_s, const double* center, const double* half_width, int ns,
                     int d, bool hess, ChebyshevTables& t) {
  for (int i = 0; i < ns; ++i) {
    const double x = (q_s[i] - center[i]) / half_width[i];
    double* v = t.v[i];
    double* d1 = t.d1[i];
    double* d2 = t.d2[i];
    v[0] = 1.0;
    d1[0] = 0.0;
    d2[0] = 0.0;
    if (d >= 1) {
      v[1] = x;
      d1[1] = 1.0;
      d2[1] = 0.0;
    }
    // recurrences carried in registers (T_{k+1} = 2x T_k - T_{k-1}, differentiated)
    const double x2 = 2.0 * x;
    double t0 = 1.0, t1 = x, e0 = 0.0, e1 = 1.0, f0 = 0.0, f1 = 0.0;
    for (int k = 1; k < d; ++k) {
      const double t2 = x2 * t1 - t0;
      const double e2 = 2.0 * t1 + x2 * e1 - e0;
      v[k + 1] = t2;
      d1[k + 1] = e2;
      if (hess) {
        const double f2 = 4.0 * e1 + x2 * f1 - f0;
        d2[k + 1] = f2;
        f0 = f1;
        f1 = f2;
      }
      t0 = t1;
      t1 = t2;
      e0 = e1;
      e1 = e2;
    }
  }
}
}  // namespace

void PathSurrogate::lengthDerivatives(const double* q_s, double& length, double* grad,
                                      double* hess) const {
  const int ns = numSpanned();
  const int d = spec_.degree;
  if (ns == 0) {
    length = nested_coefficients_.empty() ? 0.0 : nested_coefficients_[0];
    return;
  }
  ChebyshevTables t;
  chebyshevTables(q_s, spec_.center.data(), spec_.half_width.data(), ns, d, hess != nullptr, t);
  double v, g[kMaxSpanned], h[kMaxSpanned * kMaxSpanned];
  if (hess) nestedEval<true>(ns, t, d, nested_coefficients_.data(), v, g, h);
  else nestedEval<false>(ns, t, d, nested_coefficients_.data(), v, g, h);
  length = v;
  if (!grad) return;
  for (int i = 0; i < ns; ++i) grad[i] = g[i] / spec_.half_width[i];  // d/dq = d/dx / h
  if (hess)
    for (int i = 0; i < ns; ++i)
      for (int j = 0; j < ns; ++j)
        hess[i * ns + j] = h[i * ns + j] / (spec_.half_width[i] * spec_.half_width[j]);
}

bool PathSurrogate::sameBox(const PathSurrogate& o) const {
  return coordinates_ == o.coordinates_ && spec_.center == o.spec_.center &&
         spec_.half_width == o.spec_.half_width;
}

void PathSurrogate::lengthDerivativesShared(const PathSurrogate* const* s, int n,
                                            const double* q_s, double* length, double* grad) {
  if (n == 0) return;
  const PathSurrogate& s0 = *s[0];
  const int ns = s0.numSpanned();
  int d = 0;
  for (int k = 0; k < n; ++k) {
    DYNOPT_ASSERT(s[k]->sameBox(s0), "lengthDerivativesShared: surrogates of different boxes");
    d = std::max(d, s[k]->spec_.degree);
  }
  if (ns == 0) {
    for (int k = 0; k < n; ++k) s[k]->lengthDerivatives(q_s, length[k], nullptr, nullptr);
    return;
  }
  // the tables up to the largest degree hold every smaller degree's tables as a prefix
  // (the same recurrence), so each surrogate sees exactly its own values
  ChebyshevTables t;
  chebyshevTables(q_s, s0.spec_.center.data(), s0.spec_.half_width.data(), ns, d, false, t);
  for (int k = 0; k < n; ++k) {
    double g[kMaxSpanned], h[kMaxSpanned * kMaxSpanned];
    nestedEval<false>(ns, t, s[k]->spec_.degree, s[k]->nested_coefficients_.data(), length[k],
                      g, h);
    for (int i = 0; i < ns; ++i) grad[k * ns + i] = g[i] / s0.spec_.half_width[i];
  }
}

DYNOPT_PATH_SURROGATE_INSTANTIATE(, double)
DYNOPT_PATH_SURROGATE_INSTANTIATE(, Dual)
DYNOPT_PATH_SURROGATE_INSTANTIATE(, Dual2)

}  // namespace dynopt::bodies
