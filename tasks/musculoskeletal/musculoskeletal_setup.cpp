/// \file musculoskeletal_setup.cpp
#include "tasks/musculoskeletal/musculoskeletal_setup.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>

#include "bodies/models/model_file.hpp"
#include "bodies/models/surrogate_path_model.hpp"
#include "bodies/muscle/hill_muscle.hpp"
#include "engine/core/error.hpp"

namespace dynopt::tasks {

MusculoskeletalSetup makeMusculoskeletalSetup(bodies::ModelDescription model,
                                              const bodies::MusculoskeletalPlantOptions& options) {
  MusculoskeletalSetup s;
  s.model = std::move(model);
  s.skeleton = s.model.buildSkeleton();
  s.paths = bodies::makeSurrogatePathModels(s.model, s.skeleton);
  s.plant = std::make_shared<bodies::MusculoskeletalPlant>(s.model, s.paths, options);
  return s;
}

MusculoskeletalSetup loadMusculoskeletalSetup(const std::string& model_file,
                                              const bodies::MusculoskeletalPlantOptions& options) {
  bodies::PathFitReport fit;
  bodies::ModelLoadOptions lo;
  lo.fit_paths = true;
  bodies::ModelDescription model = bodies::loadModelFile(model_file, lo, &fit);
  if (fit.fitted > 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.1f", fit.seconds);
    std::cerr << "dynopt: note: " << model_file << ": fitted " << fit.fitted
              << " missing or stale path surrogates in " << buf
              << " s (they are not stored in the file; `dynopt model fit-paths " << model_file
              << "` stores them)\n";
  }
  MusculoskeletalSetup s = makeMusculoskeletalSetup(std::move(model), options);
  s.fit = fit;
  return s;
}

Eigen::VectorXd musculotendonLengths(const MusculoskeletalSetup& setup, const Eigen::VectorXd& q) {
  const int nm = static_cast<int>(setup.paths.size());
  Eigen::VectorXd L(nm);
  double qs[16], g[16];
  for (int m = 0; m < nm; ++m) {
    const auto& sp = setup.paths[m]->spannedCoordinates();
    for (size_t j = 0; j < sp.size(); ++j) qs[j] = q[sp[j]];
    setup.paths[m]->lengthAndGradient(qs, L[m], g);
  }
  return L;
}

Eigen::VectorXd restingState(const MusculoskeletalSetup& setup, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& activation) {
  const int nq = setup.skeleton.numCoordinates();
  const int nm = static_cast<int>(setup.model.muscles.size());
  if (q.size() != nq || activation.size() != nm)
    throw InternalError("restingState: expected " + std::to_string(nq) + " coordinates and " +
                        std::to_string(nm) + " activations");
  Eigen::VectorXd x = Eigen::VectorXd::Zero(setup.plant->numStates());
  x.head(nq) = q;
  x.segment(2 * nq, nm) = activation;
  const Eigen::VectorXd L = musculotendonLengths(setup, q);
  for (int m = 0; m < nm; ++m) {
    const int i = setup.plant->tendonStateIndex(m);
    if (i < 0) continue;  // rigid tendon: no state
    const bodies::HillMuscle muscle(setup.model.muscles[m].parameters);
    try {
      x[i] = muscle.calcIsometricEquilibriumNormTendonForce(activation[m], L[m]);
    } catch (const InputError& e) {
      throw InputError("muscle '" + setup.model.muscles[m].name + "': " + e.what());
    }
  }
  return x;
}

bool isModelFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == ' ' || line[0] == '\t' || line[0] == '#' || line[0] == '-')
      continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    if (key.size() >= 2 && (key.front() == '"' || key.front() == '\'') && key.back() == key.front())
      key = key.substr(1, key.size() - 2);
    if (key == "bodies") return true;
    if (key == "plant") return false;
  }
  return false;
}

std::string muscleRegionSummary(const bodies::ModelDescription& model) {
  int right = 0, left = 0, trunk = 0;
  for (const auto& m : model.muscles) {
    int side = 0;
    for (const auto& p : m.path) {
      if (p.body.size() > 2 && p.body.ends_with("_r")) side = 1;
      else if (p.body.size() > 2 && p.body.ends_with("_l")) side = 2;
      if (side) break;
    }
    (side == 1 ? right : side == 2 ? left : trunk)++;
  }
  if (right + left == 0) return "";
  return std::to_string(right) + " right leg, " + std::to_string(left) + " left leg, " +
         std::to_string(trunk) + " trunk";
}

}  // namespace dynopt::tasks
