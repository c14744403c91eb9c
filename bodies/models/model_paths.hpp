#pragma once
/// \file model_paths.hpp
/// Muscle paths and their polynomial surrogates for a whole ModelDescription.
#include <string>
#include <vector>

#include "bodies/models/model_description.hpp"
#include "bodies/paths/muscle_path.hpp"
#include "bodies/paths/path_surrogate.hpp"

namespace dynopt::bodies {

struct PathFitReport {
  int fitted = 0;             ///< surrogates fitted now
  int reused = 0;             ///< cached surrogates whose geometry hash matched
  double seconds = 0.0;       ///< wall time of the fits, s
  double max_error = 0.0;     ///< m, largest test-sample max error over the muscles
  std::string worst_muscle;   ///< muscle with that error
  double max_rms_error = 0.0; ///< m, largest test-sample RMS error
  double max_switch_error = 0.0;  ///< m, largest error inside conditional-point blend bands
  std::string worst_switch_muscle;
};

/// Exact paths of all muscles (same order as model.muscles).
std::vector<MusclePath> buildMusclePaths(const ModelDescription& model,
                                         const SkeletonModel& skeleton);

/// Makes `model.path_surrogates` hold one current surrogate per muscle, in muscle order:
/// cached specs whose geometry hash matches are kept, the others are fitted.
PathFitReport fitPathSurrogates(ModelDescription& model);

/// True when every muscle has a cached surrogate with a matching hash.
bool pathSurrogatesCurrent(const ModelDescription& model);

/// Error statistics of the surrogates in the model (from the specs, no re-measurement).
PathFitReport pathSurrogateErrors(const ModelDescription& model);

/// Surrogates of all muscles (same order). \throws InputError when they are missing or stale
/// (call fitPathSurrogates first).
std::vector<PathSurrogate> buildPathSurrogates(const ModelDescription& model,
                                               const SkeletonModel& skeleton);

}  // namespace dynopt::bodies
