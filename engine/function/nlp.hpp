#pragma once
/// \file nlp.hpp
/// `Nlp`: the finite-dimensional problem handed to a solver,
/// \f$\min_z f(z)\ \text{s.t.}\ g_L \le g(z) \le g_U,\ z_L \le z \le z_U\f$, with sparse Jacobian
/// and (optionally) the sparse lower triangle of the Hessian of the Lagrangian
/// \f$\sigma f + \lambda^T g\f$. Variables here are the solver's (scaled) variables.
#include <string>
#include <vector>

#include "engine/function/point_function.hpp"

namespace dynopt {

class Nlp {
 public:
  virtual ~Nlp() = default;
  virtual int numVariables() const = 0;
  virtual int numConstraints() const = 0;
  virtual void bounds(double* zl, double* zu, double* gl, double* gu) const = 0;
  virtual void startPoint(double* z) const = 0;
  virtual double objective(const double* z) = 0;
  virtual void gradient(const double* z, double* grad) = 0;
  virtual void constraints(const double* z, double* g) = 0;
  /// (row, col) of every structurally non-zero Jacobian entry; fixed for the NLP's lifetime.
  virtual const SparsityPattern& jacobianStructure() const = 0;
  virtual void jacobianValues(const double* z, double* values) = 0;
  virtual bool hasHessian() const { return false; }
  /// Lower triangle (row >= col) of the Lagrangian Hessian.
  virtual const SparsityPattern& hessianStructure() const;
  virtual void hessianValues(const double* z, double sigma, const double* lambda,
                             double* values);
  virtual std::string variableName(int j) const { return "z[" + std::to_string(j) + "]"; }
  virtual std::string constraintName(int i) const { return "g[" + std::to_string(i) + "]"; }
};

/// How far each constraint g_i(z) and then each variable z_j lies outside its bounds (m + n
/// entries, 0 inside; +inf for a constraint that is not finite). maxViolation and the
/// stationarity report's violations are read off this.
std::vector<double> distancesOutsideBounds(Nlp& nlp, const double* z);

}  // namespace dynopt
