#pragma once
/// \file musculoskeletal_plant.hpp
/// `MusculoskeletalPlant`: skeleton + Hill muscles with elastic tendons + smooth ground
/// contacts + passive joint moments, composed into an engine `Plant`.
///
/// States (names): q/<coordinate> (rad or m), v/<coordinate> (rad/s or m/s),
/// a/<muscle> (activation, -), ft/<muscle> (normalised tendon force F^T / F^M_o, -; elastic
/// tendons only: muscles matched by `rigid_tendons` have a rigid tendon and no ft/ state, their
/// tendon force is \f$F^T(a, l^{MT}(q), v^{MT}(q, v))\f$, see HillMuscle::calcRigid).
/// Controls: e/<muscle> (excitation, -), optional tau/<coordinate> (reserve moment, in units of
/// `reserve_optimal_force` N m or N per unit control).
/// Dynamics: \f$\dot q = v\f$, \f$\dot v = M(q)^{-1}(\tau(q, v, \tilde F^T, u) - h(q, v))\f$,
/// \f$\dot a = f_a(e, a)\f$, \f$\dot{\tilde F}{}^T = f_T(a, \tilde F^T, l^{MT}(q), v^{MT}(q, v))\f$
/// with \f$\tau = \sum_m r_m(q) F^T_m + \sum_c J_c^T F_c(q, v) + \tau_{passive}(q, v) +
/// \tau_{reserve}\f$ and moment arms \f$r_m = -\partial l^{MT}_m / \partial q\f$ from the muscle
/// path model.
///
/// Derivatives (exact, first order): the skeleton block by \f$\partial \ddot q / \partial x =
/// M^{-1}(\partial\tau/\partial x - \partial ID/\partial x|_{\ddot q})\f$ with chunked AD of
/// the inverse dynamics, the contact forces in the same AD passes (they share the kinematics);
/// muscles by AD over each muscle's own four inputs (a, F~T, l^MT, v^MT), chained with the
/// path's gradient and Hessian (\f$v^{MT} = \nabla l \cdot \dot q_s\f$). No exact Hessian: use the
/// limited-memory Hessian with this plant (as Moco and PredSim do for gait).
///
/// Outputs (musculoskeletal_outputs.cpp, one table entry each): com/{x,y,z} (m),
/// com_velocity/{x,y,z} (m/s), com/apex_height (m: \f$\hat u \cdot c +
/// \max_\epsilon(\hat u \cdot \dot c, 0)^2 / 2|g|\f$, \f$\hat u = -g/|g|\f$, the height the
/// mass centre reaches in free flight; \f$\epsilon\f$ = 0.01 m/s), grf/{group,total}/{x,y,z} (N),
/// marker/<marker>/{x,y,z} (m), marker_velocity/<marker>/{x,y,z} (m/s),
/// separation/<bodyA>/<bodyB> (m: z of A's origin minus z of B's, ground frame; each pair once,
/// A before B in model order), contact_gap/<bodyA>/<bodyB> (m: soft minimum over the pairs of
/// contact spheres on A and on B of the z gap (z_a - r_a) - (z_b + r_b), smoothing 1 mm, for
/// bodies that both carry spheres: e.g. the feet not crossing), metabolic_rate,
/// metabolic_rate_with_basal, metabolic/<term>, metabolic_rate/<muscle> (W),
/// muscle_force/<muscle> (N).
///
/// Implicit multibody option (Falisse et al. 2019): accelerations become controls
/// qdd/<coordinate>, \f$\dot v = \ddot q\f$, and the inverse-dynamics residual
/// \f$ID(q, v, \ddot q) - \tau = 0\f$ is a plant path constraint (see `pathConstraints()`).
#include <memory>
#include <string>
#include <vector>

#include "bodies/contact/ground_contact.hpp"
#include "bodies/metabolics/muscle_metabolics.hpp"
#include "bodies/models/model_description.hpp"
#include "bodies/models/musculoskeletal_options.hpp"
#include "bodies/muscle/hill_muscle.hpp"
#include "bodies/skeleton/skeleton_model.hpp"
#include "engine/ocp/plant.hpp"
#include "engine/ocp/problem.hpp"

namespace dynopt::bodies {

/// Length of one musculotendon path as a smooth function of the coordinates it spans.
class MusclePathModel {
 public:
  virtual ~MusclePathModel() = default;
  /// Global indices of the coordinates the length depends on.
  virtual const std::vector<int>& spannedCoordinates() const = 0;
  /// Length (m) and its gradient (m per rad or m/m) with respect to the spanned coordinates.
  virtual void lengthAndGradient(const double* q_spanned, double& length, double* grad) const = 0;
  virtual void lengthAndGradient(const Dual* q_spanned, Dual& length, Dual* grad) const = 0;
  /// Length (m), gradient and Hessian (k x k, row-major; m per rad^2, m per rad m or 1/m)
  /// with respect to the k spanned coordinates, in double: the plant's Jacobian needs the
  /// Hessian for \f$\partial \dot l / \partial q = H \dot q\f$ and
  /// \f$\partial (r F) / \partial q\f$. The default differentiates the Dual lengthAndGradient
  /// (kChunk directions per pass).
  virtual void lengthGradientHessian(const double* q_spanned, double& length, double* grad,
                                     double* hess) const;
};
using MusclePathPtr = std::shared_ptr<const MusclePathModel>;

class MusculoskeletalPlant final : public Plant {
 public:
  MusculoskeletalPlant(const ModelDescription& model, std::vector<MusclePathPtr> paths,
                       const MusculoskeletalPlantOptions& options = {});
  ~MusculoskeletalPlant() override;

  PointFunctionPtr dynamics() const override { return dynamics_; }
  std::vector<std::string> outputNames() const override;
  std::string outputUnit(const std::string& name) const override;
  PointFunctionPtr outputs(const std::vector<std::string>& names) const override;
  std::vector<PathConstraint> pathConstraints() const override;
  std::string summary() const override;

  const SkeletonModel& skeleton() const;
  int numCoordinates() const;
  int numMuscles() const;
  int numContacts() const;
  /// True if muscle m has a rigid tendon (no tendon-force state).
  bool rigidTendon(int m) const;
  /// Index of muscle m's state ft/<muscle> in the state vector, or -1 for a rigid tendon.
  int tendonStateIndex(int m) const;
  double totalMass() const;
  /// Shared evaluation core (exposed for tests and `dynopt simulate`).
  struct Core;
  const Core& core() const { return *core_; }

 private:
  std::shared_ptr<Core> core_;
  PointFunctionPtr dynamics_;
  std::vector<std::string> output_names_, output_units_;
};

}  // namespace dynopt::bodies
