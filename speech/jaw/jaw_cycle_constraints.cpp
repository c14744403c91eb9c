#include "speech/jaw/jaw_cycle_constraints.hpp"

#include <cmath>

#include "engine/config/task_config.hpp"
#include "engine/core/names.hpp"

namespace dynopt::speech {

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
}  // namespace

void IncisorOpeningConfig::validate(const ConfigChecker& c) const {
  if (mode != "open" && mode != "closed")
    c.fail("mode", "expected open or closed, got '" + mode + "'" +
                       didYouMean(mode, {"open", "closed"}));
  // (the default value is accepted: config.resolved.yaml writes every field)
  if (c.given("amplitude") && mode == "closed" && amplitude != IncisorOpeningConfig{}.amplitude)
    c.fail("amplitude", "'amplitude' applies to mode open only");
  if (closed_height && !std::isfinite(*closed_height))
    c.fail("closed_height", "must be a finite height (m)");
}

double outputAtDefaultPose(const Plant& plant, const std::string& output) {
  const PointLayout L = plant.pointLayout();
  std::vector<double> w(L.size(), 0.0), y(1, 0.0);
  for (int i = 0; i < L.nx; ++i) {
    const VariableInfo& s = plant.states()[i];
    if (s.name.rfind("q/", 0) == 0 && std::isfinite(s.guess)) w[L.x(i)] = s.guess;
  }
  const PointFunctionPtr f = plant.outputs({output});
  auto ws = f->createWorkspace();
  f->eval(ws.get(), w.data(), y.data());
  return y[0];
}

PointConstraint buildIncisorOpening(const IncisorOpeningConfig& c, const GoalContext& ctx) {
  const Plant& plant = *ctx.plant;
  const std::string out = "marker/" + c.marker + "/y";
  const auto names = plant.outputNames();
  if (indexOf(names, out) < 0) {
    std::vector<std::string> markers;
    for (const auto& n : names)
      if (n.rfind("marker/", 0) == 0 && n.size() > 9 && n.compare(n.size() - 2, 2, "/y") == 0)
        markers.push_back(n.substr(7, n.size() - 9));
    ctx.fail("marker", markers.empty()
                           ? "the plant has no markers (plant output marker/<name>/y)"
                           : "no marker '" + c.marker + "'" + didYouMean(c.marker, markers) +
                                 "; markers: " + join(markers));
  }
  const double yc = c.closed_height ? *c.closed_height : outputAtDefaultPose(plant, out);
  PointConstraint pc;
  pc.name = c.name.empty() ? "incisor_" + c.mode + "@" + formatNumber(c.at) : c.name;
  pc.tau = c.at;
  pc.fn = plant.outputs({out});
  if (c.mode == "open") {
    pc.lower = {-kInf};
    pc.upper = {yc - c.clearance - c.amplitude};
  } else {
    pc.lower = {yc - c.clearance};
    pc.upper = {kInf};
  }
  return pc;
}

}  // namespace dynopt::speech
