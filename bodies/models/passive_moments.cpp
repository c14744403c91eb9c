/// \file passive_moments.cpp
#include "bodies/models/passive_moments.hpp"

#include <cmath>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"

namespace dynopt::bodies {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// One coordinate of Anderson (1999) table G.2: M = k1 exp(k2 (q - th2)) + k3 exp(k4 (q - th1)).
struct AndersonEntry {
  const char* coordinate;  ///< Gait2354 name without side suffix
  double k1, k2, k3, k4;   ///< N m, 1/rad, N m, 1/rad
  double th1, th2;         ///< rad: lower and upper limits
};

// Values as tabulated by Falisse et al. (2019) from Anderson (1999), OpenSim conventions.
constexpr AndersonEntry kAnderson1999[] = {
    {"hip_flexion", -2.44, 5.05, 1.51, -21.88, -0.6981, 1.81},
    {"hip_adduction", -0.03, 14.94, 0.03, -14.94, -0.5, 0.5},
    {"hip_rotation", -0.03, 14.94, 0.03, -14.94, -0.92, 0.92},
    {"knee_angle", -6.09, 33.94, 11.03, -11.33, -2.4, 0.13},
    {"ankle_angle", -2.03, 38.11, 0.18, -12.12, -0.74, 0.52},
    {"subtalar_angle", -60.21, 16.32, 60.21, -16.32, -0.65, 0.65},
    {"mtp_angle", -0.9, 14.87, 0.18, -70.08, 0.0, 65.0 / 180.0 * kPi},
    {"lumbar_extension", -0.35, 30.72, 0.25, -20.36, -0.5235987755982988, 0.17},
    {"lumbar_bending", -0.25, 20.36, 0.25, -20.36, -0.3490658503988659, 0.3490658503988659},
    {"lumbar_rotation", -0.25, 20.36, 0.25, -20.36, -0.3490658503988659, 0.3490658503988659},
};
constexpr double kDamping = 0.1;           // N m s/rad (Falisse et al. 2019)
constexpr double kMtpStiffness = 25.0;     // N m/rad (Falisse et al. 2022)
constexpr double kMtpDamping = 2.0;        // N m s/rad (Falisse et al. 2022)

std::string baseName(const std::string& c) {
  if (c.size() > 2 && (c.ends_with("_r") || c.ends_with("_l"))) return c.substr(0, c.size() - 2);
  return c;
}

}  // namespace

std::vector<std::string> passiveMomentSets() { return {"anderson1999"}; }

std::string addPassiveJointMoments(ModelDescription& model, const std::string& set) {
  if (set != "anderson1999")
    throw InputError("unknown passive-moment set '" + set + "'" +
                     didYouMean(set, passiveMomentSets()) + "; expected anderson1999");
  std::vector<std::string> coords;
  for (const auto& b : model.bodies)
    for (const auto& c : b.joint.coordinates) coords.push_back(c.name);
  std::string covered;
  for (const std::string& c : coords) {
    const std::string base = baseName(c);
    for (const AndersonEntry& e : kAnderson1999) {
      if (base != e.coordinate) continue;
      const bool mtp = base == "mtp_angle";
      CoordinateLimitSpec up;
      up.coordinate = c;
      up.limit_upper = e.th2;
      up.limit_stiffness = -e.k1;
      up.limit_scale = 1.0 / e.k2;
      up.damping = mtp ? kMtpDamping : kDamping;
      up.stiffness = mtp ? kMtpStiffness : 0.0;
      CoordinateLimitSpec lo;
      lo.coordinate = c;
      lo.limit_lower = e.th1;
      lo.limit_stiffness = e.k3;
      lo.limit_scale = -1.0 / e.k4;
      model.coordinate_limits.push_back(up);
      model.coordinate_limits.push_back(lo);
      covered += (covered.empty() ? "" : ", ") + c;
    }
  }
  if (covered.empty())
    throw InputError("passive moments '" + set + "': the model has none of the coordinates they "
                     "cover (Gait2354 names: hip_flexion_r, knee_angle_r, ankle_angle_r, ...)");
  return "Passive joint moments (coordinate_limits, two entries per coordinate: upper and lower "
         "exponential limit springs): Anderson F.C. (1999) A dynamic optimization solution for "
         "a complete cycle of normal gait, PhD thesis, University of Texas at Austin, table G.2 "
         "and eq. 4.4, M = k1 exp(k2 (q - th2)) + k3 exp(k4 (q - th1)), as tabulated in OpenSim "
         "conventions by Falisse A. et al. (2019) J R Soc Interface 16:20190402, with their "
         "damping 0.1 N m s/rad; metatarsophalangeal joints also a linear spring of 25 N m/rad "
         "about 0 with 2 N m s/rad damping (Falisse A., Afschrift M., De Groote F. (2022) PLoS "
         "ONE 17:e0256311). Coordinates: " + covered + ".";
}

}  // namespace dynopt::bodies
