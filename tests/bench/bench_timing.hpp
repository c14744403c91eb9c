#pragma once
/// \file bench_timing.hpp
/// Shared timing loop of the plant benchmarks: repeats a fixed number of calls cycling through
/// a set of prepared states and reports the median and minimum time per call.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace dynopt::bench {

struct Timing {
  double median = 0.0, min = 0.0;  ///< microseconds per call
};

/// `repeats` samples of `calls` calls body(i % states); microseconds per call.
template <class F>
Timing timeCalls(int calls, int states, int repeats, F&& body) {
  std::vector<double> samples;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) body(i % states);
    const auto t1 = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / calls);
  }
  std::sort(samples.begin(), samples.end());
  return {samples[repeats / 2], samples.front()};
}

/// Prints one timing line; with `target` > 0 also whether the median meets it.
inline void report(const char* what, const Timing& t, double target = 0.0) {
  if (target > 0)
    std::printf("%-46s median %8.2f us   min %8.2f us   (target <= %.0f us: %s)\n", what,
                t.median, t.min, target, t.median <= target ? "met" : "NOT met");
  else
    std::printf("%-46s median %8.2f us   min %8.2f us\n", what, t.median, t.min);
}

}  // namespace dynopt::bench
