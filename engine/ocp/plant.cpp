#include "engine/ocp/plant.hpp"

#include "engine/core/names.hpp"

namespace dynopt {

namespace {
std::vector<std::string> namesOf(const std::vector<VariableInfo>& v) {
  std::vector<std::string> out;
  out.reserve(v.size());
  for (const auto& i : v) out.push_back(i.name);
  return out;
}
}  // namespace

std::vector<std::string> Plant::stateNames() const { return namesOf(states_); }
std::vector<std::string> Plant::controlNames() const { return namesOf(controls_); }
std::vector<std::string> Plant::parameterNames() const { return namesOf(parameters_); }

PointFunctionPtr Plant::outputs(const std::vector<std::string>& names) const {
  const auto all = outputNames();
  for (const auto& n : names)
    if (indexOf(all, n) < 0)
      throw InputError("plant has no output '" + n + "'" + didYouMean(n, all));
  throw InputError("plant offers no outputs");
}

}  // namespace dynopt
