#include "engine/ocp/problem.hpp"

#include "engine/core/names.hpp"

#include <algorithm>

namespace dynopt {

namespace {

std::string text(const Bounds& b) {
  return "[" + std::to_string(b.lower) + ", " + std::to_string(b.upper) + "]";
}

/// u_to in b  <=>  u_from in mapped(b) for u_to = sign * u_from.
Bounds mapped(const Bounds& b, double sign) { return sign > 0 ? b : Bounds{-b.upper, -b.lower}; }

void checkBounds(const VariableInfo& v) {
  auto bad = [&](const Bounds& b, const char* what) {
    if (std::isnan(b.lower) || std::isnan(b.upper) || b.lower > b.upper)
      throw InputError("variable '" + v.name + "': " + what + " bounds [" +
                       std::to_string(b.lower) + ", " + std::to_string(b.upper) +
                       "] are empty or not numbers");
  };
  bad(v.bounds, "");
  bad(v.bounds.intersect(v.initial), "initial");
  bad(v.bounds.intersect(v.final), "final");
  if (!(v.scale > 0.0)) throw InputError("variable '" + v.name + "': scale must be > 0");
}
}  // namespace

const ControlTie* Problem::tieOf(int c) const {
  for (const auto& t : control_ties)
    if (t.to == c) return &t;
  return nullptr;
}

VariableInfo Problem::freeControlInfo(int c) const {
  VariableInfo v = controls[c];
  for (const auto& t : control_ties) {
    if (t.from != c) continue;
    const VariableInfo& o = controls[t.to];
    v.bounds = v.bounds.intersect(mapped(o.bounds, t.sign));
    v.initial = v.initial.intersect(mapped(o.initial, t.sign));
    v.final = v.final.intersect(mapped(o.final, t.sign));
    if (std::isnan(v.guess) && !std::isnan(o.guess)) v.guess = t.sign * o.guess;
  }
  return v;
}

void Problem::validate() const {
  if (!plant) throw InputError("problem has no plant");
  for (const auto* vs : {&states, &controls, &parameters})
    for (const auto& v : *vs) checkBounds(v);
  const int nc = nu();
  for (const auto& t : control_ties) {
    if (t.from < 0 || t.from >= nc || t.to < 0 || t.to >= nc || t.from == t.to ||
        (t.sign != 1.0 && t.sign != -1.0))
      throw InputError("invalid control tie");
    if (tieOf(t.from) || tieOf(t.to) != &t)
      throw InputError("control '" + controls[t.to].name +
                       "' is tied twice or is tied and the source of a tie");
  }
  for (int c = 0; c < nc; ++c)
    if (!tieOf(c)) {
      VariableInfo v = freeControlInfo(c);
      v.name += " (with the controls tied to it)";
      checkBounds(v);
    }
  if (time.final.lower <= time.initial)
    throw InputError("final time lower bound (" + std::to_string(time.final.lower) +
                     " s) must exceed the initial time (" + std::to_string(time.initial) + " s)");
  if (time.final.lower > time.final.upper) throw InputError("final time bounds are empty");
  const auto pl = pointLayout();
  const auto el = endpointLayout();
  for (const auto& c : costs) {
    if (!c.fn || c.fn->numOutputs() != 1)
      throw InputError("cost '" + c.name + "' must be a scalar function");
    const int want = c.kind == CostKind::Integral ? pl.size() : el.size();
    DYNOPT_ASSERT(c.fn->numInputs() == want, "cost '" + c.name + "' has the wrong input size");
    if (c.normalise == Normalisation::Displacement) {
      if (!c.displacement || c.displacement->numOutputs() != 1 ||
          c.displacement->numInputs() != el.size())
        throw InputError("cost '" + c.name + "' needs a scalar displacement function");
    }
  }
  for (const auto& c : path_constraints) {
    DYNOPT_ASSERT(c.fn && c.fn->numInputs() == pl.size(), "path constraint " + c.name);
    if (static_cast<int>(c.lower.size()) != c.fn->numOutputs() ||
        static_cast<int>(c.upper.size()) != c.fn->numOutputs())
      throw InputError("path constraint '" + c.name + "': bounds size mismatch");
  }
  for (const auto& c : point_constraints) {
    DYNOPT_ASSERT(c.fn && c.fn->numInputs() == pl.size(), "point constraint " + c.name);
    if (!(c.tau >= 0.0 && c.tau <= 1.0))
      throw InputError("point constraint '" + c.name + "': normalised time must be in [0, 1]");
    if (static_cast<int>(c.lower.size()) != c.fn->numOutputs() ||
        static_cast<int>(c.upper.size()) != c.fn->numOutputs())
      throw InputError("point constraint '" + c.name + "': bounds size mismatch");
  }
  for (const auto& c : endpoint_constraints) {
    DYNOPT_ASSERT(c.fn && c.fn->numInputs() == el.size(), "endpoint constraint " + c.name);
    if (static_cast<int>(c.lower.size()) != c.fn->numOutputs() ||
        static_cast<int>(c.upper.size()) != c.fn->numOutputs())
      throw InputError("endpoint constraint '" + c.name + "': bounds size mismatch");
  }
}

ProblemBuilder::ProblemBuilder(PlantPtr plant) {
  if (!plant) throw InputError("problem has no plant");
  p_.states = plant->states();
  p_.controls = plant->controls();
  p_.parameters = plant->parameters();
  p_.path_constraints = plant->pathConstraints();
  p_.plant = std::move(plant);
}

ProblemBuilder& ProblemBuilder::setTime(const TimeSpec& t) {
  p_.time = t;
  return *this;
}

int ProblemBuilder::setBounds(const std::string& pattern, const Bounds& b, BoundsPart part) {
  int n = 0;
  std::vector<std::string> all;
  for (auto* vs : {&p_.states, &p_.controls, &p_.parameters})
    for (auto& v : *vs) {
      all.push_back(v.name);
      if (!globMatch(pattern, v.name)) continue;
      ++n;
      switch (part) {
        case BoundsPart::All: v.bounds = b; break;
        case BoundsPart::Initial: v.initial = b; break;
        case BoundsPart::Final: v.final = b; break;
      }
    }
  if (n == 0)
    throw InputError("no variable matches '" + pattern + "'" + didYouMean(pattern, all));
  return n;
}

int ProblemBuilder::setGuess(const std::string& pattern, double value) {
  int n = 0;
  std::vector<std::string> all;
  for (auto* vs : {&p_.states, &p_.controls, &p_.parameters})
    for (auto& v : *vs) {
      all.push_back(v.name);
      if (globMatch(pattern, v.name)) {
        v.guess = value;
        ++n;
      }
    }
  if (n == 0)
    throw InputError("no variable matches '" + pattern + "'" + didYouMean(pattern, all));
  return n;
}

ProblemBuilder& ProblemBuilder::addCost(CostTerm c) {
  p_.costs.push_back(std::move(c));
  return *this;
}
ProblemBuilder& ProblemBuilder::addPathConstraint(PathConstraint c) {
  p_.path_constraints.push_back(std::move(c));
  return *this;
}
ProblemBuilder& ProblemBuilder::addPointConstraint(PointConstraint c) {
  p_.point_constraints.push_back(std::move(c));
  return *this;
}
int ProblemBuilder::tieControls(const std::string& from, const std::string& to, double sign) {
  using F = ControlTieError::Field;
  if (sign != 1.0 && sign != -1.0)
    throw ControlTieError(F::Sign, "must be 1 or -1 (u_to = sign * u_from)");
  std::vector<std::string> names;
  for (const auto& v : p_.controls) names.push_back(v.name);
  // the matches of a pattern with their star values
  auto matches = [&](const std::string& pattern, F field) {
    if (std::count(pattern.begin(), pattern.end(), '*') > 1 ||
        pattern.find('?') != std::string::npos)
      throw ControlTieError(field, "'" + pattern + "': give a control name or a pattern with "
                                   "one '*' (the '*' pairs the names)");
    std::vector<std::pair<int, std::string>> m;
    for (int c = 0; c < static_cast<int>(names.size()); ++c)
      if (auto s = starValue(pattern, names[c])) m.emplace_back(c, *s);
    if (m.empty())
      throw ControlTieError(field, "no control matches '" + pattern + "'" +
                                       didYouMean(pattern, names));
    return m;
  };
  if ((from.find('*') == std::string::npos) != (to.find('*') == std::string::npos))
    throw ControlTieError(F::To, "'from' and 'to' must both hold one '*' or both be names");
  const auto fm = matches(from, F::From), tm = matches(to, F::To);
  auto partner = [](const std::vector<std::pair<int, std::string>>& in, const std::string& s) {
    for (const auto& [c, v] : in)
      if (v == s) return c;
    return -1;
  };
  std::vector<ControlTie> add;
  for (const auto& [c, s] : tm) {
    const int f = partner(fm, s);
    if (f < 0)
      throw ControlTieError(F::To, "control '" + names[c] + "' has no partner: no control "
                                   "matching '" + from + "' has '*' = '" + s + "'");
    add.push_back({f, c, sign});
  }
  for (const auto& [c, s] : fm)
    if (partner(tm, s) < 0)
      throw ControlTieError(F::From, "control '" + names[c] + "' has no partner: no control "
                                     "matching '" + to + "' has '*' = '" + s + "'");
  Problem trial = p_;  // p_ changes only when every pair is accepted
  for (const auto& t : add) {
    if (t.from == t.to)
      throw ControlTieError(F::Tie, "ties control '" + names[t.to] + "' to itself");
    for (const auto& o : trial.control_ties) {
      if (o.to == t.to)
        throw ControlTieError(F::To, "control '" + names[t.to] + "' is tied twice (to '" +
                                         names[o.from] + "' and to '" + names[t.from] + "')");
      if (o.from == t.to)
        throw ControlTieError(F::To, "control '" + names[t.to] + "' is the source of a tie "
                                     "(of '" + names[o.to] + "'), so it cannot be tied itself "
                                     "(no chains); tie both to '" + names[t.from] + "'");
      if (o.to == t.from)
        throw ControlTieError(F::From, "control '" + names[t.from] + "' is itself tied (to '" +
                                           names[o.from] + "'; no chains); tie '" +
                                           names[t.to] + "' to '" + names[o.from] + "'");
    }
    // the free control's bounds so far against the tied control's, mapped through the sign
    const VariableInfo f = trial.freeControlInfo(t.from), &g = p_.controls[t.to];
    const std::pair<Bounds, Bounds> parts[3] = {
        {f.bounds, g.bounds},
        {f.bounds.intersect(f.initial), g.bounds.intersect(g.initial)},
        {f.bounds.intersect(f.final), g.bounds.intersect(g.final)}};
    const char* part_names[3] = {"", "initial ", "final "};
    for (int k = 0; k < 3; ++k) {
      const Bounds b = parts[k].first.intersect(mapped(parts[k].second, sign));
      if (!(b.lower <= b.upper))
        throw ControlTieError(F::Tie, std::string("the ") + part_names[k] + "bounds of '" +
                                          names[t.to] + "' " + text(parts[k].second) +
                                          " and of '" + names[t.from] + "' " +
                                          text(parts[k].first) + " do not intersect" +
                                          (sign > 0 ? "" : " through the sign -1"));
    }
    trial.control_ties.push_back(t);
  }
  p_.control_ties = std::move(trial.control_ties);
  return static_cast<int>(add.size());
}

ProblemBuilder& ProblemBuilder::addEndpointConstraint(EndpointConstraint c) {
  p_.endpoint_constraints.push_back(std::move(c));
  return *this;
}

Problem ProblemBuilder::build() const {
  p_.validate();
  return p_;
}

}  // namespace dynopt
