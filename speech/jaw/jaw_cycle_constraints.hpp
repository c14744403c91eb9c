#pragma once
/// \file jaw_cycle_constraints.hpp
/// The speech-specific piece of the jaw-cycle task: the `incisor_opening` point constraint,
/// which states the doc's opening conditions (jaw_hyoid_parameters.md section 5) in terms of the
/// amplitude A and the clearance c0 instead of raw marker heights, so that a sweep can vary
/// `amplitude` directly.
///
/// With y(t) the vertical position of a marker (default `lower_incisor`, plant output
/// `marker/lower_incisor/y`, m) and y_c its height with the jaw closed (intercuspal position:
/// the model's default pose unless `closed_height` is given), the opening is d(t) = y_c - y(t):
///  - `mode: closed` (e.g. at tau = 0):   d(tau) <= c0          (within c0 of occlusion)
///  - `mode: open`   (e.g. at tau = 0.5): d(tau) >= c0 + A      (opened by at least A)
/// Together they make the peak-to-peak vertical excursion at least A. Both are ordinary
/// `PointConstraint`s (bounds on the marker output at one normalised time), so collocation needs
/// tau on its grid (0 and 0.5 with an even number of intervals) and shooting takes any tau.
///
/// ```yaml
/// point_constraints:
///   - {type: incisor_opening, mode: closed, at: 0.0, clearance: 0.0015}
///   - {type: incisor_opening, mode: open,   at: 0.5, clearance: 0.0015, amplitude: 0.010}
/// ```
#include <optional>
#include <string>

#include "engine/config/config_io.hpp"
#include "engine/ocp/problem.hpp"

namespace dynopt {
class RegistrySet;
struct GoalContext;
}  // namespace dynopt

namespace dynopt::speech {

/// Which side of the opening an `incisor_opening` constraint bounds.
enum class OpeningMode { Closed, Open };

}  // namespace dynopt::speech

namespace dynopt {
template <>
struct EnumNames<speech::OpeningMode> {
  static constexpr std::array<std::pair<speech::OpeningMode, std::string_view>, 2> names{
      {{speech::OpeningMode::Closed, "closed"}, {speech::OpeningMode::Open, "open"}}};
};
}  // namespace dynopt

namespace dynopt::speech {

struct IncisorOpeningConfig {
  std::string name;
  std::string marker = "lower_incisor";
  OpeningMode mode = OpeningMode::Open;
  double at = 0.5;
  double amplitude = 0.010;
  double clearance = 0.0015;
  std::optional<double> closed_height;

  template <class V>
  void visit(V& v) {
    v("name", name, "-", "label (empty = incisor_<mode>@<at>)");
    v("marker", marker, "-", "model marker whose vertical position y is constrained");
    v("mode", mode, "-",
      "closed: opening d = y_closed - y <= clearance; open: d >= clearance + amplitude");
    v("at", at, "-", "normalised time tau in [0, 1] (collocation: a grid point)",
      {.min = 0.0, .max = 1.0});
    v("amplitude", amplitude, "m", "A, the required opening beyond the clearance (mode open)",
      {.min = 0.0});
    v("clearance", clearance, "m", "c0, allowed gap to occlusion with the jaw 'closed'",
      {.min = 0.0});
    v("closed_height", closed_height, "m",
      "marker height with the jaw closed (null = at the model's default pose)");
  }
  void validate(const ConfigChecker& c) const;
  bool operator==(const IncisorOpeningConfig&) const = default;
};

/// Builds the point constraint (bounds on `marker/<marker>/y` at `at`).
PointConstraint buildIncisorOpening(const IncisorOpeningConfig& c, const GoalContext& ctx);

/// Height (m) of plant output `output` at the plant's default state: coordinates at their
/// defaults (VariableInfo::guess of q/ states, else 0), every other input 0.
double outputAtDefaultPose(const Plant& plant, const std::string& output);

}  // namespace dynopt::speech
