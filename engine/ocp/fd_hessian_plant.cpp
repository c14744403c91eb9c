/// \file fd_hessian_plant.cpp
#include "engine/ocp/fd_hessian_plant.hpp"

#include "engine/function/fd_hessian.hpp"

namespace dynopt {

FiniteDifferenceHessianPlant::FiniteDifferenceHessianPlant(PlantPtr inner)
    : inner_(std::move(inner)), dynamics_(withHessian(inner_->dynamics())) {
  states_ = inner_->states();
  controls_ = inner_->controls();
  parameters_ = inner_->parameters();
}

PointFunctionPtr FiniteDifferenceHessianPlant::outputs(const std::vector<std::string>& names) const {
  return withHessian(inner_->outputs(names));
}

std::vector<PathConstraint> FiniteDifferenceHessianPlant::pathConstraints() const {
  std::vector<PathConstraint> pcs = inner_->pathConstraints();
  for (auto& pc : pcs) pc.fn = withHessian(pc.fn);
  return pcs;
}

std::string FiniteDifferenceHessianPlant::summary() const {
  const std::string s = inner_->summary();
  return s + (s.empty() ? "" : "; ") + "finite-difference Hessians where the plant has none";
}

}  // namespace dynopt
