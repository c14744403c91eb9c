/// \file path_surrogate.cpp
/// PathSurrogate construction, the canonical term order, and the only instantiation of the
/// evaluation templates.
#include <cmath>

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
}

Eigen::VectorXd PathSurrogate::gather(const Eigen::VectorXd& q) const {
  Eigen::VectorXd s(numSpanned());
  for (int i = 0; i < numSpanned(); ++i) s(i) = q(coordinates_[i]);
  return s;
}

DYNOPT_PATH_SURROGATE_INSTANTIATE(, double)
DYNOPT_PATH_SURROGATE_INSTANTIATE(, Dual)
DYNOPT_PATH_SURROGATE_INSTANTIATE(, Dual2)

}  // namespace dynopt::bodies
