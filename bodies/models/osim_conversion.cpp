/// \file osim_conversion.cpp
/// The conversion pipeline of `dynopt import-osim` (see osim_conversion.hpp).
#include "bodies/models/osim_conversion.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include "bodies/models/fibre_types.hpp"
#include "bodies/models/model_file.hpp"
#include "bodies/models/model_paths.hpp"
#include "bodies/models/osim_import.hpp"
#include "bodies/models/passive_moments.hpp"
#include "engine/config/config_io.hpp"
#include "engine/core/error.hpp"
#include "engine/core/names.hpp"

namespace dynopt::bodies {

std::vector<ContactSpec> defaultFootContacts() {
  struct P {
    const char* name;
    const char* body;
    double x, y, z;
  };
  // right side (models.md section 3, OpenSim Jumper model); left: z negated
  static const P right[] = {{"heel_lat", "calcn", 0.0, 0.0, 0.025},
                            {"heel_med", "calcn", 0.0, 0.0, -0.035},
                            {"toe_lat", "calcn", 0.1425, 0.0, 0.041},
                            {"toe_med", "calcn", 0.185, 0.0, -0.0275},
                            {"toe", "toes", 0.071, 0.002, 0.014}};
  std::vector<ContactSpec> out;
  const GroundContactParameters g =
      huntCrossleyToGround(1e8, 0.5, 0.01, 0.9, 0.9, 0.6, 0.1, 0.0);
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "r" : "l";
    const double zs = side == 0 ? 1.0 : -1.0;
    for (const P& p : right) {
      ContactSpec cs;
      cs.name = s + "_" + p.name;
      cs.body = std::string(p.body) + "_" + s;
      cs.location = Eigen::Vector3d(p.x, p.y, zs * p.z);
      cs.parameters = g;
      out.push_back(cs);
    }
  }
  return out;
}

void addContacts(ModelDescription& model, const std::vector<ContactSpec>& contacts) {
  std::vector<std::string> names;
  for (const auto& b : model.bodies) names.push_back(b.body.name);
  for (const ContactSpec& c : contacts) {
    if (indexOf(names, c.body) < 0)
      throw InputError("contact '" + c.name + "': the model has no body '" + c.body + "'" +
                       didYouMean(c.body, names));
    for (const ContactSpec& e : model.contacts)
      if (e.name == c.name) throw InputError("contact '" + c.name + "' already exists");
    model.contacts.push_back(c);
  }
}

void narrowFitRanges(ModelDescription& d, const std::vector<FitRangeOverride>& ranges) {
  const std::vector<std::string> names = d.buildSkeleton().coordinateNames();
  for (const FitRangeOverride& r : ranges) {
    bool any = false;
    for (const std::string& n : names)
      if (globMatch(r.glob, n)) {
        auto& rs = d.path_fitting.ranges;
        auto it = std::find_if(rs.begin(), rs.end(),
                               [&](const PathFitRange& x) { return x.coordinate == n; });
        if (it != rs.end())
          *it = {n, r.lower, r.upper};  // a later range overrides an earlier one
        else
          rs.push_back({n, r.lower, r.upper});
        any = true;
      }
    if (!any)
      throw InputError(r.label + ": no coordinate matches '" + r.glob + "'" +
                       didYouMean(r.glob, names));
  }
}

namespace {

/// The notes on the fibre-type fractions of the imported muscles and their sources.
std::string slowTwitchNote(const ModelDescription& d) {
  std::set<std::string> seen;
  std::string st = "Slow-twitch fibre fractions (dimensionless): ";
  bool first = true;
  for (const MuscleSpec& ms : d.muscles) {
    std::string base = ms.name;
    if (base.ends_with("_r") || base.ends_with("_l")) base = base.substr(0, base.size() - 2);
    if (!seen.insert(base).second) continue;
    const SlowTwitchEntry e = slowTwitchFraction(ms.name);
    st += (first ? "" : "; ") + base + " " + formatNumber(e.fraction) + " (" + e.source + ")";
    first = false;
  }
  return st + ". Johnson M.A., Polgar J., Weightman D., Appleton D. (1973) J Neurol Sci "
              "18:111-129; Uchida T.K., Hicks J.L., Dembia C.L., Delp S.L. (2016) PLoS ONE "
              "11:e0150378. Specific tension 0.25 MPa for all muscles (Umberger et al. 2003).";
}

}  // namespace

ModelDescription convertOsimModel(const OsimConversion& c,
                                  const std::function<void(const std::string&)>& log) {
  namespace fs = std::filesystem;
  OsimImportResult r = importOsimWithWarnings(c.input);
  ModelDescription& d = r.model;
  if (c.fit_target) d.path_fitting.target_fraction = *c.fit_target;
  narrowFitRanges(d, c.fit_ranges);
  d.notes.push_back("Converted from the OpenSim model " + fs::path(c.input).filename().string() +
                    " (opensim-org/opensim-models, CC BY 3.0) with: " + c.command);
  d.notes.push_back(
      "Changes from the original: dynopt YAML format; CustomJoint axes as translations-then-"
      "rotations primitives; SimmSpline functions as natural cubic splines through the same "
      "knots; slow-twitch fractions and specific tension added; polynomial path surrogates "
      "fitted; Thelen/Millard curve shapes not kept (dynopt uses De Groote 2016 curves).");
  if (c.add_foot_contacts) {
    addContacts(d, defaultFootContacts());
    d.notes.push_back(
        "Foot contacts: 5 spheres per foot (heel lateral/medial, lateral/medial metatarsal "
        "heads on calcn, one on toes; radius 0.01 m) at the positions of the OpenSim Jumper "
        "model (DynamicJumperModel.osim; Delp, Loan, Hoy, Zajac, Topp, Rosen, Thelen, "
        "Anderson, Seth, Reinbolt; derivative of the CC BY 3.0 Gait2354 model), its "
        "Hunt-Crossley parameters converted to exponent 1.5.");
  }
  if (!c.contacts_from.empty()) {
    addContacts(d, contactsFromOsim(c.contacts_from));
    d.notes.push_back("Contact spheres and Hunt-Crossley parameters from " +
                      fs::path(c.contacts_from).filename().string() +
                      " (converted to exponent 1.5, see osim_import.hpp).");
  }
  if (!c.passive_moments.empty())
    d.notes.push_back(addPassiveJointMoments(d, c.passive_moments));
  if (!d.muscles.empty()) d.notes.push_back(slowTwitchNote(d));
  for (const std::string& w : r.warnings) log("warning: " + w);
  if (c.fit) {
    const PathFitReport rep = fitPathSurrogates(d);
    std::ostringstream msg;
    msg << "fitted " << rep.fitted << " path surrogates in " << rep.seconds << " s";
    log(msg.str());
  }
  writeModelFile(d, c.output);
  return std::move(r.model);
}

}  // namespace dynopt::bodies
