#include "engine/function/stationarity.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/core/error.hpp"

namespace dynopt {

std::vector<double> stationarityResidual(Nlp& nlp, const std::vector<double>& z,
                                         const std::vector<double>& lambda,
                                         const std::vector<double>& z_lower,
                                         const std::vector<double>& z_upper) {
  const size_t n = static_cast<size_t>(nlp.numVariables());
  const size_t m = static_cast<size_t>(nlp.numConstraints());
  if (z.size() != n || lambda.size() != m || z_lower.size() != n || z_upper.size() != n)
    throw InternalError("stationarity: the point does not match the NLP's sizes");
  std::vector<double> r(n, 0.0);
  nlp.gradient(z.data(), r.data());
  const SparsityPattern& jp = nlp.jacobianStructure();
  std::vector<double> jv(jp.size(), 0.0);
  nlp.jacobianValues(z.data(), jv.data());
  for (size_t k = 0; k < jp.size(); ++k)
    r[static_cast<size_t>(jp[k].second)] += lambda[static_cast<size_t>(jp[k].first)] * jv[k];
  for (size_t j = 0; j < n; ++j) r[j] += z_upper[j] - z_lower[j];
  return r;
}

StationarityReport stationarity(Nlp& nlp, const std::vector<double>& z,
                                const std::vector<double>& lambda,
                                const std::vector<double>& z_lower,
                                const std::vector<double>& z_upper, int top) {
  std::vector<double> r = stationarityResidual(nlp, z, lambda, z_lower, z_upper);
  const size_t n = z.size(), m = lambda.size();
  std::vector<double> zl(n), zu(n), gl(m), gu(m);
  nlp.bounds(zl.data(), zu.data(), gl.data(), gu.data());
  // a fixed variable (equal bounds) is a parameter to Ipopt, which returns no bound multipliers
  // for it: its residual says nothing, and it is left out
  for (size_t j = 0; j < n; ++j)
    if (zl[j] == zu[j]) r[j] = 0.0;
  StationarityReport rep;
  const size_t keep = static_cast<size_t>(std::max(top, 0));
  double sum2 = 0.0;
  std::vector<size_t> order(r.size());
  struct Group {
    double max_abs = 0.0, sum2 = 0.0;
    int count = 0;
  };
  std::map<std::string, Group> groups;
  for (size_t j = 0; j < r.size(); ++j) {
    order[j] = j;
    const double a = std::abs(r[j]);
    rep.max_abs = std::max(rep.max_abs, a);
    sum2 += r[j] * r[j];
    std::string name = nlp.variableName(static_cast<int>(j));
    name = name.substr(0, name.find_first_of("@#"));  // x@k (mesh point), u#nodek (node)
    Group& g = groups[name];
    g.max_abs = std::max(g.max_abs, a);
    g.sum2 += r[j] * r[j];
    ++g.count;
  }
  if (!r.empty()) rep.rms = std::sqrt(sum2 / static_cast<double>(r.size()));
  const size_t nv = std::min(keep, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(nv), order.end(),
                    [&](size_t a, size_t b) { return std::abs(r[a]) > std::abs(r[b]); });
  for (size_t k = 0; k < nv; ++k)
    rep.largest.push_back({nlp.variableName(static_cast<int>(order[k])), r[order[k]], 1,
                           sum2 > 0.0 ? r[order[k]] * r[order[k]] / sum2 : 0.0});
  for (const auto& [name, g] : groups)
    rep.groups.push_back({name, g.max_abs, g.count, sum2 > 0.0 ? g.sum2 / sum2 : 0.0});
  std::sort(rep.groups.begin(), rep.groups.end(),
            [](const StationarityEntry& a, const StationarityEntry& b) { return a.value > b.value; });
  if (rep.groups.size() > keep) rep.groups.resize(keep);

  const std::vector<double> out = distancesOutsideBounds(nlp, z.data());
  std::vector<StationarityEntry> viol;
  for (size_t i = 0; i < m; ++i)
    if (out[i] > 0.0) viol.push_back({nlp.constraintName(static_cast<int>(i)), out[i], 1, 0.0});
  for (size_t j = 0; j < n; ++j)
    if (out[m + j] > 0.0)
      viol.push_back({"bound " + nlp.variableName(static_cast<int>(j)), out[m + j], 1, 0.0});
  const size_t nk = std::min(keep, viol.size());
  std::partial_sort(viol.begin(), viol.begin() + static_cast<std::ptrdiff_t>(nk), viol.end(),
                    [](const StationarityEntry& a, const StationarityEntry& b) {
                      return a.value > b.value;
                    });
  viol.resize(nk);
  rep.violations = std::move(viol);
  return rep;
}

}  // namespace dynopt
