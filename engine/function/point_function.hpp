#pragma once
/// \file point_function.hpp
/// `PointFunction`: a smooth map y = g(w) from a small input vector w (the inputs of one grid
/// point, or of the two endpoints) to a small output vector y, with first and second derivatives.
///
/// This is the only interface through which the transcriptions see model code. Derivatives are
/// delivered in a declared sparsity: `jacobianSparsity()` lists the structurally non-zero
/// (output, input) pairs and `hessianSparsity()` the lower-triangular (row >= col) input pairs of
/// \f$\nabla^2_w (\lambda^T g)\f$ for any multipliers \f$\lambda\f$. Values are written in the
/// order of those lists. Dimensions: w in R^{numInputs()}, y in R^{numOutputs()}.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.hpp"

namespace dynopt {

using SparsityPattern = std::vector<std::pair<int, int>>;  ///< (row, col) pairs

/// Per-evaluation scratch owned by the caller (one per grid point or thread).
class FunctionWorkspace {
 public:
  virtual ~FunctionWorkspace() = default;
};

class PointFunction {
 public:
  virtual ~PointFunction() = default;

  int numInputs() const { return num_inputs_; }
  int numOutputs() const { return num_outputs_; }
  const std::string& name() const { return name_; }
  const SparsityPattern& jacobianSparsity() const { return jac_sparsity_; }
  const SparsityPattern& hessianSparsity() const { return hess_sparsity_; }
  /// True when evalHessian() is implemented (exact Hessian mode needs it).
  virtual bool hasHessian() const { return false; }

  virtual std::unique_ptr<FunctionWorkspace> createWorkspace() const { return nullptr; }

  /// y = g(w).
  void eval(FunctionWorkspace* ws, const double* w, double* y) const { doEval(ws, w, y); }
  /// y = g(w) and the Jacobian values in jacobianSparsity() order.
  void evalJacobian(FunctionWorkspace* ws, const double* w, double* y, double* jac) const {
    doEvalJacobian(ws, w, y, jac);
  }
  /// Lower triangle of the Hessian of lambda^T g(w), in hessianSparsity() order.
  void evalHessian(FunctionWorkspace* ws, const double* w, const double* lambda,
                   double* hess) const {
    if (!hasHessian()) throw InternalError("PointFunction '" + name_ + "' has no Hessian");
    doEvalHessian(ws, w, lambda, hess);
  }

 protected:
  PointFunction(std::string name, int num_inputs, int num_outputs)
      : name_(std::move(name)), num_inputs_(num_inputs), num_outputs_(num_outputs) {}
  /// Dense patterns; subclasses may narrow them (must stay a superset of the true non-zeros).
  void setDenseSparsity();
  void setJacobianSparsity(SparsityPattern p) { jac_sparsity_ = std::move(p); }
  void setHessianSparsity(SparsityPattern p) { hess_sparsity_ = std::move(p); }

  virtual void doEval(FunctionWorkspace* ws, const double* w, double* y) const = 0;
  virtual void doEvalJacobian(FunctionWorkspace* ws, const double* w, double* y,
                              double* jac) const = 0;
  virtual void doEvalHessian(FunctionWorkspace* ws, const double* w, const double* lambda,
                             double* hess) const {}

 private:
  std::string name_;
  int num_inputs_ = 0;
  int num_outputs_ = 0;
  SparsityPattern jac_sparsity_;
  SparsityPattern hess_sparsity_;
};

using PointFunctionPtr = std::shared_ptr<const PointFunction>;

}  // namespace dynopt
