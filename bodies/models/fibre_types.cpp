/// \file fibre_types.cpp
/// The slow-twitch fibre fraction table (see fibre_types.hpp).
#include "bodies/models/fibre_types.hpp"

#include <map>

namespace dynopt::bodies {

SlowTwitchEntry slowTwitchFraction(const std::string& muscle_name) {
  std::string base = muscle_name;
  if (base.size() > 2 && (base.ends_with("_r") || base.ends_with("_l")))
    base = base.substr(0, base.size() - 2);
  const std::string uj = "Johnson et al. 1973 via Uchida et al. 2016";
  const std::string none = "estimate: no fibre-type data, 0.5";
  static const std::map<std::string, SlowTwitchEntry> table = {
      {"glut_med1", {0.55, uj}},
      {"glut_med2", {0.55, uj}},
      {"glut_med3", {0.55, uj}},
      {"glut_max1", {0.55, uj}},
      {"glut_max2", {0.55, uj}},
      {"glut_max3", {0.55, uj}},
      {"glut_max", {0.55, uj}},
      {"bifemsh", {0.529, uj}},
      {"rect_fem", {0.3865, uj}},
      {"soleus", {0.803, uj}},
      {"ercspn", {0.60, uj}},
      {"intobl", {0.56, uj}},
      {"extobl", {0.58, uj}},
      {"tib_post", {0.60, "Uchida et al. 2016 (deep plantar flexors)"}},
      // lumped actuators: unweighted mean of the muscles they stand for (estimates)
      {"bifemlh", {0.4867, "estimate: mean of semimem 0.4925, semiten 0.425, bifemlh 0.5425 "
                           "(Uchida et al. 2016) for the lumped hamstrings"}},
      {"hamstrings", {0.4867, "estimate: mean of semimem 0.4925, semiten 0.425, bifemlh "
                              "0.5425 (Uchida et al. 2016)"}},
      {"add_mag2", {0.5173, "estimate: mean of add_mag 0.552, add_long 0.5, add_brev 0.5 "
                            "(Uchida et al. 2016) for the lumped adductors"}},
      {"vas_int", {0.5003, "estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 "
                           "(Uchida et al. 2016) for the lumped vasti"}},
      {"vasti", {0.5003, "estimate: mean of vas_med 0.503, vas_int 0.543, vas_lat 0.455 "
                         "(Uchida et al. 2016)"}},
      {"med_gas", {0.5365, "estimate: mean of med_gas 0.566, lat_gas 0.507 "
                           "(Uchida et al. 2016) for both gastrocnemii"}},
      {"gastroc", {0.5365, "estimate: mean of med_gas 0.566, lat_gas 0.507 "
                           "(Uchida et al. 2016)"}},
      {"tib_ant", {0.7375, "estimate: mean of tib_ant 0.70, ext_dig, ext_hal, per_tert 0.75 "
                           "(Uchida et al. 2016) for the lumped dorsiflexors"}},
      {"sar", {0.5, none}},
      {"tfl", {0.5, none}},
      {"pect", {0.5, none}},
      {"grac", {0.5, none}},
      {"iliacus", {0.5, none}},
      {"psoas", {0.5, none}},
      {"iliopsoas", {0.5, none}},
      {"quad_fem", {0.5, none}},
      {"gem", {0.5, none}},
      {"peri", {0.5, none}},
  };
  auto it = table.find(base);
  if (it != table.end()) return it->second;
  return {0.5, none};
}

}  // namespace dynopt::bodies
