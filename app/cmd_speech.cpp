/// \file cmd_speech.cpp
/// `dynopt speech metrics DIR...` (speech::writeSpeechMetrics, speech/jaw/speech_metrics.hpp;
/// one line per folder) and `dynopt speech cache-paths MODEL.yaml`, the earlier name of
/// `dynopt model fit-paths` (tasks/musculoskeletal/fit_paths.hpp).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/register_all.hpp"
#include "engine/config/registry.hpp"
#include "engine/core/error.hpp"
#include "speech/jaw/speech_metrics.hpp"
#include "tasks/musculoskeletal/fit_paths.hpp"

namespace dynopt::app {

int cmdSpeech(const Args& args) {
  static const char* usage =
      "usage: dynopt speech metrics DIR...\n\n"
      "Post-processes jaw-cycle result folders (dynopt run of configs/speech/*.yaml): writes\n"
      "DIR/speech_metrics.json (energy per cycle and per second, heat terms, work, bursts of\n"
      "closers / openers / hyoid muscles, peak excitations, incisor / condyle / hyoid paths)\n"
      "and DIR/speech_paths.csv. See speech/README.md. Exit codes: 0 ok, 2 bad input.\n"
      "\n"
      "       dynopt speech cache-paths MODEL.yaml\n\n"
      "The earlier name of dynopt model fit-paths MODEL.yaml (fits the stale path surrogates\n"
      "and stores them in the model file).\n";
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << usage;
    return args.empty() ? kExitInput : kExitOk;
  }
  if (args[0] == "cache-paths") {  // the earlier name of dynopt model fit-paths
    if (args.size() != 2) throw InputError("speech cache-paths: give one model file");
    const tasks::FitPathsOutcome o = tasks::fitPathsInFile(args[1]);
    std::printf("%s: %s (dynopt model fit-paths does this for any model file)\n",
                args[1].c_str(),
                o.written ? ("stored " + std::to_string(o.fit.fitted) + " fitted path surrogates")
                                .c_str()
                          : "the path surrogates are current");
    return kExitOk;
  }
  if (args[0] != "metrics")
    throw InputError("speech: unknown subcommand '" + args[0] + "' (dynopt speech --help)");
  if (args.size() < 2) throw InputError("speech metrics: no result folder given");
  RegistrySet reg;
  registerAll(reg);
  for (size_t i = 1; i < args.size(); ++i) {
    const nlohmann::ordered_json j = speech::writeSpeechMetrics(args[i], reg);
    std::printf("%s: f %.3g Hz, opening %.2f mm, energy %.5g J/cycle, %.5g W, peak excitation "
                "%.3f (%s)\n",
                args[i].c_str(), j["frequency_hz"].get<double>(),
                j["paths"].contains("lower_incisor")
                    ? j["paths"]["lower_incisor"]["y_range_mm"].get<double>()
                    : std::nan(""),
                j["energy"]["per_cycle_J"].get<double>(), j["energy"]["per_second_W"].get<double>(),
                j["excitation"]["peak"].get<double>(),
                j["excitation"]["peak_muscle"].get<std::string>().c_str());
  }
  return kExitOk;
}

}  // namespace dynopt::app
