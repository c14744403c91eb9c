#pragma once
/// \file sweep.hpp
/// `dynopt sweep`: solve one task over a grid of config values.
///
/// A sweep file names a task file and one or more *axes*, each a config key path with a list
/// of values; the grid is their Cartesian product. The first axis is the *chain* axis: points
/// along it are solved in order and each is warm-started from the solved neighbour before it
/// (`problem.guess.result = <neighbour's result folder>`, clearing any `problem.guess.file` of the
/// task, which then seeds only the first point of each chain). Chains (combinations of the other
/// axes) are independent and run in parallel child processes (Ipopt 3.11 is not thread-safe),
/// up to `jobs` at a time; under MPI (`mpirun -n K dynopt sweep ...`) rank r takes the chains
/// c with c mod K = r and rank 0 gathers the table. Every point is an ordinary `dynopt run`
/// with its own atomic result folder, so an interrupted sweep keeps its finished points and a
/// rerun skips them (a point is finished when its folder has a summary.json, converged or not).
/// Outputs in the sweep folder: `table.csv`, `table.json`, one SVG plot per requested metric
/// (metric against the chain axis, one line per combination of the other axes, the minimum of
/// each line marked), `report.html` (unless `report: false`; `dynopt report DIR`) and the
/// points' result folders with their logs under `points/` (a sweep folder of the earlier
/// layout, points beside the table, is moved into it on the next run).
///
/// **Post-processing and metric files.** An optional `post` command runs in each point once its
/// run has finished (before the chain moves on), e.g. `post: {command: ["{dynopt}", "speech",
/// "metrics", "{dir}"], creates: speech_metrics.json}` (`{dynopt}` = the dynopt executable,
/// `{dir}` = the point's result folder). It is skipped when the point folder already holds the
/// `creates` file, so a resumed sweep post-processes only the points that lack it. A metric or
/// plot path is a dot path into the point's summary.json, or `FILE:dot.path` into another JSON
/// file of the point folder (e.g. `speech_metrics.json:energy.per_cycle_J`).
///
/// **Multi-start** (`starts:`, off by default; without it a sweep runs exactly as above). Each
/// point is solved from several starts, each an ordinary run in
/// `points/<point>.starts/<start>/`, and the point folder becomes a copy of the start with the
/// lowest objective among those that converged (else of the `chain` start), with `starts.json`
/// listing every start's status, objective, iterations and warm start, the best start and the
/// spread (max - min) / min of the converged objectives. The starts:
///  - `chain`: the warm-start chain above, unchanged (so the multi-start best is never above
///    the single-start result of the same binary);
///  - `reverse` (`chains: both`): the chain run back the other way, each point warm-started from
///    the final (best) result of the point after it in its chain: a point of a chain that goes
///    up along the axis gets a start from the point above it, and vice versa; the chain's last
///    point has no reverse start;
///  - `guess` (`guess: true`): the task's own guess (skipped, status `same_as_chain`, where the
///    chain start had no warm start);
///  - `perturbed_1..K` (`perturbed: K`): the better converged of `chain` and `guess` (else the
///    task's guess) perturbed by `problem.guess.perturb` with amplitude `amplitude` and a seed
///    drawn from `seed`, the point's grid position and k.
/// Every start's inputs depend only on results that precede it in this order, so the outcome
/// does not depend on `jobs` or on the order the processes finish, and an interrupted sweep
/// resumes start by start (a start is finished when its folder has a summary.json).
#include <string>
#include <vector>

namespace dynopt {

struct SweepAxis {
  std::string key;                  ///< config key path, e.g. speech.frequency
  std::vector<std::string> values;  ///< as written in YAML (passed to --set verbatim)
  std::string label;                ///< axis label for tables and plots
  /// What is passed to --set: the value itself, or its reciprocal (sweep a frequency f while
  /// setting a duration 1/f, e.g. problem.time.final).
  bool reciprocal = false;
  /// Chain axis only: index of the value the warm-start chains start from (`chain_from:` in
  /// the file, one of the values). Each chain then splits in two independent chains, upwards
  /// from it and downwards from its neighbour below, both seeded by the task's own guess: a
  /// guess made for a mid value starts both near it, and twice as many chains share the cores.
  int chain_from = 0;
};

struct SweepPlot {
  std::string y;      ///< summary.json path (dot-separated), or FILE:path (another JSON file)
  std::string label;  ///< y-axis label
  bool mark_min = true;
};

/// Command run in every finished point (see the file comment).
struct SweepPost {
  std::vector<std::string> command;  ///< argv; "{dynopt}" and "{dir}" are substituted
  std::string creates;               ///< file (relative to the point folder) the command writes
  bool empty() const { return command.empty(); }
};

/// `starts:` of a sweep file (see the file comment).
struct SweepStarts {
  bool enabled = false;     ///< a `starts` map was given
  bool both = false;        ///< chains: both (add the reverse chains) | one
  bool guess = false;       ///< a start from the task's guess
  int perturbed = 0;        ///< K perturbed starts
  int seed = 1;             ///< base seed of the perturbations (>= 0)
  double amplitude = 0.1;   ///< problem.guess.perturb.amplitude (fraction of each variable's
                            ///< range over the perturbed guess)
};

struct SweepConfig {
  std::string file;       ///< the sweep file itself (for messages)
  std::string task;       ///< task file (absolute or relative to the sweep file)
  std::string output;     ///< sweep folder (relative paths: to the working directory)
  int jobs = 0;           ///< parallel processes; 0 = number of cores
  std::vector<SweepAxis> axes;
  std::vector<std::string> set;      ///< extra "key=value" overrides for every point
  std::vector<std::string> metrics;  ///< extra summary.json paths (or FILE:path) per point
  std::vector<SweepPlot> plots;
  SweepPost post;                    ///< optional per-point post-processing
  SweepStarts starts;                ///< multi-start per point (off by default)
  /// Optional command run once in the end, after the table (`finish: {command: [...]}`;
  /// "{dynopt}" and "{dir}" = the sweep folder are substituted), e.g. a summary of the grid
  /// (`dynopt speech rate-map {dir}`). A failure is reported and changes nothing else.
  std::vector<std::string> finish;
  /// Write report.html (`dynopt report`: the table's metrics against the first axis, each
  /// point linked to its own report.html, written then, after the post-processing).
  bool report = true;
};

/// Reads a sweep file strictly (unknown keys, wrong types, empty axes -> InputError with
/// file:line:col).
SweepConfig loadSweepConfig(const std::string& path, const std::vector<std::string>& overrides);

/// One grid point: indices along each axis and its result folder.
struct SweepPoint {
  std::vector<int> index;
  std::string dir;
};
/// The `key=value` overrides a point's run gets (axis values, reciprocal applied, then `set`).
std::vector<std::string> pointOverrides(const SweepConfig& cfg, const std::vector<int>& index);
/// Grid points in chain order (chain-axis index fastest within a chain).
std::vector<std::vector<SweepPoint>> sweepChains(const SweepConfig& cfg);

/// Runs the sweep with the given dynopt executable; returns 0 if every point converged, 3 if
/// some did not, 2 for bad input. Progress lines go to stderr.
int runSweep(const SweepConfig& cfg, const std::string& dynopt_exe, bool force_table = true);

/// Writes table.csv, table.json and the plots from whatever points have results.
void writeSweepTable(const SweepConfig& cfg);

/// `dynopt sweep` entry point (argv after the subcommand).
int sweepMain(int argc, char** argv, const std::string& dynopt_exe);

}  // namespace dynopt
