/// \file fullbody_plant.cpp
/// Benchmark of the full-body musculoskeletal plant (configs/models/fullbody_23dof_54mus.yaml:
/// 23 coordinates, 54 muscles, 10 contacts, reserves on every coordinate; 154 states,
/// 77 controls) at one collocation node (plain main, prints medians and minima over repeats):
///  - the dynamics xdot = f(w) (targets: <= 20 us) and its sparse Jacobian (<= 500 us);
///  - the metabolic_rate output (Bhargava 2004, summed over the muscles) and its Jacobian;
///  - for orientation, parts of the dynamics: the 54 path surrogates (length and gradient, one
///    by one in double and in Dual, and grouped by coordinate box as the dynamics evaluates
///    them), the 54 muscles' tendon-force rates, the kinematics with the contact forces, and
///    the skeleton's forward dynamics alone (the dynamics reuses its kinematics).
/// Figures on the 2-core shared development machine (Dec 2026, runs of this binary and of the
/// one before the second plant-speed pass back to back, each with the model file it shipped
/// with; other tenants keep the load near 1): f(w) median of the run medians 19 us (range
/// 17.4-25.1 over 9 runs) against ~30 us (25.8-37.9) before, ratio ~0.65; f(w) + Jacobian
/// 230-320 us against 295-460. Of that pass: shared surrogate tables per coordinate box, a
/// Halley first step in the fibre-velocity solve, -O3 for the plant kernels and the full-body
/// surrogates refitted at 0.8 of the 1 mm tolerance (6996 -> 4996 terms). Parts (medians, quiet
/// run): surrogates grouped as in f(w) 7.0 us, muscle rates 8.8, kinematics and contacts 2.8,
/// forward dynamics 4.4. Under load the medians rise by up to 1.5x: compare builds back to
/// back, not with these numbers.
/// The nodes are standing-like states (default pose lowered 1 mm into the ground, small
/// velocities, varied activations and excitations, tendon forces near equilibrium); each sample
/// times a fixed number of evaluations cycling through `kStates` nodes. Usage:
/// `bench_fullbody_plant [MODEL.yaml]` (default: the shipped full-body model).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include "bodies/models/surrogate_path_model.hpp"
#include "bodies/skeleton/skeleton_algorithms.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"
#include "tasks/musculoskeletal/static_equilibrium.hpp"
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


}  // namespace

int main(int argc, char** argv) {
  // the model: argv[1], else configs/models/ of the source tree this file is in
  const std::filesystem::path file =
      argc > 1 ? std::filesystem::path(argv[1])
               : std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() /
                     "configs/models/fullbody_23dof_54mus.yaml";
  if (!std::filesystem::exists(file)) {
    std::printf("bench_fullbody_plant: %s is absent; nothing to measure\n", file.c_str());
    return 0;
  }
  bodies::MusculoskeletalPlantOptions o;
  o.reserve_coordinates = {"*"};
  o.reserve_optimal_force = 50.0;
  o.min_excitation = 0.01;
  const MusculoskeletalSetup s = loadMusculoskeletalSetup(file.string(), o);
  const auto& p = *s.plant;
  const int nq = p.numCoordinates(), nm = p.numMuscles();
  const auto pl = p.pointLayout();

  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Eigen::VectorXd q0 = lowerOntoGround(s, s.skeleton.defaultCoordinates(), 1e-3);
  std::vector<std::vector<double>> nodes;
  for (int k = 0; k < kStates; ++k) {
    Eigen::VectorXd q = q0;
    for (int j = 6; j < nq; ++j) q[j] += 0.02 * U(rng);  // joints only: feet stay on the ground
    Eigen::VectorXd act(nm);
    for (int m = 0; m < nm; ++m) act[m] = 0.05 + 0.4 * (0.5 + 0.5 * U(rng));
    const Eigen::VectorXd x = restingState(s, q, act);
    std::vector<double> w(pl.size(), 0.0);
    w[0] = 0.01 * k;
    for (int i = 0; i < pl.nx; ++i) w[pl.x(i)] = x[i];
    for (int j = 0; j < nq; ++j) w[pl.x(nq + j)] = 0.1 * U(rng);
    for (int m = 0; m < nm; ++m) w[pl.x(2 * nq + nm + m)] *= 1.0 + 0.05 * U(rng);
    for (int m = 0; m < nm; ++m) w[pl.u(m)] = 0.05 + 0.5 * (0.5 + 0.5 * U(rng));
    for (int j = nm; j < pl.nu; ++j) w[pl.u(j)] = 0.02 * U(rng);
    nodes.push_back(std::move(w));
  }

  std::printf("bench_fullbody_plant: %s\n", p.summary().c_str());
  std::printf("  %d states, %d controls, point input %d; %d samples of %d nodes\n", pl.nx, pl.nu,
              pl.size(), kRepeats, kStates);

  const PointFunctionPtr f = p.dynamics();
  auto fws = f->createWorkspace();
  std::vector<double> y(f->numOutputs()), jac(f->jacobianSparsity().size());
  std::printf("  dynamics Jacobian: %zu structural non-zeros\n", jac.size());
  report("dynamics f(w)", time(2000, [&](int k) {
           f->eval(fws.get(), nodes[k].data(), y.data());
           g_sink = g_sink + y[pl.nx - 1];
         }), 20.0);
  report("dynamics f(w) + Jacobian", time(200, [&](int k) {
           f->evalJacobian(fws.get(), nodes[k].data(), y.data(), jac.data());
           g_sink = g_sink + jac[jac.size() / 2];
         }), 500.0);

  const PointFunctionPtr met = p.outputs({"metabolic_rate"});
  auto mws = met->createWorkspace();
  double e = 0.0;
  std::vector<double> mj(met->jacobianSparsity().size());
  std::printf("  metabolic_rate Jacobian: %zu structural non-zeros\n", mj.size());
  report("metabolic_rate", time(2000, [&](int k) {
           met->eval(mws.get(), nodes[k].data(), &e);
           g_sink = g_sink + e;
         }), 0.0);
  report("metabolic_rate + Jacobian", time(500, [&](int k) {
           met->evalJacobian(mws.get(), nodes[k].data(), &e, mj.data());
           g_sink = g_sink + mj[0];
         }), 0.0);

  std::printf("  parts:\n");
  int terms = 0;
  for (const auto& sp : s.model.path_surrogates) terms += static_cast<int>(sp.coefficients.size());
  std::printf("  path surrogates: %d muscles, %d polynomial terms in all\n", nm, terms);
  double qs[16], g[16];
  Dual qd[16], gd[16];
  report("  path surrogates, L and dL/dq (double)", time(2000, [&](int k) {
           double acc = 0.0, L = 0.0;
           for (int m = 0; m < nm; ++m) {
             const auto& sp = s.paths[m]->spannedCoordinates();
             for (size_t j = 0; j < sp.size(); ++j) qs[j] = nodes[k][pl.x(sp[j])];
             s.paths[m]->lengthAndGradient(qs, L, g);
             acc += L + g[0];
           }
           g_sink = g_sink + acc;
         }), 0.0);
  {
    // as the dynamics evaluates them: muscles on the same box share the Chebyshev tables
    std::vector<std::vector<const bodies::PathSurrogate*>> groups;
    for (const auto& path : s.paths) {
      const auto* sp = dynamic_cast<const bodies::SurrogatePathModel*>(path.get());
      if (!sp) continue;
      auto it = std::find_if(groups.begin(), groups.end(),
                             [&](const auto& G) { return G[0]->sameBox(sp->surrogate()); });
      if (it == groups.end()) it = groups.insert(it, std::vector<const bodies::PathSurrogate*>{});
      it->push_back(&sp->surrogate());
    }
    std::printf("  path surrogates: %zu groups of the same coordinates and box\n", groups.size());
    double Ls[64], gs[64 * bodies::PathSurrogate::kMaxSpanned];
    report("  path surrogates, grouped (double, as f(w))", time(2000, [&](int k) {
             double acc = 0.0;
             for (const auto& G : groups) {
               const auto& sp = G[0]->coordinates();
               for (size_t j = 0; j < sp.size(); ++j) qs[j] = nodes[k][pl.x(sp[j])];
               bodies::PathSurrogate::lengthDerivativesShared(G.data(), static_cast<int>(G.size()),
                                                              qs, Ls, gs);
               acc += Ls[0] + gs[0];
             }
             g_sink = g_sink + acc;
           }), 0.0);
  }
  report("  path surrogates, L and dL/dq (Dual, 1 chunk)", time(500, [&](int k) {
           double acc = 0.0;
           Dual L;
           for (int m = 0; m < nm; ++m) {
             const auto& sp = s.paths[m]->spannedCoordinates();
             for (size_t j = 0; j < sp.size(); ++j) {
               qd[j] = Dual(nodes[k][pl.x(sp[j])]);
               qd[j].derivatives().setZero();
               if (j < static_cast<size_t>(kChunk)) qd[j].derivatives()(j) = 1.0;
             }
             s.paths[m]->lengthAndGradient(qd, L, gd);
             acc += L.value() + gd[0].derivatives()(0);
           }
           g_sink = g_sink + acc;
         }), 0.0);
  std::vector<bodies::HillMuscle> muscles;
  for (const auto& ms : s.model.muscles) muscles.emplace_back(ms.parameters);
  std::vector<std::vector<double>> lengths(kStates, std::vector<double>(2 * nm));
  for (int k = 0; k < kStates; ++k)
    for (int m = 0; m < nm; ++m) {
      const auto& sp = s.paths[m]->spannedCoordinates();
      for (size_t j = 0; j < sp.size(); ++j) qs[j] = nodes[k][pl.x(sp[j])];
      double L = 0.0, Ld = 0.0;
      s.paths[m]->lengthAndGradient(qs, L, g);
      for (size_t j = 0; j < sp.size(); ++j) Ld += g[j] * nodes[k][pl.x(nq + sp[j])];
      lengths[k][2 * m] = L;
      lengths[k][2 * m + 1] = Ld;
    }
  report("  muscle tendon-force rates (double)", time(2000, [&](int k) {
           double acc = 0.0;
           for (int m = 0; m < nm; ++m)
             acc += muscles[m].calcNormTendonForceDerivative(
                 nodes[k][pl.x(2 * nq + m)], nodes[k][pl.x(2 * nq + nm + m)], lengths[k][2 * m],
                 lengths[k][2 * m + 1]);
           g_sink = g_sink + acc;
         }), 0.0);
  std::vector<bodies::GroundContact> contacts;
  std::vector<int> contact_body;
  for (const auto& cs : s.model.contacts) {
    contacts.emplace_back(cs.parameters);
    contact_body.push_back(s.skeleton.bodyIndex(cs.body));
  }
  bodies::SkeletonWorkspace<double> cw(s.skeleton);
  Eigen::VectorXd qc(nq), vc(nq), tc(nq);
  report("  kinematics and contact forces (double)", time(2000, [&](int k) {
           for (int j = 0; j < nq; ++j) qc[j] = nodes[k][pl.x(j)], vc[j] = nodes[k][pl.x(nq + j)];
           tc.setZero();
           bodies::forwardKinematics(s.skeleton, cw, bodies::InVector<double>(qc),
                                     bodies::InVector<double>(vc));
           for (size_t c = 0; c < contacts.size(); ++c) {
             const Eigen::Vector3d lp = s.model.contacts[c].location;
             const Eigen::Vector3d p = bodies::pointPosition(cw, contact_body[c], lp);
             const Eigen::Vector3d v = bodies::pointVelocity(cw, contact_body[c], lp);
             const Eigen::Vector3d F = contacts[c].calcForce(p, v);
             bodies::generalizedForceFromPointForce(s.skeleton, cw, contact_body[c], p, F,
                                                    bodies::OutVector<double>(tc));
           }
           g_sink = g_sink + tc[0];
         }), 0.0);
  bodies::SkeletonWorkspace<double> sw(s.skeleton);
  Eigen::VectorXd qv(nq), vv(nq), tau = Eigen::VectorXd::Zero(nq), qdd(nq);
  report("  skeleton forward dynamics (RNEA + CRBA + LDL)", time(2000, [&](int k) {
           for (int j = 0; j < nq; ++j) qv[j] = nodes[k][pl.x(j)], vv[j] = nodes[k][pl.x(nq + j)];
           bodies::forwardDynamics(s.skeleton, sw, bodies::InVector<double>(qv),
                                   bodies::InVector<double>(vv), bodies::InVector<double>(tau),
                                   bodies::OutVector<double>(qdd));
           g_sink = g_sink + qdd[0];
         }), 0.0);
  return 0;
}
