#include "engine/sweep/sweep.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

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

std::string where(const std::string& file, const YAML::Node& n, const std::string& key) {
  const auto m = n.Mark();
  std::ostringstream os;
  os << file;
  if (m.line >= 0) os << ":" << (m.line + 1) << ":" << (m.column + 1);
  os << ": " << key << ": ";
  return os.str();
}

void checkKeys(const std::string& file, const YAML::Node& map, const std::string& path,
               const std::vector<std::string>& allowed) {
  if (!map.IsMap()) throw InputError(where(file, map, path) + "expected a mapping");
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (indexOf(allowed, k) < 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where(file, kv.first, path.empty() ? k : path + "." + k) +
                       "unknown key" + didYouMean(k, allowed) + "; allowed: " + list);
    }
  }
}

std::string scalar(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) throw InputError(where(file, n, key) + "expected a scalar");
  return n.as<std::string>();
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

std::string pointName(const SweepConfig& cfg, const std::vector<int>& idx) {
  std::string s = "point";
  for (size_t a = 0; a < idx.size(); ++a) {
    std::string v = cfg.axes[a].values[idx[a]];
    for (auto& c : v)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
    s += "_" + std::to_string(idx[a]) + "-" + v;
  }
  return s;
}

}  // namespace

namespace {
SweepConfig readSweepConfig(const std::string& path, const std::vector<std::string>& overrides);
}  // namespace

SweepConfig loadSweepConfig(const std::string& path, const std::vector<std::string>& overrides) {
  // a conversion yaml-cpp refuses where the reader does not check first (a map as a key, a
  // list where true/false belongs) is bad input at its mark, not an escaped YAML exception
  // (exit 1; found by fuzz_sweep)
  try {
    return readSweepConfig(path, overrides);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

namespace {
SweepConfig readSweepConfig(const std::string& path, const std::vector<std::string>& overrides) {
  SweepConfig cfg;
  cfg.file = path;
  // the error_code forms: a name the system refuses (too long, a loop) is bad input, not a throw
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(path + (ec ? ": cannot read (" + ec.message() + ")" : ": file not found"));
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  checkKeys(path, root, "",
            {"task", "output", "jobs", "axes", "set", "metrics", "plots", "post", "report"});
  if (!root["task"]) throw InputError(path + ": task: missing (the task file to sweep)");
  const fs::path base = fs::path(path).parent_path();
  cfg.task = scalar(path, root["task"], "task");
  if (fs::path(cfg.task).is_relative()) cfg.task = (base / cfg.task).lexically_normal().string();
  if (!fs::exists(cfg.task, ec))
    throw InputError(where(path, root["task"], "task") +
                     (ec ? "cannot read " + cfg.task + " (" + ec.message() + ")"
                         : "file not found: " + cfg.task));
  cfg.output = root["output"] ? scalar(path, root["output"], "output")
                              : "results/" + fs::path(path).stem().string();
  if (root["jobs"]) {
    try {
      cfg.jobs = root["jobs"].as<int>();
    } catch (...) {
      throw InputError(where(path, root["jobs"], "jobs") + "expected an integer");
    }
    if (cfg.jobs < 0) throw InputError(where(path, root["jobs"], "jobs") + "must be >= 0");
  }
  const YAML::Node axes = root["axes"];
  if (!axes || !axes.IsSequence() || axes.size() == 0)
    throw InputError(where(path, axes ? axes : root, "axes") + "expected a non-empty list");
  for (size_t i = 0; i < axes.size(); ++i) {
    const std::string p = "axes[" + std::to_string(i) + "]";
    const YAML::Node a = axes[i];
    checkKeys(path, a, p, {"key", "values", "label", "transform", "chain_from"});
    if (!a["key"]) throw InputError(where(path, a, p) + "key: missing");
    SweepAxis ax;
    ax.key = scalar(path, a["key"], p + ".key");
    const YAML::Node vals = a["values"];
    if (!vals || !vals.IsSequence() || vals.size() == 0)
      throw InputError(where(path, vals ? vals : a, p + ".values") + "expected a non-empty list");
    for (size_t k = 0; k < vals.size(); ++k)
      ax.values.push_back(scalar(path, vals[k], p + ".values[" + std::to_string(k) + "]"));
    ax.label = a["label"] ? scalar(path, a["label"], p + ".label") : ax.key;
    if (a["transform"]) {
      const std::string t = scalar(path, a["transform"], p + ".transform");
      if (t != "none" && t != "reciprocal")
        throw InputError(where(path, a["transform"], p + ".transform") +
                         "expected none or reciprocal");
      ax.reciprocal = t == "reciprocal";
      if (ax.reciprocal)
        for (size_t k = 0; k < ax.values.size(); ++k) {
          char* end = nullptr;
          const double v = std::strtod(ax.values[k].c_str(), &end);
          if (!end || *end || v == 0.0)
            throw InputError(where(path, vals[k], p + ".values[" + std::to_string(k) + "]") +
                             "a reciprocal axis needs non-zero numbers");
        }
    }
    if (a["chain_from"]) {
      if (i != 0)
        throw InputError(where(path, a["chain_from"], p + ".chain_from") +
                         "only the first (chain) axis has warm-start chains");
      const std::string v = scalar(path, a["chain_from"], p + ".chain_from");
      const auto it = std::find(ax.values.begin(), ax.values.end(), v);
      if (it == ax.values.end())
        throw InputError(where(path, a["chain_from"], p + ".chain_from") + "'" + v +
                         "' is not one of the axis values");
      ax.chain_from = static_cast<int>(it - ax.values.begin());
    }
    cfg.axes.push_back(std::move(ax));
  }
  size_t points = 1;  // (the product stops at the limit, so it cannot overflow)
  for (const auto& ax : cfg.axes) points = std::min(points * ax.values.size(), kMaxSweepPoints + 1);
  if (points > kMaxSweepPoints)
    throw InputError(where(path, axes, "axes") + "the grid has more than " +
                     std::to_string(kMaxSweepPoints) +
                     " points (the product of the axes' lengths; each point is one solve)");
  if (root["set"]) {
    if (!root["set"].IsMap()) throw InputError(where(path, root["set"], "set") + "expected a mapping");
    for (const auto& kv : root["set"])
      cfg.set.push_back(kv.first.as<std::string>() + "=" + scalar(path, kv.second, "set"));
  }
  for (const auto& o : overrides) cfg.set.push_back(o);
  if (root["metrics"]) {
    if (!root["metrics"].IsSequence())
      throw InputError(where(path, root["metrics"], "metrics") + "expected a list");
    for (const auto& m : root["metrics"]) cfg.metrics.push_back(scalar(path, m, "metrics"));
  }
  if (root["plots"]) {
    if (!root["plots"].IsSequence())
      throw InputError(where(path, root["plots"], "plots") + "expected a list");
    for (size_t i = 0; i < root["plots"].size(); ++i) {
      const std::string p = "plots[" + std::to_string(i) + "]";
      const YAML::Node pl = root["plots"][i];
      checkKeys(path, pl, p, {"y", "label", "mark_min"});
      if (!pl["y"]) throw InputError(where(path, pl, p) + "y: missing");
      SweepPlot sp;
      sp.y = scalar(path, pl["y"], p + ".y");
      sp.label = pl["label"] ? scalar(path, pl["label"], p + ".label") : sp.y;
      if (pl["mark_min"]) sp.mark_min = pl["mark_min"].as<bool>();
      cfg.plots.push_back(sp);
    }
  }
  if (root["report"]) {
    try {
      cfg.report = root["report"].as<bool>();
    } catch (...) {
      throw InputError(where(path, root["report"], "report") + "expected true or false");
    }
  }
  if (root["post"]) {
    const YAML::Node po = root["post"];
    checkKeys(path, po, "post", {"command", "creates"});
    if (!po["command"] || !po["command"].IsSequence() || po["command"].size() == 0)
      throw InputError(where(path, po["command"] ? po["command"] : po, "post.command") +
                       "expected a non-empty list (argv; {dynopt} and {dir} are substituted)");
    for (size_t k = 0; k < po["command"].size(); ++k)
      cfg.post.command.push_back(
          scalar(path, po["command"][k], "post.command[" + std::to_string(k) + "]"));
    if (!po["creates"])
      throw InputError(where(path, po, "post") +
                       "creates: missing (the file the command writes in the point folder)");
    cfg.post.creates = scalar(path, po["creates"], "post.creates");
  }
  return cfg;
}
}  // namespace

std::vector<std::vector<SweepPoint>> sweepChains(const SweepConfig& cfg) {
  std::vector<std::vector<SweepPoint>> chains;
  const int na = static_cast<int>(cfg.axes.size());
  std::vector<int> rest(na, 0);  // indices of axes 1..na-1
  const int n0 = static_cast<int>(cfg.axes[0].values.size());
  const int c0 = cfg.axes[0].chain_from;
  auto point = [&](int i) {
    SweepPoint p;
    p.index = rest;
    p.index[0] = i;
    p.dir = (fs::path(cfg.output) / "points" / pointName(cfg, p.index)).string();
    return p;
  };
  while (true) {
    std::vector<SweepPoint> up, down;
    for (int i = c0; i < n0; ++i) up.push_back(point(i));
    for (int i = c0 - 1; i >= 0; --i) down.push_back(point(i));
    chains.push_back(std::move(up));
    if (!down.empty()) chains.push_back(std::move(down));
    int a = 1;
    for (; a < na; ++a) {
      if (++rest[a] < static_cast<int>(cfg.axes[a].values.size())) break;
      rest[a] = 0;
    }
    if (a >= na) break;
  }
  return chains;
}

std::vector<std::vector<int>> sweepCorners(const SweepConfig& cfg) {
  // only the axes with two or more values double the corners (looping over 2^axes instead
  // hung on 40 one-value axes, found by fuzz_sweep)
  std::vector<size_t> multi;
  for (size_t a = 0; a < cfg.axes.size(); ++a)
    if (cfg.axes[a].values.size() > 1) multi.push_back(a);
  std::vector<std::vector<int>> corners;
  for (size_t corner = 0; corner < (size_t{1} << multi.size()); ++corner) {
    std::vector<int> index(cfg.axes.size(), 0);
    for (size_t k = 0; k < multi.size(); ++k)
      if ((corner >> k) & 1u)
        index[multi[k]] = static_cast<int>(cfg.axes[multi[k]].values.size()) - 1;
    corners.push_back(std::move(index));
  }
  return corners;
}

std::vector<std::string> pointOverrides(const SweepConfig& cfg, const std::vector<int>& index) {
  std::vector<std::string> sets;
  for (size_t a = 0; a < cfg.axes.size(); ++a) {
    std::string v = cfg.axes[a].values[index[a]];
    if (cfg.axes[a].reciprocal) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", 1.0 / std::strtod(v.c_str(), nullptr));
      v = buf;
    }
    sets.push_back(cfg.axes[a].key + "=" + v);
  }
  sets.insert(sets.end(), cfg.set.begin(), cfg.set.end());
  return sets;
}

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

pid_t launchPoint(const SweepConfig& cfg, const SweepPoint& p, const std::string& exe,
                  const std::string& warm) {
  std::vector<std::string> args = {exe, "run", cfg.task, "-o", p.dir};
  for (const auto& s : pointOverrides(cfg, p.index)) args.push_back("--set=" + s);
  if (!warm.empty()) {
    // the warm start replaces any guess file of the task (file and result are exclusive)
    args.push_back("--set=problem.guess.file=\"\"");
    args.push_back("--set=problem.guess.result=" + warm);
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
  std::vector<std::string> args = {exe, "check", cfg.task};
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
                   cfg.task + " at the first grid point):\n" + err);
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
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = owner.find(pid);
    if (it == owner.end()) continue;
    const size_t c = it->second;
    owner.erase(it);
    st[c].running = 0;
    const SweepPoint& p = chains[c][st[c].next];
    if (st[c].posting) {
      st[c].posting = false;
      if (g_interrupted) break;
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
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
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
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
  const int nc = runChains(cfg, chains, exe, jobs);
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
    if (cfg.report && !g_interrupted) writeReport(cfg, exe);
  }
  if (g_interrupted) return 3;
  return total_nc > 0 ? 3 : 0;
}

int sweepMain(int argc, char** argv, const std::string& exe) {
  std::string file;
  std::vector<std::string> sets;
  std::string out;
  int jobs = -1;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::printf(
          "usage: dynopt sweep SWEEP.yaml [-o DIR] [--jobs N] [--set key=value]...\n\n"
          "Solves the sweep file's task over the grid of its axes (first axis = warm-start\n"
          "chain), in parallel processes, resuming finished points. Under mpirun each rank\n"
          "takes a share of the chains and rank 0 writes the table.\n"
          "Writes DIR/table.csv, DIR/table.json, one SVG per plot, one result folder per point.\n"
          "--set overrides apply to every point. Exit: 0 all converged, 3 some did not, 2 bad input.\n");
      return 0;
    }
    if ((a == "-o" || a == "--output") && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--jobs" && i + 1 < argc) {
      jobs = std::atoi(argv[++i]);
    } else if (a == "--set" && i + 1 < argc) {
      sets.push_back(argv[++i]);
    } else if (a.rfind("--set=", 0) == 0) {
      sets.push_back(a.substr(6));
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("sweep: unknown option '" + a + "' (see dynopt sweep --help)");
    } else if (file.empty()) {
      file = a;
    } else {
      throw InputError("sweep: more than one sweep file given");
    }
  }
  if (file.empty()) throw InputError("sweep: no sweep file given (see dynopt sweep --help)");
  SweepConfig cfg = loadSweepConfig(file, sets);
  if (!out.empty()) cfg.output = out;
  if (jobs >= 0) cfg.jobs = jobs;
  return runSweep(cfg, exe);
}

}  // namespace dynopt
