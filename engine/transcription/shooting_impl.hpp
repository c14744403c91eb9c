#pragma once
/// \file shooting_impl.hpp
/// Internal to the shooting transcription (shooting.cpp: construction and services,
/// shooting_evaluation.cpp: inputs and evaluation): the NLP behind `ShootingTranscription`. See
/// shooting.hpp for the mathematics.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/transcription/shooting.hpp"
#include "engine/transcription/variable_layout.hpp"

namespace dynopt {

namespace shooting_detail {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kTauEps = 1e-12;
inline constexpr double kIpoptInf = 1e20;

inline double ipoptBound(double v) {
  return std::isfinite(v) ? v : (v > 0 ? kIpoptInf : -kIpoptInf);
}

inline CvodesOptions cvodesOptions(const ShootingOptions& o) {
  CvodesOptions co;
  co.rtol = o.rtol;
  co.atol = o.atol;
  co.sensitivity_error_control = o.sensitivity_error_control;
  co.staggered = o.staggered_corrector;
  co.restart_at_nodes = o.restart_at_nodes;
  return co;
}

/// d(input)/dz per input of a point or endpoint function: (column, coefficient) lists.
using DerivList = std::vector<std::vector<std::pair<int, double>>>;

/// A point function with its own workspace and output / Jacobian scratch.
struct FnUse {
  PointFunctionPtr fn;
  std::unique_ptr<FunctionWorkspace> ws;
  std::vector<double> y, jac;
  std::vector<std::vector<std::pair<int, int>>> by_row;  // per output: (input, Jacobian slot)
  explicit FnUse(PointFunctionPtr f)
      : fn(std::move(f)), ws(fn->createWorkspace()), y(fn->numOutputs()),
        jac(fn->jacobianSparsity().size()) {
    by_row.resize(fn->numOutputs());
    const auto& sp = fn->jacobianSparsity();
    for (size_t s = 0; s < sp.size(); ++s)
      by_row[sp[s].first].emplace_back(sp[s].second, static_cast<int>(s));
  }
  void evaluate(const std::vector<double>& w) {
    fn->evalJacobian(ws.get(), w.data(), y.data(), jac.data());
  }
  /// Calls add(col, d y_r / d z_col) for output r, given the input derivatives dw.
  template <class Add>
  void rowDerivatives(int r, const DerivList& dw, Add&& add) const {
    for (const auto& [in, slot] : by_row[r])
      for (const auto& [col, coef] : dw[in]) add(col, jac[slot] * coef);
  }
};

}  // namespace shooting_detail

class ShootingTranscription::Impl final : public Nlp {
 public:
  using FnUse = shooting_detail::FnUse;
  using DerivList = shooting_detail::DerivList;

  Impl(const Problem& problem, const ShootingOptions& opt);

  // ---- Nlp --------------------------------------------------------------------------------
  int numVariables() const override { return static_cast<int>(var_.size()); }
  int numConstraints() const override { return static_cast<int>(rows_.size()); }
  void bounds(double* zl, double* zu, double* gl, double* gu) const override {
    for (int j = 0; j < numVariables(); ++j) {
      zl[j] = var_[j].lo;
      zu[j] = var_[j].hi;
    }
    for (int i = 0; i < numConstraints(); ++i) {
      gl[i] = rows_[i].lo;
      gu[i] = rows_[i].hi;
    }
  }
  void startPoint(double* z) const override {
    for (int j = 0; j < numVariables(); ++j) z[j] = var_[j].start;
  }
  double objective(const double* z) override {
    evaluate(z);
    return cache_.f;
  }
  void gradient(const double* z, double* grad) override {
    evaluate(z);
    std::copy(cache_.grad.begin(), cache_.grad.end(), grad);
  }
  void constraints(const double* z, double* g) override {
    evaluate(z);
    std::copy(cache_.g.begin(), cache_.g.end(), g);
  }
  const SparsityPattern& jacobianStructure() const override { return jac_structure_; }
  void jacobianValues(const double* z, double* values) override {
    evaluate(z);
    std::copy(cache_.jac.begin(), cache_.jac.end(), values);
  }
  bool hasHessian() const override { return false; }
  std::string variableName(int j) const override { return var_[j].name; }
  std::string constraintName(int i) const override { return rows_[i].name; }

  // ---- transcription services -------------------------------------------------------------
  Trajectory unpack(const double* z) const;
  void setGuess(const Trajectory& g);
  /// Overwrites the start values of the interior shooting-node states s with mask[s] by a
  /// forward simulation of the start controls, interval by interval, each interval from its own
  /// (already seeded) start node; values are clamped to the bounds. Stops at the first interval
  /// whose integration fails (the remaining nodes keep their values).
  void seedFromSimulation(std::vector<double>& z, const std::vector<bool>& mask) const;
  std::string layoutSummary() const;
  std::vector<std::pair<std::string, double>> costTerms(const double* z);
  double finalTime(const double* z) const {
    return vars_.tf >= 0 ? physical(z, vars_.tf) : prob_.time.final.lower;
  }
  /// Normalised times of the control nodes.
  const std::vector<double>& nodeTau() const { return vars_.controls.slotTau(); }

  Problem prob_;
  ShootingOptions opt_;
  std::vector<double> shoot_tau_;
  long evaluations_ = 0, failed_ = 0;
  std::string last_failure_;
  std::unique_ptr<CvodesIntegrator> integ_;
  /// integrators of worker threads 1..threads-1 (thread 0 uses integ_); each has its own CVODES
  /// memory and plant workspaces
  std::vector<std::unique_ptr<CvodesIntegrator>> workers_;

 private:
  static constexpr int kNodeVariable = -1;  // state is the shooting-node variable x_k
  static constexpr int kIntervalEnd = -2;   // state is Phi_k at the end of interval k
  struct Var {
    std::string name;
    double lo, hi, scale, offset, start;
  };
  struct Row {
    std::string name;
    double lo, hi;
    std::vector<int> cols;  // sorted
    int off = 0;            // first Jacobian slot
  };
  struct StateSource {
    int interval;
    int output;  // kNodeVariable, kIntervalEnd or an index into the interval's outputs
  };
  struct CheckPoint {
    double tau;
    StateSource src;
  };
  struct ThetaCol {
    int col;
    double coef;  // d theta_j / d z_col
  };
  struct CostRec {
    std::string name;
    double weight;
    CostKind kind;
    int quad = -1;  // quadrature index (Integral)
    std::unique_ptr<FnUse> fn;  // endpoint function (Endpoint)
    Normalisation norm;
    std::unique_ptr<FnUse> disp;
  };
  struct Cache {
    std::vector<double> z;
    bool valid = false, ok = false;
    double f = shooting_detail::kNaN;
    std::vector<double> grad, g, jac, terms;
  };

  int addVariable(const VariableSpec& s);
  double physical(const double* z, int j) const { return var_[j].scale * z[j] + var_[j].offset; }
  double scaledFromPhysical(int j, double v) const { return (v - var_[j].offset) / var_[j].scale; }
  void addRow(const std::string& name, double lo, double hi, const std::set<int>& cols);
  /// The control nodes at z for the integrator (free controls, with the tied controls' sources).
  void nodeControl(const double* z, PiecewiseLinearControl& u) const;
  /// Plant control j at tau (physical) from the variables at z.
  double controlValue(const double* z, int j, double tau) const;

  // Input values and derivatives. With `values` false only the structure is produced
  // (coefficients 1) and no integration result is read.
  void stateInput(const StateSource& src, int s, bool values, double& v,
                  std::vector<std::pair<int, double>>& d) const;
  void controlInput(double tau, int j, bool values, double& v,
                    std::vector<std::pair<int, double>>& d) const;
  void pointSite(const CheckPoint& c, bool values, std::vector<double>& w, DerivList& dw) const;
  void endpointSite(bool values, std::vector<double>& e, DerivList& de) const;

  void evaluate(const double* z);
  /// Integrates all intervals and fills the cache; sets cache_.ok. CVODES failures propagate.
  void compute();
  /// Marks the cached point as failed: NaN objective, constraints and derivatives.
  void markFailed(const std::string& why);
  void clearAccumulator();
  void add(int col, double v) {
    if (!mark_[col]) {
      mark_[col] = 1;
      touched_.push_back(col);
    }
    acc_[col] += v;
  }
  void flushRow(int row);

  // dimensions
  int nx_, nu_, np_, K_, M_;
  double t0_;
  // variables: states per shooting node k < K, control nodes, parameters, tf
  std::vector<Var> var_;
  VariableLayout vars_;
  std::vector<double> state_scale_;
  // per interval
  std::vector<std::vector<ThetaCol>> theta_;
  std::vector<std::vector<double>> out_tau_;
  std::vector<CheckPoint> checks_;  // path-constraint sites, then one per point constraint
  int num_path_sites_ = 0;
  // constraints
  std::vector<int> final_states_;
  std::vector<Row> rows_;
  SparsityPattern jac_structure_;
  std::vector<std::unique_ptr<FnUse>> path_fns_, point_fns_, endpoint_fns_;
  std::vector<CostRec> costs_;
  std::vector<PointFunctionPtr> integrands_;  // integral-cost integrands, one quadrature each
  // evaluation state
  Cache cache_;
  PiecewiseLinearControl ctrl_;
  std::vector<IntegrationResult> res_;
  std::vector<Eigen::VectorXd> X_;
  Eigen::VectorXd P_;
  double tf_ = 0.0;
  std::vector<double> acc_;
  std::vector<char> mark_;
  std::vector<int> touched_;
};

}  // namespace dynopt
