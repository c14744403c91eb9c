#include "engine/components/goals.hpp"

#include <algorithm>
#include <cmath>

#include "engine/components/point_functions.hpp"
#include "engine/config/registry.hpp"
#include "engine/core/names.hpp"

namespace dynopt {

namespace {

std::vector<std::string> outputNamesOf(const Plant& p) { return p.outputNames(); }

void requireMatch(const std::vector<Quantity>& q, const std::string& pattern,
                  const std::vector<std::string>& all, const std::string& what,
                  const GoalContext& ctx, const std::string& key) {
  if (!q.empty()) return;
  ctx.fail(key, "no " + what + " matches '" + pattern + "'" + didYouMean(pattern, all) +
                    (all.empty() ? "" : "; available: " + [&] {
                      std::string s;
                      for (size_t i = 0; i < all.size() && i < 30; ++i)
                        s += (i ? ", " : "") + all[i];
                      if (all.size() > 30) s += ", ...";
                      return s;
                    }()));
}

PointFunctionPtr displacementFunction(const Plant& plant, const std::string& state,
                                      const GoalContext& ctx) {
  const int i = indexOf(plant.stateNames(), state);
  if (i < 0)
    ctx.fail("displacement.state",
             "no state '" + state + "'" + didYouMean(state, plant.stateNames()));
  const auto el = plant.endpointLayout();
  return makeLinearFunction(el.size(), {{0.0, {{el.xf(i), 1.0}, {el.x0(i), -1.0}}}},
                            "displacement(" + state + ")");
}

CostTerm withCommon(CostTerm t, const CostCommon& c, const GoalContext& ctx) {
  t.name = c.name;
  t.weight = c.weight;
  t.normalise = c.normalise;
  if (c.normalise == Normalisation::Displacement)
    t.displacement = displacementFunction(*ctx.plant, c.displacement.state, ctx);
  return t;
}

Quantity single(const Plant& plant, const std::string& name, bool outputs, bool parameters,
                const GoalContext& ctx, const std::string& key) {
  const auto q = matchQuantities(plant, name, outputs, parameters);
  requireMatch(q, name, quantityNames(plant, outputs, parameters), "variable", ctx, key);
  if (q.size() > 1)
    ctx.fail(key, "'" + name + "' matches " + std::to_string(q.size()) +
                      " variables; name exactly one here");
  return q.front();
}

}  // namespace

void validateBounds(const ConfigChecker& c, double lower, double upper) {
  if (lower > upper)
    c.fail("upper", "empty bounds [" + formatNumber(lower) + ", " + formatNumber(upper) +
                        "]: lower exceeds upper");
  if (std::isinf(lower) && std::isinf(upper) && lower < 0 && upper > 0)
    c.fail("lower", "give a finite lower and/or upper bound");
}

// ---------------------------------------------------------------------------------------------

std::vector<Quantity> matchQuantities(const Plant& plant, const std::string& pattern, bool outputs,
                                      bool parameters) {
  std::vector<Quantity> q;
  const auto add = [&](const std::vector<std::string>& names, QuantityKind k) {
    for (size_t i = 0; i < names.size(); ++i)
      if (globMatch(pattern, names[i])) q.push_back({k, static_cast<int>(i), names[i]});
  };
  add(plant.stateNames(), QuantityKind::State);
  add(plant.controlNames(), QuantityKind::Control);
  if (parameters) add(plant.parameterNames(), QuantityKind::Parameter);
  if (outputs) add(outputNamesOf(plant), QuantityKind::Output);
  return q;
}

std::vector<std::string> quantityNames(const Plant& plant, bool outputs, bool parameters) {
  std::vector<std::string> all = plant.stateNames();
  for (const auto& n : plant.controlNames()) all.push_back(n);
  if (parameters)
    for (const auto& n : plant.parameterNames()) all.push_back(n);
  if (outputs)
    for (const auto& n : outputNamesOf(plant)) all.push_back(n);
  return all;
}

PointFunctionPtr quantityFunction(const Plant& plant, const std::vector<Quantity>& q,
                                  const std::string& name) {
  const auto pl = plant.pointLayout();
  std::vector<LinearRow> rows;
  std::vector<std::string> outs;
  for (const auto& x : q) {
    switch (x.kind) {
      case QuantityKind::State:
        rows.push_back({0.0, {{pl.x(x.index), 1.0}}});
        break;
      case QuantityKind::Control:
        rows.push_back({0.0, {{pl.u(x.index), 1.0}}});
        break;
      case QuantityKind::Parameter:
        rows.push_back({0.0, {{pl.p(x.index), 1.0}}});
        break;
      case QuantityKind::Output:
        outs.push_back(x.name);
        break;
    }
  }
  std::vector<PointFunctionPtr> parts;
  if (!rows.empty()) parts.push_back(makeLinearFunction(pl.size(), std::move(rows), name));
  if (!outs.empty()) parts.push_back(plant.outputs(outs));
  return makeStack(std::move(parts), name);
}

// ---------------------------------------------------------------------------------------------
// Costs

void CostCommon::validateCommon(const ConfigChecker& c) const {
  if (normalise == Normalisation::Displacement && displacement.state.empty())
    c.fail("displacement.state", "required when normalise is 'displacement'");
  if (normalise != Normalisation::Displacement && !displacement.state.empty())
    c.fail("displacement", "is only used with normalise: displacement");
  if (!std::isfinite(weight)) c.fail("weight", "must be finite");
}

void ControlEffortConfig::validate(const ConfigChecker& c) const {
  validateCommon(c);
  const bool even = std::fmod(exponent, 2.0) == 0.0 && exponent >= 2.0;
  if (smoothing == 0.0 && !even)
    c.fail("exponent", "exponent " + formatNumber(exponent) +
                           " needs smoothing > 0 (|u|^p is not smooth at 0 unless p is an even "
                           "integer)");
  if (controls.empty()) c.fail("controls", "must not be empty");
}

void IntegralOfSquareConfig::validate(const ConfigChecker& c) const {
  validateCommon(c);
  if (variables.empty()) c.fail("variables", "name at least one variable");
}

CostTerm buildControlEffort(const ControlEffortConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const auto pl = plant.pointLayout();
  std::vector<PowerTerm> terms;
  const auto names = plant.controlNames();
  for (size_t j = 0; j < names.size(); ++j)
    if (globMatch(c.controls, names[j])) terms.push_back({pl.u(static_cast<int>(j)), 1.0, 0.0});
  if (terms.empty())
    ctx.fail("controls", "no control matches '" + c.controls + "'" + didYouMean(c.controls, names));
  CostTerm t;
  t.kind = CostKind::Integral;
  t.fn = makePowerSum(pl.size(), std::move(terms), c.exponent, c.smoothing,
                      "control_effort(" + c.controls + ")");
  return withCommon(std::move(t), c, ctx);
}

CostTerm buildFinalTime(const FinalTimeConfig& c, const GoalContext& ctx) {
  const auto el = ctx.plant->endpointLayout();
  CostTerm t;
  t.kind = CostKind::Endpoint;
  t.fn = makeLinearFunction(el.size(), {{0.0, {{el.tf(), 1.0}}}}, "final_time");
  return withCommon(std::move(t), c, ctx);
}

CostTerm buildEndpointValueCost(const EndpointValueCostConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const Quantity q = single(plant, c.variable, true, true, ctx, "variable");
  CostTerm t;
  t.kind = CostKind::Endpoint;
  t.fn = atEndpoint(quantityFunction(plant, {q}, c.variable), plant.endpointLayout(), c.at);
  return withCommon(std::move(t), c, ctx);
}

CostTerm buildIntegralOfSquare(const IntegralOfSquareConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  std::vector<Quantity> all;
  for (size_t k = 0; k < c.variables.size(); ++k) {
    const auto q = matchQuantities(plant, c.variables[k], true, false);
    requireMatch(q, c.variables[k], quantityNames(plant, true, false), "state, control or output",
                 ctx, "variables[" + std::to_string(k) + "]");
    for (const auto& x : q) {
      const bool seen = std::any_of(all.begin(), all.end(), [&](const Quantity& y) {
        return y.kind == x.kind && y.index == x.index;
      });
      if (!seen) all.push_back(x);
    }
  }
  CostTerm t;
  t.kind = CostKind::Integral;
  t.fn = makeSumOfSquares(quantityFunction(plant, all, "integral_of_square"), 1.0,
                          "integral_of_square");
  return withCommon(std::move(t), c, ctx);
}

CostTerm buildPlantOutputCost(const PlantOutputCostConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const auto outs = plant.outputNames();
  if (indexOf(outs, c.output) < 0)
    ctx.fail("output", outs.empty()
                           ? "this plant offers no outputs"
                           : "plant has no output '" + c.output + "'" + didYouMean(c.output, outs));
  CostTerm t;
  t.kind = CostKind::Integral;
  t.fn = plant.outputs({c.output});
  return withCommon(std::move(t), c, ctx);
}

// ---------------------------------------------------------------------------------------------
// Path constraints

PathConstraint buildPathBounds(const PathBoundsConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const auto q = matchQuantities(plant, c.variable, true, false);
  requireMatch(q, c.variable, quantityNames(plant, true, false), "state, control or output", ctx,
               "variable");
  PathConstraint pc;
  pc.name = c.name.empty() ? "bounds:" + c.variable : c.name;
  pc.fn = quantityFunction(plant, q, pc.name);
  pc.lower.assign(q.size(), c.lower);
  pc.upper.assign(q.size(), c.upper);
  pc.at_final = c.at_final;
  return pc;
}

// ---------------------------------------------------------------------------------------------
// Endpoint constraints

void PeriodicPairConfig::validate(const ConfigChecker& c) const {
  if (sign != 1.0 && sign != -1.0) c.fail("sign", "must be +1 or -1, got " + formatNumber(sign));
  if (!std::isfinite(offset)) c.fail("offset", "must be finite");
  const std::pair<const char*, const std::string*> sides[] = {{"from", &from}, {"to", &to}};
  for (const auto& [key, p] : sides)
    if (std::count(p->begin(), p->end(), '*') > 1 || p->find('?') != std::string::npos)
      c.fail(key, "'" + *p + "': give a name or a pattern with one '*' (the '*' pairs the names)");
  if ((from.find('*') == std::string::npos) != (to.find('*') == std::string::npos))
    c.fail("to", "'from' and 'to' must both hold one '*' or both be names");
}

void PeriodicConfig::validate(const ConfigChecker& c) const {
  if (states.empty() && controls.empty() && map.empty())
    c.fail("map", "give 'states' (x(tf) = x(t0)), 'controls' (u(tf) = u(t0)) and/or a 'map' of "
                  "{from, to, sign, offset}");
}

namespace {

/// The rows of a periodic constraint with the variables already used on either side.
class PeriodicRows {
 public:
  PeriodicRows(const Plant& plant, const GoalContext& ctx)
      : el_(plant.endpointLayout()), ctx_(ctx) {
    for (const auto& n : plant.stateNames()) names_.push_back(n);
    for (const auto& n : plant.controlNames()) names_.push_back(n);
    nx_ = plant.numStates();
    from_.assign(names_.size(), "");
    to_.assign(names_.size(), "");
  }
  const std::vector<std::string>& names() const { return names_; }
  bool isState(int v) const { return v < nx_; }
  /// y_to(tf) - sign y_from(t0) - offset = 0; v indexes states then controls.
  void add(int from, int to, double sign, double offset, const std::string& key) {
    claim(to_, to, "final", key);
    claim(from_, from, "initial", key);
    rows_.push_back({-offset, {{end(to, true), 1.0}, {end(from, false), -sign}}});
  }
  std::vector<LinearRow> take() { return std::move(rows_); }

 private:
  int end(int v, bool final) const {
    if (isState(v)) return final ? el_.xf(v) : el_.x0(v);
    return final ? el_.uf(v - nx_) : el_.u0(v - nx_);
  }
  void claim(std::vector<std::string>& used, int v, const char* side, const std::string& key) {
    if (!used[v].empty())
      ctx_.fail(key, "'" + names_[v] + "' is mapped twice at the " + side + " time (first by " +
                         used[v] + "); each variable may appear once as 'from' and once as 'to'");
    used[v] = key;
  }
  EndpointLayout el_;
  const GoalContext& ctx_;
  std::vector<std::string> names_, from_, to_;
  int nx_ = 0;
  std::vector<LinearRow> rows_;
};

}  // namespace

EndpointConstraint buildPeriodic(const PeriodicConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const auto el = plant.endpointLayout();
  PeriodicRows rows(plant, ctx);
  const auto& all = rows.names();
  const auto identity = [&](const std::vector<std::string>& globs, const std::string& field,
                            bool states) {
    const auto names = states ? plant.stateNames() : plant.controlNames();
    const int first = states ? 0 : plant.numStates();
    for (size_t k = 0; k < globs.size(); ++k) {
      const std::string key = field + "[" + std::to_string(k) + "]";
      int n = 0;
      for (size_t i = 0; i < names.size(); ++i)
        if (globMatch(globs[k], names[i])) {
          const int v = first + static_cast<int>(i);
          rows.add(v, v, 1.0, 0.0, key);
          ++n;
        }
      if (n == 0)
        ctx.fail(key, std::string("no ") + (states ? "state" : "control") + " matches '" +
                          globs[k] + "'" + didYouMean(globs[k], names));
    }
  };
  identity(c.states, "states", true);
  identity(c.controls, "controls", false);
  for (size_t k = 0; k < c.map.size(); ++k) {
    const auto& m = c.map[k];
    const std::string base = "map[" + std::to_string(k) + "]";
    const bool star = m.from.find('*') != std::string::npos;
    // matches of 'from' and 'to' with the text their '*' stands for
    std::vector<std::pair<int, std::string>> fm, tm;
    for (int v = 0; v < static_cast<int>(all.size()); ++v) {
      if (auto s = starValue(m.from, all[v])) fm.emplace_back(v, *s);
      if (auto s = starValue(m.to, all[v])) tm.emplace_back(v, *s);
    }
    const auto none = [&](const std::string& p, const std::string& field) {
      ctx.fail(base + "." + field, std::string(star ? "no state or control matches '"
                                                    : "no state or control '") +
                                       p + "'" + didYouMean(p, all));
    };
    if (fm.empty()) none(m.from, "from");
    if (tm.empty()) none(m.to, "to");
    const auto partner = [](const std::vector<std::pair<int, std::string>>& in,
                            const std::string& s) {
      for (const auto& [v, t] : in)
        if (t == s) return v;
      return -1;
    };
    for (const auto& [v, s] : tm)
      if (partner(fm, s) < 0)
        ctx.fail(base + ".to", "'" + all[v] + "' has no partner: nothing matching '" + m.from +
                                   "' has '*' = '" + s + "'");
    for (const auto& [f, s] : fm) {
      const int t = partner(tm, s);
      if (t < 0)
        ctx.fail(base + ".from", "'" + all[f] + "' has no partner: nothing matching '" + m.to +
                                     "' has '*' = '" + s + "'");
      if (rows.isState(f) != rows.isState(t))
        ctx.fail(base + ".to", "'" + all[f] + "' is a " + (rows.isState(f) ? "state" : "control") +
                                   " but '" + all[t] + "' is a " +
                                   (rows.isState(t) ? "state" : "control") +
                                   "; map states onto states and controls onto controls");
      rows.add(f, t, m.sign, m.offset, base);
    }
  }
  EndpointConstraint ec;
  ec.name = c.name.empty() ? "periodic" : c.name;
  auto r = rows.take();
  const size_t n = r.size();
  ec.fn = makeLinearFunction(el.size(), std::move(r), ec.name);
  ec.lower.assign(n, 0.0);
  ec.upper.assign(n, 0.0);
  return ec;
}

EndpointConstraint buildEndpointBounds(const EndpointBoundsConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const Quantity q = single(plant, c.variable, true, true, ctx, "variable");
  EndpointConstraint ec;
  ec.name = c.name.empty() ? "endpoint_value:" + c.variable : c.name;
  ec.fn = atEndpoint(quantityFunction(plant, {q}, ec.name), plant.endpointLayout(), c.at);
  ec.lower = {c.lower};
  ec.upper = {c.upper};
  return ec;
}

void AverageRateConfig::validate(const ConfigChecker& c) const {
  if (!value) return validateBounds(c, lower, upper);
  if (!std::isfinite(*value)) c.fail("value", "must be a finite number");
  // (the defaults are allowed: config.resolved.yaml writes every key and must read back)
  if ((c.given("lower") && lower != -kInf) || (c.given("upper") && upper != kInf))
    c.fail("value", "give either value or lower/upper, not both");
}

std::pair<double, double> AverageRateConfig::range() const {
  return value ? std::pair{*value, *value} : std::pair{lower, upper};
}

EndpointConstraint buildAverageRate(const AverageRateConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const Quantity q = single(plant, c.variable, false, false, ctx, "variable");
  if (q.kind != QuantityKind::State)
    ctx.fail("variable", "'" + c.variable + "' is not a state: average_rate bounds the mean "
                         "rate of change of a state");
  const auto el = plant.endpointLayout();
  EndpointConstraint ec;
  ec.name = c.name.empty() ? "average_rate:" + c.variable : c.name;
  std::vector<LinearRow> rows;
  // (x_f - x_0) - r (t_f - t_0): >= 0 for r = lower, <= 0 for r = upper
  const auto row = [&](double r, double lo, double hi) {
    rows.push_back({0.0, {{el.xf(q.index), 1.0}, {el.x0(q.index), -1.0}, {el.tf(), -r},
                          {el.t0(), r}}});
    ec.lower.push_back(lo);
    ec.upper.push_back(hi);
  };
  const auto [lower, upper] = c.range();
  if (lower == upper) {
    row(lower, 0.0, 0.0);
  } else {
    if (std::isfinite(lower)) row(lower, 0.0, kInf);
    if (std::isfinite(upper)) row(upper, -kInf, 0.0);
  }
  ec.fn = makeLinearFunction(el.size(), std::move(rows), ec.name);
  return ec;
}

// ---------------------------------------------------------------------------------------------
// Point constraints

PointConstraint buildPointBounds(const PointBoundsConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const auto q = matchQuantities(plant, c.variable, true, false);
  requireMatch(q, c.variable, quantityNames(plant, true, false), "state, control or output", ctx,
               "variable");
  PointConstraint pc;
  pc.name = c.name.empty() ? "point_bounds:" + c.variable + "@" + formatNumber(c.at) : c.name;
  pc.tau = c.at;
  pc.fn = quantityFunction(plant, q, pc.name);
  pc.lower.assign(q.size(), c.lower);
  pc.upper.assign(q.size(), c.upper);
  return pc;
}

// ---------------------------------------------------------------------------------------------

void registerGoals(RegistrySet& reg) {
  auto& costs = costRegistry(reg);
  costs.add<ControlEffortConfig>("control_effort",
                                 "integral of sum |u_j|^p over controls matching a glob",
                                 buildControlEffort, {"effort"});
  costs.add<FinalTimeConfig>("final_time", "final time t_f (minimum time with weight > 0)",
                             buildFinalTime);
  costs.add<EndpointValueCostConfig>("endpoint_value",
                                     "a state, control, parameter or output at t0 or tf",
                                     buildEndpointValueCost);
  costs.add<IntegralOfSquareConfig>("integral_of_square",
                                    "integral of the sum of squares of named states, controls "
                                    "and plant outputs",
                                    buildIntegralOfSquare);
  costs.add<PlantOutputCostConfig>("plant_output",
                                   "integral of a named plant output over the motion",
                                   buildPlantOutputCost);

  auto& path = pathConstraintRegistry(reg);
  path.add<PathBoundsConfig>("bounds",
                             "lower <= q <= upper at every mesh point for a state, control or "
                             "plant output q",
                             buildPathBounds);

  auto& ends = endpointConstraintRegistry(reg);
  ends.add<PeriodicConfig>("periodic",
                           "y_to(tf) = sign * y_from(t0) + offset for a map of states and controls",
                           buildPeriodic);
  ends.add<AverageRateConfig>("average_rate",
                              "lower <= (x(tf) - x(t0)) / (tf - t0) <= upper for a state x (e.g. "
                              "a prescribed mean speed with a free final time)",
                              buildAverageRate);
  ends.add<EndpointBoundsConfig>("endpoint_value",
                                 "lower <= q <= upper for a state, control, parameter or output "
                                 "at t0 or tf",
                                 buildEndpointBounds);

  auto& points = pointConstraintRegistry(reg);
  points.add<PointBoundsConfig>("bounds",
                                "lower <= q <= upper at one normalised time tau (`at`) for a "
                                "state, control or plant output q",
                                buildPointBounds);
}

}  // namespace dynopt
