#pragma once
/// \file collocation.hpp
/// Direct collocation of a `Problem` on a uniform mesh of N intervals.
///
///  - Trapezoidal: \f$x_{k+1} - x_k - \tfrac{h}{2}(f_k + f_{k+1}) = 0\f$, trapezoidal quadrature
///    of integral costs (second order).
///  - Hermite–Simpson, separated form (Hargraves & Paris 1987; as in Moco): midpoint states and
///    controls are variables, with the Hermite interpolation
///    \f$x_m - \tfrac12(x_k + x_{k+1}) - \tfrac{h}{8}(f_k - f_{k+1}) = 0\f$ and the Simpson defect
///    \f$x_{k+1} - x_k - \tfrac{h}{6}(f_k + 4 f_m + f_{k+1}) = 0\f$; Simpson quadrature (fourth
///    order).
/// \f$h = (t_f - t_0)/N\f$; with a free final time h is affine in the tf variable.
/// Controls are either values at every collocation point, or piecewise-linear *control nodes*
/// shared by all points (the seed paper's parameterisation; first-order hold), or nodes for
/// all but the `mesh_controls`, which keep their point values; tied controls are eliminated.
/// All are a `ControlLayout` (control_layout.hpp).
/// Path constraints are imposed at mesh points. Variables are scaled from their bounds.
#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/enum_names.hpp"
#include "engine/io/trajectory.hpp"
#include "engine/ocp/problem.hpp"
#include "engine/transcription/affine_nlp.hpp"
#include "engine/transcription/transcription.hpp"
#include "engine/transcription/variable_layout.hpp"

namespace dynopt {

enum class CollocationScheme { Trapezoidal, HermiteSimpson };
enum class ControlMode { MeshPoints, Nodes };
template <>
struct EnumNames<ControlMode> {
  static constexpr std::array<std::pair<ControlMode, std::string_view>, 2> names{
      {{ControlMode::MeshPoints, "mesh"}, {ControlMode::Nodes, "nodes"}}};
};

/// The options of a collocation, and the keys of `transcription: { type: trapezoidal |
/// hermite_simpson, ... }` in a task file (`visit`, engine/config/config_io.hpp). The scheme
/// is the registered type, not a key; `interpolate_control_midpoints` is Hermite-Simpson's.
struct CollocationOptions {
  CollocationScheme scheme = CollocationScheme::HermiteSimpson;
  int intervals = 50;                             ///< N, mesh intervals
  ControlMode controls = ControlMode::MeshPoints;
  int control_nodes = 16;                         ///< for ControlMode::Nodes (>= 2)
  bool interpolate_control_midpoints = false;     ///< HS: u_m = (u_k + u_{k+1}) / 2 as constraints
  /// With ControlMode::Nodes: globs of the controls that keep a value at every collocation
  /// point instead (e.g. "qdd/*", the accelerations of an implicit multibody plant).
  std::vector<std::string> mesh_controls;

  template <class V>
  void visit(V& v) {
    v("intervals", intervals, "-", "mesh intervals N (uniform mesh)", {.min = 1, .max = 1e6});
    v("controls", controls, "-",
      "controls as values at every collocation point (mesh) or piecewise-linear nodes");
    v("control_nodes", control_nodes, "-", "control nodes per control (controls: nodes)",
      {.min = 2, .max = 1e6});
    v("mesh_controls", mesh_controls, "-",
      "with controls: nodes, globs of the controls that keep a value at every collocation point "
      "instead (e.g. [\"qdd/*\"]: implicit accelerations on the mesh, excitations on the nodes)");
    if (scheme == CollocationScheme::HermiteSimpson)
      v("interpolate_control_midpoints", interpolate_control_midpoints, "-",
        "constrain midpoint controls to u_m = (u_k + u_k+1) / 2");
  }
  bool operator==(const CollocationOptions&) const = default;
};

/// Which plant controls have a value at every collocation point: all with ControlMode::
/// MeshPoints, those matching `mesh_controls` with ControlMode::Nodes.
std::vector<bool> controlsOnPoints(const Problem& problem, const CollocationOptions& opt);

class DirectCollocation final : public Transcription {
 public:
  DirectCollocation(const Problem& problem, const CollocationOptions& opt);

  AffineNlp& nlp() override { return *nlp_; }
  AffineNlp& affineNlp() { return *nlp_; }
  const Problem& problem() const { return problem_; }
  const CollocationOptions& options() const { return opt_; }
  /// Which NLP variables hold the final time, states, controls and parameters.
  const VariableLayout& layout() const { return vars_; }

  /// Grid of collocation points (mesh points and, for Hermite-Simpson, midpoints), as
  /// normalised times tau in [0, 1].
  const std::vector<double>& pointTau() const { return tau_; }
  /// States, controls and parameters at every collocation point.
  Trajectory unpack(const double* z) const override;
  /// Sets the start point from a trajectory (linear interpolation onto the grid, clamped to
  /// bounds); missing names keep their default guess.
  void setGuess(const Trajectory& guess) override;
  /// Number of NLP variables / constraints (for `dynopt check`).
  std::string layoutSummary() const override;
  double finalTime(const double* z) const override;
  /// Largest violation of constraint rows and variable bounds (in the NLP's scaled units:
  /// defects are divided by their state's scale).
  double maxViolation(const double* z) override { return dynopt::maxViolation(*nlp_, z); }
  std::vector<std::pair<std::string, double>> costTerms(const double* z) override {
    return nlp_->objectiveTerms(z);
  }

 private:
  double tf(const double* z) const;
  Affine timeAt(double tau) const;
  Affine stepH() const;
  std::vector<Affine> pointInputs(int point) const;
  Affine controlExpr(int point, int j) const;

  Problem problem_;
  CollocationOptions opt_;
  std::unique_ptr<AffineNlp> nlp_;
  std::vector<double> tau_;       // per collocation point
  VariableLayout vars_;           // states per collocation point, controls, parameters, tf
  std::vector<int> mesh_point_;  // point index of mesh point k
  int mid_stride_ = 1;           // 2 for HS (points interleave mesh and midpoints)
};

}  // namespace dynopt
