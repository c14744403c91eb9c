#pragma once
/// \file fd_hessian.hpp
/// `FiniteDifferenceHessian`: gives a point function with an exact Jacobian a Hessian of
/// \f$\lambda^T g(w)\f$ by forward differences of its exact gradient \f$J(w)^T\lambda\f$.
///
/// Column i of \f$H = \nabla^2_w(\lambda^T g)\f$ is \f$(J(w + h_i e_i)^T\lambda -
/// J(w)^T\lambda) / h_i\f$ with \f$h_i = \epsilon\,\max(1, |w_i|)\f$. Columns are grouped
/// (Curtis, Powell & Reid 1974): inputs i and j may be perturbed together when no output row
/// depends on both, because then the rows of H that column i can touch (the inputs sharing an
/// output row with i) and those of column j never meet. One Jacobian evaluation per group plus
/// one at w gives the whole lower triangle, which is then symmetrised as (H_ij + H_ji)/2 where
/// both entries are computed. The structure (hessianSparsity) is every input pair that shares
/// an output row, a superset of the true second-derivative pattern.
///
/// Accuracy: forward differences of exact first derivatives, relative error about
/// \f$\sqrt{\epsilon_{mach}}\f$ times the third derivatives' scale; enough for Newton steps
/// (Ipopt's exact-Hessian mode), not for derivative tests of the Hessian itself.
#include <memory>
#include <utility>
#include <vector>

#include "engine/function/point_function.hpp"

namespace dynopt {

class FiniteDifferenceHessian final : public PointFunction {
 public:
  /// `inner` must have an exact Jacobian; `relative_step` is epsilon above (-).
  explicit FiniteDifferenceHessian(PointFunctionPtr inner, double relative_step = 1e-7);

  bool hasHessian() const override { return true; }
  std::unique_ptr<FunctionWorkspace> createWorkspace() const override;
  const PointFunction& inner() const { return *inner_; }
  /// Number of perturbation groups (Jacobian evaluations per Hessian, besides the base one).
  int numGroups() const { return static_cast<int>(groups_.size()); }

 private:
  void doEval(FunctionWorkspace* ws, const double* w, double* y) const override;
  void doEvalJacobian(FunctionWorkspace* ws, const double* w, double* y,
                      double* jac) const override;
  void doEvalHessian(FunctionWorkspace* ws, const double* w, const double* lambda,
                     double* hess) const override;

  PointFunctionPtr inner_;
  double eps_;
  std::vector<std::vector<int>> groups_;  ///< inputs perturbed together
  std::vector<int> group_of_;             ///< input -> group
  /// Per group: the (input i, row k) pairs of H's columns that its difference fills.
  std::vector<std::vector<std::pair<int, int>>> scatter_;
};

/// `fn` itself when it has a Hessian, else wrapped in FiniteDifferenceHessian.
PointFunctionPtr withHessian(PointFunctionPtr fn);

}  // namespace dynopt
