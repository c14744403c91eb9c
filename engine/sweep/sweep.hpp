#pragma once
/// \file sweep.hpp
/// `dynopt sweep`: solve one task over a grid of config values.
///
/// A sweep file names a task file and one or more *axes*, each a config key path with a list
/// of values; the grid is their Cartesian product. The first axis is the *chain* axis: points
/// along it are solved in order and each is warm-started from the solved neighbour before it
/// (`problem.guess.result = <neighbour's result folder>`, clearing any `problem.guess.file` and
/// `problem.guess.nlp_point` of the task, which then seed only the first point of each chain). Chains (combinations of the other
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
#include <array>
#include <optional>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/config/config_io.hpp"

namespace dynopt {

/// What an axis passes to `--set`: its values, or their reciprocals.
enum class AxisTransform { None, Reciprocal };
template <>
struct EnumNames<AxisTransform> {
  static constexpr std::array<std::pair<AxisTransform, std::string_view>, 2> names{
      {{AxisTransform::None, "none"}, {AxisTransform::Reciprocal, "reciprocal"}}};
};

/// The fields of a sweep file, each written once in its `visit` (read strictly by the config
/// reader, so errors carry FILE:LINE:COL; `dynopt describe sweep` lists them). Members after
/// the visited ones are derived by loadSweepConfig.
struct SweepAxis {
  std::string key;                  ///< config key path, e.g. speech.frequency
  std::vector<std::string> values;  ///< as written in YAML (passed to --set verbatim)
  std::string label;                ///< axis label for tables and plots (default: key)
  /// What is passed to --set: the value itself, or its reciprocal (sweep a frequency f while
  /// setting a duration 1/f, e.g. problem.time.final).
  AxisTransform transform = AxisTransform::None;
  std::optional<std::string> chain_from_value;  ///< `chain_from:` as written
  template <class V>
  void visit(V& v) {
    v("key", key, "-", "task config key path the axis sets, e.g. problem.time.final",
      {.required = true});
    v("values", values, "units of the key",
      "the values, passed to --set as written (non-empty list)", {.required = true});
    v("label", label, "-", "axis label in tables and plots (default: the key)");
    v("transform", transform, "-",
      "none: pass the values; reciprocal: pass 1/value (sweep a frequency, set a duration)");
    v("chain_from", chain_from_value, "units of the key",
      "first axis only: the value the warm-start chains start from (one of the values; the "
      "chain splits into one upwards from it and one downwards from its neighbour below)");
  }
  void validate(const ConfigChecker& c) const;

  bool reciprocal = false;  ///< transform == Reciprocal
  /// Chain axis only: index of `chain_from` in the values (0 when not given). Each chain then
  /// splits in two independent chains, upwards from it and downwards from its neighbour below,
  /// both seeded by the task's own guess: a guess made for a mid value starts both near it, and
  /// twice as many chains share the cores.
  int chain_from = 0;
};

struct SweepPlot {
  std::string y;      ///< summary.json path (dot-separated), or FILE:path (another JSON file)
  std::string label;  ///< y-axis label (default: y)
  bool mark_min = true;
  template <class V>
  void visit(V& v) {
    v("y", y, "-", "metric: a dot path into summary.json, or FILE:dot.path into FILE",
      {.required = true});
    v("label", label, "-", "y-axis label (default: y)");
    v("mark_min", mark_min, "-", "mark the minimum of each line");
  }
};

/// Command run in every finished point (see the file comment).
struct SweepPost {
  std::vector<std::string> command;  ///< argv; "{dynopt}" and "{dir}" are substituted
  std::string creates;               ///< file (relative to the point folder) the command writes
  bool empty() const { return command.empty(); }
  template <class V>
  void visit(V& v) {
    v("command", command, "-",
      "argv of the command run in each finished point ({dynopt} and {dir} are substituted)");
    v("creates", creates, "-",
      "the file the command writes in the point folder (present = the point is done)");
  }
  void validate(const ConfigChecker& c) const;
};

/// `starts.chains`: the chain start alone, or also the reverse chains.
enum class StartChains { One, Both };
template <>
struct EnumNames<StartChains> {
  static constexpr std::array<std::pair<StartChains, std::string_view>, 2> names{
      {{StartChains::One, "one"}, {StartChains::Both, "both"}}};
};

/// `starts:` of a sweep file (see the file comment).
struct SweepStarts {
  StartChains chains = StartChains::One;
  bool guess = false;       ///< a start from the task's guess
  int perturbed = 0;        ///< K perturbed starts
  int seed = 1;             ///< base seed of the perturbations (>= 0)
  double amplitude = 0.1;   ///< problem.guess.perturb.amplitude (fraction of each variable's
                            ///< range over the perturbed guess)
  template <class V>
  void visit(V& v) {
    v("chains", chains, "-", "one: the warm-start chain; both: also the reverse chains");
    v("guess", guess, "-", "also a start from the task's own guess");
    v("perturbed", perturbed, "-", "K seeded perturbed starts", {.min = 0, .max = 1000000});
    v("seed", seed, "-", "base seed of the perturbations", {.min = 0, .max = 1000000});
    v("amplitude", amplitude, "-",
      "perturbation size, a fraction of each variable's range over the guess",
      {.min = 0.0, .min_exclusive = true});
  }

  bool enabled = false;  ///< a `starts` map was written (derived by loadSweepConfig)
  bool both = false;     ///< chains == Both (derived)
};

/// `finish:` of a sweep file: a command run once at the end, after the table.
struct SweepFinish {
  std::vector<std::string> command;  ///< argv; "{dynopt}" and "{dir}" (the sweep folder)
  template <class V>
  void visit(V& v) {
    v("command", command, "-",
      "argv run once after the table ({dynopt} and {dir} = the sweep folder are substituted)");
  }
  void validate(const ConfigChecker& c) const;
};

struct SweepConfig {
  FilePath task;       ///< task file (relative to the sweep file), stored absolute
  std::string output;  ///< sweep folder (relative paths: to the working directory)
  int jobs = 0;        ///< parallel processes; 0 = number of cores
  std::vector<SweepAxis> axes;
  NamedList<std::string> set;        ///< overrides for every point (key path -> value)
  std::vector<std::string> metrics;  ///< extra summary.json paths (or FILE:path) per point
  std::vector<SweepPlot> plots;
  SweepPost post;                    ///< optional per-point post-processing
  SweepStarts starts;                ///< multi-start per point (off by default)
  /// Optional command run once in the end, after the table (`finish: {command: [...]}`;
  /// "{dynopt}" and "{dir}" = the sweep folder are substituted), e.g. a summary of the grid
  /// (`dynopt speech rate-map {dir}`). A failure is reported and changes nothing else.
  SweepFinish finish;
  /// Write report.html (`dynopt report`: the table's metrics against the first axis, each
  /// point linked to its own report.html, written then, after the post-processing).
  bool report = true;
  template <class V>
  void visit(V& v) {
    v("task", task, "-", "the task file to sweep (relative to this file)", {.required = true});
    v("output", output, "-",
      "sweep folder (relative to the working directory; default results/<sweep file stem>)");
    v("jobs", jobs, "-", "parallel processes; 0 = number of cores", {.min = 0});
    v("axes", axes, "-",
      "the grid's axes (non-empty list); the first is the warm-start chain axis");
    v("set", set, "-", "key path -> value overrides applied to every point");
    v("metrics", metrics, "-", "extra table columns: summary.json dot paths or FILE:dot.path");
    v("plots", plots, "-", "one SVG per entry: the metric against the first axis");
    v("post", post, "-", "command run in each finished point (see dynopt sweep --help)");
    v("starts", starts, "-",
      "multi-start per point: {chains: one|both, guess, perturbed: K, seed, amplitude} (off "
      "when absent)");
    v("finish", finish, "-", "{command: [...]} run once after the table");
    v("report", report, "-", "write report.html (dynopt report) at the end");
  }
  void validate(const ConfigChecker& c) const;

  std::string file;                     ///< the sweep file itself (for messages)
  std::vector<std::string> overrides;   ///< the command line's --set, after `set`
};

/// Largest grid a sweep file may describe (points = product of the axes' lengths). Each point is
/// a whole solve; a larger grid is almost surely a mistake, and listing it would take long.
inline constexpr size_t kMaxSweepPoints = 10000;

/// Reads a sweep file (includes allowed) strictly with the config reader: unknown keys, wrong
/// types, empty axes, a missing task file, a grid larger than kMaxSweepPoints -> ConfigError
/// with FILE:LINE:COL. `overrides` are the command line's --set for every point.
SweepConfig loadSweepConfig(const std::string& path, const std::vector<std::string>& overrides);

/// One grid point: indices along each axis and its result folder.
struct SweepPoint {
  std::vector<int> index;
  std::string dir;
};
/// The `key=value` overrides a point's run gets (axis values, reciprocal applied, then `set`).
std::vector<std::string> pointOverrides(const SweepConfig& cfg, const std::vector<int>& index);
/// The corners of the grid (first or last value of each axis; an axis of one value has one),
/// each as indices along the axes: 2^m of them for m axes with more than one value (m <= 13
/// within kMaxSweepPoints).
std::vector<std::vector<int>> sweepCorners(const SweepConfig& cfg);
/// Grid points in chain order (chain-axis index fastest within a chain).
std::vector<std::vector<SweepPoint>> sweepChains(const SweepConfig& cfg);

/// Runs the sweep with the given dynopt executable; returns 0 if every point converged, 3 if
/// some did not, 2 for bad input. Progress lines go to stderr.
int runSweep(const SweepConfig& cfg, const std::string& dynopt_exe, bool force_table = true);

/// Writes table.csv, table.json and the plots from whatever points have results.
void writeSweepTable(const SweepConfig& cfg);

}  // namespace dynopt
