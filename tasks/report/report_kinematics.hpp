#pragma once
/// \file report_kinematics.hpp
/// What the report's animation draws, from a musculoskeletal model's forward kinematics: for
/// each time of a solution, the world positions (m) of a fixed list of points (joint centres,
/// segment tips, markers, contact sphere centres, muscle path points), which path points are
/// active, the mass centre, and the ground contact forces per sphere and per contact group
/// with their centres of pressure.
///
/// Points are fixed in bodies (body-frame locations) except moving path points, whose location
/// is a spline of a coordinate; all are evaluated by the skeleton's forward kinematics
/// (bodies/skeleton/skeleton_algorithms.hpp) and the exact path geometry
/// (bodies/paths/muscle_path.hpp), not by the plant's surrogates. Contact forces come from the
/// model's contact law (bodies/contact/ground_contact.hpp) at the sphere centre and its
/// velocity; contacts are grouped as the plant groups them for its `grf/<group>/x|y|z`
/// outputs (body name ending in _r: right, _l: left, else the body's name), which the tests
/// check against the plant outputs.
///
/// Body drawing: a body's *joint centre* is the origin of its joint's child frame M (fixed in
/// the body). Segments join each body's joint centre to its children's (the thigh from the hip
/// to the knee centre, which may translate along the femur with the knee angle); a body without
/// children gets a segment to its *tip*: its markers if it has any, else the point mirrored
/// from the joint centre through the mass centre (jc + 2 (c - jc)), when the mass centre is off
/// the joint.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "bodies/contact/ground_contact.hpp"
#include "bodies/paths/muscle_path.hpp"
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

namespace dynopt::tasks {

class ReportKinematics {
 public:
  enum class PointKind { JointCentre, Tip, Marker, Contact, PathPoint };
  struct Point {
    int body = -1;             ///< body index (skeleton order)
    Eigen::Vector3d location;  ///< m, body frame (PathPoint: see `muscle`, `path_index`)
    PointKind kind = PointKind::JointCentre;
    std::string name;          ///< marker / contact name (empty otherwise)
    int muscle = -1, path_index = -1;  ///< PathPoint: muscle and its point index
  };
  struct Contact {
    std::string name, group;
    int point = -1;            ///< index of its centre in points()
    double radius = 0.0;       ///< m
  };
  struct Muscle {
    std::string name;
    std::vector<int> points;   ///< indices in points(), in path order
    bool conditional = false;  ///< has conditional points (the active set changes)
  };
  /// Everything at one state.
  struct Pose {
    std::vector<Eigen::Vector3d> points;      ///< m, world, one per points()
    std::vector<std::vector<char>> active;    ///< per muscle, per path point: in the path
    Eigen::Vector3d com;                      ///< m, world
    std::vector<Eigen::Vector3d> contact_force;  ///< N, world, on the body, per contact
    std::vector<Eigen::Vector3d> contact_point;  ///< m, where it acts (centre - r y)
    std::vector<Eigen::Vector3d> group_force;    ///< N, per groups() entry
    /// m, centre of pressure per group: contact points weighted by their normal forces (the
    /// group's mean contact point when it carries no load)
    std::vector<Eigen::Vector3d> group_cop;
  };

  /// \throws InputError when the model's paths cannot be resolved
  explicit ReportKinematics(const MusculoskeletalSetup& setup);

  const std::vector<Point>& points() const { return points_; }
  /// Segments as pairs of point indices (joint centres of a parent and a child, or a body's
  /// joint centre and one of its tips or markers).
  const std::vector<std::pair<int, int>>& segments() const { return segments_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const std::vector<Muscle>& muscles() const { return muscles_; }
  /// Contact groups in the plant's order (grf/<group>/... outputs).
  const std::vector<std::string>& groups() const { return groups_; }
  /// Body names and parents (-1 = ground).
  std::vector<std::string> bodyNames() const;
  std::vector<int> bodyParents() const;
  /// Ground height (m): the contacts' plane (0 without contacts).
  double groundHeight() const { return ground_height_; }

  /// Pose at coordinates q (rad or m) and speeds qd (rad/s or m/s), size nq each.
  Pose pose(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;

 private:
  bodies::SkeletonModel skel_;
  std::vector<Point> points_;
  std::vector<std::pair<int, int>> segments_;
  std::vector<Contact> contacts_;
  std::vector<bodies::GroundContact> laws_;
  std::vector<int> contact_group_;
  std::vector<std::string> groups_;
  std::vector<Muscle> muscles_;
  std::vector<bodies::MusclePath> paths_;
  double ground_height_ = 0.0;
};

/// Name of the contact group of a contact on `body` (as the plant groups grf outputs).
std::string contactGroupOf(const std::string& body);

}  // namespace dynopt::tasks
