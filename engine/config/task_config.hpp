#pragma once
/// \file task_config.hpp
/// The typed task file: `TaskConfig` and its parts, the component kinds it is made of, and
/// `loadTask` (file + includes + `--set` -> typed config with marks).
///
/// Layout (every key has a default unless marked required; SI units):
/// ```yaml
/// name: double_integrator                     # run name (results folder, .sto header)
/// plant: { type: double_integrator }          # required; dynopt describe plant
/// problem:
///   time: { initial: 0.0, final: 1.0 }        # s; final: [lo, hi] = free final time
///   bounds: { "u": [-50, 50] }                # glob -> [lower, upper] over the whole motion
///   initial: { x: 0.0, v: 0.0 }               # glob -> value or [lo, hi] at t0
///   final: { x: 1.0, v: 0.0 }                 # glob -> value or [lo, hi] at tf
///   guess: { file: previous.sto }             # or { result: dir } and/or { values: {glob: v} }
///   costs: [ { type: control_effort, weight: 1.0 } ]
///   path_constraints: []
///   endpoint_constraints: []
///   point_constraints: [ { type: bounds, variable: x, at: 0.5, lower: 0.4 } ]  # at tau = 0.5
///   tied_controls: [ { from: "e/*_r", to: "e/*_l" } ]   # u_to = sign * u_from, not NLP variables
/// transcription: { type: hermite_simpson, intervals: 50 }
/// solver: { type: ipopt, hessian: exact, tolerance: 1.0e-8 }
/// output: { dir: results/double_integrator, write_sto: true, report: true }
/// ```
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/config/config_io.hpp"
#include "engine/config/registry.hpp"
#include "engine/ocp/plant.hpp"
#include "engine/ocp/problem.hpp"
#include "engine/solver/ipopt_solver.hpp"
#include "engine/transcription/transcription.hpp"

namespace dynopt {

/// Where a component was written, so builders can report errors at a precise key.
struct BuildLocation {
  const SourceMap* marks = nullptr;
  std::string path;  ///< key path of the component, e.g. "problem.costs[1]"
  /// Throws ConfigError at `path` + `rel` ("map[0].from", "variable"); InputError without marks.
  [[noreturn]] void fail(const std::string& rel, const std::string& what) const;
  std::string sub(const std::string& rel) const;
};

/// Plants are built first, from their config alone.
struct PlantContext : BuildLocation {
  std::filesystem::path base_dir;  ///< directory of the task file (for model files)
};

/// Costs and constraints resolve names against the plant.
struct GoalContext : BuildLocation {
  const Plant* plant = nullptr;
};

struct TranscriptionContext : BuildLocation {
  const Problem* problem = nullptr;
  HessianMode hessian = HessianMode::Exact;  ///< what the solver will ask for
};

struct SolverContext : BuildLocation {};

using TranscriptionPtr = std::unique_ptr<Transcription>;

using PlantComponent = Component<PlantPtr, PlantContext>;
using CostComponent = Component<CostTerm, GoalContext>;
using PathConstraintComponent = Component<PathConstraint, GoalContext>;
using EndpointConstraintComponent = Component<EndpointConstraint, GoalContext>;
using PointConstraintComponent = Component<PointConstraint, GoalContext>;
using TranscriptionComponent = Component<TranscriptionPtr, TranscriptionContext>;
using SolverComponent = Component<IpoptOptions, SolverContext>;

using PlantRegistry = Registry<PlantPtr, PlantContext>;
using CostRegistry = Registry<CostTerm, GoalContext>;
using PathConstraintRegistry = Registry<PathConstraint, GoalContext>;
using EndpointConstraintRegistry = Registry<EndpointConstraint, GoalContext>;
using PointConstraintRegistry = Registry<PointConstraint, GoalContext>;
using TranscriptionRegistry = Registry<TranscriptionPtr, TranscriptionContext>;
using SolverRegistry = Registry<IpoptOptions, SolverContext>;

/// Creates (once, in this order) the registries a task file uses: plant, cost,
/// path_constraint, endpoint_constraint, point_constraint, transcription, solver.
void createTaskRegistries(RegistrySet& reg);
PlantRegistry& plantRegistry(RegistrySet& reg);
CostRegistry& costRegistry(RegistrySet& reg);
PathConstraintRegistry& pathConstraintRegistry(RegistrySet& reg);
EndpointConstraintRegistry& endpointConstraintRegistry(RegistrySet& reg);
PointConstraintRegistry& pointConstraintRegistry(RegistrySet& reg);
TranscriptionRegistry& transcriptionRegistry(RegistrySet& reg);
SolverRegistry& solverRegistry(RegistrySet& reg);

/// `problem.time`.
struct TimeConfig {
  double initial = 0.0;                   ///< s
  Interval final = Interval::fixed(1.0);  ///< s; an interval means a free final time
  std::optional<double> final_guess;      ///< s; default: fixed value or interval midpoint

  template <class V>
  void visit(V& v) {
    v("initial", initial, "s", "initial time t0 (fixed)");
    v("final", final, "s", "final time tf: a value (fixed) or [lo, hi] (free final time)");
    v("final_guess", final_guess, "s", "initial guess of a free final time (null = midpoint)");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const TimeConfig&) const = default;
  TimeSpec spec() const;
};

/// `problem.guess.perturb`: a seeded, smooth perturbation of a guess read from a file or a
/// result folder (multi-start). Every state and control column v of the guess gets
/// \f$v(\tau) + a R_v (c_0 + c_1 \sin 2\pi\tau + c_2 \cos 2\pi\tau)/3\f$, with
/// \f$\tau\f$ the time normalised to [0, 1] over the guess, \f$c_i\f$ uniform in [-1, 1]
/// (drawn per variable from a 64-bit Mersenne Twister seeded with `seed`, in the order of the
/// plant's states then controls), \f$R_v\f$ the range (max - min) of v over the guess or, where
/// the guess is constant, the variable's bound range (no perturbation if that is infinite);
/// then clipped to the bounds. The harmonic form keeps a periodic guess periodic.
/// Deterministic for a seed.
struct GuessPerturbConfig {
  double amplitude = 0.0;  ///< a (-): 0 = no perturbation
  int seed = 0;

  template <class V>
  void visit(V& v) {
    v("amplitude", amplitude, "-",
      "perturbation size as a fraction of each variable's range over the guess (its bound "
      "range where the guess is constant); 0 = none",
      {.min = 0.0});
    v("seed", seed, "-", "seed of the perturbation (same seed = same perturbed guess)",
      {.min = 0.0});
  }
  bool operator==(const GuessPerturbConfig&) const = default;
};

/// `problem.guess`.
struct GuessConfig {
  FilePath file;             ///< CSV or .sto with a time column and named columns
  FilePath result;           ///< a previous run folder (its states.csv and controls.csv)
  NamedList<double> values;  ///< glob -> constant value (SI), applied before file/result
  FilePath nlp_point;        ///< a run's nlp_point.csv: warm start (primal and dual)
  GuessPerturbConfig perturb;  ///< perturbation of the file/result guess (multi-start)

  template <class V>
  void visit(V& v) {
    v("file", file, "-",
      "CSV or OpenSim .sto file (time column + variable columns), interpolated onto the grid");
    v("result", result, "-", "folder of a previous dynopt run (reads states.csv, controls.csv)");
    v("values", values, "SI", "constant guesses: variable name or glob -> value");
    v("nlp_point", nlp_point, "-",
      "nlp_point.csv of an earlier run of the same task and mesh: Ipopt starts from its "
      "variables and multipliers (warm_start_init_point); used only when every variable name "
      "matches, else the run says why and starts from the guess above; constraint multipliers "
      "are matched by name (0 for a constraint the point lacks, e.g. after removing a "
      "prescribed speed)");
    v("perturb", perturb, "-",
      "{amplitude, seed}: seeded smooth perturbation of the file/result guess (multi-start)");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const GuessConfig&) const = default;
};

/// One entry of `problem.tied_controls` (ProblemBuilder::tieControls).
struct TiedControlConfig {
  std::string from;
  std::string to;
  double sign = 1.0;

  template <class V>
  void visit(V& v) {
    v("from", from, "-", "the free control(s): a control name or a pattern with one '*'",
      {.required = true});
    v("to", to, "-",
      "the tied control(s): a name or a pattern with one '*'; each match equals sign times the "
      "'from' match whose '*' stands for the same text (one to one)",
      {.required = true});
    v("sign", sign, "-", "u_to = sign * u_from over the whole motion: 1 or -1");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const TiedControlConfig&) const = default;
};

/// `problem`.
struct ProblemConfig {
  TimeConfig time;
  NamedList<Interval> bounds;   ///< glob -> bounds over the whole motion
  NamedList<Interval> initial;  ///< glob -> value or bounds at t0
  NamedList<Interval> final;    ///< glob -> value or bounds at tf
  GuessConfig guess;
  std::vector<CostComponent> costs;
  std::vector<PathConstraintComponent> path_constraints;
  std::vector<EndpointConstraintComponent> endpoint_constraints;
  std::vector<PointConstraintComponent> point_constraints;
  std::vector<TiedControlConfig> tied_controls;

  template <class V>
  void visit(V& v) {
    v("time", time, "-", "time horizon");
    v("bounds", bounds, "SI",
      "variable name or glob -> [lower, upper] over the whole motion (later entries win)");
    v("initial", initial, "SI", "variable name or glob -> value or [lower, upper] at t0");
    v("final", final, "SI", "variable name or glob -> value or [lower, upper] at tf");
    v("guess", guess, "-", "initial guess (default: bound midpoints)");
    v("costs", costs, "-", "cost terms, summed (dynopt describe cost)");
    v("path_constraints", path_constraints, "-",
      "constraints at every mesh point (dynopt describe path_constraint)");
    v("endpoint_constraints", endpoint_constraints, "-",
      "constraints on initial/final values (dynopt describe endpoint_constraint)");
    v("point_constraints", point_constraints, "-",
      "constraints at one normalised time tau in [0, 1] inside the motion (dynopt describe "
      "point_constraint)");
    v("tied_controls", tied_controls, "-",
      "controls equal to others (u_to = sign * u_from, e.g. left = right excitations): they are "
      "not NLP variables (the free control's bounds become the intersection of the pair's); "
      "results still list every control");
  }
  bool operator==(const ProblemConfig&) const = default;
};

/// `output`.
struct OutputConfig {
  std::string dir;  ///< results folder; empty = results/<name> (relative to the current dir)
  bool write_sto = true;
  bool write_nlp_point = true;
  bool stationarity = true;
  bool report = true;

  template <class V>
  void visit(V& v) {
    v("dir", dir, "-",
      "results folder, relative to the current directory (empty = results/<name>)");
    v("write_sto", write_sto, "-", "also write solution.sto (OpenSim storage)");
    v("write_nlp_point", write_nlp_point, "-",
      "also write nlp_point.csv (Ipopt's final variables and multipliers, for "
      "problem.guess.nlp_point)");
    v("stationarity", stationarity, "-",
      "report in summary.json where Ipopt's final point fails optimality (the residual of the "
      "Lagrangian's gradient by variable and group, the constraints furthest outside their "
      "bounds); costs one gradient and Jacobian evaluation after the solve (with shooting, one "
      "integration with sensitivities)");
    v("report", report, "-",
      "write report.html after the run, a self-contained page with the summary, plots and an "
      "animation, for plants that have a report post step (dynopt describe post_step); "
      "false skips it (dynopt report DIR makes one later)");
  }
  bool operator==(const OutputConfig&) const = default;
};

/// A whole task file.
struct TaskConfig {
  std::string name = "task";
  PlantComponent plant;
  ProblemConfig problem;
  TranscriptionComponent transcription{"hermite_simpson"};
  SolverComponent solver{"ipopt"};
  OutputConfig output;

  template <class V>
  void visit(V& v) {
    v("name", name, "-", "run name (used for the default results folder and file headers)");
    v("plant", plant, "-", "the dynamical system (dynopt describe plant)", {.required = true});
    v("problem", problem, "-", "time, bounds, guess, costs and constraints");
    v("transcription", transcription, "-", "how the problem becomes an NLP");
    v("solver", solver, "-", "NLP solver and its options");
    v("output", output, "-", "what is written after a run");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const TaskConfig&) const = default;
};

/// A task read from a file, with the marks of every key.
struct LoadedTask {
  TaskConfig config;
  SourceMap marks;
  std::filesystem::path file;  ///< the task file as given
};

/// Reads a task file: YAML with marks, includes, `--set` overrides (KEY.PATH=VALUE, in order),
/// strict typed reading, and defaults filled in (output.dir). Throws ConfigError (an
/// InputError) with "FILE:LINE:COL: KEY.PATH: what is wrong".
LoadedTask loadTask(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                    const RegistrySet& reg);
/// The same from an already loaded tree (tests, sweeps).
LoadedTask readTask(const ConfigNode& root, const RegistrySet& reg,
                    const std::filesystem::path& file = {});

/// The fully resolved task as YAML (every default written), for config.resolved.yaml.
std::string resolvedYaml(const TaskConfig& task);

/// Schema of the task file layout (top-level keys and nested sections).
SchemaRows taskSchema(const RegistrySet& reg);

}  // namespace dynopt
