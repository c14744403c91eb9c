#pragma once
/// \file study.hpp
/// `Study`: a loaded task turned into plant -> Problem -> Transcription -> initial guess ->
/// IpoptSolver -> Solution, and `runTask`, everything `dynopt run` does after loading (a sweep
/// can call it once per process with its own overrides).
///
/// Every mistake that can be found before solving is found in the constructor (unknown names,
/// empty bounds, missing guess files, options Ipopt would reject, an exact Hessian the
/// transcription cannot provide) and thrown as ConfigError "FILE:LINE:COL: KEY.PATH: what".
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/config/task_config.hpp"
#include "engine/function/derivative_check.hpp"
#include "engine/io/solution.hpp"

namespace dynopt {

/// Sink for progress and report lines (default: stderr).
using LogSink = std::function<void(const std::string&)>;

class Study {
 public:
  /// Builds plant, problem, solver options, transcription and initial guess.
  Study(const LoadedTask& task, const RegistrySet& reg, LogSink log = {});
  ~Study();
  Study(const Study&) = delete;
  Study& operator=(const Study&) = delete;

  const TaskConfig& config() const { return task_.config; }
  const SourceMap& marks() const { return task_.marks; }
  const Plant& plant() const { return *plant_; }
  const Problem& problem() const { return problem_; }
  Transcription& transcription() { return *transcription_; }
  const IpoptOptions& solverOptions() const { return ipopt_; }
  ProblemSize size() const;
  /// Seconds spent in the constructor.
  double setupSeconds() const { return setup_seconds_; }
  /// Where the initial guess came from ("bound midpoints", "file X", "result folder X").
  const std::string& guessSource() const { return guess_source_; }

  /// The `dynopt check` report: plant, time, variables with bounds, costs, constraints,
  /// transcription layout, solver.
  std::string describe() const;

  /// The initial guess's largest constraint and bound violations (NLP units: defects are
  /// scaled by their state's scale), `top` of each, as report lines for `dynopt check`.
  std::string guessViolations(int top = 5);

  /// Compares the NLP's derivatives with finite differences at the start point (central
  /// differences, then a Richardson step sweep on failing columns: derivative_check.hpp).
  DerivativeReport checkDerivatives(const DerivativeCheckOptions& opt = {});

  /// Solves from the initial guess; honours `stopRequested()` (status "interrupted").
  Solution solve();

 private:
  void buildProblem(const RegistrySet& reg);
  void buildGuess();
  void loadWarmStart();
  /// problem.guess.perturb applied to the guess read from a file or result (GuessPerturbConfig).
  void perturbGuess(Trajectory& guess, double amplitude, std::uint64_t seed) const;
  void log(const std::string& line) const;

  LoadedTask task_;
  LogSink log_;
  PlantPtr plant_;
  Problem problem_;
  IpoptOptions ipopt_;
  TranscriptionPtr transcription_;
  std::string guess_source_ = "bound midpoints";
  std::optional<NlpPoint> warm_start_;  ///< from problem.guess.nlp_point, when it matches
  double setup_seconds_ = 0.0;
  std::optional<DerivativeReport> derivative_report_;
};

/// Options of `runTask`.
struct RunOptions {
  bool force = false;              ///< replace an existing results folder
  bool check_derivatives = false;  ///< FD check at the start point (reported, not fatal)
  LogSink log;                     ///< default: stderr
};

struct RunOutcome {
  Solution solution;
  std::filesystem::path dir;  ///< the results folder written
  int exit_code = 0;          ///< 0 converged, 3 not converged (the CLI's convention)
  std::vector<std::string> failed_post_steps;  ///< post steps that threw (post_steps.hpp)
};

/// Checks the results folder is free, builds the study, optionally checks derivatives,
/// solves and writes the results folder atomically, then runs the registered post steps
/// (engine/study/post_steps.hpp) on it. Throws InputError for bad input (nothing
/// written); solver failures are reported in the outcome (exit code 3).
RunOutcome runTask(const LoadedTask& task, const RegistrySet& reg, const RunOptions& opt);

}  // namespace dynopt
