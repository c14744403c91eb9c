/// \file cmd_model.cpp
/// `dynopt model fit-paths MODEL.yaml...` (tasks/musculoskeletal/fit_paths.hpp) and the
/// dispatch to `dynopt model equilibrium` (cmd_model_equilibrium.cpp).
#include "app/commands.hpp"

#include <cstdio>
#include <iostream>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "tasks/musculoskeletal/fit_paths.hpp"

namespace dynopt::app {

int cmdModel(const Args& args) {
  static const char* usage =
      "usage: dynopt model fit-paths MODEL.yaml...\n"
      "       dynopt model equilibrium MODEL.yaml [options]   (see dynopt model equilibrium -h)\n\n"
      "Fits the path surrogates of each model file that are missing or stale (the muscle\n"
      "geometry or path_fitting changed) and stores them in the file's path_surrogates\n"
      "section (replaced; the rest of the file, comments included, is kept), so that runs load\n"
      "them instead of refitting. Works for hand-written model files and for those written by\n"
      "dynopt import-osim. A file whose surrogates are current is left as it is.\n"
      "equilibrium: the static start state of a pose (minimal activations) as a task fragment.\n"
      "Exit codes: 0 ok, 2 bad input.\n";
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "equilibrium")
    return cmdModelEquilibrium(Args(args.begin() + 1, args.end()));
  if (args[0] != "fit-paths")
    throw InputError("model: unknown subcommand '" + args[0] + "'" +
                     didYouMean(args[0], {"fit-paths", "equilibrium"}) + " (dynopt model --help)");
  if (args.size() < 2) throw InputError("model fit-paths: give at least one model file");
  for (size_t i = 1; i < args.size(); ++i) {
    if (!args[i].empty() && args[i][0] == '-')
      throw InputError("model fit-paths: unknown option '" + args[i] + "'");
    const tasks::FitPathsOutcome o = tasks::fitPathsInFile(args[i]);
    if (!o.written)
      std::printf("%s: all %d path surrogates are current (file unchanged)\n", args[i].c_str(),
                  o.surrogates);
    else
      std::printf("%s: fitted %d of %d path surrogates in %.1f s and stored them (max error "
                  "%.2f um, %s)\n",
                  args[i].c_str(), o.fit.fitted, o.surrogates, o.fit.seconds,
                  o.fit.max_error * 1e6, o.fit.worst_muscle.c_str());
  }
  return 0;
}

}  // namespace dynopt::app
