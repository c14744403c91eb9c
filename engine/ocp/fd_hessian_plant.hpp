#pragma once
/// \file fd_hessian_plant.hpp
/// `FiniteDifferenceHessianPlant`: the same plant, with every point function it hands out
/// (dynamics, outputs, path constraints) given a Hessian: its own where it has one, else a
/// finite-difference Hessian of its exact Jacobian (engine/function/fd_hessian.hpp). Used by
/// the Study for `solver: {hessian: exact, finite_difference_hessian: true}`.
#include "engine/ocp/plant.hpp"

namespace dynopt {

class FiniteDifferenceHessianPlant final : public Plant {
 public:
  explicit FiniteDifferenceHessianPlant(PlantPtr inner);

  PointFunctionPtr dynamics() const override { return dynamics_; }
  std::vector<std::string> outputNames() const override { return inner_->outputNames(); }
  std::string outputUnit(const std::string& name) const override {
    return inner_->outputUnit(name);
  }
  PointFunctionPtr outputs(const std::vector<std::string>& names) const override;
  std::vector<PathConstraint> pathConstraints() const override;
  std::string summary() const override;
  const Plant& inner() const { return *inner_; }

 private:
  PlantPtr inner_;
  PointFunctionPtr dynamics_;
};

}  // namespace dynopt
