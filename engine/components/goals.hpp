#pragma once
/// \file goals.hpp
/// Registered cost terms, path constraints and endpoint constraints: their configs (the YAML
/// schema, see `dynopt describe cost`) and builders.
///
/// Names in these configs refer to the plant's states, controls, parameters and named outputs
/// (`Plant::outputNames()`); unknown names are reported at their key with the closest match.
///
/// Costs (each adds \f$w\,N/D\f$ to the objective, see problem.hpp):
///  - `control_effort`: \f$\int \sum_{j \in glob} |u_j|^p\,dt\f$ (p = `exponent`, default 2).
///  - `final_time`: \f$t_f\f$.
///  - `endpoint_value`: a state, control, parameter or output at t0 or tf.
///  - `integral_of_square`: \f$\int \sum_i q_i^2\,dt\f$ over named states, controls, outputs.
///  - `plant_output`: a named plant output integrated over the motion (its value at t0 or tf:
///    `endpoint_value`).
/// Path constraints: `bounds` (lower <= q <= upper at every mesh point).
/// Endpoint constraints: `periodic` (y_to(tf) = sign y_from(t0) + offset for states and
/// controls y, with name patterns pairing e.g. right onto left), `endpoint_value`.
/// Point constraints: `bounds` (lower <= q <= upper at one normalised time tau = `at`, e.g. the
/// jaw fully open at half the cycle; collocation needs tau on its grid).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/config/task_config.hpp"
#include "engine/ocp/functions.hpp"

namespace dynopt {

class RegistrySet;

// ------------------------------------------------------------------------------------------
// Name resolution

enum class QuantityKind { State, Control, Parameter, Output };
struct Quantity {
  QuantityKind kind;
  int index;  ///< into states / controls / parameters / outputNames()
  std::string name;
};
/// Every state, control, (parameter) and (output) whose name matches the glob.
std::vector<Quantity> matchQuantities(const Plant& plant, const std::string& pattern, bool outputs,
                                      bool parameters);
/// All names that `matchQuantities` could match (for suggestions).
std::vector<std::string> quantityNames(const Plant& plant, bool outputs, bool parameters);
/// A point function of w = [t, x, u, p] giving the quantities (rows in the given order for
/// states/controls/parameters, followed by the outputs).
PointFunctionPtr quantityFunction(const Plant& plant, const std::vector<Quantity>& q,
                                  const std::string& name);

/// The check shared by the bounds constraints: lower <= upper, and not both infinite.
void validateBounds(const ConfigChecker& c, double lower, double upper);

// ------------------------------------------------------------------------------------------
// Costs

struct DisplacementConfig {
  std::string state;
  template <class V>
  void visit(V& v) {
    v("state", state, "-",
      "state whose final minus initial value divides the cost (normalise: displacement)");
  }
  bool operator==(const DisplacementConfig&) const = default;
};

/// Keys shared by every cost type.
struct CostCommon {
  std::string name;  ///< empty = the type name
  double weight = 1.0;
  Normalisation normalise = Normalisation::None;
  DisplacementConfig displacement;

  template <class V>
  void visitCommon(V& v) {
    v("name", name, "-", "label in summary.json (empty = the type name)");
    v("weight", weight, "-", "weight w of the term (negative = maximise)");
    v("normalise", normalise, "-",
      "divide by nothing, the duration tf - t0, or a displacement (see displacement.state)");
    v("displacement", displacement, "-", "divisor for normalise: displacement");
  }
  void validateCommon(const ConfigChecker& c) const;
  bool operator==(const CostCommon&) const = default;
};

struct ControlEffortConfig : CostCommon {
  std::string controls = "*";
  double exponent = 2.0;
  double smoothing = 0.0;
  template <class V>
  void visit(V& v) {
    visitCommon(v);
    v("controls", controls, "-", "glob over control names", {});
    v("exponent", exponent, "-", "p in sum |u|^p", {.min = 0.0, .min_exclusive = true});
    v("smoothing", smoothing, "control unit",
      "eps of the smooth |u| = sqrt(u^2 + eps^2) (needed for odd or fractional p)", {.min = 0.0});
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const ControlEffortConfig&) const = default;
};

struct FinalTimeConfig : CostCommon {
  template <class V>
  void visit(V& v) {
    visitCommon(v);
  }
  void validate(const ConfigChecker& c) const { validateCommon(c); }
  bool operator==(const FinalTimeConfig&) const = default;
};

struct EndpointValueCostConfig : CostCommon {
  std::string variable;
  EndpointSide at = EndpointSide::Final;
  template <class V>
  void visit(V& v) {
    visitCommon(v);
    v("variable", variable, "-", "state, control, parameter or plant output name",
      {.required = true});
    v("at", at, "-", "evaluated at the initial or final time");
  }
  void validate(const ConfigChecker& c) const { validateCommon(c); }
  bool operator==(const EndpointValueCostConfig&) const = default;
};

struct IntegralOfSquareConfig : CostCommon {
  std::vector<std::string> variables;
  template <class V>
  void visit(V& v) {
    visitCommon(v);
    v("variables", variables, "-", "names or globs of states, controls and plant outputs",
      {.required = true});
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const IntegralOfSquareConfig&) const = default;
};

/// The integral of one plant output over the motion (its value at t0 or tf is an
/// `endpoint_value` cost).
struct PlantOutputCostConfig : CostCommon {
  std::string output;
  template <class V>
  void visit(V& v) {
    retiredKey(v, "at",
               "plant_output is the integral of the output over the motion; for its value at "
               "t0 or tf use {type: endpoint_value, variable: NAME, at: initial | final}");
    visitCommon(v);
    v("output", output, "-", "name of a plant output (Plant::outputNames), integrated over the "
      "motion", {.required = true});
  }
  void validate(const ConfigChecker& c) const { validateCommon(c); }
  bool operator==(const PlantOutputCostConfig&) const = default;
};

CostTerm buildControlEffort(const ControlEffortConfig& c, const GoalContext& ctx);
CostTerm buildFinalTime(const FinalTimeConfig& c, const GoalContext& ctx);
CostTerm buildEndpointValueCost(const EndpointValueCostConfig& c, const GoalContext& ctx);
CostTerm buildIntegralOfSquare(const IntegralOfSquareConfig& c, const GoalContext& ctx);
CostTerm buildPlantOutputCost(const PlantOutputCostConfig& c, const GoalContext& ctx);

// ------------------------------------------------------------------------------------------
// Path constraints

struct PathBoundsConfig {
  std::string name;
  std::string variable;
  double lower = -kInf;
  double upper = kInf;
  bool at_final = true;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "label (empty = bounds:<variable>)");
    v("variable", variable, "-", "state, control or plant output name (a glob bounds every match)",
      {.required = true});
    v("lower", lower, "SI", "lower bound at every mesh point (-.inf = none)");
    v("upper", upper, "SI", "upper bound at every mesh point (.inf = none)");
    v("at_final", at_final, "-",
      "also at the final time tf (false: every mesh point but the last, e.g. a ground force "
      "that stays positive until a lift-off at tf)");
  }
  void validate(const ConfigChecker& c) const { validateBounds(c, lower, upper); }
  bool operator==(const PathBoundsConfig&) const = default;
};
PathConstraint buildPathBounds(const PathBoundsConfig& c, const GoalContext& ctx);

// ------------------------------------------------------------------------------------------
// Endpoint constraints

/// One entry of a periodic map: \f$y_{to}(t_f) = s\,y_{from}(t_0) + c\f$ for states or
/// controls y (u(t0), u(tf) are the controls' values at the ends, which every transcription
/// holds as NLP variables: first and last control slot). `from` and `to` are names or patterns
/// with one `*`; each match of `from` pairs with the name `to` with the `*` replaced by the text
/// the `*` stood for (as `problem.tied_controls` pairs names), so `{from: "*_r", to: "*_l"}`
/// maps every right-side state and control onto its left partner; both must be states or both
/// controls, and every match of `to` needs a partner.
struct PeriodicPairConfig {
  std::string from;
  std::string to;
  double sign = 1.0;
  double offset = 0.0;
  template <class V>
  void visit(V& v) {
    v("from", from, "-", "state or control at the initial time: a name or a pattern with one "
      "'*'", {.required = true});
    v("to", to, "-", "state or control at the final time: a name or a pattern with one '*' "
      "(paired with 'from' by the text the '*' stands for)", {.required = true});
    v("sign", sign, "-", "+1 or -1: y_to(tf) = sign * y_from(t0) + offset");
    v("offset", offset, "unit of 'to'", "offset added (e.g. forward travel of the pelvis)");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const PeriodicPairConfig&) const = default;
};

/// `periodic`: y(tf) = y(t0) for the states matching `states` and the controls matching
/// `controls`, and the rows of `map`. No variable may be the final-time side (`to`) of two rows
/// nor the initial-time side (`from`) of two rows: a variable mapped twice is an error at the
/// entry that maps it the second time. Variables in no row are free at tf (e.g. the forward
/// position of a walking pelvis).
struct PeriodicConfig {
  std::string name;
  std::vector<std::string> states;
  std::vector<std::string> controls;
  std::vector<PeriodicPairConfig> map;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "label (empty = periodic)");
    v("states", states, "-", "globs of states with x(tf) = x(t0)");
    v("controls", controls, "-", "globs of controls with u(tf) = u(t0)");
    v("map", map, "-",
      "state and control map {from, to, sign, offset}: y_to(tf) = sign * y_from(t0) + offset "
      "(e.g. a symmetric half gait cycle: {from: '*_r', to: '*_l'} and {from: '*_l', to: "
      "'*_r'})");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const PeriodicConfig&) const = default;
};

struct EndpointBoundsConfig {
  std::string name;
  std::string variable;
  EndpointSide at = EndpointSide::Final;
  double lower = -kInf;
  double upper = kInf;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "label (empty = endpoint_value:<variable>)");
    v("variable", variable, "-", "state, control, parameter or plant output name",
      {.required = true});
    v("at", at, "-", "initial or final time");
    v("lower", lower, "SI", "lower bound (-.inf = none)");
    v("upper", upper, "SI", "upper bound (.inf = none); lower = upper for an equality");
  }
  void validate(const ConfigChecker& c) const { validateBounds(c, lower, upper); }
  bool operator==(const EndpointBoundsConfig&) const = default;
};

/// `{type: average_rate, variable: STATE, lower, upper}`: bounds on the mean rate of change of a
/// state over the motion, \f$\bar r = (x(t_f) - x(t_0)) / (t_f - t_0)\f$ (unit of the state per
/// second; e.g. the average forward speed of a walk with a free final time). Imposed as the
/// linear rows \f$x(t_f) - x(t_0) - r_b (t_f - t_0) \gtrless 0\f$, one per finite bound
/// \f$r_b\f$ (one equality row when lower = upper), exact because \f$t_f > t_0\f$.
struct AverageRateConfig {
  std::string name;
  std::string variable;
  std::optional<double> value;
  double lower = -kInf;
  double upper = kInf;
  template <class V>
  void visit(V& v) {
    v("name", name, "-", "label (empty = average_rate:<variable>)");
    v("variable", variable, "-", "state name", {.required = true});
    v("value", value, "state unit/s",
      "the mean rate as an equality (lower = upper = value; a single key for a sweep axis); "
      "null = use lower and upper");
    v("lower", lower, "state unit/s", "lower bound of (x(tf) - x(t0)) / (tf - t0) (-.inf = none)");
    v("upper", upper, "state unit/s",
      "upper bound (.inf = none); lower = upper for an equality (e.g. a prescribed mean speed)");
  }
  void validate(const ConfigChecker& c) const;
  /// [lower, upper], or [value, value] when value is given.
  std::pair<double, double> range() const;
  bool operator==(const AverageRateConfig&) const = default;
};

EndpointConstraint buildPeriodic(const PeriodicConfig& c, const GoalContext& ctx);
EndpointConstraint buildAverageRate(const AverageRateConfig& c, const GoalContext& ctx);
EndpointConstraint buildEndpointBounds(const EndpointBoundsConfig& c, const GoalContext& ctx);

// ------------------------------------------------------------------------------------------
// Point constraints

/// `problem.point_constraints: [{type: bounds, variable: NAME, at: TAU, lower, upper}]`.
struct PointBoundsConfig {
  std::string name;
  std::string variable;
  double at = 0.5;
  double lower = -kInf;
  double upper = kInf;
  template <class V>
  void visit(V& v) {
    retiredKey(v, "output", "name the plant output with 'variable' (it names states, controls "
               "and plant outputs)");
    v("name", name, "-", "label (empty = point_bounds:<variable>@<at>)");
    v("variable", variable, "-", "state, control or plant output name (a glob bounds every match)",
      {.required = true});
    v("at", at, "-",
      "normalised time tau in [0, 1] of the instant t = t0 + tau (tf - t0) (collocation: must "
      "be a grid point, e.g. 0.5 with an even number of intervals)",
      {.min = 0.0, .max = 1.0});
    v("lower", lower, "SI", "lower bound at that instant (-.inf = none)");
    v("upper", upper, "SI", "upper bound at that instant (.inf = none); lower = upper for an "
      "equality");
  }
  void validate(const ConfigChecker& c) const { validateBounds(c, lower, upper); }
  bool operator==(const PointBoundsConfig&) const = default;
};
PointConstraint buildPointBounds(const PointBoundsConfig& c, const GoalContext& ctx);

/// Registers the cost, path-, endpoint- and point-constraint types above.
void registerGoals(RegistrySet& reg);

}  // namespace dynopt
