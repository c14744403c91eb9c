#pragma once
/// \file transcription.hpp
/// `Transcription`: turns a `Problem` into an `Nlp` and maps solver vectors back to
/// trajectories. Implemented by `DirectCollocation` (trapezoidal, Hermite–Simpson) and by the
/// CVODES shooting transcription.
#include <string>
#include <utility>
#include <vector>

#include "engine/function/nlp.hpp"
#include "engine/io/trajectory.hpp"

namespace dynopt {

class Transcription {
 public:
  virtual ~Transcription() = default;
  virtual Nlp& nlp() = 0;
  /// States, controls and parameters on the transcription's output grid (SI units).
  virtual Trajectory unpack(const double* z) const = 0;
  /// Sets the NLP start point from a guess trajectory (interpolated in normalised time,
  /// clamped to bounds; variables the guess does not name keep their default guess).
  virtual void setGuess(const Trajectory& guess) = 0;
  /// Human-readable layout: grid, variable and constraint counts, non-zeros.
  virtual std::string layoutSummary() const = 0;
  /// Largest violation of constraints and bounds at z (solver's scaled units).
  virtual double maxViolation(const double* z) = 0;
  /// Each cost term's contribution w_k N_k / D_k at z, in problem order.
  virtual std::vector<std::pair<std::string, double>> costTerms(const double* z) = 0;
  /// Final time at z (s).
  virtual double finalTime(const double* z) const = 0;
  /// Work counters of the transcription for the run summary (e.g. CVODES steps), name -> value.
  virtual std::vector<std::pair<std::string, double>> counters() const { return {}; }
  /// Why the last failed NLP evaluation failed, when the transcription knows (e.g. the
  /// integrator's message with the shooting interval and time); "" otherwise.
  virtual std::string lastEvaluationFailure() const { return ""; }
};

}  // namespace dynopt
