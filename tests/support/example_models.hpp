#pragma once
/// \file example_models.hpp
/// Synthetic skeletons built in code, for tests and benchmarks. Geometry and masses follow the
/// OpenSim Gait2354 tables (models.md §1; CC BY 3.0, Delp et al. 1990, Anderson & Pandy 1999),
/// but the model is not an import: inertias can be made non-diagonal and joint child frames
/// non-trivial on purpose, to exercise every code path.
#include "bodies/skeleton/skeleton_model.hpp"

namespace dynopt::bodies {

struct GaitModelOptions {
  /// Knees as Gait2354 CustomJoints: rotation about z by knee_angle plus x/y translations given
  /// by natural cubic splines of knee_angle. Otherwise hinges at the spline value for q = 0.
  bool spline_knees = false;
  /// Rotate each body's principal inertia by a body-specific rotation (products of inertia != 0).
  bool non_diagonal_inertia = true;
  /// Give some joints non-identity child frames (X_BM) and rotated parent frames.
  bool offset_frames = true;
};

/// 12 bodies, 23 dof, 75.1646 kg: free pelvis (tx, ty, tz, then body-fixed z-x-y rotations),
/// ball hips (z, x, y; left z, -x, -y) and lumbar (z, x, y), hinge knees, oblique hinge ankles,
/// subtalars and mtps. Coordinates use the Gait2354 names (pelvis_ty defaults to 0.95 m).
SkeletonModel makeGaitModel(const GaitModelOptions& options = {});

}  // namespace dynopt::bodies
