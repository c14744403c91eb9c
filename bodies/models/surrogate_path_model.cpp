/// \file surrogate_path_model.cpp
#include "bodies/models/surrogate_path_model.hpp"

#include <memory>

#include "bodies/models/model_paths.hpp"

namespace dynopt::bodies {

void SurrogatePathModel::lengthAndGradient(const double* q, double& length, double* grad) const {
  surrogate_.calc<double>(q, nullptr, &length, nullptr, grad);
  for (int i = 0; i < surrogate_.numSpanned(); ++i) grad[i] = -grad[i];
}

void SurrogatePathModel::lengthAndGradient(const Dual* q, Dual& length, Dual* grad) const {
  surrogate_.calc<Dual>(q, nullptr, &length, nullptr, grad);
  for (int i = 0; i < surrogate_.numSpanned(); ++i) grad[i] = -grad[i];
}

void SurrogatePathModel::lengthGradientHessian(const double* q, double& length, double* grad,
                                               double* hess) const {
  surrogate_.lengthDerivatives(q, length, grad, hess);
}

std::vector<MusclePathPtr> makeSurrogatePathModels(const ModelDescription& model,
                                                   const SkeletonModel& skeleton) {
  std::vector<MusclePathPtr> out;
  for (PathSurrogate& s : buildPathSurrogates(model, skeleton))
    out.push_back(std::make_shared<SurrogatePathModel>(std::move(s)));
  return out;
}

}  // namespace dynopt::bodies
