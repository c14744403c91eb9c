/// \file cmd_speech.cpp
/// `dynopt speech metrics DIR...` (speech::writeSpeechMetrics, speech/jaw/speech_metrics.hpp;
/// one line per folder), `dynopt speech rate-map SWEEP_DIR [--budget W]` (speech::writeRateMap,
/// speech/jaw/rate_map.hpp) and `dynopt speech cache-paths MODEL.yaml`, the earlier name of
/// `dynopt model fit-paths` (tasks/musculoskeletal/fit_paths.hpp).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "app/register_all.hpp"
#include "app/task_args.hpp"
#include "engine/config/registry.hpp"
#include "engine/core/error.hpp"
#include "speech/jaw/rate_map.hpp"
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
      "       dynopt speech rate-map SWEEP_DIR [--budget W]\n\n"
      "Hypo/hyperspeech from a rate sweep's folder (f x A, points post-processed by speech\n"
      "metrics): writes SWEEP_DIR/rate_map.json (for each A the f of least energy per cycle;\n"
      "for each f the power of each A and the largest A within the budget, default 1 W, net\n"
      "and with the 1 W/kg muscle floor) and SWEEP_DIR/energy_map.svg (heat map of energy per\n"
      "cycle over f and A with those marked); prints the budget table.\n"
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
  if (args[0] == "rate-map") {
    std::string dir;
    double budget = 1.0;
    for (size_t i = 1; i < args.size(); ++i) {
      if (args[i] == "--budget" && i + 1 < args.size()) {
        const auto v = parseFiniteNumber(args[++i]);
        if (!v || !(*v > 0.0))
          throw InputError("speech rate-map: --budget: expected a power > 0 (W), got '" +
                           args[i] + "'");
        budget = *v;
      } else if (!args[i].empty() && args[i][0] == '-') {
        throw InputError("speech rate-map: unknown option '" + args[i] + "'");
      } else if (dir.empty()) {
        dir = args[i];
      } else {
        throw InputError("speech rate-map: give one sweep folder");
      }
    }
    if (dir.empty()) throw InputError("speech rate-map: no sweep folder given");
    const nlohmann::ordered_json m = speech::writeRateMap(dir, budget);
    std::printf("%s: energy_map.svg, rate_map.json (budget %g W)\n", dir.c_str(), budget);
    for (const auto& e : m["minimum_per_amplitude"])
      std::printf("  A = %g mm: least energy per cycle at f = %s Hz (%s J)\n",
                  1e3 * e["amplitude_m"].get<double>(), e["frequency_hz"].dump().c_str(),
                  e["energy_per_cycle_J"].dump().c_str());
    for (const auto& e : m["largest_amplitude_within_budget"]) {
      if (e["largest_amplitude_m"].is_number())
        std::printf("  f = %g Hz: largest A within %g W: %g mm (%.3g W)\n",
                    e["frequency_hz"].get<double>(), budget,
                    1e3 * e["largest_amplitude_m"].get<double>(), e["power_W"].get<double>());
      else
        std::printf("  f = %g Hz: no converged A within %g W\n", e["frequency_hz"].get<double>(),
                    budget);
    }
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
