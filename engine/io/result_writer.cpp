#include "engine/io/result_writer.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/version.hpp"
#include "engine/io/table_io.hpp"

namespace dynopt {

namespace fs = std::filesystem;

namespace {

nlohmann::ordered_json num(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

void writeFile(const fs::path& p, const std::string& text) {
  {
    std::ofstream os(p, std::ios::binary | std::ios::trunc);
    if (!os)
      throw InputError(p.string() + ": cannot create the file (" + std::strerror(errno) + ")");
    os << text;
    os.flush();
    if (!os) throw InputError(p.string() + ": write failed (" + std::strerror(errno) + ")");
  }
  const int fd = ::open(p.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void syncDir(const fs::path& d) {
  const int fd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

std::string iterationsCsv(const std::vector<IterationRecord>& log) {
  std::ostringstream os;
  os << "iteration,objective,inf_pr,inf_du,mu,elapsed_s\n";
  for (const auto& r : log)
    os << r.iter << ',' << formatValue(r.objective) << ',' << formatValue(r.inf_pr) << ','
       << formatValue(r.inf_du) << ',' << formatValue(r.mu) << ',' << formatValue(r.elapsed)
       << '\n';
  return os.str();
}

std::string tableText(const Table& t, bool sto, const std::string& name) {
  std::ostringstream os;
  if (sto)
    writeSto(os, t, name);
  else
    writeCsv(os, t);
  return os.str();
}

fs::path uniqueSibling(const fs::path& dir, const char* tag) {
  static std::atomic<int> counter{0};
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  for (int k = 0; k < 1000; ++k) {
    fs::path p = parent / ("." + dir.filename().string() + "." + tag + "-" +
                           std::to_string(::getpid()) + "-" + std::to_string(counter++));
    if (!fs::exists(p)) return p;
  }
  throw InputError(dir.string() + ": cannot find a free temporary name next to it");
}

/// "out/" -> "out", "a/./b" -> "a/b".
fs::path normalDir(const fs::path& p) {
  fs::path d = p.lexically_normal();
  while (!d.empty() && d.filename().empty() && d != d.root_path()) d = d.parent_path();
  return d;
}

/// --force may only replace an empty folder or a previous run folder, never the current
/// directory or one of its ancestors.
void checkReplaceable(const fs::path& dir) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(dir, ec);
  const fs::path cwd = fs::current_path(ec);
  if (!c.empty() && !cwd.empty()) {
    auto ci = c.begin();
    auto wi = cwd.begin();
    for (; ci != c.end() && wi != cwd.end() && *ci == *wi; ++ci, ++wi) {
    }
    if (ci == c.end())
      throw InputError(dir.string() +
                       ": refusing to replace the current directory or one of "
                       "its parents");
  }
  const bool empty = fs::is_empty(dir, ec);
  const bool run =
      fs::exists(dir / "summary.json", ec) || fs::exists(dir / "config.resolved.yaml", ec);
  if (!empty && !run)
    throw InputError(dir.string() +
                     ": refusing to replace it with --force: it does not look "
                     "like a dynopt results folder (no summary.json)");
}

}  // namespace

namespace {
/// Temporary siblings `.NAME.tmp-*` / `.NAME.old-*` of a run that was killed while writing
/// (SIGKILL, power loss). Only called under the folder's lock, so no live run owns them.
void removeLeftovers(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string f = e.path().filename().string();
    for (const char* tag : {".tmp-", ".old-"}) {
      const std::string prefix = "." + name + tag;
      if (f.rfind(prefix, 0) == 0) fs::remove_all(e.path(), ec);
    }
  }
}
}  // namespace

ResultFolderLock::ResultFolderLock(const fs::path& dir_in) {
  const fs::path dir = normalDir(dir_in);
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(parent.string() + ": cannot create the folder (" + ec.message() + ")");
  file_ = parent / ("." + dir.filename().string() + ".lock");
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(dir.string() + ": cannot write the results here (" + file_.string() +
                       ": " + std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char pid[32] = {0};
      // the holder writes its pid just after taking the lock: give it a moment (<= 100 ms)
      ssize_t k = ::pread(fd, pid, sizeof pid - 1, 0);
      for (int wait = 0; k <= 0 && wait < 20; ++wait) {
        ::usleep(5000);
        k = ::pread(fd, pid, sizeof pid - 1, 0);
      }
      ::close(fd);
      if (err == EWOULDBLOCK)
        throw InputError(dir.string() + ": another dynopt run (pid " +
                         (k > 0 ? std::string(pid, static_cast<size_t>(k)) : "?") +
                         ") is writing this results folder (" + file_.string() +
                         " is locked); choose another -o DIR or wait for it");
      throw InputError(file_.string() + ": cannot lock (" + std::strerror(err) + ")");
    }
    // the holder before us may have removed the file between our open and flock: only a lock
    // on the file that is still at the path counts
    struct stat a {}, b {};
    if (::fstat(fd, &a) == 0 && ::stat(file_.c_str(), &b) == 0 && a.st_ino == b.st_ino &&
        a.st_dev == b.st_dev) {
      const std::string me = std::to_string(::getpid());
      if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, me.data(), me.size(), 0) < 0) {
        // the pid is only for the other run's message
      }
      fd_ = fd;
      removeLeftovers(parent, dir.filename().string());
      return;
    }
    ::close(fd);
  }
  throw InputError(file_.string() + ": cannot lock (the file keeps being replaced)");
}

ResultFolderLock::~ResultFolderLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still holding the lock (see the constructor's check)
  ::close(fd_);
}

void checkResultFolder(const fs::path& dir_in, bool force) {
  if (dir_in.empty()) throw InputError("output.dir is empty");
  const fs::path dir = normalDir(dir_in);
  if (dir.empty() || dir.filename() == "." || dir.filename() == "..")
    throw InputError("'" + dir_in.string() + "' cannot be a results folder; name a new folder");
  std::error_code ec;
  const auto st = fs::symlink_status(dir, ec);
  if (ec || !fs::exists(st)) return;
  if (!fs::is_directory(st))
    throw InputError(dir.string() + ": exists and is not a folder; choose another output folder");
  if (!force)
    throw InputError(dir.string() +
                     ": results folder already exists; use --force to replace it or -o DIR "
                     "to choose another");
  checkReplaceable(dir);
}

std::string summaryJson(const Solution& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["status"] = s.status;
  j["converged"] = s.converged;
  j["ipopt_status"] = s.ipopt_status;
  j["ipopt_status_name"] = s.ipopt_status_name;
  j["objective"] = num(s.objective);
  auto& terms = j["cost_terms"] = nlohmann::ordered_json::object();
  for (const auto& [n, v] : s.cost_terms) terms[n] = num(v);
  j["max_constraint_violation"] = num(s.max_constraint_violation);
  j["ipopt_constraint_violation"] = num(s.ipopt_constraint_violation);
  j["iterations"] = s.iterations;
  j["final_time_s"] = num(s.final_time);
  j["wall_seconds"] = num(s.setup_seconds + s.solve_seconds);  // setup + solve
  j["time"] = {{"solve_wall_s", num(s.solve_seconds)},
               {"nlp_evaluation_s", num(s.eval_seconds)},
               {"ipopt_internal_s", num(s.solve_seconds - s.eval_seconds)},
               {"setup_s", num(s.setup_seconds)}};
  j["memory"] = {{"peak_rss_mb", num(s.peak_rss_mb)}};  // MB = 10^6 bytes (getrusage)
  if (!s.stop_reason.empty()) j["stop_reason"] = s.stop_reason;
  j["iterate"] = s.iterate;
  j["nonfinite_evaluations"] = s.nonfinite_evaluations;
  j["problem"] = {{"variables", s.size.variables},
                  {"constraints", s.size.constraints},
                  {"jacobian_nonzeros", s.size.jacobian_nonzeros},
                  {"hessian_nonzeros", s.size.hessian_nonzeros},
                  {"hessian", s.hessian}};
  if (!s.counters.empty()) {
    auto& c = j["counters"] = nlohmann::ordered_json::object();
    for (const auto& [n, v] : s.counters) c[n] = num(v);
  }
  j["plant"] = s.plant;
  j["transcription"] = s.transcription;
  auto& params = j["parameters"] = nlohmann::ordered_json::object();
  for (size_t l = 0; l < s.trajectory.parameter_names.size(); ++l)
    params[s.trajectory.parameter_names[l]] = num(s.trajectory.parameters(static_cast<int>(l)));
  if (s.derivative_check) {
    const auto& d = *s.derivative_check;
    j["derivative_check"] = {{"max_error", num(d.max_error)},
                             {"worst", d.worst},
                             {"checked", d.checked},
                             {"missing", d.missing},
                             {"refined", d.refined},
                             {"wrong", d.wrong},
                             {"unresolved", d.unresolved},
                             {"ok", d.ok(1e-6)},
                             {"verdict", d.verdict(1e-6)}};
  }
  if (s.stationarity) {
    const StationarityReport& st = *s.stationarity;
    auto& o = j["stationarity"] = nlohmann::ordered_json::object();
    o["about"] = "residual of df/dz + J^T lambda - z_L + z_U at the final point, NLP variables";
    o["max_abs"] = num(st.max_abs);
    o["rms"] = num(st.rms);
    auto& l = o["largest"] = nlohmann::ordered_json::array();
    for (const auto& e : st.largest) l.push_back({{"variable", e.name}, {"residual", num(e.value)}});
    auto& g = o["groups"] = nlohmann::ordered_json::array();
    for (const auto& e : st.groups)
      g.push_back({{"group", e.name},
                   {"max_abs", num(e.value)},
                   {"variables", e.count},
                   {"share_of_squares", num(e.share)}});
    auto& v = o["largest_violations"] = nlohmann::ordered_json::array();
    for (const auto& e : st.violations)
      v.push_back({{"constraint", e.name}, {"outside_by", num(e.value)}});
  }
  j["task_file"] = s.task_file;
  j["dynopt_version"] = dynoptVersion();
  return j.dump(2) + "\n";
}

void writeResultFolder(const fs::path& dir_in, const Solution& s, const std::string& resolved_yaml,
                       const ResultOptions& opt) {
  checkResultFolder(dir_in, opt.force);
  const fs::path dir = normalDir(dir_in);
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(parent.string() + ": cannot create the folder (" + ec.message() + ")");
  const fs::path tmp = uniqueSibling(dir, "tmp");
  if (!fs::create_directory(tmp, ec) || ec)
    throw InputError(tmp.string() + ": cannot create (" + ec.message() + ")");
  try {
    writeFile(tmp / "summary.json", summaryJson(s));
    writeFile(tmp / "states.csv", tableText(stateTable(s.trajectory), false, s.name));
    writeFile(tmp / "controls.csv", tableText(controlTable(s.trajectory), false, s.name));
    if (opt.write_sto)
      writeFile(tmp / "solution.sto", tableText(fullTable(s.trajectory), true, s.name));
    writeFile(tmp / "iterations.csv", iterationsCsv(s.log));
    if (s.nlp_point && opt.write_nlp_point)
      writeFile(tmp / "nlp_point.csv", nlpPointCsv(*s.nlp_point, s.name));
    writeFile(tmp / "config.resolved.yaml", resolved_yaml);
    for (const auto& [name, text] : opt.extra_files) {
      const fs::path f(name);
      if (name.empty() || f.has_parent_path() || f.is_absolute() || name == "." || name == "..")
        throw InternalError("result folder: extra file name '" + name + "' is not a plain name");
      writeFile(tmp / f, text);
    }
    syncDir(tmp);

    if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_NOREPLACE) == 0) {
      syncDir(parent);
      return;
    }
    const int err = errno;
    if (err == EEXIST || err == ENOTEMPTY) {
      if (!opt.force)
        throw InputError(dir.string() +
                         ": results folder already exists; use --force to replace it");
      checkReplaceable(dir);
      if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, dir.c_str(), RENAME_EXCHANGE) == 0) {
        fs::remove_all(tmp, ec);  // tmp now holds the old folder
        syncDir(parent);
        return;
      }
      // file system without RENAME_EXCHANGE: move the old folder away first
      const fs::path old = uniqueSibling(dir, "old");
      fs::rename(dir, old);
      fs::rename(tmp, dir);
      fs::remove_all(old, ec);
      syncDir(parent);
      return;
    }
    if (err == EINVAL || err == ENOSYS) {  // no renameat2 flags on this file system
      if (fs::exists(dir)) {
        if (!opt.force) throw InputError(dir.string() + ": results folder already exists");
        const fs::path old = uniqueSibling(dir, "old");
        fs::rename(dir, old);
        fs::rename(tmp, dir);
        fs::remove_all(old, ec);
      } else {
        fs::rename(tmp, dir);
      }
      syncDir(parent);
      return;
    }
    throw InputError(dir.string() + ": cannot move the results into place (" + std::strerror(err) +
                     ")");
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace dynopt
