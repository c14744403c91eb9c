#pragma once
/// \file model_files.hpp
/// Where the tests find model files: the shipped ones (configs/models/) and the OpenSim
/// sources they were converted from (../shared/data/opensim, not distributed with dynopt:
/// tests that need them skip with a message when it is absent).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace dynopt::testing {

inline const std::string kModels = std::string(DYNOPT_SOURCE_DIR) + "/configs/models";
inline const std::filesystem::path kFullBodyModel = kModels + "/fullbody_23dof_54mus.yaml";
inline const std::filesystem::path kPlanarModel = kModels + "/planar_10dof_18mus.yaml";

inline const std::string kShared = std::string(DYNOPT_SOURCE_DIR) + "/../shared/data/opensim";
inline const std::string kGait2354 = kShared + "/gait2354_simbody.osim";
inline const std::string kGait10 = kShared + "/gait10dof18musc.osim";
inline const std::string kJumper = kShared + "/jumper/DynamicJumperModel.osim";

}  // namespace dynopt::testing

/// Skips the test when the OpenSim source models are absent.
#define SKIP_WITHOUT_SHARED()                                                                 \
  if (!std::filesystem::exists(dynopt::testing::kGait2354))                              \
  GTEST_SKIP() << "OpenSim models not found at " << dynopt::testing::kShared             \
               << " (../shared/data is not distributed with dynopt)"

/// Skips the test when a shipped model file is absent.
#define REQUIRE_MODEL(path)                                                                   \
  if (!std::filesystem::exists(path))                                                        \
  GTEST_SKIP() << "model file " << (path) << " is absent (skipped)"
