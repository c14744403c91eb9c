#pragma once
/// \file bullet_multibody.hpp
/// Independent forward dynamics of a SkeletonModel by Bullet's btMultiBody (double precision,
/// articulated-body algorithm), used as a cross-check. Built only with DYNOPT_WITH_BULLET.
///
/// Mapping: Bullet has one joint per link and no Euler-angle ball joint (its spherical joint
/// uses quaternions), so every primitive transform axis becomes its own revolute or prismatic
/// link. All links of a joint but the last are massless and inertia-free intermediate frames
/// (M_1 ... M_{n-1}); the last link carries the body, in Bullet's frame convention (origin at
/// the COM, axes on the principal axes of inertia: I = Q diag(lambda) Q^T, det Q = +1). A weld
/// becomes a fixed link. The base is Bullet's fixed base placed at the world origin, so a free
/// joint is three prismatic and three revolute links. Bullet coordinates then equal dynopt's
/// one to one. Gravity is added by hand as m g on every link, damping is zero, the velocity
/// clamp is lifted, forces are cleared at every evaluation (toolchain.md §5).
///
/// Supported: primitives with identity functions, each coordinate driving exactly one
/// primitive. Anything else (splines, linear, constant primitives) throws InputError.
#if defined(DYNOPT_WITH_BULLET) && DYNOPT_WITH_BULLET

#include <memory>

#include "bodies/skeleton/skeleton_model.hpp"

class btMultiBody;

namespace dynopt::bodies {

class BulletMultiBody {
 public:
  /// \throws InputError if the model uses features Bullet's links cannot represent (see above)
  explicit BulletMultiBody(const SkeletonModel& model);
  ~BulletMultiBody();
  BulletMultiBody(const BulletMultiBody&) = delete;
  BulletMultiBody& operator=(const BulletMultiBody&) = delete;

  /// Sets q (rad or m) and qd in Bullet's links.
  void setState(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// qdd = FD(q, qd, tau) by Bullet's ABA (dt = 0: accelerations only).
  void forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       const Eigen::VectorXd& tau, Eigen::VectorXd& qdd);
  /// World pose of dynopt body b's frame, from Bullet's link transforms after setState.
  void bodyPose(int b, Eigen::Matrix3d& R_WB, Eigen::Vector3d& p_WB) const;

  int numLinks() const;
  btMultiBody& multiBody();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynopt::bodies

#endif
