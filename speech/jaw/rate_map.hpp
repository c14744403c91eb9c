#pragma once
/// \file rate_map.hpp
/// Hypo- and hyperspeech from a rate sweep (configs/speech/rate_sweep.yaml: frequency f x
/// opening A): the amplitude-rate trade-off Pandy & Anderson (2000) point to with Lindblom's
/// H&H theory. Written by `dynopt speech rate-map SWEEP_DIR [--budget W]` (and by the sweep's
/// `finish` step of the speech sweep files) to `SWEEP_DIR/rate_map.json` and
/// `SWEEP_DIR/energy_map.svg`.
///
/// **Inputs.** `table.json` of the sweep (its axes: the one with key `problem.time.final` holds
/// f in Hz, the one whose key ends in `amplitude` holds A in m; no other axis) and each
/// converged point's `speech_metrics.json` (`dynopt speech metrics`): net muscle energy per
/// cycle E(f, A) (J), power P = f E (W), and P with the 1 W/kg muscle heat floor (W).
///
/// **Outputs.** For each A, the f of least energy per cycle (net and with the floor); for each
/// f, the power of each A and the largest A whose power is within the budget P_max (W;
/// default 1 W, the middle of the doc's 0.1-2 W estimate), net and with the floor (null when
/// no converged A fits). Unconverged points are left out (null). The SVG is a heat map of E
/// over f and A (mm) with each A's minimum circled and each f's largest A within the budget
/// outlined.
#include <filesystem>
#include <nlohmann/json.hpp>

namespace dynopt::speech {

/// Computes the map of a sweep folder. \throws InputError (missing table, axes not f x A,
/// budget not > 0).
nlohmann::ordered_json computeRateMap(const std::filesystem::path& sweep_dir, double budget_w);

/// computeRateMap, then writes rate_map.json and energy_map.svg atomically; returns the map.
nlohmann::ordered_json writeRateMap(const std::filesystem::path& sweep_dir, double budget_w);

}  // namespace dynopt::speech
