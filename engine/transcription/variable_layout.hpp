#pragma once
/// \file variable_layout.hpp
/// `VariableLayout`: where a transcription keeps its NLP variables — the free final time, the
/// states at their grid points, the controls (`ControlLayout`) and the static parameters — and
/// the services every transcription needs from it: the start point from a guess trajectory and
/// the largest violation at a point. Used by `DirectCollocation` and `ShootingTranscription`.
#include <functional>
#include <vector>

#include "engine/io/trajectory.hpp"
#include "engine/ocp/problem.hpp"
#include "engine/transcription/control_layout.hpp"
#include "engine/transcription/nlp.hpp"

namespace dynopt {

struct VariableLayout {
  int tf = -1;                            ///< final-time variable, -1 for a fixed final time
  std::vector<double> state_tau;          ///< normalised times of the state grid points
  std::vector<std::vector<int>> states;   ///< [point][state] variable ids
  ControlLayout controls;
  std::vector<int> parameters;            ///< [parameter] variable ids
};

/// Scaled value z of variable j for the physical value v (v = scale z + offset).
using ScaledFromPhysical = std::function<double(int j, double v)>;

/// Writes guess `g` into the start point z (scaled; z holds the default start point on entry):
/// the final time (the guess's last time, clamped to the final-time bounds), and every state,
/// control slot and parameter the guess names, interpolated linearly in normalised time (the
/// guess's own time range is mapped onto [0, 1], so a guess of another duration still fits) and
/// clamped to the variable's bounds. A free control the guess does not name takes the column of
/// a control tied to it (times the sign). Returns, per state, whether the guess named it.
std::vector<bool> applyGuess(const Trajectory& g, const Problem& problem,
                             const VariableLayout& layout, const Nlp& nlp,
                             const ScaledFromPhysical& scaled, std::vector<double>& z);

/// Largest violation of the constraint rows and the variable bounds at z, in the NLP's scaled
/// units: \f$\max(0,\ g_L - g,\ g - g_U,\ z_L - z,\ z - z_U)\f$; +inf when a constraint value is
/// not finite (a failed evaluation).
double maxViolation(Nlp& nlp, const double* z);

}  // namespace dynopt
