#include "engine/transcription/control_layout.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/error.hpp"
#include "engine/transcription/scaling.hpp"

namespace dynopt {

namespace {

std::vector<double> slotTimes(int slots) {
  std::vector<double> tau;
  for (int k = 0; k < slots; ++k) tau.push_back(static_cast<double>(k) / (slots - 1));
  tau.back() = 1.0;
  return tau;
}

}  // namespace

ControlLayout::ControlLayout(const Problem& problem, Kind kind, int slots) {
  DYNOPT_ASSERT(slots >= 2, "a control layout needs at least two slots");
  init(problem, kind == Kind::Points ? slots : 0, kind == Kind::Nodes ? slots : 0,
       std::vector<bool>(problem.nu(), kind == Kind::Points));
}

ControlLayout::ControlLayout(const Problem& problem, int points, int nodes,
                             const std::vector<bool>& on_points) {
  DYNOPT_ASSERT(points >= 2 && nodes >= 2, "a control layout needs at least two slots");
  DYNOPT_ASSERT(static_cast<int>(on_points.size()) == problem.nu(), "one flag per control");
  init(problem, points, nodes, on_points);
}

void ControlLayout::init(const Problem& problem, int points, int nodes,
                         const std::vector<bool>& on_points) {
  if (points > 0) tau_[static_cast<int>(Kind::Points)] = slotTimes(points);
  if (nodes > 0) tau_[static_cast<int>(Kind::Nodes)] = slotTimes(nodes);
  const int nu = problem.nu();
  source_.resize(nu);
  for (int c = 0; c < nu; ++c) {
    if (problem.tieOf(c)) continue;
    source_[c] = {static_cast<int>(free_.size()), 1.0};
    free_.push_back(c);
    kind_.push_back(on_points[c] ? Kind::Points : Kind::Nodes);
    info_.push_back(problem.freeControlInfo(c));
  }
  for (int c = 0; c < nu; ++c)
    if (const ControlTie* t = problem.tieOf(c)) source_[c] = {source_[t->from].free, t->sign};
  if (const ControlTie* t = tieAcrossKinds(problem, on_points))
    throw InputError("control '" + problem.controls[t->to].name + "' is tied to '" +
                     problem.controls[t->from].name + "', but only one of the two is in "
                     "transcription.mesh_controls: tied controls share one parameterisation");
  for (int i = 0; i < numFree(); ++i) var_.emplace_back(numSlots(i), -1);
}

ControlLayout::Kind ControlLayout::kind() const {
  DYNOPT_ASSERT(!mixed(), "kind() of a mixed control layout");
  return tau_[static_cast<int>(Kind::Points)].empty() ? Kind::Nodes : Kind::Points;
}

const std::vector<double>& ControlLayout::slotTau() const { return tau_[static_cast<int>(kind())]; }

const ControlTie* ControlLayout::tieAcrossKinds(const Problem& problem,
                                                const std::vector<bool>& on_points) {
  for (const ControlTie& t : problem.control_ties)
    if (on_points[t.from] != on_points[t.to]) return &t;
  return nullptr;
}

bool ControlLayout::mixed() const {
  return std::any_of(kind_.begin(), kind_.end(), [](Kind k) { return k == Kind::Points; }) &&
         std::any_of(kind_.begin(), kind_.end(), [](Kind k) { return k == Kind::Nodes; });
}

VariableSpec ControlLayout::variable(int k, int i) const {
  const VariableInfo& v = info_[i];
  VariableSpec s;
  s.name = v.name + (kind_[i] == Kind::Points ? "@" : "#node") + std::to_string(k);
  s.bounds = v.bounds;
  if (k == 0) s.bounds = s.bounds.intersect(v.initial);
  if (k == numSlots(i) - 1) s.bounds = s.bounds.intersect(v.final);
  scaleFromBounds(v.bounds, v.scale, s.scale, s.offset);
  s.guess = midpointGuess(v, slotTau(i)[k]);
  return s;
}

ControlTerms ControlLayout::terms(int c, double tau) const {
  const int i = source_[c].free, S = numSlots(i);
  const double sg = source_[c].sign;
  const double s = tau * (S - 1);
  const int m = std::clamp(static_cast<int>(std::floor(s)), 0, S - 2);
  const double a = s - m;
  // tau k/(S-1) of slot k gives sigma = k up to a few ulps of k
  const double snap = 1e-14 * std::max(1.0, s);
  ControlTerms t;
  if (a <= snap) {
    t.terms[t.count++] = {var_[i][m], sg};
  } else if (a >= 1.0 - snap) {
    t.terms[t.count++] = {var_[i][m + 1], sg};
  } else {
    t.terms[t.count++] = {var_[i][m], sg * (1.0 - a)};
    t.terms[t.count++] = {var_[i][m + 1], sg * a};
  }
  return t;
}

std::string ControlLayout::summary() const {
  int points = 0, nodes = 0;
  for (Kind k : kind_) (k == Kind::Points ? points : nodes)++;
  const auto& tp = tau_[static_cast<int>(Kind::Points)];
  const auto& tn = tau_[static_cast<int>(Kind::Nodes)];
  std::string s;
  auto part = [&](int n, std::size_t slots, const char* unit) {
    s += (s.empty() ? "controls " : " + ") + std::to_string(n) + " free x " +
         std::to_string(slots) + unit;
  };
  if (nodes > 0 || (points == 0 && !tn.empty())) part(nodes, tn.size(), " nodes");
  if (points > 0 || (nodes == 0 && !tp.empty())) part(points, tp.size(), "");
  return s + ", " + std::to_string(numTied()) + " tied";
}

}  // namespace dynopt
