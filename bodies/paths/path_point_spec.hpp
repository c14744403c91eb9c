#pragma once
/// \file path_point_spec.hpp
/// Plain-data description of one point of a muscle path (fixed, conditional or moving), shared
/// by the model description (bodies/models) and the path geometry (bodies/paths).
#include <array>
#include <optional>
#include <string>

#include "bodies/skeleton/natural_cubic_spline.hpp"

namespace dynopt::bodies {

/// One point of a muscle path, fixed in a body unless conditional or moving.
///
/// - *Fixed* point: `location` (m, body frame) is constant.
/// - *Conditional* point (OpenSim ConditionalPathPoint): part of the path only while the value
///   of `coordinate` lies in [range_min, range_max] (rad or m, both ends included).
/// - *Moving* point (OpenSim MovingPathPoint): each component k with `moving_location[k]` set
///   is a natural cubic spline of `coordinate` (x in rad or m, value in m); unset components
///   stay at `location[k]`.
struct PathPointSpec {
  std::string body;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();  ///< m, body frame
  bool conditional = false;
  std::string coordinate;                   ///< driving coordinate (conditional or moving)
  double range_min = 0.0, range_max = 0.0;  ///< rad or m (conditional points)
  bool moving = false;
  std::array<std::optional<NaturalCubicSpline>, 3> moving_location;  ///< m as functions of q
};

}  // namespace dynopt::bodies
