#pragma once
/// \file surrogate_path_model.hpp
/// The plant's MusclePathModel interface backed by the fitted polynomial path surrogates.
#include <vector>

#include "bodies/models/musculoskeletal_plant.hpp"
#include "bodies/paths/path_surrogate.hpp"

namespace dynopt::bodies {

/// Length L (m) and gradient dL/dq_s (m/rad or m/m) of one muscle from its PathSurrogate; the
/// gradient and Hessian are the exact derivatives of the polynomial (moment arms
/// r = -dL/dq_s).
class SurrogatePathModel final : public MusclePathModel {
 public:
  explicit SurrogatePathModel(PathSurrogate surrogate) : surrogate_(std::move(surrogate)) {}
  const std::vector<int>& spannedCoordinates() const override {
    return surrogate_.coordinates();
  }
  void lengthAndGradient(const double* q_spanned, double& length, double* grad) const override;
  void lengthAndGradient(const Dual* q_spanned, Dual& length, Dual* grad) const override;
  void lengthGradientHessian(const double* q_spanned, double& length, double* grad,
                             double* hess) const override;
  const PathSurrogate& surrogate() const { return surrogate_; }

 private:
  PathSurrogate surrogate_;
};

/// One SurrogatePathModel per muscle (model order), e.g. for `MusculoskeletalPlant(model,
/// makeSurrogatePathModels(model, skeleton))`. \throws InputError when the surrogates are
/// missing (call fitPathSurrogates, or load the model with loadModelFile, first)
std::vector<MusclePathPtr> makeSurrogatePathModels(const ModelDescription& model,
                                                   const SkeletonModel& skeleton);

}  // namespace dynopt::bodies
