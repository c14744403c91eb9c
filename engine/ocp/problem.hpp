#pragma once
/// \file problem.hpp
/// `Problem`: plant + time + bounds + costs + constraints, immutable once built.
///
/// Objective \f$J = \sum_k w_k\, N_k / D_k\f$ where \f$N_k\f$ is either an integral
/// \f$\int_{t_0}^{t_f} L_k(w(t))\,dt\f$ or an endpoint function \f$\phi_k(e)\f$, and the
/// normaliser \f$D_k\f$ is 1, the duration \f$t_f - t_0\f$, or a displacement \f$d(e)\f$ (an endpoint
/// function, e.g. forward travel of the pelvis), as in Moco's goal normalisation.
#include <cmath>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/variable_info.hpp"
#include "engine/ocp/plant.hpp"

namespace dynopt {

enum class CostKind { Integral, Endpoint };
enum class Normalisation { None, Duration, Displacement };

struct CostTerm {
  std::string name;
  double weight = 1.0;
  CostKind kind = CostKind::Integral;
  PointFunctionPtr fn;  ///< scalar; point layout (Integral) or endpoint layout (Endpoint)
  Normalisation normalise = Normalisation::None;
  PointFunctionPtr displacement;  ///< scalar endpoint function, for Normalisation::Displacement
};

/// lower <= g(w(t)) <= upper at one instant t = t0 + tau (tf - t0), tau in [0, 1] (an interior
/// "event", e.g. the jaw fully open at half the cycle). Transcriptions require tau to fall on
/// their grid.
struct PointConstraint {
  std::string name;
  double tau = 0.5;     ///< normalised time (-)
  PointFunctionPtr fn;  ///< point layout
  std::vector<double> lower, upper;
};

/// lower <= c(e) <= upper on the endpoint input e.
struct EndpointConstraint {
  std::string name;
  PointFunctionPtr fn;  ///< endpoint layout
  std::vector<double> lower, upper;
};

/// Initial time is fixed; the final time is fixed when final.lower == final.upper (s).
struct TimeSpec {
  double initial = 0.0;
  Bounds final{1.0, 1.0};
  double final_guess = std::nan("");
  bool isFree() const { return !final.isFixed(); }
  double guess() const {
    if (!std::isnan(final_guess)) return final_guess;
    return final.isFixed() ? final.lower : 0.5 * (final.lower + final.upper);
  }
};

/// Tied controls: \f$u_{to}(t) = s\,u_{from}(t)\f$ over the whole motion, \f$s = \pm 1\f$ (e.g. the
/// left excitations equal to the right ones). A tied control is not an NLP variable: the
/// transcriptions eliminate it in their `ControlLayout`; results still list it.
struct ControlTie {
  int from = -1;      ///< index of the free control in Problem::controls
  int to = -1;        ///< index of the tied control
  double sign = 1.0;  ///< s, +1 or -1
};

/// A bad `ProblemBuilder::tieControls` call; `field` says which part of the tie is wrong, so a
/// config reader can point at that key.
class ControlTieError : public InputError {
 public:
  enum class Field { Tie, From, To, Sign };
  ControlTieError(Field f, const std::string& what) : InputError(what), field(f) {}
  Field field;
};

class Problem {
 public:
  PlantPtr plant;
  TimeSpec time;
  /// Copies of the plant's variable infos with the problem's bounds applied.
  std::vector<VariableInfo> states, controls, parameters;
  std::vector<CostTerm> costs;
  std::vector<PathConstraint> path_constraints;
  std::vector<EndpointConstraint> endpoint_constraints;
  std::vector<PointConstraint> point_constraints;
  /// Tied controls (each control is the `to` of at most one tie and never both a `to` and a
  /// `from`); empty = every control is free.
  std::vector<ControlTie> control_ties;

  PointLayout pointLayout() const { return plant->pointLayout(); }
  EndpointLayout endpointLayout() const { return plant->endpointLayout(); }
  int nx() const { return static_cast<int>(states.size()); }
  int nu() const { return static_cast<int>(controls.size()); }
  int np() const { return static_cast<int>(parameters.size()); }

  /// The tie whose `to` is control c, or nullptr when c is free.
  const ControlTie* tieOf(int c) const;
  /// The free control c as one NLP variable: its bounds, initial and final bounds intersected
  /// with those of every control tied to it mapped through the sign (u_to in [l, u] means
  /// u_from in [l, u] for s = 1, in [-u, -l] for s = -1); its guess, else a tied control's guess
  /// times s. Without ties this is `controls[c]`.
  VariableInfo freeControlInfo(int c) const;

  /// Validates sizes, bounds and ties; throws InputError with the offending name.
  void validate() const;
};

/// Which part of a variable's bounds a `setBounds` call sets.
enum class BoundsPart { All, Initial, Final };

/// Builds a Problem from a plant; names and glob patterns are resolved here, once.
class ProblemBuilder {
 public:
  explicit ProblemBuilder(PlantPtr plant);
  ProblemBuilder& setTime(const TimeSpec& t);
  /// Applies bounds to every state, control or parameter whose name matches the glob; returns
  /// the number matched. Throws InputError (with a suggestion) if none match.
  int setBounds(const std::string& pattern, const Bounds& b, BoundsPart part = BoundsPart::All);
  /// Sets the initial guess (value, SI) of matching variables.
  int setGuess(const std::string& pattern, double value);
  ProblemBuilder& addCost(CostTerm c);
  ProblemBuilder& addPathConstraint(PathConstraint c);
  ProblemBuilder& addEndpointConstraint(EndpointConstraint c);
  ProblemBuilder& addPointConstraint(PointConstraint c);
  /// Ties every control matching the glob `to` to the control matching `from` with the same
  /// star value: each pattern is a control name or holds one `*`, and the control "e/a_l"
  /// matching "e/*_l" (star value "a") is tied to the "e/a_r" matching "e/*_r":
  /// u_to = sign * u_from. The matches must pair one to one; a control may not be tied twice,
  /// to itself, or be both tied and a source (no chains); the paired bounds (through the sign)
  /// must intersect, so call this after setBounds. Returns the number of pairs; throws
  /// ControlTieError.
  int tieControls(const std::string& from, const std::string& to, double sign = 1.0);
  /// Validates and returns the problem.
  Problem build() const;
  const Problem& current() const { return p_; }

 private:
  Problem p_;
};

}  // namespace dynopt
