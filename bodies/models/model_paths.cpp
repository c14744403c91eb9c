/// \file model_paths.cpp
#include "bodies/models/model_paths.hpp"

#include <chrono>

#include "bodies/paths/path_fitting.hpp"
#include "engine/core/error.hpp"

namespace dynopt::bodies {

std::vector<MusclePath> buildMusclePaths(const ModelDescription& model,
                                         const SkeletonModel& skeleton) {
  std::vector<MusclePath> out;
  out.reserve(model.muscles.size());
  for (const MuscleSpec& m : model.muscles) out.emplace_back(skeleton, m.path, m.name);
  return out;
}

namespace {
const PathSurrogateSpec* cached(const ModelDescription& model, const std::string& muscle) {
  for (const PathSurrogateSpec& s : model.path_surrogates)
    if (s.muscle == muscle) return &s;
  return nullptr;
}
}  // namespace

PathFitReport pathSurrogateErrors(const ModelDescription& model) {
  PathFitReport r;
  for (const PathSurrogateSpec& s : model.path_surrogates) {
    if (s.max_error >= r.max_error) {
      r.max_error = s.max_error;
      r.worst_muscle = s.muscle;
    }
    r.max_rms_error = std::max(r.max_rms_error, s.rms_error);
    if (s.switch_max_error > r.max_switch_error) {
      r.max_switch_error = s.switch_max_error;
      r.worst_switch_muscle = s.muscle;
    }
  }
  return r;
}

bool pathSurrogatesCurrent(const ModelDescription& model) {
  const SkeletonModel sk = model.buildSkeleton();
  for (const MuscleSpec& m : model.muscles) {
    const PathSurrogateSpec* c = cached(model, m.name);
    if (!c) return false;
    const MusclePath path(sk, m.path, m.name);
    const PathFitBox box = pathFitBox(sk, path, model.path_fitting.ranges);
    if (c->geometry_hash != pathGeometryHash(sk, path, box, model.path_fitting)) return false;
  }
  return model.path_surrogates.size() == model.muscles.size();
}

PathFitReport fitPathSurrogates(ModelDescription& model) {
  const auto t0 = std::chrono::steady_clock::now();
  const SkeletonModel sk = model.buildSkeleton();
  PathFitReport r;
  std::vector<PathSurrogateSpec> out;
  for (const MuscleSpec& m : model.muscles) {
    const MusclePath path(sk, m.path, m.name);
    const PathFitBox box = pathFitBox(sk, path, model.path_fitting.ranges);
    const std::string hash = pathGeometryHash(sk, path, box, model.path_fitting);
    const PathSurrogateSpec* c = cached(model, m.name);
    if (c && c->geometry_hash == hash) {
      out.push_back(*c);
      ++r.reused;
    } else {
      out.push_back(fitPathSurrogate(sk, path, model.path_fitting));
      ++r.fitted;
    }
  }
  model.path_surrogates = std::move(out);
  const PathFitReport e = pathSurrogateErrors(model);
  r.max_error = e.max_error;
  r.worst_muscle = e.worst_muscle;
  r.max_rms_error = e.max_rms_error;
  r.max_switch_error = e.max_switch_error;
  r.worst_switch_muscle = e.worst_switch_muscle;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<PathSurrogate> buildPathSurrogates(const ModelDescription& model,
                                               const SkeletonModel& skeleton) {
  std::vector<PathSurrogate> out;
  for (const MuscleSpec& m : model.muscles) {
    const PathSurrogateSpec* c = cached(model, m.name);
    if (!c)
      throw InputError("muscle '" + m.name + "' has no path surrogate; fit the paths first");
    out.emplace_back(*c, skeleton);
  }
  return out;
}

}  // namespace dynopt::bodies
