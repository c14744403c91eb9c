#pragma once
/// \file control_layout.hpp
/// `ControlLayout`: the control parameterisation shared by direct collocation (controls at the
/// mesh points, or control nodes) and the single and multiple shooting transcriptions — which
/// NLP variables hold which control at which slot, the interpolation between slots, and the
/// derivative of a plant control with respect to those variables.
///
/// **Free and tied controls.** With the problem's ties (`Problem::control_ties`) the plant's
/// controls are \f$u_c = s_c\, v_{f(c)}\f$: v are the *free* controls (the controls that are not
/// tied, in plant order), f(c) the free control behind c (c itself when c is free) and
/// \f$s_c = \pm 1\f$ the tie's sign (1 for a free control). Tied controls have no NLP variables.
/// A free control's variables carry `Problem::freeControlInfo` (its bounds intersected with those
/// of the controls tied to it).
///
/// **Slots.** Every free control i has one NLP variable \f$V_{k,i}\f$ per slot k = 0..S-1, at the
/// equally spaced normalised times \f$\tau_k = k/(S-1)\f$: a slot per collocation point
/// (`Kind::Points`, collocation with `controls: mesh`) or per control node (`Kind::Nodes`,
/// collocation with `controls: nodes` and both shooting transcriptions). Between slots the
/// control is linear (first-order hold): with \f$\sigma = \tau (S-1)\f$,
/// \f$m = \min(\lfloor\sigma\rfloor, S-2)\f$ and \f$a = \sigma - m\f$,
/// \f[ v_i(\tau) = (1-a)\,V_{m,i} + a\,V_{m+1,i}, \qquad
///     u_c(\tau) = s_c\, v_{f(c)}(\tau), \qquad
///     \frac{\partial u_c}{\partial V_{k,i}} = [i = f(c)]\; s_c\, w_k(\tau), \f]
/// \f$w_m = 1-a\f$, \f$w_{m+1} = a\f$, other weights 0; a within \f$10^{-14}\max(1, \sigma)\f$ of 0
/// or 1 (rounding of \f$\tau_k (S-1)\f$) snaps to the one slot, so at a slot's own time the
/// control is that slot's variable alone. The weights are
/// physical (per unit of the variable's physical value); a transcription multiplies them by the
/// variable's scale for derivatives with respect to the scaled NLP variable.
///
/// **Variables.** Slot k of free control i is bounded by the free control's bounds,
/// intersected with its initial bounds at k = 0 and its final bounds at k = S-1; it is scaled
/// from the whole-motion bounds (`scaling.hpp`) and starts at `midpointGuess` at \f$\tau_k\f$.
/// The transcription adds the variables (`addSlot`) where its variable order wants them:
/// collocation interleaves slot k with the states of point k, shooting adds all nodes after the
/// shooting-node states.
///
/// **Mixed layouts.** Collocation with `controls: nodes` may keep some controls on the points
/// (`mesh_controls`, e.g. the implicit accelerations `qdd/*`, which must follow the dynamics at
/// every point while the excitations take the paper's 16 nodes). Each free control then has the
/// slots of its own kind (`kind(i)`, `numSlots(i)`, `slotTau(i)`); a tie joins controls of one
/// kind only.
#include <array>
#include <string>
#include <vector>

#include "engine/ocp/problem.hpp"

namespace dynopt {

/// An NLP variable to be added: physical bounds and guess, v = scale * z + offset.
struct VariableSpec {
  std::string name;
  Bounds bounds;
  double guess = 0.0;
  double scale = 1.0;
  double offset = 0.0;
};

/// One term of a control's value: weight * (physical value of NLP variable `var`).
struct ControlTerm {
  int var = -1;
  double weight = 0.0;
};

/// The one or two terms of a control's value at an instant.
struct ControlTerms {
  std::array<ControlTerm, 2> terms;
  int count = 0;
  const ControlTerm* begin() const { return terms.data(); }
  const ControlTerm* end() const { return terms.data() + count; }
};

class ControlLayout {
 public:
  enum class Kind {
    Points,  ///< a slot per collocation point (variables named "u@k")
    Nodes    ///< a slot per control node (variables named "u#nodek")
  };

  ControlLayout() = default;
  /// Layout of the problem's controls on `slots` equally spaced slots (>= 2).
  ControlLayout(const Problem& problem, Kind kind, int slots);
  /// Mixed layout: plant control c on `points` point slots where on_points[c], else on `nodes`
  /// node slots (both >= 2). Throws InputError when a tie joins a point and a node control.
  ControlLayout(const Problem& problem, int points, int nodes, const std::vector<bool>& on_points);

  /// The kind of every control (uniform layouts only).
  Kind kind() const;
  int numControls() const { return static_cast<int>(source_.size()); }  ///< plant controls
  int numFree() const { return static_cast<int>(free_.size()); }
  int numTied() const { return numControls() - numFree(); }
  /// Slots and their normalised times (uniform layouts only).
  int numSlots() const { return static_cast<int>(slotTau().size()); }
  const std::vector<double>& slotTau() const;
  /// Kind, number of slots and normalised slot times (0 to 1) of free control i.
  Kind kind(int i) const { return kind_[i]; }
  int numSlots(int i) const { return static_cast<int>(slotTau(i).size()); }
  const std::vector<double>& slotTau(int i) const { return tau_[static_cast<int>(kind_[i])]; }

  /// Plant control of free control i.
  int plantControl(int i) const { return free_[i]; }
  /// Free control behind plant control c (f(c)) and its sign s_c.
  int freeIndex(int c) const { return source_[c].free; }
  double sign(int c) const { return source_[c].sign; }
  /// Bounds, scale and guess of free control i (Problem::freeControlInfo).
  const VariableInfo& freeInfo(int i) const { return info_[i]; }

  /// The NLP variable of free control i at slot k, before it is added.
  VariableSpec variable(int k, int i) const;
  /// Adds the variables of slot k (free controls in order) through add(VariableSpec) -> id;
  /// in a mixed layout, of the free controls of kind `only` alone.
  template <class Add>
  void addSlot(int k, Add&& add) {
    for (int i = 0; i < numFree(); ++i) var_[i][k] = add(variable(k, i));
  }
  template <class Add>
  void addSlot(Kind only, int k, Add&& add) {
    for (int i = 0; i < numFree(); ++i)
      if (kind_[i] == only) var_[i][k] = add(variable(k, i));
  }
  /// True when free controls of both kinds exist.
  bool mixed() const;
  /// The first tie of the problem that joins a control on the points with one on the nodes
  /// (on_points: one flag per plant control), or nullptr: such a tie has no layout.
  static const ControlTie* tieAcrossKinds(const Problem& problem,
                                          const std::vector<bool>& on_points);
  /// NLP variable of free control i at slot k (after addSlot).
  int var(int k, int i) const { return var_[i][k]; }

  /// Plant control c at normalised time tau as weighted NLP variables (sign included).
  ControlTerms terms(int c, double tau) const;

  /// "controls 2 free x 51, 0 tied", "controls 27 free x 16 nodes, 27 tied" or, mixed,
  /// "controls 27 free x 16 nodes + 23 free x 101, 27 tied", for layout summaries.
  std::string summary() const;

 private:
  struct Source {
    int free = 0;
    double sign = 1.0;
  };
  void init(const Problem& problem, int points, int nodes, const std::vector<bool>& on_points);
  std::array<std::vector<double>, 2> tau_;  // slot times per kind (Points, Nodes)
  std::vector<Kind> kind_;                   // per free control
  std::vector<int> free_;
  std::vector<Source> source_;
  std::vector<VariableInfo> info_;
  std::vector<std::vector<int>> var_;  // [free control][slot]
};

}  // namespace dynopt
