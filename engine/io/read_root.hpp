#pragma once
/// \file read_root.hpp
/// Confinement of the files that the task, sweep and table readers open to one folder, for as
/// long as a `ScopedReadRoot` lives. dynopt itself never sets one (a task may include fragments
/// from anywhere); the fuzz harnesses (app/fuzz_inputs.hpp) do, so that a fuzzed `include:`,
/// sweep `task:` or guess file name (`/proc/kcore`, `../../x`) cannot make them read a file
/// outside their scratch folder.
///
/// Checked by `loadConfigFile` (every task, sweep or fragment file, includes included), by
/// `readTable` and the NLP-point reader, and by the model readers of bodies/models (model YAML,
/// `.osim`). A path is inside the root when its canonical form (symbolic links and `..`
/// resolved, as far as it exists) starts with the root's canonical form, segment by segment.
///
/// The root is one per process (not per thread): the harnesses read one input at a time.
#include <filesystem>
#include <optional>

namespace dynopt {

/// Sets the read root to `root` for its lifetime (restoring the previous one after it).
class ScopedReadRoot {
 public:
  explicit ScopedReadRoot(const std::filesystem::path& root);
  ~ScopedReadRoot();
  ScopedReadRoot(const ScopedReadRoot&) = delete;
  ScopedReadRoot& operator=(const ScopedReadRoot&) = delete;

 private:
  std::optional<std::filesystem::path> previous_;
};

/// The canonical read root, when one is set.
const std::optional<std::filesystem::path>& readRoot();

/// True when no read root is set or `file` lies inside it.
bool readAllowed(const std::filesystem::path& file);

}  // namespace dynopt
