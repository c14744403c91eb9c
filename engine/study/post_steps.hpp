#pragma once
/// \file post_steps.hpp
/// Post-run steps: named actions that higher modules register and `runTask` runs after a
/// run's results folder has been written (e.g. the HTML report of a musculoskeletal run,
/// task metrics). The engine knows only the list; what a step does and when it applies is the
/// registering module's business, so the engine stays task-agnostic.
///
/// **Contract.** A step runs after the folder is complete (renamed into place), in
/// registration order, each only when its `applies(task)` is true. It reads what it needs
/// (usually the folder itself, e.g. tasks/results/run_folder.hpp, so that the same code serves
/// a later `dynopt report DIR`) and writes its files into the folder with
/// `writeFileAtomically` (temporary file, then rename), never touching the files of the run.
/// A step that throws is reported on stderr ("dynopt: post step 'NAME' failed: ...") and the
/// following steps still run; the results stay as written and the exit code is the solver's.
///
/// **Adding a step** (e.g. jump metrics), in the module's register function:
/// ```
/// addPostStep(reg, "jump_metrics", "writes jump_metrics.json (height, take-off time, ...)",
///             [](const TaskConfig& t) { return t.plant.type == "musculoskeletal" && ...; },
///             [](const PostStepInput& in) {
///               writeFileAtomically(in.dir / "jump_metrics.json",
///                                   computeJumpMetrics(in.dir, in.reg));
///             });
/// ```
/// Steps whose output other steps read must be registered first: the report
/// (tasks/report/register_report.hpp) is registered last in `registerAll`, so it shows the
/// metrics files written before it. `dynopt describe post_step` lists the steps.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "engine/config/task_config.hpp"
#include "engine/io/solution.hpp"

namespace dynopt {

/// What a post step gets.
struct PostStepInput {
  const LoadedTask& task;       ///< the task as run (resolved config, marks)
  const Solution& solution;     ///< the solution just written
  std::filesystem::path dir;    ///< the complete results folder
  const RegistrySet& reg;       ///< the registries of the run (to read the folder back)
  /// progress and warning lines (stderr unless the caller redirects them)
  std::function<void(const std::string&)> log;
};

using PostStepApplies = std::function<bool(const TaskConfig&)>;
using PostStepRun = std::function<void(const PostStepInput&)>;

/// One registered step.
struct PostStep {
  std::string name;
  PostStepApplies applies;
  PostStepRun run;
};

/// Registers a step (names must be unique). Listed by `dynopt describe post_step`.
void addPostStep(RegistrySet& reg, const std::string& name, const std::string& summary,
                 PostStepApplies applies, PostStepRun run);

/// The registered steps, in registration order (empty when none was registered).
std::vector<PostStep> postSteps(const RegistrySet& reg);

/// Runs every applicable step on a written folder; failures go to `in.log` (one line each)
/// and do not stop the others. Returns the names of the steps that failed.
std::vector<std::string> runPostSteps(const PostStepInput& in);

}  // namespace dynopt
