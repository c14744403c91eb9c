#pragma once
/// \file kernel_plant.hpp
/// `KernelPlant<K>`: a plant whose dynamics is one templated kernel
/// `template <class T> void operator()(const T* w, T* xdot) const` over w = [t, x, u, p],
/// differentiated by `AutoDiffFunction`. Suits small plants (examples, toy problems).
#include "engine/function/autodiff_function.hpp"
#include "engine/ocp/plant.hpp"

namespace dynopt {

/// Gives a size-less kernel its input and output counts.
template <class K>
struct SizedKernel {
  K k;
  int n, m;
  int numInputs() const { return n; }
  int numOutputs() const { return m; }
  template <class T>
  void operator()(const T* w, T* y) const { k(w, y); }
};

template <class K>
class KernelPlant final : public Plant {
 public:
  KernelPlant(K kernel, std::vector<VariableInfo> states, std::vector<VariableInfo> controls,
              std::vector<VariableInfo> parameters, std::string summary)
      : summary_(std::move(summary)) {
    states_ = std::move(states);
    controls_ = std::move(controls);
    parameters_ = std::move(parameters);
    dyn_ = makeAutoDiff(Sized{std::move(kernel), pointLayout().size(), numStates()}, "dynamics");
  }
  using Sized = SizedKernel<K>;
  PointFunctionPtr dynamics() const override { return dyn_; }
  std::string summary() const override { return summary_; }

 private:
  PointFunctionPtr dyn_;
  std::string summary_;
};

}  // namespace dynopt
