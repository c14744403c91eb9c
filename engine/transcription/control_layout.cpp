#include "engine/transcription/control_layout.hpp"

#include <algorithm>
#include <cmath>

#include "engine/transcription/scaling.hpp"

namespace dynopt {

ControlLayout::ControlLayout(const Problem& problem, Kind kind, int slots) : kind_(kind) {
  DYNOPT_ASSERT(slots >= 2, "a control layout needs at least two slots");
  for (int k = 0; k < slots; ++k) tau_.push_back(static_cast<double>(k) / (slots - 1));
  tau_.back() = 1.0;
  const int nu = problem.nu();
  source_.resize(nu);
  for (int c = 0; c < nu; ++c) {
    if (problem.tieOf(c)) continue;
    source_[c] = {static_cast<int>(free_.size()), 1.0};
    free_.push_back(c);
    info_.push_back(problem.freeControlInfo(c));
  }
  for (int c = 0; c < nu; ++c)
    if (const ControlTie* t = problem.tieOf(c)) source_[c] = {source_[t->from].free, t->sign};
  var_.assign(slots, std::vector<int>(free_.size(), -1));
}

VariableSpec ControlLayout::variable(int k, int i) const {
  const VariableInfo& v = info_[i];
  VariableSpec s;
  s.name = v.name + (kind_ == Kind::Points ? "@" : "#node") + std::to_string(k);
  s.bounds = v.bounds;
  if (k == 0) s.bounds = s.bounds.intersect(v.initial);
  if (k == numSlots() - 1) s.bounds = s.bounds.intersect(v.final);
  scaleFromBounds(v.bounds, v.scale, s.scale, s.offset);
  s.guess = midpointGuess(v, tau_[k]);
  return s;
}

ControlTerms ControlLayout::terms(int c, double tau) const {
  const int S = numSlots(), i = source_[c].free;
  const double sg = source_[c].sign;
  const double s = tau * (S - 1);
  const int m = std::clamp(static_cast<int>(std::floor(s)), 0, S - 2);
  const double a = s - m;
  // tau k/(S-1) of slot k gives sigma = k up to a few ulps of k
  const double snap = 1e-14 * std::max(1.0, s);
  ControlTerms t;
  if (a <= snap) {
    t.terms[t.count++] = {var_[m][i], sg};
  } else if (a >= 1.0 - snap) {
    t.terms[t.count++] = {var_[m + 1][i], sg};
  } else {
    t.terms[t.count++] = {var_[m][i], sg * (1.0 - a)};
    t.terms[t.count++] = {var_[m + 1][i], sg * a};
  }
  return t;
}

std::string ControlLayout::summary() const {
  return "controls " + std::to_string(numFree()) + " free x " + std::to_string(numSlots()) +
         (kind_ == Kind::Nodes ? " nodes" : "") + ", " + std::to_string(numTied()) + " tied";
}

}  // namespace dynopt
