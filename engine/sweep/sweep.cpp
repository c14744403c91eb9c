/// \file sweep.cpp
/// Running a sweep (sweep.hpp): child processes per point, post-processing, the table, plots
/// and report; the sweep file itself is read in sweep_config.cpp.
#include "engine/sweep/sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include "engine/config/config_loader.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/core/timer.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/svg_plot.hpp"

#ifdef DYNOPT_WITH_MPI
#include <mpi.h>
#endif

namespace fs = std::filesystem;
using nlohmann::json;

namespace dynopt {

namespace {

/// fs::exists without throwing: a path the system refuses (name too long, a loop) counts as
/// absent (the callers then report it as bad input or create it, which fails with a message).
bool existsNoThrow(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

volatile sig_atomic_t g_interrupted = 0;
void onSigint(int) { g_interrupted = 1; }

bool launchedUnderMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") ||
         std::getenv("PMIX_RANK");
}

/// Finished = has a summary.json whose status is not "interrupted".
bool pointFinished(const std::string& dir, json* out = nullptr) {
  const fs::path p = fs::path(dir) / "summary.json";
  if (!existsNoThrow(p)) return false;
  try {
    std::ifstream in(p);
    json j = json::parse(in);
    if (j.value("status", std::string()) == "interrupted") return false;
    if (out) *out = std::move(j);
    return true;
  } catch (...) {
    return false;
  }
}

bool pointConverged(const json& j) { return j.value("converged", false); }

const json* lookup(const json& j, const std::string& path) {
  const json* cur = &j;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &(*cur)[part];
  }
  return cur;
}

/// A metric of a finished point: a dot path into its summary.json (`summary`), or
/// `FILE:dot.path` into the JSON file FILE of the point folder (read once into `files`).
const json* lookupMetric(const std::string& dir, const json& summary, const std::string& path,
                         std::map<std::string, json>& files) {
  const size_t colon = path.find(':');
  if (colon == std::string::npos) return lookup(summary, path);
  const std::string file = path.substr(0, colon);
  auto it = files.find(file);
  if (it == files.end()) {
    json j;
    try {
      std::ifstream in(fs::path(dir) / file);
      if (in) j = json::parse(in);
    } catch (...) {
      j = json();
    }
    it = files.emplace(file, std::move(j)).first;
  }
  return lookup(it->second, path.substr(colon + 1));
}

}  // namespace

namespace {

/// Forks and executes args (args[0] is the program, looked up on PATH when `search_path`).
/// The child's stdout goes to the file `log` (truncated), or to /dev/null when `log` is empty;
/// its stderr goes to `err_fd` when >= 0, else with stdout. The child ignores SIGINT (the sweep
/// decides) and gets SIGTERM when the sweep dies. Returns the child's pid.
pid_t spawn(std::vector<std::string> args, const std::string& log, int err_fd = -1,
            bool search_path = false) {
  const pid_t pid = fork();
  if (pid < 0) throw InternalError("fork failed");
  if (pid > 0) return pid;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  signal(SIGINT, SIG_IGN);
  const int out = open(log.empty() ? "/dev/null" : log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (out >= 0) dup2(out, 1);
  if (err_fd >= 0) dup2(err_fd, 2);
  else if (out >= 0) dup2(out, 2);
  if (out >= 0) close(out);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (search_path) execvp(argv[0], argv.data());
  else execv(argv[0], argv.data());
  _exit(127);
}

/// One child of the sweep's schedulers ended (or the wait was interrupted): the slot `owner`
/// gave its pid, and its exit code (128 + signal for a signalled child). `slot` is empty when
/// the wait should be repeated (EINTR, a pid of no slot); `stop` when no child is left.
struct Reaped {
  bool stop = false;
  std::optional<size_t> slot;
  int code = 0;
};

Reaped reapChild(std::map<pid_t, size_t>& owner) {
  int status = 0;
  const pid_t pid = waitpid(-1, &status, 0);
  if (pid < 0) return {errno != EINTR, std::nullopt, 0};
  const auto it = owner.find(pid);
  if (it == owner.end()) return {};
  const size_t slot = it->second;
  owner.erase(it);
  return {false, slot, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
}

pid_t launchPoint(const SweepConfig& cfg, const SweepPoint& p, const std::string& exe,
                  const std::string& warm, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {exe, "run", cfg.task.path, "-o", p.dir};
  for (const auto& s : pointOverrides(cfg, p.index)) args.push_back("--set=" + s);
  if (!warm.empty()) {
    // the warm start replaces any guess file of the task (file and result are exclusive) and
    // any NLP point it names (that point is the task's, not the neighbour's)
    args.push_back("--set=problem.guess.file=\"\"");
    args.push_back("--set=problem.guess.nlp_point=\"\"");
    args.push_back("--set=problem.guess.result=" + warm);
  }
  args.insert(args.end(), extra.begin(), extra.end());
  if (cfg.starts.enabled) {
    // a start records its warm start beside its folder (read by the guess start and starts.json)
    std::ofstream(p.dir + ".warm") << (warm.empty() ? "task guess" : warm) << "\n";
  }
  // the sweep's report writes the points' reports at the end, after their post-processing
  if (cfg.report) args.push_back("--set=output.report=false");
  return spawn(std::move(args), p.dir + ".log");
}

/// Runs `exe check TASK` with the overrides of the grid's first point, before any point is
/// launched: a bad --set key or value (or a task that does not build) is reported once, with
/// the task checker's message, instead of as one failed run per point.
/// \throws InputError with that message.
void preflight(const SweepConfig& cfg, const std::string& exe) {
  std::vector<std::string> args = {exe, "check", cfg.task.path};
  for (const auto& s : pointOverrides(cfg, std::vector<int>(cfg.axes.size(), 0)))
    args.push_back("--set=" + s);
  int fds[2];  // the child's stderr; close-on-exec, so the child keeps only its fd 2
  if (pipe2(fds, O_CLOEXEC) != 0) throw InternalError("pipe failed");
  const pid_t pid = spawn(std::move(args), "", fds[1]);
  close(fds[1]);
  std::string err;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    err.append(buf, static_cast<size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  while (!err.empty() && err.back() == '\n') err.pop_back();
  throw InputError("sweep: the task does not build with the sweep's overrides (dynopt check " +
                   cfg.task.path + " at the first grid point):\n" + err);
}

/// True when the point has a post command to run (its `creates` file is missing).
bool needsPost(const SweepConfig& cfg, const SweepPoint& p) {
  std::error_code ec;
  return !cfg.post.empty() && !fs::exists(fs::path(p.dir) / cfg.post.creates, ec);
}

pid_t launchPost(const SweepConfig& cfg, const SweepPoint& p, const std::string& exe) {
  std::vector<std::string> args;
  for (std::string a : cfg.post.command) {
    for (const auto& [key, val] : {std::pair<std::string, std::string>{"{dynopt}", exe},
                                   std::pair<std::string, std::string>{"{dir}", p.dir}})
      for (size_t at = a.find(key); at != std::string::npos; at = a.find(key, at + val.size()))
        a.replace(at, key.size(), val);
    args.push_back(a);
  }
  return spawn(std::move(args), p.dir + ".post.log", -1, true);
}

std::string describePoint(const SweepConfig& cfg, const SweepPoint& p) {
  std::string s;
  for (size_t a = 0; a < cfg.axes.size(); ++a)
    s += (a ? ", " : "") + cfg.axes[a].label + " = " + cfg.axes[a].values[p.index[a]];
  return s;
}

/// Runs the given chains with up to `jobs` child processes. Returns the number of points that
/// finished without converging.
int runChains(const SweepConfig& cfg, const std::vector<std::vector<SweepPoint>>& chains,
              const std::string& exe, int jobs) {
  struct ChainState {
    size_t next = 0;
    pid_t running = 0;
    bool posting = false;  // the running process is the post command of point `next`
    std::string last_converged;
  };
  std::vector<ChainState> st(chains.size());
  size_t total = 0, done = 0;
  int not_converged = 0;
  for (const auto& c : chains) total += c.size();
  // skip finished points, remembering the last converged one for warm starts
  size_t already = 0;  // points with results from an earlier run (post-processed or not)
  for (const auto& ch : chains)
    for (const auto& p : ch) already += pointFinished(p.dir) ? 1 : 0;
  for (size_t c = 0; c < chains.size(); ++c) {
    while (st[c].next < chains[c].size()) {
      json j;
      if (!pointFinished(chains[c][st[c].next].dir, &j)) break;
      if (pointConverged(j)) st[c].last_converged = chains[c][st[c].next].dir;
      if (needsPost(cfg, chains[c][st[c].next])) break;  // finished, post-processed below
      ++st[c].next;
      ++done;
    }
  }
  if (already > 0)
    std::fprintf(stderr, "sweep: %zu of %zu points already finished, resuming\n", already, total);
  if (already > done)
    std::fprintf(stderr, "sweep: %zu finished points still need their post-processing\n",
                 already - done);
  std::map<pid_t, size_t> owner;
  Stopwatch clock;
  while (done < total && !g_interrupted) {
    // launch ready chains, those with the most points left first (longest-processing-time
    // order: a long chain started last would finish alone on one core; ties keep file order)
    std::vector<size_t> order(chains.size());
    for (size_t c = 0; c < chains.size(); ++c) order[c] = c;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return chains[a].size() - st[a].next > chains[b].size() - st[b].next;
    });
    for (size_t c : order) {
      if (static_cast<int>(owner.size()) >= jobs) break;
      if (st[c].running || st[c].next >= chains[c].size()) continue;
      const SweepPoint& p = chains[c][st[c].next];
      if (pointFinished(p.dir) && needsPost(cfg, p)) {
        // a finished point (this run or an earlier one) that still lacks its post-processing
        st[c].posting = true;
        st[c].running = launchPost(cfg, p, exe);
        owner[st[c].running] = c;
        continue;
      }
      // a stale folder of an interrupted point is moved away so the rerun can write it
      if (existsNoThrow(p.dir)) {
        std::error_code ec;
        fs::remove_all(p.dir, ec);
      }
      st[c].posting = false;
      st[c].running = launchPoint(cfg, p, exe, st[c].last_converged);
      owner[st[c].running] = c;
    }
    const Reaped r = reapChild(owner);
    if (r.stop) break;
    if (!r.slot) continue;
    const size_t c = *r.slot;
    const int code = r.code;
    st[c].running = 0;
    const SweepPoint& p = chains[c][st[c].next];
    if (st[c].posting) {
      st[c].posting = false;
      if (g_interrupted) break;
      if (code != 0 || needsPost(cfg, p))
        std::fprintf(stderr, "sweep: post-processing of %s failed (exit %d, see %s.post.log)\n",
                     p.dir.c_str(), code, p.dir.c_str());
      json jp;
      if (pointFinished(p.dir, &jp) && pointConverged(jp)) st[c].last_converged = p.dir;
      st[c].next++;
      ++done;
      continue;
    }
    json j;
    const bool fin = pointFinished(p.dir, &j);
    if (g_interrupted && !fin) break;
    ++done;
    std::string what;
    if (fin) {
      if (pointConverged(j)) {
        st[c].last_converged = p.dir;
        what = "converged";
      } else {
        ++not_converged;
        what = "NOT converged (" + j.value("status", std::string("?")) + ")";
      }
      char buf[128];
      std::snprintf(buf, sizeof buf, ", objective %.6g, %d iterations",
                    j.value("objective", std::nan("")), j.value("iterations", -1));
      what += buf;
    } else {
      ++not_converged;
      what = "FAILED (exit " + std::to_string(code) + ", see " + p.dir + ".log)";
      // record the failure so the table shows it and resume does not loop on bad input
      fs::create_directories(p.dir);
      json f = {{"status", "failed"}, {"converged", false}, {"exit_code", code}};
      std::ofstream(fs::path(p.dir) / "summary.json") << f.dump(2) << "\n";
    }
    std::fprintf(stderr, "sweep: [%zu/%zu] %s: %s (%.1f s elapsed)\n", done, total,
                 describePoint(cfg, p).c_str(), what.c_str(), clock.seconds());
    if (fin && needsPost(cfg, p)) {
      --done;  // counted when its post-processing ends (launched in the next round)
      continue;
    }
    st[c].next++;
  }
  if (g_interrupted) {
    for (const auto& [pid, c] : owner) kill(pid, SIGTERM);
    for (const auto& [pid, c] : owner) waitpid(pid, nullptr, 0);
    std::fprintf(stderr, "sweep: interrupted; %zu of %zu points finished (rerun to resume)\n",
                 done, total);
  }
  return not_converged;
}

/// The start folders of a point: `<point>.starts/<name>`.
std::string startDir(const SweepPoint& p, const std::string& name) {
  return p.dir + ".starts/" + name;
}

/// Names of the starts every point may have, in their order (see sweep.hpp).
std::vector<std::string> startNames(const SweepStarts& s) {
  std::vector<std::string> v = {"chain"};
  if (s.both) v.push_back("reverse");
  if (s.guess) v.push_back("guess");
  for (int k = 1; k <= s.perturbed; ++k) v.push_back("perturbed_" + std::to_string(k));
  return v;
}

/// Writes a summary.json for a start that was not run (status `same_as_chain` or `skipped`).
void writeNotRun(const std::string& dir, const std::string& status, const std::string& why) {
  fs::create_directories(dir);
  writeFileAtomically(fs::path(dir) / "summary.json",
                      json{{"status", status}, {"converged", false}, {"reason", why}}.dump(2) +
                          "\n");
}

/// Seed of perturbed start k at the grid point with linear index `ordinal` (deterministic).
int perturbSeed(int base, size_t ordinal, int k) {
  const std::uint64_t s = static_cast<std::uint64_t>(base) * 1000003u +
                          static_cast<std::uint64_t>(ordinal) * 1009u + static_cast<unsigned>(k);
  return static_cast<int>(s % 2147483647u);
}

/// The point's final folder: a copy of its best start with starts.json, made atomically
/// (copied beside it, then renamed into place). Returns a one-line description.
std::string finalisePoint(const SweepPoint& p, const std::vector<std::string>& names) {
  json starts = json::object();
  std::string best;
  double best_obj = std::numeric_limits<double>::infinity();
  double lo = best_obj, hi = -best_obj;
  int converged = 0, ran = 0;
  for (const auto& n : names) {
    json j;
    json e = {{"status", "none"}};  // no such start here (a reverse start at a chain's end)
    if (pointFinished(startDir(p, n), &j)) {
      const std::string st = j.value("status", std::string("?"));
      if (st != "same_as_chain" && st != "skipped") ++ran;
      e = {{"status", j.value("status", std::string("?"))},
           {"converged", pointConverged(j)},
           {"objective", j.contains("objective") ? j["objective"] : json(nullptr)},
           {"iterations", j.contains("iterations") ? j["iterations"] : json(nullptr)}};
      if (j.contains("reason")) e["reason"] = j["reason"];
      const fs::path w = startDir(p, n) + ".warm";
      if (fs::exists(w)) {
        std::ifstream in(w);
        std::string line;
        std::getline(in, line);
        e["warm_start"] = line;
      }
      const double obj = j.value("objective", std::nan(""));
      if (pointConverged(j) && std::isfinite(obj)) {
        ++converged;
        lo = std::min(lo, obj);
        hi = std::max(hi, obj);
        if (obj < best_obj) best_obj = obj, best = n;  // ties: the earlier start
      }
    }
    starts[n] = e;
  }
  json info = {{"starts", starts},
               {"run", ran},
               {"converged", converged},
               {"best", best.empty() ? json(nullptr) : json(best)}};
  info["best_objective"] = best.empty() ? json(nullptr) : json(best_obj);
  info["spread"] = converged >= 2 ? json((hi - lo) / std::fabs(lo)) : json(nullptr);
  info["worst_objective"] = converged >= 1 ? json(hi) : json(nullptr);
  const std::string from = best.empty() ? "chain" : best;
  const fs::path tmp = p.dir + ".final.tmp";
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (pointFinished(startDir(p, from)) && fs::exists(fs::path(startDir(p, from)) / "states.csv"))
    fs::copy(startDir(p, from), tmp, fs::copy_options::recursive);
  else
    fs::create_directories(tmp);
  if (!fs::exists(tmp / "summary.json"))
    std::ofstream(tmp / "summary.json")
        << json{{"status", "failed"}, {"converged", false}}.dump(2) << "\n";
  info["copied_from"] = from;
  std::ofstream(tmp / "starts.json") << info.dump(2) << "\n";
  fs::remove_all(p.dir, ec);
  fs::rename(tmp, p.dir);
  char buf[160];
  if (best.empty())
    std::snprintf(buf, sizeof buf, "no start converged");
  else
    std::snprintf(buf, sizeof buf,
                  "best start %s, objective %.6g, %d of %d starts converged, spread %.3g %%",
                  best.c_str(), best_obj, converged, ran,
                  converged >= 2 ? 100.0 * (hi - lo) / std::fabs(lo) : 0.0);
  return buf;
}

/// Multi-start version of runChains (see sweep.hpp): a graph of runs, each launched once the
/// runs its warm start reads have finished. Returns the number of points whose best start did
/// not converge.
int runMultiStart(const SweepConfig& cfg, const std::vector<std::vector<SweepPoint>>& chains,
                  const std::string& exe, int jobs) {
  enum Kind { Chain, Reverse, Guess, Perturbed, Final, Post };
  struct Node {
    Kind kind;
    size_t c, j;  // chain and position
    int k = 0;    // perturbed index (1-based)
    std::string name;
    std::vector<size_t> deps;
    bool done = false;
    pid_t pid = 0;
  };
  const std::vector<std::string> names = startNames(cfg.starts);
  std::vector<Node> nodes;
  // node ids per chain position: starts by name, final, post
  std::vector<std::vector<std::map<std::string, size_t>>> id(chains.size());
  for (size_t c = 0; c < chains.size(); ++c) {
    id[c].resize(chains[c].size());
    for (size_t j = 0; j < chains[c].size(); ++j) {
      auto add = [&](Kind kind, const std::string& name, int k = 0) {
        nodes.push_back({kind, c, j, k, name, {}});
        id[c][j][name] = nodes.size() - 1;
      };
      add(Chain, "chain");
      if (cfg.starts.both && j + 1 < chains[c].size()) add(Reverse, "reverse");
      if (cfg.starts.guess) add(Guess, "guess");
      for (int k = 1; k <= cfg.starts.perturbed; ++k)
        add(Perturbed, "perturbed_" + std::to_string(k), k);
      add(Final, "#final");
      if (!cfg.post.empty()) add(Post, "#post");
    }
  }
  for (size_t c = 0; c < chains.size(); ++c)
    for (size_t j = 0; j < chains[c].size(); ++j) {
      auto& m = id[c][j];
      auto dep = [&](const std::string& on, const std::string& who) {
        if (m.count(on) && m.count(who)) nodes[m[who]].deps.push_back(m[on]);
      };
      if (j > 0) nodes[m["chain"]].deps.push_back(id[c][j - 1]["chain"]);
      dep("chain", "guess");
      for (int k = 1; k <= cfg.starts.perturbed; ++k) {
        dep("chain", "perturbed_" + std::to_string(k));
        dep("guess", "perturbed_" + std::to_string(k));
      }
      if (m.count("reverse")) nodes[m["reverse"]].deps.push_back(id[c][j + 1]["#final"]);
      for (const auto& [n, i] : m)
        if (n[0] != '#') nodes[m["#final"]].deps.push_back(i);
      dep("#final", "#post");
    }
  // resume: what earlier runs finished
  size_t runs_total = 0, runs_done = 0;
  for (auto& n : nodes) {
    const SweepPoint& p = chains[n.c][n.j];
    if (n.kind == Final) n.done = pointFinished(p.dir);
    else if (n.kind == Post) n.done = pointFinished(p.dir) && !needsPost(cfg, p);
    else {
      ++runs_total;
      n.done = pointFinished(startDir(p, n.name)) || pointFinished(p.dir);
      runs_done += n.done;
    }
  }
  if (runs_done > 0)
    std::fprintf(stderr, "sweep: %zu of %zu starts already finished, resuming\n", runs_done,
                 runs_total);
  // the grid position of each point (perturbation seeds)
  auto ordinal = [&](const SweepPoint& p) {
    size_t o = 0;
    for (size_t a = 0; a < cfg.axes.size(); ++a)
      o = o * cfg.axes[a].values.size() + static_cast<size_t>(p.index[a]);
    return o;
  };
  auto converged = [](const std::string& dir, double* obj = nullptr) {
    json j;
    if (!pointFinished(dir, &j) || !pointConverged(j)) return false;
    if (obj) *obj = j.value("objective", std::nan(""));
    return true;
  };
  int not_converged = 0;
  std::map<pid_t, size_t> owner;
  Stopwatch clock;
  auto remaining = [&](size_t c) {
    size_t r = 0;
    for (size_t j = 0; j < chains[c].size(); ++j)
      for (const auto& [n, i] : id[c][j]) r += !nodes[i].done && nodes[i].kind != Final;
    return r;
  };
  // Starts a ready node: returns false if it finished at once (not run / inline).
  auto start = [&](size_t i) -> bool {
    Node& n = nodes[i];
    const SweepPoint& p = chains[n.c][n.j];
    if (n.kind == Final) {
      const std::string what = finalisePoint(p, names);
      json j;
      if (!(pointFinished(p.dir, &j) && pointConverged(j))) ++not_converged;
      std::fprintf(stderr, "sweep: %s: %s (%.1f s elapsed)\n", describePoint(cfg, p).c_str(),
                   what.c_str(), clock.seconds());
      n.done = true;
      return false;
    }
    if (n.kind == Post) {
      n.pid = launchPost(cfg, p, exe);
      return true;
    }
    const std::string dir = startDir(p, n.name);
    std::string warm;  // result folder of the warm start ("" = the task's guess)
    std::vector<std::string> extra;
    if (n.kind == Chain) {
      for (size_t j = n.j; j-- > 0;)
        if (converged(startDir(chains[n.c][j], "chain"))) {
          warm = startDir(chains[n.c][j], "chain");
          break;
        }
    } else if (n.kind == Reverse) {
      for (size_t j = n.j + 1; j < chains[n.c].size() && warm.empty(); ++j)
        if (converged(chains[n.c][j].dir)) warm = chains[n.c][j].dir;
      if (warm.empty()) {
        writeNotRun(dir, "skipped", "no converged point after it in its chain");
        n.done = true;
        return false;
      }
    } else if (n.kind == Guess) {
      const fs::path w = startDir(p, "chain") + ".warm";
      std::string line;
      if (std::ifstream in(w); in) std::getline(in, line);
      if (line.empty() || line == "task guess") {
        writeNotRun(dir, "same_as_chain", "the chain start used the task's guess");
        n.done = true;
        return false;
      }
    } else if (n.kind == Perturbed) {
      double best = std::numeric_limits<double>::infinity(), o = 0.0;
      for (const char* s : {"chain", "guess"})
        if (converged(startDir(p, s), &o) && o < best) best = o, warm = startDir(p, s);
      char amp[64];
      std::snprintf(amp, sizeof amp, "%.17g", cfg.starts.amplitude);
      extra.push_back(std::string("--set=problem.guess.perturb.amplitude=") + amp);
      extra.push_back("--set=problem.guess.perturb.seed=" +
                      std::to_string(perturbSeed(cfg.starts.seed, ordinal(p), n.k)));
    }
    std::error_code ec;
    fs::remove_all(dir, ec);  // a stale folder of an interrupted start
    fs::create_directories(fs::path(dir).parent_path());
    SweepPoint sp = p;
    sp.dir = dir;
    n.pid = launchPoint(cfg, sp, exe, warm, extra);
    return true;
  };
  size_t finished_runs = runs_done;
  while (!g_interrupted) {
    bool all = true, progressed = true;
    while (progressed && !g_interrupted) {  // inline nodes may make others ready
      progressed = false;
      std::vector<size_t> ready;
      for (size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i].done || nodes[i].pid) continue;
        bool ok = true;
        for (size_t d : nodes[i].deps) ok = ok && nodes[d].done;
        if (ok) ready.push_back(i);
      }
      // chains with the most work left first (ties: file order); finals and skips first
      std::vector<size_t> rem(chains.size());
      for (size_t c = 0; c < chains.size(); ++c) rem[c] = remaining(c);
      std::stable_sort(ready.begin(), ready.end(), [&](size_t a, size_t b) {
        return rem[nodes[a].c] > rem[nodes[b].c];
      });
      for (size_t i : ready) {
        const bool process = nodes[i].kind == Post || nodes[i].kind == Chain ||
                             nodes[i].kind == Reverse || nodes[i].kind == Perturbed ||
                             nodes[i].kind == Guess;
        if (process && nodes[i].kind != Guess && static_cast<int>(owner.size()) >= jobs) continue;
        if (nodes[i].kind == Guess && static_cast<int>(owner.size()) >= jobs) {
          // a guess start that will not run (same as chain) is decided without a free job
          const fs::path w = startDir(chains[nodes[i].c][nodes[i].j], "chain") + ".warm";
          std::string line;
          if (std::ifstream in(w); in) std::getline(in, line);
          if (!(line.empty() || line == "task guess")) continue;
        }
        if (start(i)) {
          owner[nodes[i].pid] = i;
        } else {
          if (nodes[i].kind != Final) ++finished_runs;
          progressed = true;
        }
      }
    }
    for (const auto& n : nodes) all = all && n.done;
    if (all || owner.empty()) break;
    const Reaped r = reapChild(owner);
    if (r.stop) break;
    if (!r.slot) continue;
    Node& n = nodes[*r.slot];
    n.pid = 0;
    const SweepPoint& p = chains[n.c][n.j];
    const int code = r.code;
    if (n.kind == Post) {
      if (g_interrupted) break;
      if (code != 0 || needsPost(cfg, p))
        std::fprintf(stderr, "sweep: post-processing of %s failed (exit %d, see %s.post.log)\n",
                     p.dir.c_str(), code, p.dir.c_str());
      n.done = true;
      continue;
    }
    const std::string dir = startDir(p, n.name);
    json j;
    const bool fin = pointFinished(dir, &j);
    if (g_interrupted && !fin) break;
    std::string what;
    if (fin) {
      what = pointConverged(j) ? "converged"
                               : "NOT converged (" + j.value("status", std::string("?")) + ")";
      char buf[128];
      std::snprintf(buf, sizeof buf, ", objective %.6g, %d iterations",
                    j.value("objective", std::nan("")), j.value("iterations", -1));
      what += buf;
    } else {
      what = "FAILED (exit " + std::to_string(code) + ", see " + dir + ".log)";
      fs::create_directories(dir);
      std::ofstream(fs::path(dir) / "summary.json")
          << json{{"status", "failed"}, {"converged", false}, {"exit_code", code}}.dump(2)
          << "\n";
    }
    n.done = true;
    ++finished_runs;
    std::fprintf(stderr, "sweep: [%zu/%zu] %s, start %s: %s (%.1f s elapsed)\n", finished_runs,
                 runs_total, describePoint(cfg, p).c_str(), n.name.c_str(), what.c_str(),
                 clock.seconds());
  }
  if (g_interrupted) {
    for (const auto& [pid, i] : owner) kill(pid, SIGTERM);
    for (const auto& [pid, i] : owner) waitpid(pid, nullptr, 0);
    std::fprintf(stderr, "sweep: interrupted; %zu of %zu starts finished (rerun to resume)\n",
                 finished_runs, runs_total);
  }
  return not_converged;
}

double toNumber(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' ? v : std::nan("");
}

std::string csvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

}  // namespace

void writeSweepTable(const SweepConfig& cfg) {
  // table rows and plot lines in axis order: one line per combination of the other axes, even
  // when the warm-start chains are split at chain_from
  SweepConfig in_order = cfg;
  in_order.axes[0].chain_from = 0;
  const auto chains = sweepChains(in_order);
  std::vector<std::string> cols = {"status", "converged", "objective", "iterations",
                                   "wall_seconds"};
  for (const auto& m : cfg.metrics)
    if (indexOf(cols, m) < 0) cols.push_back(m);
  if (cfg.starts.enabled) {  // the spread across starts (starts.json of each point)
    for (const char* k : {"best", "converged", "best_objective", "worst_objective", "spread"})
      cols.push_back(std::string("starts.json:") + k);
    for (const auto& n : startNames(cfg.starts))
      for (const char* k : {"status", "objective", "iterations"})
        cols.push_back("starts.json:starts." + n + "." + k);
  }
  json table = json::array();
  std::ostringstream csv;
  for (const auto& a : cfg.axes) csv << csvEscape(a.key) << ",";
  for (size_t k = 0; k < cols.size(); ++k) csv << csvEscape(cols[k]) << (k + 1 < cols.size() ? "," : "\n");
  for (const auto& chain : chains)
    for (const auto& p : chain) {
      json row;
      for (size_t a = 0; a < cfg.axes.size(); ++a) {
        const std::string& v = cfg.axes[a].values[p.index[a]];
        const double num = toNumber(v);
        row[cfg.axes[a].key] = std::isnan(num) ? json(v) : json(num);
        csv << csvEscape(v) << ",";
      }
      json j;
      const bool fin = pointFinished(p.dir, &j);
      std::map<std::string, json> files;
      row["result"] = p.dir;
      for (size_t k = 0; k < cols.size(); ++k) {
        const json* v = fin ? lookupMetric(p.dir, j, cols[k], files) : nullptr;
        if (!fin && cols[k] == "status") {
          row["status"] = "pending";
          csv << "pending";
        } else if (v) {
          row[cols[k]] = *v;
          csv << csvEscape(v->is_string() ? v->get<std::string>() : v->dump());
        } else {
          row[cols[k]] = nullptr;
        }
        csv << (k + 1 < cols.size() ? "," : "\n");
      }
      table.push_back(row);
    }
  fs::create_directories(cfg.output);
  const fs::path out(cfg.output);
  {
    std::ofstream(out / "table.csv.tmp") << csv.str();
    fs::rename(out / "table.csv.tmp", out / "table.csv");
    std::ofstream(out / "table.json.tmp") << json{{"axes", [&] {
                                                     json a = json::array();
                                                     for (const auto& x : cfg.axes)
                                                       a.push_back({{"key", x.key}, {"label", x.label}, {"values", x.values}});
                                                     return a;
                                                   }()},
                                                  {"points", table}}
                                                 .dump(2)
                                          << "\n";
    fs::rename(out / "table.json.tmp", out / "table.json");
  }
  for (const auto& plot : cfg.plots) {
    std::vector<std::pair<std::string, std::vector<std::pair<double, double>>>> lines;
    for (const auto& chain : chains) {
      std::string name;
      for (size_t a = 1; a < cfg.axes.size(); ++a)
        name += (a > 1 ? ", " : "") + cfg.axes[a].label + " = " + cfg.axes[a].values[chain[0].index[a]];
      std::vector<std::pair<double, double>> pts;
      for (const auto& p : chain) {
        json j;
        double y = std::nan("");
        std::map<std::string, json> files;
        if (pointFinished(p.dir, &j) && pointConverged(j))
          if (const json* v = lookupMetric(p.dir, j, plot.y, files); v && v->is_number())
            y = v->get<double>();
        pts.emplace_back(toNumber(cfg.axes[0].values[p.index[0]]), y);
      }
      lines.emplace_back(name.empty() ? plot.y : name, pts);
    }
    std::string fname = plot.y;
    std::replace(fname.begin(), fname.end(), '.', '_');
    std::replace(fname.begin(), fname.end(), ':', '-');
    SvgPlot svg;
    svg.title = plot.label;
    svg.xlabel = cfg.axes[0].label;
    svg.ylabel = plot.label;
    svg.mark_min = plot.mark_min;
    for (auto& [name, pts] : lines) svg.series.push_back({name, std::move(pts)});
    writeFileAtomically(out / (fname + ".svg"), renderSvgPlot(svg));
  }
}

namespace {

/// Sweep folders written before points/ existed: their point folders (and logs) are moved
/// into points/ so that a rerun resumes them.
void movePointsIntoPointsFolder(const SweepConfig& cfg,
                                const std::vector<std::vector<SweepPoint>>& chains) {
  int moved = 0;
  for (const auto& ch : chains)
    for (const auto& p : ch) {
      const fs::path now(p.dir), old = fs::path(cfg.output) / now.filename();
      std::error_code ec;
      if (!fs::is_directory(old, ec) || fs::exists(now, ec)) continue;
      fs::rename(old, now, ec);
      if (ec) continue;
      ++moved;
      for (const char* ext : {".log", ".post.log"})
        if (fs::exists(old.string() + ext, ec))
          fs::rename(old.string() + ext, now.string() + ext, ec);
    }
  if (moved)
    std::fprintf(stderr, "sweep: moved %d point folder(s) of an earlier sweep into %s/points\n",
                 moved, cfg.output.c_str());
}

/// The `finish` command in the sweep folder's parent working directory; its output goes to
/// OUTPUT/finish.log, a failure is reported.
void runFinish(const SweepConfig& cfg, const std::string& exe) {
  std::vector<std::string> args;
  for (std::string a : cfg.finish.command) {
    for (const auto& [key, val] : {std::pair<std::string, std::string>{"{dynopt}", exe},
                                   std::pair<std::string, std::string>{"{dir}", cfg.output}})
      for (size_t at = a.find(key); at != std::string::npos; at = a.find(key, at + val.size()))
        a.replace(at, key.size(), val);
    args.push_back(a);
  }
  const std::string log = (fs::path(cfg.output) / "finish.log").string();
  const pid_t pid = spawn(std::move(args), log, -1, true);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
    std::fprintf(stderr, "sweep: finish step done (%s)\n", log.c_str());
  else
    std::fprintf(stderr, "sweep: the finish step failed (see %s); the table is complete\n",
                 log.c_str());
}

/// `{dynopt} report OUTPUT` (the sweep's report.html and the points' reports); a failure is
/// reported and leaves the table alone.
void writeReport(const SweepConfig& cfg, const std::string& exe) {
  const std::string log = (fs::path(cfg.output) / "report.log").string();
  const pid_t pid = spawn({exe, "report", cfg.output}, log);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    std::fprintf(stderr, "sweep: report written to %s/report.html\n", cfg.output.c_str());
    std::error_code ec;
    fs::remove(log, ec);
  } else {
    std::fprintf(stderr, "sweep: the report failed (see %s); the table is complete\n",
                 log.c_str());
  }
}

}  // namespace

int runSweep(const SweepConfig& cfg, const std::string& exe, bool) {
  if (cfg.starts.enabled && launchedUnderMpi())
    throw InputError(cfg.file + ": starts: multi-start sweeps run in one process (without mpirun)");
  preflight(cfg, exe);  // before anything is written
  fs::create_directories(fs::path(cfg.output) / "points");
  auto chains = sweepChains(cfg);
  movePointsIntoPointsFolder(cfg, chains);
  signal(SIGINT, onSigint);
  signal(SIGTERM, onSigint);
  int jobs = cfg.jobs > 0 ? cfg.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int rank = 0, size = 1;
#ifdef DYNOPT_WITH_MPI
  const bool mpi = launchedUnderMpi();
  if (mpi) {
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    std::vector<std::vector<SweepPoint>> mine;
    for (size_t c = 0; c < chains.size(); ++c)
      if (static_cast<int>(c % size) == rank) mine.push_back(chains[c]);
    chains.swap(mine);
    if (cfg.jobs == 0) jobs = 1;
  }
#else
  if (launchedUnderMpi())
    std::fprintf(stderr, "sweep: this dynopt was built without MPI; running all points here\n");
#endif
  const int nc = cfg.starts.enabled ? runMultiStart(cfg, chains, exe, jobs)
                                    : runChains(cfg, chains, exe, jobs);
  int total_nc = nc;
#ifdef DYNOPT_WITH_MPI
  if (mpi) {
    // gather every rank's point summaries on rank 0 (works without a shared file system)
    json mine = json::array();
    for (const auto& ch : chains)
      for (const auto& p : ch) {
        json j;
        if (pointFinished(p.dir, &j)) mine.push_back({{"dir", p.dir}, {"summary", j}});
      }
    const std::string buf = mine.dump();
    int len = static_cast<int>(buf.size());
    std::vector<int> lens(size), offs(size);
    MPI_Gather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string all;
    if (rank == 0) {
      int tot = 0;
      for (int r = 0; r < size; ++r) offs[r] = tot, tot += lens[r];
      all.resize(tot);
    }
    MPI_Gatherv(buf.data(), len, MPI_CHAR, all.data(), lens.data(), offs.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    MPI_Reduce(&nc, &total_nc, 1, MPI_INT, MPI_SUM, 0, MPI_COMM_WORLD);
    if (rank == 0)
      for (int r = 0; r < size; ++r) {
        const json part = json::parse(all.substr(offs[r], lens[r]));
        for (const auto& e : part) {
          const fs::path d = e["dir"].get<std::string>();
          if (!existsNoThrow(d / "summary.json")) {
            fs::create_directories(d);
            std::ofstream(d / "summary.json") << e["summary"].dump(2) << "\n";
          }
        }
      }
    MPI_Finalize();
  }
#endif
  if (rank == 0) {
    writeSweepTable(cfg);
    std::fprintf(stderr, "sweep: table written to %s/table.csv\n", cfg.output.c_str());
    if (!cfg.finish.command.empty() && !g_interrupted) runFinish(cfg, exe);
    if (cfg.report && !g_interrupted) writeReport(cfg, exe);
  }
  if (g_interrupted) return 3;
  return total_nc > 0 ? 3 : 0;
}

}  // namespace dynopt
