#include "tasks/examples/register_examples.hpp"

#include <cmath>

#include "engine/config/task_config.hpp"
#include "engine/core/names.hpp"
#include "engine/function/autodiff_function.hpp"

namespace dynopt::tasks {

namespace {

/// Output kernels of w = [t, x, u, p]: `value<T>(w, id)` for output `id`.
struct DoubleIntegratorOutputs {
  static std::vector<std::string> names() { return {"kinetic_energy", "power"}; }
  static std::vector<std::string> units() { return {"J/kg", "W/kg"}; }
  template <class T>
  T value(const T* w, int id) const {
    const T& v = w[2];
    const T& u = w[3];
    return id == 0 ? T(0.5 * v * v) : T(u * v);
  }
};

struct GoddardOutputs {
  GoddardParams p;
  static std::vector<std::string> names() { return {"drag"}; }
  static std::vector<std::string> units() { return {"-"}; }
  template <class T>
  T value(const T* w, int) const {
    using std::exp;
    const T& h = w[1];
    const T& v = w[2];
    return p.drag_coefficient * v * v * exp(-p.drag_scale_height * (h - 1.0));
  }
};

template <class K>
struct SelectedOutputs {
  K k;
  std::vector<int> ids;
  int n;
  int numInputs() const { return n; }
  int numOutputs() const { return static_cast<int>(ids.size()); }
  template <class T>
  void operator()(const T* w, T* y) const {
    for (size_t i = 0; i < ids.size(); ++i) y[i] = k.value(w, ids[i]);
  }
};

/// A plant with the dynamics of `inner` and the named outputs of kernel K.
template <class K>
class WithOutputs final : public Plant {
 public:
  WithOutputs(PlantPtr inner, K k) : inner_(std::move(inner)), k_(std::move(k)) {
    states_ = inner_->states();
    controls_ = inner_->controls();
    parameters_ = inner_->parameters();
  }
  PointFunctionPtr dynamics() const override { return inner_->dynamics(); }
  std::vector<std::string> outputNames() const override { return K::names(); }
  std::string outputUnit(const std::string& name) const override {
    const int i = indexOf(K::names(), name);
    return i < 0 ? std::string() : K::units()[i];
  }
  PointFunctionPtr outputs(const std::vector<std::string>& names) const override {
    std::vector<int> ids;
    for (const auto& n : names) {
      const int i = indexOf(K::names(), n);
      if (i < 0) throw InputError("plant has no output '" + n + "'" + didYouMean(n, K::names()));
      ids.push_back(i);
    }
    return makeAutoDiff(SelectedOutputs<K>{k_, ids, pointLayout().size()}, "outputs");
  }
  std::string summary() const override {
    std::string s = inner_->summary() + "; outputs:";
    for (const auto& n : K::names()) s += " " + n;
    return s;
  }

 private:
  PlantPtr inner_;
  K k_;
};

}  // namespace

PlantPtr makeDoubleIntegratorWithOutputs(const DoubleIntegratorConfig& c) {
  return std::make_shared<WithOutputs<DoubleIntegratorOutputs>>(
      makeDoubleIntegrator(c.control_bound), DoubleIntegratorOutputs{});
}

PlantPtr makeGoddardWithOutputs(const GoddardConfig& c) {
  return std::make_shared<WithOutputs<GoddardOutputs>>(makeGoddard(c.params),
                                                       GoddardOutputs{c.params});
}

void registerExamples(RegistrySet& reg) {
  auto& plants = plantRegistry(reg);
  plants.add<DoubleIntegratorConfig>(
      "double_integrator",
      "x' = v, v' = u; states x (m), v (m/s); control u (m/s^2); outputs kinetic_energy, power",
      [](const DoubleIntegratorConfig& c, const PlantContext&) {
        return makeDoubleIntegratorWithOutputs(c);
      });
  plants.add<BrachistochroneConfig>(
      "brachistochrone",
      "bead on a wire, y down: states x, y (m), v (m/s); control theta (rad from vertical)",
      [](const BrachistochroneConfig& c, const PlantContext&) {
        return makeBrachistochrone(c.gravity);
      });
  plants.add<GoddardConfig>(
      "goddard", "Goddard rocket, COPS 3.0 dimensionless: states h, v, m; control T; output drag",
      [](const GoddardConfig& c, const PlantContext&) { return makeGoddardWithOutputs(c); });
}

}  // namespace dynopt::tasks
