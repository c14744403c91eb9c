#pragma once
/// \file result_writer.hpp
/// One folder per run, written atomically.
///
/// Files: `summary.json`, `states.csv`, `controls.csv`, `solution.sto` (optional, OpenSim
/// storage of states and controls), `iterations.csv` (the iteration log) and
/// `config.resolved.yaml` (the task with every default filled in).
///
/// Atomicity: everything is written into a hidden temporary sibling `.NAME.tmp-PID-N`, flushed
/// to disk, then renamed onto NAME with `renameat2(RENAME_NOREPLACE)`, so the folder either
/// appears complete or not at all, and an existing folder is never overwritten. With `force`,
/// an existing folder is swapped out atomically (`RENAME_EXCHANGE`) and then deleted.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/io/solution.hpp"

namespace dynopt {

struct ResultOptions {
  bool write_sto = true;
  bool write_nlp_point = true;  ///< nlp_point.csv when the solution has one
  bool force = false;  ///< replace an existing folder
  /// Further files (name, text) written into the folder with the others (e.g. the ground
  /// reaction forces of a simulation); names must be plain file names.
  std::vector<std::pair<std::string, std::string>> extra_files;
};

/// Throws InputError if `dir` exists (and `force` is false) or is not a directory.
void checkResultFolder(const std::filesystem::path& dir, bool force);

/// One run's exclusive claim on a results folder, held from before the solve until the folder
/// is written: `flock(2)` on the hidden sibling `.NAME.lock` (created, removed on release). A
/// second run into the same folder fails at once with InputError instead of solving and then
/// losing the race for the rename. The kernel drops the lock when the process dies (also by
/// SIGKILL), so a crash leaves no stale claim; the temporary siblings such a crash leaves behind
/// (`.NAME.tmp-*`, `.NAME.old-*`) are removed by the next run that takes the lock. Creating the
/// lock file is also the early test
/// that the output location is writable (its parent folders are created here).
class ResultFolderLock {
 public:
  explicit ResultFolderLock(const std::filesystem::path& dir);
  ~ResultFolderLock();
  ResultFolderLock(const ResultFolderLock&) = delete;
  ResultFolderLock& operator=(const ResultFolderLock&) = delete;
  const std::filesystem::path& file() const { return file_; }

 private:
  int fd_ = -1;
  std::filesystem::path file_;
};

/// summary.json text.
std::string summaryJson(const Solution& s);

/// Writes the run folder atomically. Throws InputError if it exists without `force`.
void writeResultFolder(const std::filesystem::path& dir, const Solution& s,
                       const std::string& resolved_yaml, const ResultOptions& opt);

}  // namespace dynopt
