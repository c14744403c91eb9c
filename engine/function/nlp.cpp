#include "engine/function/nlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynopt {

const SparsityPattern& Nlp::hessianStructure() const {
  static const SparsityPattern empty;
  return empty;
}

void Nlp::hessianValues(const double*, double, const double*, double*) {
  throw InternalError("this NLP has no exact Hessian; use hessian: limited_memory");
}

std::vector<double> distancesOutsideBounds(Nlp& nlp, const double* z) {
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> zl(n), zu(n), gl(m), gu(m), g(m);
  nlp.bounds(zl.data(), zu.data(), gl.data(), gu.data());
  nlp.constraints(z, g.data());
  std::vector<double> d(static_cast<size_t>(m + n));
  for (int i = 0; i < m; ++i)
    d[i] = std::isfinite(g[i]) ? std::max({gl[i] - g[i], g[i] - gu[i], 0.0})
                               : std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) d[m + j] = std::max({zl[j] - z[j], z[j] - zu[j], 0.0});
  return d;
}

}  // namespace dynopt
