#pragma once
/// \file jump_resimulation.hpp
/// Dynamic consistency of a solved jump: the solution's controls (every e/ and tau/ column of
/// controls.csv, linearly interpolated between the solution's grid points) drive a forward
/// simulation (CVODES, rtol 1e-6) of the task's plant with forward dynamics from the solution's
/// initial state to its final time; the re-simulated apex height com/apex_height(tf) (m) is
/// compared with the collocation solution's. A collocation jump whose mesh is too coarse for
/// the stiff foot contacts shows here as an apex difference of centimetres.
#include <filesystem>
#include <string>

#include "engine/config/registry.hpp"

namespace dynopt::tasks {

struct JumpResimulation {
  double final_time = 0.0;        ///< s, the solution's tf
  double apex_solution = 0.0;     ///< m, com/apex_height at tf of the solution
  double apex_resimulated = 0.0;  ///< m, the same of the forward simulation
  double apex_difference = 0.0;   ///< m, resimulated - solution
  double max_coordinate_difference = 0.0;  ///< rad or m, max over rows and coordinates
  std::string worst_coordinate;             ///< where that maximum is
  bool completed = false;         ///< false: CVODES failed (`failure` says where)
  std::string failure;
};

/// \throws InputError for a folder that is not a musculoskeletal run with com/apex_height
JumpResimulation resimulateJump(const std::filesystem::path& run_dir, const RegistrySet& reg);

}  // namespace dynopt::tasks
