/// \file cmd_speech.cpp
/// `dynopt speech metrics DIR...` (speech::writeSpeechMetrics, one line per folder) and
/// `dynopt speech cache-paths MODEL.yaml` (speech::cachePathSurrogates); speech/jaw/
/// speech_metrics.hpp.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "engine/core/error.hpp"
#include "speech/jaw/speech_metrics.hpp"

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
      "Fits the model's path surrogates and appends them to the (hand-written) model file as\n"
      "a generated path_surrogates section, replacing an earlier generated one, so that runs\n"
      "load them instead of refitting (configs/models/jaw_hyoid.yaml).\n";
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cout << usage;
    return args.empty() ? kExitInput : kExitOk;
  }
  if (args[0] == "cache-paths") {
    if (args.size() != 2) throw InputError("speech cache-paths: give one model file");
    const speech::PathCacheReport r = speech::cachePathSurrogates(args[1]);
    std::printf("%s: cached %zu path surrogates (max error %.2f um, %s)\n", args[1].c_str(),
                r.cached, r.max_error * 1e6, r.worst_muscle.c_str());
    return kExitOk;
  }
  if (args[0] != "metrics")
    throw InputError("speech: unknown subcommand '" + args[0] + "' (dynopt speech --help)");
  if (args.size() < 2) throw InputError("speech metrics: no result folder given");
  for (size_t i = 1; i < args.size(); ++i) {
    const nlohmann::ordered_json j = speech::writeSpeechMetrics(args[i]);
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
