/// \file model_summary.cpp
#include "bodies/models/model_summary.hpp"

#include <cstdio>
#include <sstream>

#include "bodies/models/model_paths.hpp"

namespace dynopt::bodies {

std::string modelSummary(const ModelDescription& model) {
  const SkeletonModel sk = model.buildSkeleton();
  int right = 0, left = 0, other = 0;
  for (const MuscleSpec& m : model.muscles) {
    if (m.name.ends_with("_r"))
      ++right;
    else if (m.name.ends_with("_l"))
      ++left;
    else
      ++other;
  }
  std::ostringstream os;
  char buf[256];
  os << "model: " << model.name << "\n";
  os << "  bodies: " << sk.numBodies() << "\n";
  os << "  coordinates: " << sk.numCoordinates() << "\n";
  os << "  muscles: " << model.muscles.size() << " (right " << right << ", left " << left
     << ", other " << other << ")\n";
  os << "  contacts: " << model.contacts.size() << "\n";
  os << "  coordinate limits: " << model.coordinate_limits.size() << "\n";
  std::snprintf(buf, sizeof buf, "  total mass: %.4f kg\n", sk.totalMass());
  os << buf;
  if (model.muscles.empty()) {
    os << "  path surrogates: none (no muscles)\n";
  } else if (model.path_surrogates.size() != model.muscles.size()) {
    os << "  path surrogates: not fitted\n";
  } else {
    const PathFitReport r = pathSurrogateErrors(model);
    int max_degree = 0;
    for (const auto& s : model.path_surrogates) max_degree = std::max(max_degree, s.degree);
    std::snprintf(buf, sizeof buf,
                  "  path surrogates: %zu, max length error %.3f mm (%s), max RMS error "
                  "%.3f mm, degrees <= %d, tolerance %.3f mm\n",
                  model.path_surrogates.size(), 1e3 * r.max_error, r.worst_muscle.c_str(),
                  1e3 * r.max_rms_error, max_degree, 1e3 * model.path_fitting.tolerance);
    os << buf;
    if (r.max_switch_error > 0.0) {
      std::snprintf(buf, sizeof buf,
                    "  path surrogates near conditional-point switches (blend half-width "
                    "%.3g): max error %.3f mm (%s)\n",
                    model.path_fitting.switch_blend_width, 1e3 * r.max_switch_error,
                    r.worst_switch_muscle.c_str());
      os << buf;
    }
    if (!pathSurrogatesCurrent(model)) os << "  warning: path surrogates are stale (refit)\n";
  }
  return os.str();
}

}  // namespace dynopt::bodies
