#pragma once
/// \file static_equilibrium.hpp
/// Static poses of a musculoskeletal plant: lowering a pose onto the ground, and the static
/// equilibrium NLP (solved with Ipopt) used to find a standing pose.
///
/// **Static equilibrium.** With all velocities zero and the activations a fixed at a passive
/// level (excitations equal to them, so \f$\dot a = 0\f$), find coordinates q (rad or m),
/// normalised tendon forces \f$\tilde F^T\f$ (-) and reserve controls r (-) with
/// \f[ \min\ \sum_k r_k^2 + w_q \sum_j (q_j - q^{ref}_j)^2
///     \quad\text{s.t.}\quad M_0\,\ddot q(q, 0, a, \tilde F^T, r) = 0,\quad
///     \dot{\tilde F}{}^T(q, 0, a, \tilde F^T) = 0, \f]
/// i.e. every generalised force balances (gravity against contacts, passive muscles, passive
/// joint moments and reserves) and every tendon is at its isometric equilibrium. The
/// acceleration rows are premultiplied by the constant mass matrix \f$M_0 = M(q^{start})\f$
/// (kg m^2, kg m, kg), turning them into torque balances of comparable size (N m or N) — light
/// bodies such as the toes otherwise make the rows of \f$\ddot q\f$ differ by orders of
/// magnitude. The Jacobian is exact (the plant's dynamics Jacobian premultiplied by M0); the
/// Hessian is Ipopt's limited-memory approximation.
///
/// **Free activations** (`free_activations`): the activations a (= excitations, in [a_min, 1])
/// become unknowns too and the cost gains \f$w_a \sum_m a_m^2\f$: the static solution with
/// minimal (squared) activation that holds a pose which passive forces alone cannot hold, e.g.
/// a squat. Per-coordinate pose weights (`pose_weights`) let a task hold the joint angles it
/// gives (large weight) while the floating base settles (small weight).
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "engine/solver/ipopt_solver.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::tasks {

/// Index of the coordinate that translates every contact straight up (the root's vertical
/// translation, e.g. pelvis_ty), found by moving each coordinate a little; -1 when none.
int verticalCoordinate(const MusculoskeletalSetup& setup, const Eigen::VectorXd& q);

/// Lowest contact sphere surface height above its ground plane at q (m, negative = inside).
double lowestContactClearance(const MusculoskeletalSetup& setup, const Eigen::VectorXd& q);

/// q moved along verticalCoordinate so that the lowest contact sphere penetrates the ground by
/// `penetration` (m). \throws InputError when the model has no contacts or no vertical
/// coordinate
Eigen::VectorXd lowerOntoGround(const MusculoskeletalSetup& setup, Eigen::VectorXd q,
                                double penetration = 1e-3);

/// q moved along verticalCoordinate so that the total vertical ground reaction force at rest
/// (v = 0) equals the body weight m |g| (N), by bisection on the vertical coordinate.
/// \throws InputError as lowerOntoGround
Eigen::VectorXd lowerToCarryWeight(const MusculoskeletalSetup& setup, Eigen::VectorXd q);

struct StaticEquilibriumOptions {
  /// Activation and excitation of every muscle (-); negative = the lower bound of the a/ states
  /// (the plant's min_excitation).
  double activation = -1.0;
  /// Weight w_q of the pose regularisation (per rad^2 or m^2); makes the pose unique (a free
  /// floating base can stand anywhere on the plane).
  double pose_weight = 1e-2;
  /// Per-coordinate pose weights (per rad^2 or m^2, size nq) replacing pose_weight; empty =
  /// pose_weight for every coordinate.
  Eigen::VectorXd pose_weights;
  /// Coordinates held exactly at q_start (their bounds become [q_start, q_start]); empty = none.
  std::vector<bool> fixed_coordinates;
  /// Activations (= excitations) are unknowns in [a_min, 1] with cost activation_weight * sum a^2.
  bool free_activations = false;
  double activation_weight = 1.0;  ///< w_a (-)
  /// Weight of the squared reserve controls (-).
  double reserve_weight = 1.0;
  /// Start point as a full state [q, v, a, ft] (e.g. an earlier solution); empty = q_start with
  /// the resting state. q_start stays the reference pose.
  Eigen::VectorXd x_start;
  /// Start value of free activations (-); negative = `activation`.
  double start_activation = -1.0;
  /// Start and reference pose (empty = the model's default pose lowered until the contacts carry
  /// the body weight, lowerToCarryWeight).
  Eigen::VectorXd q_start;
  IpoptOptions ipopt = defaultIpopt();

  static IpoptOptions defaultIpopt() {
    IpoptOptions o;
    o.hessian = HessianMode::LimitedMemory;
    o.tolerance = 1e-8;
    o.constraint_tolerance = 1e-8;
    o.max_iterations = 500;
    o.progress = false;
    return o;
  }
};

struct StaticEquilibriumResult {
  bool converged = false;
  std::string status;      ///< toString(SolveStatus)
  int iterations = 0;
  Eigen::VectorXd x;       ///< full state [q, v = 0, a, ft]
  Eigen::VectorXd u;       ///< full control [e = a, reserves]
  double max_acceleration = 0.0;     ///< max |qdd| at the solution (rad/s^2 or m/s^2)
  double max_tendon_rate = 0.0;      ///< max |dft/dt| at the solution (1/s)
  double max_generalised_residual = 0.0;  ///< max |M0 qdd| (N m or N)
  double objective = 0.0;
  double max_activation = 0.0;  ///< max a at the solution (-)
};

/// Solves the static equilibrium NLP. The plant should have reserves (reserve_coordinates);
/// without any it only succeeds when passive forces alone can hold the pose.
StaticEquilibriumResult solveStaticEquilibrium(const MusculoskeletalSetup& setup,
                                               const StaticEquilibriumOptions& options = {});

}  // namespace dynopt::tasks
