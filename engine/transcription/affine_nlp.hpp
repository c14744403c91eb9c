#pragma once
/// \file affine_nlp.hpp
/// `AffineNlp`: a generic sparse NLP assembled from point functions whose inputs are affine in
/// the NLP variables.
///
/// Every direct-collocation scheme fits one pattern: each grid point evaluates a few point
/// functions (dynamics, integrands, path constraints) at an input vector w_e that is an affine
/// image of the variables z (states and controls picked out, time t = t0 + tau (tf - t0),
/// control nodes interpolated, scaling folded in). Every scalar the NLP needs — a defect row, a
/// path-constraint row, a quadrature, an endpoint value — is an *aggregate*
/// \f[ Q(z) = c + a^T z + \sum_t \alpha_t(z)\, y_{e_t, i_t}(w_{e_t}(z)), \f]
/// with affine weights \f$\alpha_t\f$ (e.g. \f$-h/2\f$ with \f$h = (t_f - t_0)/N\f$). The
/// objective is \f$\sum_k w_k N_k / D_k\f$ over aggregates. From that description alone this class
/// computes values, the sparse Jacobian (structure fixed at build time, values scattered into
/// precomputed slots) and the exact sparse Hessian of the Lagrangian (per-point second
/// derivatives pulled back through the affine maps, plus the cross terms of the weights and of
/// the ratios). Each point function is evaluated once per new z.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/function/nlp.hpp"
#include "engine/function/point_function.hpp"

namespace dynopt {

/// c + sum_j a_j z_j over (scaled) NLP variables.
struct Affine {
  double c = 0.0;
  std::vector<std::pair<int, double>> a;
  static Affine constant(double v) { return {v, {}}; }
  Affine& operator*=(double s) {
    c *= s;
    for (auto& [j, v] : a) v *= s;
    return *this;
  }
  Affine& operator+=(const Affine& o) {
    c += o.c;
    a.insert(a.end(), o.a.begin(), o.a.end());
    return *this;
  }
  friend Affine operator*(double s, Affine x) { return x *= s; }
  friend Affine operator+(Affine x, const Affine& y) { return x += y; }
  bool isConstant() const { return a.empty(); }
};

class AffineNlp final : public Nlp {
 public:
  AffineNlp() = default;

  // ---- building --------------------------------------------------------------------------
  /// Adds a variable with physical value v = scale * z + offset; bounds and guess physical.
  int addVariable(const std::string& name, double lower, double upper, double guess,
                  double scale = 1.0, double offset = 0.0);
  /// The physical value of variable j as an affine expression of z.
  Affine var(int j) const;
  /// Adds an evaluation of fn at inputs w = inputs (one Affine per input); returns its id.
  int addEval(const PointFunctionPtr& fn, std::vector<Affine> inputs);
  /// Adds an aggregate (scalar) and returns its id; `scale` multiplies everything added to it.
  int addAggregate(double scale = 1.0);
  void addLinear(int agg, const Affine& lin);
  void addTerm(int agg, int eval, int output, const Affine& weight);
  /// Makes aggregate `agg` a constraint row lower <= Q <= upper (bounds are multiplied by the
  /// aggregate's scale).
  void addConstraintRow(int agg, const std::string& name, double lower, double upper);
  /// Adds w * N / D to the objective (den = -1: D = 1).
  void addObjective(const std::string& name, double weight, int num, int den = -1);
  /// Freezes the structure (Jacobian and Hessian sparsity). Must be called before solving.
  void finalize();

  // ---- queries ---------------------------------------------------------------------------
  int numVariables() const override { return static_cast<int>(var_lo_.size()); }
  int numConstraints() const override { return static_cast<int>(rows_.size()); }
  int numEvals() const { return static_cast<int>(evals_.size()); }
  void bounds(double* zl, double* zu, double* gl, double* gu) const override;
  void startPoint(double* z) const override;
  void setStartPoint(const std::vector<double>& z_scaled) { start_ = z_scaled; }
  /// Physical value of variable j at scaled point z.
  double physical(const double* z, int j) const { return var_scale_[j] * z[j] + var_offset_[j]; }
  double scaledFromPhysical(int j, double v) const {
    return (v - var_offset_[j]) / var_scale_[j];
  }
  double objective(const double* z) override;
  void gradient(const double* z, double* grad) override;
  void constraints(const double* z, double* g) override;
  const SparsityPattern& jacobianStructure() const override { return jac_structure_; }
  void jacobianValues(const double* z, double* values) override;
  bool hasHessian() const override { return has_hessian_; }
  const SparsityPattern& hessianStructure() const override { return hess_structure_; }
  void hessianValues(const double* z, double sigma, const double* lambda,
                     double* values) override;
  std::string variableName(int j) const override { return var_names_[j]; }
  std::string constraintName(int i) const override { return rows_[i].name; }

  /// Value of an aggregate at z (physical units, unscaled by the aggregate scale).
  double aggregateValue(const double* z, int agg);
  /// Value of each objective term w_k N_k / D_k at z, with its name.
  std::vector<std::pair<std::string, double>> objectiveTerms(const double* z);
  /// Outputs of evaluation e at z (after evaluating values).
  std::vector<double> evalOutputs(const double* z, int e);
  /// Seconds spent evaluating point functions and assembling (cumulative).
  double evaluationSeconds() const { return eval_seconds_; }

 private:
  struct AffRef {
    int begin = 0, end = 0;
    double c = 0.0;
  };
  struct Eval {
    int fn = 0;      // index into fns_
    int in_begin;    // first AffRef of its inputs in eval_inputs_
    int y_off = 0;   // offset of outputs in y_
    int j_off = 0;   // offset of Jacobian values in jv_
    int m_off = 0;   // offset of multipliers in mult_
    int h_off = 0;   // offset of Hessian values in hv_
  };
  struct Fn {
    PointFunctionPtr f;
    std::unique_ptr<FunctionWorkspace> ws;
    std::vector<std::vector<std::pair<int, int>>> rows;  // per output: (input, jac slot)
  };
  struct TermRec {
    int eval, out;
    AffRef w;
  };
  struct Agg {
    double scale = 1.0;
    std::vector<AffRef> lin;
    std::vector<TermRec> terms;
  };
  struct Row {
    int agg;
    std::string name;
    double lo, hi;
  };
  struct Obj {
    std::string name;
    double weight;
    int num, den;
    std::vector<int> num_cols, den_cols;  // non-zero gradient columns
  };

  AffRef store(const Affine& a);
  double affValue(const AffRef& r, const double* z) const {
    double v = r.c;
    for (int k = r.begin; k < r.end; ++k) v += aff_coef_[k] * z[aff_col_[k]];
    return v;
  }
  void setPoint(const double* z);
  void ensureValues();
  void ensureJacobians();
  double aggValue(int agg) const;
  /// Calls emit(col, value) for every gradient contribution of aggregate `agg` (scaled).
  template <class Emit>
  void aggGradient(int agg, Emit&& emit) const;
  /// Calls emit(row, col, value) for every Lagrangian Hessian contribution.
  template <class Emit>
  void hessianContributions(double sigma, const double* lambda, Emit&& emit);
  void aggGradientDense(int agg, std::vector<double>& g, const std::vector<int>& cols) const;

  // variables
  std::vector<std::string> var_names_;
  std::vector<double> var_lo_, var_hi_, var_scale_, var_offset_, start_;
  // affine pool
  std::vector<int> aff_col_;
  std::vector<double> aff_coef_;
  // functions and evaluations
  std::vector<Fn> fns_;
  std::unordered_map<const PointFunction*, int> fn_index_;
  std::vector<Eval> evals_;
  std::vector<AffRef> eval_inputs_;
  std::vector<Agg> aggs_;
  std::vector<Row> rows_;
  std::vector<Obj> objs_;
  bool finalized_ = false;
  bool has_hessian_ = true;
  // structures and slots
  SparsityPattern jac_structure_, hess_structure_;
  std::vector<int> jac_slot_, hess_slot_;
  // caches
  std::vector<double> z_, w_, y_, jv_, mult_, hv_;
  bool values_ok_ = false, jac_ok_ = false;
  std::vector<double> tmp_grad_num_, tmp_grad_den_;
  double eval_seconds_ = 0.0;
};

}  // namespace dynopt
