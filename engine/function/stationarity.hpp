#pragma once
/// \file stationarity.hpp
/// Where a primal-dual point fails the first-order optimality condition of an `Nlp`.
///
/// At a point (z, lambda, z_L, z_U) the residual of stationarity is, per solver variable j,
/// \f$r_j = \partial f/\partial z_j + \sum_i \lambda_i\,\partial g_i/\partial z_j
///        - z_{L,j} + z_{U,j}\f$
/// (Ipopt's sign convention: Lagrangian \f$f + \lambda^T g\f$, bound multipliers >= 0).
/// Ipopt's "dual infeasibility" is \f$\max_j |r_j|\f$ in its own scaled space (its gradient-
/// based scaling of the objective and of each constraint row multiplies r by the objective's
/// factor). This report gives the same residual in the NLP's variables, by variable and by
/// variable group (the name before '@' or '#': one state or control over the mesh or its
/// nodes), so that a user
/// can see which part of a problem holds the dual infeasibility up when a solve stalls. Fixed
/// variables (equal bounds) are left out of the report (r_j = 0): Ipopt treats them as
/// parameters and returns no bound multipliers for them.
#include <string>
#include <vector>

#include "engine/function/nlp.hpp"

namespace dynopt {

struct StationarityEntry {
  std::string name;  ///< variable name, or group name (the variable name before '@' or '#')
  double value = 0.0;  ///< residual r_j (variables); max |r_j| over the group (groups)
  int count = 1;       ///< variables in the group (1 for a variable)
  double share = 0.0;  ///< the group's part of sum r_j^2 (0..1)
};

struct StationarityReport {
  double max_abs = 0.0;  ///< max_j |r_j|
  double rms = 0.0;      ///< sqrt(mean r_j^2)
  std::vector<StationarityEntry> largest;  ///< the variables with the largest |r_j|, largest first
  std::vector<StationarityEntry> groups;   ///< groups by max |r_j|, largest first
  /// the constraints (and variable bounds, by variable name) furthest outside their bounds at
  /// the point, largest first: value = the distance outside (NLP units), count = 1
  std::vector<StationarityEntry> violations;
};

/// The stationarity residual of `nlp` at (z, lambda, z_lower, z_upper); `top` variables and
/// groups (and violated constraints) are kept. Throws InternalError when the sizes do not
/// match the NLP.
StationarityReport stationarity(Nlp& nlp, const std::vector<double>& z,
                                const std::vector<double>& lambda,
                                const std::vector<double>& z_lower,
                                const std::vector<double>& z_upper, int top = 8);

/// The residual vector r itself (solver variables), for tests and tools.
std::vector<double> stationarityResidual(Nlp& nlp, const std::vector<double>& z,
                                         const std::vector<double>& lambda,
                                         const std::vector<double>& z_lower,
                                         const std::vector<double>& z_upper);

}  // namespace dynopt
