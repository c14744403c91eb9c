#include "engine/ocp/problem.hpp"

#include "engine/core/names.hpp"

namespace dynopt {

namespace {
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

void Problem::validate() const {
  if (!plant) throw InputError("problem has no plant");
  for (const auto* vs : {&states, &controls, &parameters})
    for (const auto& v : *vs) checkBounds(v);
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
ProblemBuilder& ProblemBuilder::addEndpointConstraint(EndpointConstraint c) {
  p_.endpoint_constraints.push_back(std::move(c));
  return *this;
}

Problem ProblemBuilder::build() const {
  p_.validate();
  return p_;
}

}  // namespace dynopt
