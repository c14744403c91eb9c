// Passive joint moments (Anderson 1999 via Falisse et al. 2019) as coordinate_limits entries.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bodies/models/model_file.hpp"
#include "bodies/models/passive_moments.hpp"
#include "engine/core/error.hpp"

using namespace dynopt;
using namespace dynopt::bodies;

namespace {

/// Moment of the entries for `coord` at (q, v), the model file's law per entry.
double moment(const ModelDescription& m, const std::string& coord, double q, double v) {
  double t = 0.0;
  for (const auto& l : m.coordinate_limits) {
    if (l.coordinate != coord) continue;
    t += -l.stiffness * (q - l.rest) - l.damping * v;
    if (l.limit_stiffness > 0.0)
      t += l.limit_stiffness *
           (std::exp((l.limit_lower - q) / l.limit_scale) - std::exp((q - l.limit_upper) / l.limit_scale));
  }
  return t;
}

ModelDescription shipped(const char* name) {
  return loadModelFile(std::string(DYNOPT_SOURCE_DIR) + "/configs/models/" + name);
}

}  // namespace

TEST(PassiveMoments, EntriesReproduceAndersonsTwoExponentials) {
  ModelDescription m = shipped("planar_10dof_18mus.yaml");
  m.coordinate_limits.clear();
  const std::string note = addPassiveJointMoments(m, "anderson1999");
  EXPECT_NE(note.find("Anderson"), std::string::npos);
  EXPECT_EQ(m.coordinate_limits.size(), 14u);  // 7 coordinates x 2 sides
  // knee: M = -6.09 exp(33.94 (q - 0.13)) + 11.03 exp(-11.33 (q + 2.4)) - 0.1 qdot
  for (double q : {-2.5, -2.0, -1.0, 0.0, 0.1, 0.2})
    for (double v : {0.0, 1.5}) {
      const double want = -6.09 * std::exp(33.94 * (q - 0.13)) +
                          11.03 * std::exp(-11.33 * (q + 2.4)) - 0.1 * v;
      EXPECT_NEAR(moment(m, "knee_angle_r", q, v), want, 1e-9 * std::max(1.0, std::abs(want)))
          << q;
    }
  // hip flexion: -2.44 exp(5.05 (q - 1.81)) + 1.51 exp(-21.88 (q + 0.6981))
  for (double q : {-0.8, 0.0, 1.3, 1.9}) {
    const double want = -2.44 * std::exp(5.05 * (q - 1.81)) + 1.51 * std::exp(-21.88 * (q + 0.6981));
    EXPECT_NEAR(moment(m, "hip_flexion_l", q, 0.0), want, 1e-9 * std::max(1.0, std::abs(want)));
  }
  // the moments push back from the range ends
  EXPECT_LT(moment(m, "knee_angle_r", 0.25, 0.0), -10.0);
  EXPECT_GT(moment(m, "ankle_angle_r", -0.9, 0.0), 1.0);
  EXPECT_THROW(addPassiveJointMoments(m, "nope"), InputError);
}

TEST(PassiveMoments, FullBodyGetsEveryJointAndTheToeSpring) {
  ModelDescription m = shipped("fullbody_23dof_54mus.yaml");
  // the shipped model carries them (34 entries: hips 3 x 2, knees, ankles, subtalar, mtp, lumbar 3)
  EXPECT_EQ(m.coordinate_limits.size(), 34u);
  // toes: a linear spring of 25 N m/rad about 0 with 2 N m s/rad inside the exponential range
  EXPECT_NEAR(moment(m, "mtp_angle_r", 0.2, 0.0), -25.0 * 0.2 + 0.18 * std::exp(-70.08 * 0.2) -
                                                       0.9 * std::exp(14.87 * (0.2 - 65.0 * M_PI / 180.0)),
              1e-9);
  EXPECT_NEAR(moment(m, "mtp_angle_r", 0.2, 1.0) - moment(m, "mtp_angle_r", 0.2, 0.0), -2.0, 1e-12);
  ModelDescription none;
  EXPECT_THROW(addPassiveJointMoments(none, "anderson1999"), InputError);
}
