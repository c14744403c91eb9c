#pragma once
/// \file plant.hpp
/// `Plant`: the dynamical system being optimised, \f$\dot x = f(t, x, u, p)\f$.
///
/// Symbols: nx states, nu controls, np static parameters. Every point function of a plant takes
/// the *point input* w = [t, x (nx), u (nu), p (np)] (size 1 + nx + nu + np, see `PointLayout`).
/// The engine knows nothing about what the states mean (joints, muscles, jaws are the plants'
/// business); it sees named variables with bounds and scales, the dynamics and named outputs.
#include <memory>
#include <string>
#include <vector>

#include "engine/core/variable_info.hpp"
#include "engine/function/point_function.hpp"

namespace dynopt {

/// Index map of the point input w = [t, x, u, p].
struct PointLayout {
  int nx = 0, nu = 0, np = 0;
  int size() const { return 1 + nx + nu + np; }
  int t() const { return 0; }
  int x(int i) const { return 1 + i; }
  int u(int j) const { return 1 + nx + j; }
  int p(int l) const { return 1 + nx + nu + l; }
};

/// Index map of the endpoint input e = [t0, tf, x(t0) (nx), x(tf) (nx), u(t0), u(tf), p].
struct EndpointLayout {
  int nx = 0, nu = 0, np = 0;
  int size() const { return 2 + 2 * nx + 2 * nu + np; }
  int t0() const { return 0; }
  int tf() const { return 1; }
  int x0(int i) const { return 2 + i; }
  int xf(int i) const { return 2 + nx + i; }
  int u0(int j) const { return 2 + 2 * nx + j; }
  int uf(int j) const { return 2 + 2 * nx + nu + j; }
  int p(int l) const { return 2 + 2 * nx + 2 * nu + l; }
};

/// lower <= g(w) <= upper at every grid point (equality when lower == upper).
struct PathConstraint {
  std::string name;
  PointFunctionPtr fn;  ///< point layout
  std::vector<double> lower, upper;
  /// Also imposed at the final grid point (false: every point but the last, e.g. a contact
  /// force that must stay positive until a lift-off at tf).
  bool at_final = true;
};

class Plant {
 public:
  virtual ~Plant() = default;

  const std::vector<VariableInfo>& states() const { return states_; }
  const std::vector<VariableInfo>& controls() const { return controls_; }
  const std::vector<VariableInfo>& parameters() const { return parameters_; }
  int numStates() const { return static_cast<int>(states_.size()); }
  int numControls() const { return static_cast<int>(controls_.size()); }
  int numParameters() const { return static_cast<int>(parameters_.size()); }
  PointLayout pointLayout() const { return {numStates(), numControls(), numParameters()}; }
  EndpointLayout endpointLayout() const { return {numStates(), numControls(), numParameters()}; }
  std::vector<std::string> stateNames() const;
  std::vector<std::string> controlNames() const;
  std::vector<std::string> parameterNames() const;

  /// Explicit dynamics xdot = f(w), a point function R^{1+nx+nu+np} -> R^{nx}.
  virtual PointFunctionPtr dynamics() const = 0;

  /// Names of the outputs this plant offers to costs and constraints (e.g. a centre of mass
  /// height); units are documented by `outputUnit`.
  virtual std::vector<std::string> outputNames() const { return {}; }
  virtual std::string outputUnit(const std::string& name) const { return ""; }
  /// A point function of w computing the named outputs, in the order given. Throws InputError
  /// with a suggestion for an unknown name.
  virtual PointFunctionPtr outputs(const std::vector<std::string>& names) const;

  /// Constraints the plant itself needs at every grid point (e.g. the inverse-dynamics residual
  /// of an implicit formulation); problems include them automatically.
  virtual std::vector<PathConstraint> pathConstraints() const { return {}; }

  /// Short description for `dynopt check`.
  virtual std::string summary() const { return ""; }

 protected:
  std::vector<VariableInfo> states_, controls_, parameters_;
};

using PlantPtr = std::shared_ptr<const Plant>;

}  // namespace dynopt
