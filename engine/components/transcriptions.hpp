#pragma once
/// \file transcriptions.hpp
/// Registered transcriptions (`trapezoidal`, `hermite_simpson`, `single_shooting`,
/// `multiple_shooting`) and the `ipopt` solver: configs and builders.
#include <string>

#include "engine/config/task_config.hpp"
#include "engine/transcription/collocation.hpp"
#include "engine/transcription/shooting.hpp"

namespace dynopt {

class RegistrySet;

template <>
struct EnumNames<ControlMode> {
  static constexpr std::array<std::pair<ControlMode, std::string_view>, 2> names{
      {{ControlMode::MeshPoints, "mesh"}, {ControlMode::Nodes, "nodes"}}};
};
template <>
struct EnumNames<HessianMode> {
  static constexpr std::array<std::pair<HessianMode, std::string_view>, 2> names{
      {{HessianMode::Exact, "exact"}, {HessianMode::LimitedMemory, "limited_memory"}}};
};

/// `trapezoidal` and (with `interpolate_control_midpoints`) `hermite_simpson`.
struct CollocationConfig {
  int intervals = 50;
  ControlMode controls = ControlMode::MeshPoints;
  int control_nodes = 16;
  template <class V>
  void visit(V& v) {
    v("intervals", intervals, "-", "mesh intervals N (uniform mesh)", {.min = 1, .max = 1e6});
    v("controls", controls, "-",
      "controls as values at every collocation point (mesh) or piecewise-linear nodes");
    v("control_nodes", control_nodes, "-", "control nodes per control (controls: nodes)",
      {.min = 2, .max = 1e6});
  }
  bool operator==(const CollocationConfig&) const = default;
};

struct HermiteSimpsonConfig : CollocationConfig {
  bool interpolate_control_midpoints = false;
  template <class V>
  void visit(V& v) {
    CollocationConfig::visit(v);
    v("interpolate_control_midpoints", interpolate_control_midpoints, "-",
      "constrain midpoint controls to u_m = (u_k + u_k+1) / 2");
  }
  bool operator==(const HermiteSimpsonConfig&) const = default;
};

/// `single_shooting` (one interval) and `multiple_shooting`.
struct ShootingConfig {
  int control_nodes = 16;
  double rtol = 1e-8;
  double atol = 1e-10;
  int path_points_per_interval = 1;
  bool sensitivity_error_control = true;
  bool staggered_corrector = true;
  bool restart_at_nodes = true;
  int threads = 1;
  template <class V>
  void visit(V& v) {
    v("control_nodes", control_nodes, "-", "piecewise-linear nodes per control",
      {.min = 2, .max = 1e5});
    v("rtol", rtol, "-", "CVODES relative tolerance", {.min = 0.0, .min_exclusive = true});
    v("atol", atol, "state units", "CVODES absolute tolerance",
      {.min = 0.0, .min_exclusive = true});
    v("path_points_per_interval", path_points_per_interval, "-",
      "points per shooting interval where path constraints are imposed", {.min = 1, .max = 1e4});
    v("sensitivity_error_control", sensitivity_error_control, "-",
      "sensitivities take part in CVODES's local error test (false: the states alone choose "
      "the steps; often several times faster, derivatives slightly less accurate)");
    v("staggered_corrector", staggered_corrector, "-",
      "CVODES staggered sensitivity corrector (false: simultaneous)");
    v("restart_at_nodes", restart_at_nodes, "-",
      "re-initialise CVODES at every control node, where the controls have a kink (false: "
      "only stop there and keep the BDF history)");
    v("threads", threads, "-",
      "threads that integrate the shooting intervals in parallel (results do not depend on "
      "it; in a sweep with jobs > 1 keep 1: the processes already share the cores)",
      {.min = 1, .max = 256});
  }
  bool operator==(const ShootingConfig&) const = default;
};

struct MultipleShootingConfig : ShootingConfig {
  int intervals = 20;
  template <class V>
  void visit(V& v) {
    v("intervals", intervals, "-", "shooting intervals K", {.min = 1, .max = 1e5});
    ShootingConfig::visit(v);
  }
  bool operator==(const MultipleShootingConfig&) const = default;
};

/// Ipopt mu update strategies.
enum class MuStrategy { Adaptive, Monotone };
template <>
struct EnumNames<MuStrategy> {
  static constexpr std::array<std::pair<MuStrategy, std::string_view>, 2> names{
      {{MuStrategy::Adaptive, "adaptive"}, {MuStrategy::Monotone, "monotone"}}};
};

/// `solver: { type: ipopt, ... }` -> IpoptOptions.
struct IpoptConfig {
  int max_iterations = 1000;
  double tolerance = 1e-8;
  double constraint_tolerance = 1e-6;
  double acceptable_tolerance = 1e-6;
  HessianMode hessian = HessianMode::Exact;
  MuStrategy mu_strategy = MuStrategy::Adaptive;
  double bound_relax_factor = 1e-8;
  int mumps_permuting_scaling = 0;
  int mumps_scaling = 0;
  int mumps_pivot_order = 7;
  int limited_memory_max_history = 6;
  bool finite_difference_hessian = false;
  int print_level = 0;
  bool progress = true;
  double max_wall_time = 0.0;
  NamedList<std::string> ipopt;

  template <class V>
  void visit(V& v) {
    v("max_iterations", max_iterations, "-", "Ipopt max_iter", {.min = 0});
    v("tolerance", tolerance, "-", "Ipopt tol (scaled NLP error)",
      {.min = 0.0, .min_exclusive = true});
    v("constraint_tolerance", constraint_tolerance, "scaled",
      "Ipopt constr_viol_tol (constraints in the NLP's scaled units)",
      {.min = 0.0, .min_exclusive = true});
    v("acceptable_tolerance", acceptable_tolerance, "-", "Ipopt acceptable_tol",
      {.min = 0.0, .min_exclusive = true});
    v("hessian", hessian, "-",
      "exact second derivatives or limited-memory (L-BFGS) approximation (shooting: "
      "limited_memory only)");
    v("mu_strategy", mu_strategy, "-", "barrier parameter update");
    v("bound_relax_factor", bound_relax_factor, "-", "Ipopt bound_relax_factor (0 = exact bounds)",
      {.min = 0.0});
    v("mumps_permuting_scaling", mumps_permuting_scaling, "-", "MUMPS permuting scaling",
      {.min = 0, .max = 7});
    v("mumps_scaling", mumps_scaling, "-", "MUMPS scaling", {.min = -2, .max = 77});
    v("mumps_pivot_order", mumps_pivot_order, "-", "MUMPS pivot order", {.min = 0, .max = 7});
    v("limited_memory_max_history", limited_memory_max_history, "-",
      "L-BFGS history (hessian: limited_memory)", {.min = 0});
    v("finite_difference_hessian", finite_difference_hessian, "-",
      "with hessian: exact, give plant functions that have no exact second derivatives (e.g. "
      "the musculoskeletal plant) a Hessian by forward differences of their exact Jacobians "
      "(one Jacobian evaluation per group of inputs that share no output)");
    v("print_level", print_level, "-", "Ipopt's own console output", {.min = 0, .max = 12});
    v("progress", progress, "-", "one progress line per iteration on stderr");
    v("max_wall_time", max_wall_time, "s", "stop after this wall time (0 = no limit)",
      {.min = 0.0});
    v("ipopt", ipopt, "-",
      "further Ipopt options, passed through unchanged (linear_solver: mumps only)");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const IpoptConfig&) const = default;
  IpoptOptions options() const;
};

TranscriptionPtr buildTrapezoidal(const CollocationConfig& c, const TranscriptionContext& ctx);
TranscriptionPtr buildHermiteSimpson(const HermiteSimpsonConfig& c,
                                     const TranscriptionContext& ctx);
TranscriptionPtr buildSingleShooting(const ShootingConfig& c, const TranscriptionContext& ctx);
TranscriptionPtr buildMultipleShooting(const MultipleShootingConfig& c,
                                       const TranscriptionContext& ctx);
/// Converts the config and checks every pass-through option with Ipopt itself (unknown names
/// and rejected values fail at their key).
IpoptOptions buildIpopt(const IpoptConfig& c, const SolverContext& ctx);

/// Registers the transcriptions and the solver.
void registerTranscriptions(RegistrySet& reg);

}  // namespace dynopt
