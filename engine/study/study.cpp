#include "engine/study/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <optional>
#include <sstream>

#include "engine/config/config_node.hpp"
#include "engine/core/timer.hpp"
#include "engine/ocp/fd_hessian_plant.hpp"
#include "engine/io/result_writer.hpp"
#include "engine/io/table_io.hpp"
#include "engine/study/post_steps.hpp"

namespace dynopt {

namespace fs = std::filesystem;

namespace {

std::string boundsText(const Bounds& b) {
  if (b.lower == b.upper) return "= " + formatNumber(b.lower);
  if (b.lower == -kInf && b.upper == kInf) return "free";
  return "[" + formatNumber(b.lower) + ", " + formatNumber(b.upper) + "]";
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// Makes names unique: "a", "a" -> "a", "a#2".
void uniquify(std::vector<std::string>& names) {
  std::map<std::string, int> seen;
  for (auto& n : names) {
    const int k = ++seen[n];
    if (k > 1) n += "#" + std::to_string(k);
  }
}

/// Runs f; a plain InputError (no location yet) is re-thrown at `path`.
template <class F>
auto located(const SourceMap& marks, const std::string& path, F&& f) {
  try {
    return f();
  } catch (const ConfigError&) {
    throw;
  } catch (const InputError& e) {
    marks.fail(path, e.what());
  }
}

/// Builds the goals of `problem.<key>` (costs or constraints) in order, names the unnamed
/// ones after their type, makes the names unique and hands each to `add`.
template <class Product, class Add>
void buildGoals(const RegistrySet& reg, const std::vector<Component<Product, GoalContext>>& list,
                const std::string& key, GoalContext& g, Add add) {
  std::vector<Product> built;
  std::vector<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    g.path = indexPath("problem." + key, i);
    built.push_back(reg.get<Product, GoalContext>().build(list[i], g, g.marks, g.path));
    if (built.back().name.empty()) built.back().name = list[i].type;
    names.push_back(built.back().name);
  }
  uniquify(names);
  for (size_t i = 0; i < built.size(); ++i) {
    built[i].name = names[i];
    add(std::move(built[i]));
  }
}

}  // namespace

Study::Study(const LoadedTask& task, const RegistrySet& reg, LogSink log)
    : task_(task), log_(std::move(log)) {
  Stopwatch sw;
  buildProblem(reg);
  buildGuess();
  loadWarmStart();
  setup_seconds_ = sw.seconds();
}

Study::~Study() = default;

void Study::log(const std::string& line) const {
  if (log_)
    log_(line);
  else
    std::cerr << line << '\n';
}

void Study::buildProblem(const RegistrySet& reg) {
  const TaskConfig& c = task_.config;
  const SourceMap& m = task_.marks;

  PlantContext pctx;
  pctx.marks = &m;
  pctx.path = "plant";
  pctx.base_dir = task_.file.has_parent_path() ? task_.file.parent_path() : fs::path(".");
  plant_ = reg.get<PlantPtr, PlantContext>().build(c.plant, pctx, &m, "plant");
  if (!plant_) throw InternalError("plant builder returned nothing");

  // solver options first: the plant's Hessians and the transcription depend on the Hessian mode
  SolverContext sctx;
  sctx.marks = &m;
  sctx.path = "solver";
  ipopt_ = reg.get<IpoptOptions, SolverContext>().build(c.solver, sctx, &m, "solver");
  if (ipopt_.finite_difference_hessian) {
    if (ipopt_.hessian != HessianMode::Exact)
      m.fail("solver.finite_difference_hessian", "needs solver.hessian: exact");
    plant_ = std::make_shared<FiniteDifferenceHessianPlant>(plant_);
  }

  ProblemBuilder b(plant_);
  b.setTime(c.problem.time.spec());
  // the structured bindings are init-captured (clang 14 cannot capture them, C++20 P1091)
  const auto applyBounds = [&](const NamedList<Interval>& list, const std::string& key,
                               BoundsPart part) {
    for (const auto& [glob, iv] : list.items)
      located(m, joinPath("problem." + key, glob),
              [&, &glob = glob, &iv = iv] { return b.setBounds(glob, iv.bounds(), part); });
  };
  applyBounds(c.problem.bounds, "bounds", BoundsPart::All);
  applyBounds(c.problem.initial, "initial", BoundsPart::Initial);
  applyBounds(c.problem.final, "final", BoundsPart::Final);
  for (const auto& [glob, v] : c.problem.guess.values.items)
    located(m, joinPath("problem.guess.values", glob),
            [&, &glob = glob, &v = v] { return b.setGuess(glob, v); });
  for (size_t i = 0; i < c.problem.tied_controls.size(); ++i) {  // after the bounds
    const TiedControlConfig& t = c.problem.tied_controls[i];
    const std::string at = indexPath("problem.tied_controls", i);
    try {
      b.tieControls(t.from, t.to, t.sign);
    } catch (const ControlTieError& e) {
      using F = ControlTieError::Field;
      m.fail(e.field == F::Tie ? at : joinPath(at, e.field == F::From ? "from"
                                                   : e.field == F::To ? "to"
                                                                      : "sign"),
             e.what());
    }
  }

  // costs and constraints
  GoalContext g;
  g.marks = &m;
  g.plant = plant_.get();
  buildGoals(reg, c.problem.costs, "costs", g, [&](CostTerm t) { b.addCost(std::move(t)); });
  buildGoals(reg, c.problem.path_constraints, "path_constraints", g,
             [&](PathConstraint p) { b.addPathConstraint(std::move(p)); });
  buildGoals(reg, c.problem.endpoint_constraints, "endpoint_constraints", g,
             [&](EndpointConstraint e) { b.addEndpointConstraint(std::move(e)); });
  buildGoals(reg, c.problem.point_constraints, "point_constraints", g,
             [&](PointConstraint p) { b.addPointConstraint(std::move(p)); });
  problem_ = located(m, "problem", [&] { return b.build(); });

  TranscriptionContext tctx;
  tctx.marks = &m;
  tctx.path = "transcription";
  tctx.problem = &problem_;
  tctx.hessian = ipopt_.hessian;
  transcription_ = reg.get<TranscriptionPtr, TranscriptionContext>().build(c.transcription, tctx,
                                                                           &m, "transcription");
  if (!transcription_) throw InternalError("transcription builder returned nothing");
  if (ipopt_.hessian == HessianMode::Exact && !transcription_->nlp().hasHessian())
    m.fail(m.has("solver.hessian") ? "solver.hessian" : "solver",
           "an exact Hessian is not available for this plant/transcription (" +
               c.transcription.type + "); set solver.hessian: limited_memory");
}

void Study::buildGuess() {
  const GuessConfig& g = task_.config.problem.guess;
  const SourceMap& m = task_.marks;
  std::vector<Table> tables;
  std::string key;
  if (!g.file.empty()) {
    key = "problem.guess.file";
    std::error_code ec;
    if (!fs::is_regular_file(g.file.path, ec))
      m.fail(key, "cannot read the guess file '" + g.file.path + "' (" +
                      (fs::exists(g.file.path, ec) ? "not a regular file" : "no such file") + ")");
    try {
      tables.push_back(readTable(g.file.path));
    } catch (const InputError& e) {
      throw ConfigError(std::string(e.what()) + " (guess file of " + m.key(key).str() + ": " + key +
                        ")");
    }
    guess_source_ = "file " + g.file.path;
  } else if (!g.result.empty()) {
    key = "problem.guess.result";
    std::error_code ec;
    if (!fs::is_directory(g.result.path, ec))
      m.fail(key, "'" + g.result.path + "' is not a results folder");
    for (const char* f : {"states.csv", "controls.csv"}) {
      const fs::path p = fs::path(g.result.path) / f;
      if (!fs::is_regular_file(p, ec)) m.fail(key, "the results folder has no " + std::string(f));
      try {
        tables.push_back(readTable(p));
      } catch (const InputError& e) {
        throw ConfigError(std::string(e.what()) + " (guess of " + m.key(key).str() + ": " + key +
                          ")");
      }
    }
    guess_source_ = "result folder " + g.result.path;
  }
  if (tables.empty()) {
    if (!g.values.empty()) guess_source_ = "bound midpoints and constant values";
    return;
  }
  std::vector<std::string> sn, cn;
  for (const auto& v : problem_.states) sn.push_back(v.name);
  for (const auto& v : problem_.controls) cn.push_back(v.name);
  int matched = 0;
  Trajectory tr = trajectoryFromTables(tables, sn, cn, &matched);
  if (matched == 0) {
    std::string cols;
    for (const auto& t : tables)
      for (size_t k = 1; k < t.columns.size(); ++k)
        cols += (cols.empty() ? "" : ", ") + t.columns[k];
    m.fail(key, "no column names a state or control of the plant (columns: " + cols + ")");
  }
  if (g.perturb.amplitude > 0.0) {
    perturbGuess(tr, g.perturb.amplitude, static_cast<std::uint64_t>(g.perturb.seed));
    guess_source_ += ", perturbed (amplitude " + formatNumber(g.perturb.amplitude) + ", seed " +
                     std::to_string(g.perturb.seed) + ")";
  }
  transcription_->setGuess(tr);
}

void Study::loadWarmStart() {
  const GuessConfig& g = task_.config.problem.guess;
  if (g.nlp_point.empty()) return;
  const std::string key = "problem.guess.nlp_point";
  if (g.perturb.amplitude > 0.0) {  // a perturbed start must not be replaced by the point
    log("dynopt: " + key + " not used: the guess is perturbed (problem.guess.perturb)");
    return;
  }
  std::error_code ec;
  if (!fs::is_regular_file(g.nlp_point.path, ec))
    task_.marks.fail(key, "cannot read the NLP point file '" + g.nlp_point.path + "'");
  NamedNlpPoint p;
  try {
    p = readNlpPoint(g.nlp_point.path);
  } catch (const InputError& e) {
    throw ConfigError(std::string(e.what()) + " (NLP point of " + task_.marks.key(key).str() +
                      ": " + key + ")");
  }
  const std::string why = nlpPointMismatch(p, transcription_->nlp());
  if (!why.empty()) {
    log("dynopt: " + key + " not used: " + why + "; starting from the guess");
    return;
  }
  const size_t there = p.constraints.size();
  const int matched = alignConstraints(p, transcription_->nlp());
  const int m = transcription_->nlp().numConstraints();
  warm_start_ = std::move(p.point);
  guess_source_ += " (warm start: variables and multipliers of " + g.nlp_point.path + ")";
  std::string which = "Ipopt's variables and multipliers";
  if (matched != m || static_cast<size_t>(matched) != there)
    which += "; constraints by name: " + std::to_string(matched) + " of " + std::to_string(m) +
             " matched, the others start at 0, " + std::to_string(there - matched) +
             " of the point's dropped";
  log("dynopt: warm start from " + g.nlp_point.path + " (" + which + ")");
}

void Study::perturbGuess(Trajectory& tr, double amplitude, std::uint64_t seed) const {
  std::mt19937_64 rng(seed);
  // uniform in [-1, 1] from the raw 64-bit output (the standard fixes mt19937_64's sequence,
  // not that of uniform_real_distribution)
  auto uniform = [&] { return 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0; };
  const int n = tr.size();
  const double t0 = n > 0 ? tr.time.front() : 0.0;
  const double span = n > 1 ? tr.time.back() - t0 : 1.0;
  auto perturbColumn = [&](Eigen::MatrixXd& m, int col, const Bounds& b) {
    const double c0 = uniform(), c1 = uniform(), c2 = uniform();
    // the variable's excursion over the guess; its bound range where the guess is constant
    double range = n > 0 ? m.col(col).maxCoeff() - m.col(col).minCoeff() : 0.0;
    if (!(range > 0.0) && b.isFinite()) range = b.upper - b.lower;
    if (!(range > 0.0) || !std::isfinite(range)) return;
    for (int r = 0; r < n; ++r) {
      const double w = 2.0 * std::numbers::pi * (tr.time[r] - t0) / span;
      const double v = m(r, col) + amplitude * range *
                                       (c0 + c1 * std::sin(w) + c2 * std::cos(w)) / 3.0;
      m(r, col) = std::clamp(v, b.lower, b.upper);
    }
  };
  // fixed order (the plant's states, then its controls) whatever the columns of the guess
  for (const auto& v : problem_.states) {
    const int c = indexOf(tr.state_names, v.name);
    if (c >= 0) perturbColumn(tr.states, c, v.bounds);
    else
      for (int k = 0; k < 3; ++k) uniform();
  }
  for (const auto& v : problem_.controls) {
    const int c = indexOf(tr.control_names, v.name);
    if (c >= 0) perturbColumn(tr.controls, c, v.bounds);
    else
      for (int k = 0; k < 3; ++k) uniform();
  }
}

ProblemSize Study::size() const {
  Nlp& nlp = transcription_->nlp();
  ProblemSize s;
  s.variables = nlp.numVariables();
  s.constraints = nlp.numConstraints();
  s.jacobian_nonzeros = static_cast<long>(nlp.jacobianStructure().size());
  s.hessian_nonzeros = ipopt_.hessian == HessianMode::Exact && nlp.hasHessian()
                           ? static_cast<long>(nlp.hessianStructure().size())
                           : 0;
  return s;
}

std::string Study::describe() const {
  const TaskConfig& c = task_.config;
  std::ostringstream os;
  os << "task: " << c.name << " (" << task_.file.string() << ")\n";
  os << "plant: " << c.plant.type;
  if (!plant_->summary().empty()) os << " - " << plant_->summary();
  os << "\n";
  const auto& t = problem_.time;
  os << "time: t0 = " << formatNumber(t.initial) << " s, tf ";
  if (t.isFree())
    os << "free in [" << formatNumber(t.final.lower) << ", " << formatNumber(t.final.upper)
       << "] s, guess " << formatNumber(t.guess()) << " s\n";
  else
    os << "= " << formatNumber(t.final.lower) << " s\n";
  const auto table = [&](const char* title, const std::vector<VariableInfo>& vs, bool ends) {
    os << title << " (" << vs.size() << "):\n";
    size_t w = 4;
    for (const auto& v : vs) w = std::max(w, v.name.size());
    for (const auto& v : vs) {
      std::string n = v.name;
      n.resize(w, ' ');
      std::string u = v.unit.empty() ? "-" : v.unit;
      u.resize(std::max<size_t>(u.size(), 6), ' ');
      os << "  " << n << "  " << u << "  bounds " << boundsText(v.bounds);
      if (ends) {
        const Bounds i = v.bounds.intersect(v.initial), f = v.bounds.intersect(v.final);
        os << "  initial " << boundsText(i) << "  final " << boundsText(f);
      }
      if (!std::isnan(v.guess)) os << "  guess " << formatNumber(v.guess);
      os << "\n";
    }
  };
  table("states", problem_.states, true);
  table("controls", problem_.controls, true);
  table("parameters", problem_.parameters, false);
  const auto outs = plant_->outputNames();
  if (!outs.empty()) {
    os << "plant outputs:";
    for (const auto& o : outs) os << " " << o << " (" << plant_->outputUnit(o) << ")";
    os << "\n";
  }
  os << "costs (" << problem_.costs.size() << "):\n";
  for (const auto& k : problem_.costs) {
    os << "  " << k.name << ": " << enumName(k.kind) << ", weight " << formatNumber(k.weight)
       << ", normalise " << enumName(k.normalise) << "\n";
  }
  os << "path constraints (" << problem_.path_constraints.size() << "):\n";
  for (const auto& p : problem_.path_constraints)
    os << "  " << p.name << ": " << p.fn->numOutputs() << " row(s) per mesh point\n";
  os << "endpoint constraints (" << problem_.endpoint_constraints.size() << "):\n";
  for (const auto& p : problem_.endpoint_constraints)
    os << "  " << p.name << ": " << p.fn->numOutputs() << " row(s)\n";
  if (!problem_.point_constraints.empty()) {
    os << "point constraints (" << problem_.point_constraints.size() << "):\n";
    for (const auto& p : problem_.point_constraints)
      os << "  " << p.name << ": " << p.fn->numOutputs() << " row(s) at tau = "
         << formatNumber(p.tau) << "\n";
  }
  os << "initial guess: " << guess_source_ << "\n";
  os << "transcription: " << transcription_->layoutSummary();
  const std::string ls = transcription_->layoutSummary();
  if (ls.empty() || ls.back() != '\n') os << "\n";
  os << "solver: ipopt, hessian " << enumName(ipopt_.hessian) << ", tolerance "
     << formatNumber(ipopt_.tolerance) << ", max_iterations " << ipopt_.max_iterations << "\n";
  const ProblemSize s = size();
  os << "NLP: " << s.variables << " variables, " << s.constraints << " constraints, "
     << s.jacobian_nonzeros << " Jacobian non-zeros, " << s.hessian_nonzeros
     << " Hessian non-zeros\n";
  return os.str();
}

std::string Study::guessViolations(int top) {
  Nlp& nlp = transcription_->nlp();
  const int n = nlp.numVariables(), m = nlp.numConstraints();
  std::vector<double> z(n), zl(n), zu(n), gl(m), gu(m), g(m);
  nlp.startPoint(z.data());
  nlp.bounds(zl.data(), zu.data(), gl.data(), gu.data());
  if (m) nlp.constraints(z.data(), g.data());
  std::vector<std::pair<double, int>> rows, vars;
  for (int i = 0; i < m; ++i) {
    const double v = std::max(gl[i] - g[i], g[i] - gu[i]);
    if (v > 0.0) rows.emplace_back(v, i);
  }
  for (int j = 0; j < n; ++j) {
    const double v = std::max(zl[j] - z[j], z[j] - zu[j]);
    if (v > 0.0) vars.emplace_back(v, j);
  }
  const auto byViolation = [](const auto& a, const auto& b) { return a.first > b.first; };
  std::sort(rows.begin(), rows.end(), byViolation);
  std::sort(vars.begin(), vars.end(), byViolation);
  std::ostringstream os;
  os << "guess: " << rows.size() << " of " << m << " constraints violated";
  if (!rows.empty()) os << ", largest " << formatNumber(rows.front().first);
  os << "; " << vars.size() << " variables outside their bounds\n";
  for (size_t k = 0; k < rows.size() && static_cast<int>(k) < top; ++k)
    os << "  " << nlp.constraintName(rows[k].second) << ": violated by "
       << formatNumber(rows[k].first) << "\n";
  for (size_t k = 0; k < vars.size() && static_cast<int>(k) < top; ++k)
    os << "  " << nlp.variableName(vars[k].second) << ": outside its bounds by "
       << formatNumber(vars[k].first) << "\n";
  return os.str();
}

DerivativeReport Study::checkDerivatives(const DerivativeCheckOptions& opt) {
  Nlp& nlp = transcription_->nlp();
  std::vector<double> z(nlp.numVariables());
  nlp.startPoint(z.data());
  Stopwatch sw;
  DerivativeReport r = checkNlp(nlp, z, opt);
  const std::string sampled =
      r.columns < r.total_columns ? ", " + std::to_string(r.columns) + " of " +
                                        std::to_string(r.total_columns) + " columns"
                                  : "";
  log("derivative check at the start point: max relative error " + fmt("%.3e", r.max_error) +
      " over " + std::to_string(r.checked) + " entries" + sampled + " (" +
      std::to_string(r.refined) + " re-checked by the Richardson step sweep), " +
      std::to_string(r.missing) +
      " undeclared non-zeros" + (r.worst.empty() ? "" : "; worst " + r.worst) + " (" +
      fmt("%.2f", sw.seconds()) + " s)" +
      (r.ok(1e-6) ? "" : "  ** exceeds 1e-6: " + r.verdict(1e-6) + " **"));
  for (const auto& [e, what] : r.largest_central_errors)
    log("  re-checked: " + what);
  derivative_report_ = r;
  return r;
}

namespace {
/// Objective, constraints and the point itself finite at z.
bool finiteAt(Nlp& nlp, const std::vector<double>& z) {
  if (static_cast<int>(z.size()) != nlp.numVariables()) return false;
  for (double v : z)
    if (!std::isfinite(v)) return false;
  if (!std::isfinite(nlp.objective(z.data()))) return false;
  std::vector<double> g(nlp.numConstraints());
  if (!g.empty()) nlp.constraints(z.data(), g.data());
  for (double v : g)
    if (!std::isfinite(v)) return false;
  return true;
}
}  // namespace

Solution Study::solve() {
  Nlp& nlp = transcription_->nlp();
  IpoptSolver solver(ipopt_);
  solver.progress_sink = [this](const std::string& l) { log(l); };
  const ProblemSize sz = size();
  log("dynopt: solving '" + task_.config.name + "': " + std::to_string(sz.variables) +
      " variables, " + std::to_string(sz.constraints) + " constraints, " +
      task_.config.transcription.type + ", hessian " + std::string(enumName(ipopt_.hessian)));
  NlpResult r = located(task_.marks, "solver", [&] {
    return solver.solve(nlp, warm_start_ ? &*warm_start_ : nullptr);
  });

  Solution s;
  s.name = task_.config.name;
  // The plant (or the integrator) returned NaN or Inf somewhere: Ipopt cut those trial steps
  // back; if it still ended on a point without finite values, the results are the last
  // accepted iterate with finite objective and constraints (or the start point), flagged.
  s.nonfinite_evaluations = r.nonfinite_evaluations;
  if (r.nonfinite_evaluations > 0 || !finiteAt(nlp, r.z)) {
    const std::string where = transcription_->lastEvaluationFailure();
    std::string why = std::to_string(r.nonfinite_evaluations) +
                      " NLP evaluations returned NaN or Inf" +
                      (where.empty() ? "" : " (last failure: " + where + ")");
    if (!finiteAt(nlp, r.z)) {
      if (!r.last_finite_z.empty() && finiteAt(nlp, r.last_finite_z)) {
        r.z = r.last_finite_z;
        s.iterate = "last_finite";
        why += "; the results are the last iterate with finite values (iteration " +
               std::to_string(r.last_finite_iteration) + ")";
      } else {
        r.z.assign(nlp.numVariables(), 0.0);
        nlp.startPoint(r.z.data());
        s.iterate = "start_point";
        why += "; no iterate had finite values: the results are the start point";
      }
      if (r.converged()) r.status = SolveStatus::Failed;
    }
    if (!r.converged()) {
      r.stop_reason = r.stop_reason.empty() ? why : r.stop_reason + "; " + why;
    } else {
      log("dynopt: " + why + " (trial points only; Ipopt stepped back)");
    }
  }
  s.status = toString(r.status);
  s.converged = r.converged();
  s.ipopt_status = r.ipopt_status;
  s.ipopt_status_name = r.ipopt_message;
  s.objective = nlp.objective(r.z.data());
  s.cost_terms = transcription_->costTerms(r.z.data());
  s.max_constraint_violation = transcription_->maxViolation(r.z.data());
  s.ipopt_constraint_violation = r.constraint_violation;
  s.iterations = r.iterations;
  s.solve_seconds = r.wall_seconds;
  s.eval_seconds = r.nlp_eval_seconds;
  s.setup_seconds = setup_seconds_;
  s.peak_rss_mb = peakResidentMegabytes();
  s.stop_reason = r.stop_reason;
  if (!r.stop_reason.empty()) log("dynopt: stopped: " + r.stop_reason);
  s.final_time = transcription_->finalTime(r.z.data());
  s.size = sz;
  s.plant = task_.config.plant.type;
  s.transcription = task_.config.transcription.type;
  s.hessian = enumName(ipopt_.hessian);
  s.task_file = task_.file.string();
  s.trajectory = transcription_->unpack(r.z.data());
  s.log = r.log;
  s.counters = transcription_->counters();
  s.derivative_check = derivative_report_;
  if (s.iterate == "final" && r.z_lower.size() == r.z.size() &&
      r.lambda.size() == static_cast<size_t>(nlp.numConstraints())) {
    NamedNlpPoint p;
    p.point = {r.z, r.z_lower, r.z_upper, r.lambda};
    for (int j = 0; j < nlp.numVariables(); ++j) p.variables.push_back(nlp.variableName(j));
    for (int i = 0; i < nlp.numConstraints(); ++i) p.constraints.push_back(nlp.constraintName(i));
    s.nlp_point = std::move(p);
    if (task_.config.output.stationarity)
      s.stationarity = stationarity(nlp, r.z, r.lambda, r.z_lower, r.z_upper);
  }
  log("dynopt: " + s.status + " (" + s.ipopt_status_name + ") after " +
      std::to_string(s.iterations) + " iterations; objective " + fmt("%.10g", s.objective) +
      ", max violation " + fmt("%.2e", s.max_constraint_violation) + ", " +
      fmt("%.3f", s.solve_seconds) + " s (NLP evaluations " + fmt("%.3f", s.eval_seconds) + " s)");
  if (s.stationarity && !s.converged && !s.stationarity->groups.empty()) {
    const StationarityReport& st = *s.stationarity;
    std::string where;
    for (size_t k = 0; k < std::min<size_t>(3, st.groups.size()); ++k)
      where += (k ? ", " : "") + st.groups[k].name + " " + fmt("%.2e", st.groups[k].value);
    log("dynopt: stationarity residual max " + fmt("%.2e", st.max_abs) + " (NLP variables), " +
        "largest in " + where + " (summary.json \"stationarity\")");
  }
  return s;
}

RunOutcome runTask(const LoadedTask& task, const RegistrySet& reg, const RunOptions& opt) {
  const fs::path dir = task.config.output.dir;
  try {
    checkResultFolder(dir, opt.force);
  } catch (const ConfigError&) {
    throw;
  } catch (const InputError& e) {
    throw ConfigError(locatedMessage(task.marks.key("output.dir"), "output.dir", e.what()));
  }
  Study study(task, reg, opt.log);
  // claim the folder before the solve (a second run into it fails now, not after solving), and
  // check it again under the claim: a run that held it before may have written it meanwhile
  std::optional<ResultFolderLock> lock;
  try {
    lock.emplace(dir);
    checkResultFolder(dir, opt.force);
  } catch (const ConfigError&) {
    throw;
  } catch (const InputError& e) {
    throw ConfigError(locatedMessage(task.marks.key("output.dir"), "output.dir", e.what()));
  }
  if (opt.check_derivatives) study.checkDerivatives();
  RunOutcome out;
  out.solution = study.solve();
  out.dir = dir;
  ResultOptions ro;
  ro.write_sto = task.config.output.write_sto;
  ro.write_nlp_point = task.config.output.write_nlp_point;
  ro.force = opt.force;
  writeResultFolder(dir, out.solution, resolvedYaml(task.config), ro);
  const auto log = [&](const std::string& line) {
    if (opt.log)
      opt.log(line);
    else
      std::cerr << line << '\n';
  };
  log("dynopt: results written to " + dir.string());
  out.failed_post_steps = runPostSteps({task, out.solution, dir, reg, log});  // post_steps.hpp
  out.exit_code = out.solution.converged ? 0 : 3;
  return out;
}

}  // namespace dynopt
