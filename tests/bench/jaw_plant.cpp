/// \file jaw_plant.cpp
/// Benchmark of the jaw-hyoid plant (configs/models/jaw_hyoid.yaml: 4 coordinates, 17 muscles)
/// at one collocation node, with rigid tendons (the jaw tasks' setting, 25 states) and with the
/// elastic tendons of the model file (42 states): the dynamics and its Jacobian, and the
/// metabolic_rate output (the jaw cycle's cost) and its Jacobian. These are the plant's share
/// of an Ipopt iteration of configs/speech/jaw_cycle.yaml (21 nodes: one Jacobian of each per
/// node and iteration, plus the values of the line search). Plain main; prints medians and
/// minima over repeats. Usage: `bench_jaw_plant [MODEL.yaml]`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"
#include "tests/bench/bench_timing.hpp"

namespace {

using namespace dynopt;
using namespace dynopt::tasks;

constexpr int kStates = 16;
constexpr int kRepeats = 15;

volatile double g_sink = 0.0;

using bench::report;
using bench::Timing;

template <class F>
Timing time(int calls, F&& body) {
  return bench::timeCalls(calls, kStates, kRepeats, body);
}


void benchPlant(const std::string& file, bool rigid) {
  bodies::MusculoskeletalPlantOptions o;
  if (rigid) o.rigid_tendons = {"*"};
  const MusculoskeletalSetup s = loadMusculoskeletalSetup(file, o);
  const auto& p = *s.plant;
  const auto pl = p.pointLayout();
  const int nq = p.numCoordinates(), nm = p.numMuscles();
  // opening-like nodes: jaw 0-0.2 rad open, moving at up to 3 rad/s, varied activations
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<std::vector<double>> w(kStates, std::vector<double>(pl.size(), 0.0));
  for (auto& wk : w) {
    Eigen::VectorXd q(nq), a(nm);
    q << 0.2 * U(rng), 0.004 * U(rng), 0.002 * (U(rng) - 0.5), 0.002 * (U(rng) - 0.5);
    for (int m = 0; m < nm; ++m) a[m] = 0.01 + 0.3 * U(rng);
    const Eigen::VectorXd x = restingState(s, q, a);
    for (int i = 0; i < pl.nx; ++i) wk[pl.x(i)] = x[i];
    wk[pl.x(nq)] = 6.0 * (U(rng) - 0.5);
    for (int m = 0; m < nm; ++m) wk[pl.u(m)] = U(rng);
  }
  const auto f = p.dynamics();
  const auto g = p.outputs({"metabolic_rate"});
  auto fws = f->createWorkspace();
  auto gws = g->createWorkspace();
  std::vector<double> y(pl.nx), jf(f->jacobianSparsity().size()), jg(g->jacobianSparsity().size());
  double z = 0.0;
  std::printf("%s tendons: %d states, %d controls; dynamics Jacobian %zu entries, metabolic %zu\n",
              rigid ? "rigid" : "elastic", pl.nx, pl.nu, jf.size(), jg.size());
  report("  dynamics f(w)", time(2000, [&](int k) {
           f->eval(fws.get(), w[k].data(), y.data());
           g_sink = y[nq];
         }));
  report("  dynamics f(w) + Jacobian", time(500, [&](int k) {
           f->evalJacobian(fws.get(), w[k].data(), y.data(), jf.data());
           g_sink = jf[0];
         }));
  report("  metabolic_rate", time(2000, [&](int k) {
           g->eval(gws.get(), w[k].data(), &z);
           g_sink = z;
         }));
  report("  metabolic_rate + Jacobian", time(500, [&](int k) {
           g->evalJacobian(gws.get(), w[k].data(), &z, jg.data());
           g_sink = jg[0];
         }));
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path file =
      argc > 1 ? std::filesystem::path(argv[1])
               : std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() /
                     "configs/models/jaw_hyoid.yaml";
  if (!std::filesystem::exists(file)) {
    std::fprintf(stderr, "bench_jaw_plant: no model file %s\n", file.c_str());
    return 2;
  }
  benchPlant(file.string(), true);
  benchPlant(file.string(), false);
  return 0;
}
