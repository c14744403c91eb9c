#pragma once
/// \file osim_conversion.hpp
/// The whole conversion of an OpenSim model into a dynopt model file, as `dynopt import-osim`
/// runs it (the command's argument parsing is app/cmd_import_osim.cpp): import
/// (osim_import.hpp), added foot contacts, narrowed path fitting ranges, the provenance and
/// data-source notes, the path surrogate fit, the written YAML.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bodies/models/model_description.hpp"

namespace dynopt::bodies {

/// The Jumper model's five contact spheres per foot (models.md section 3: heel lateral /
/// medial and lateral / medial metatarsal heads on calcn_r/l, one on toes_r/l; radius 0.01 m;
/// Hunt-Crossley stiffness 1e8 Pa, dissipation 0.5 s/m converted as in osim_import.hpp).
std::vector<ContactSpec> defaultFootContacts();

/// Adds contacts to a model, checking that their bodies exist. \throws InputError
void addContacts(ModelDescription& model, const std::vector<ContactSpec>& contacts);

/// A narrowed path fitting range: every coordinate matching `glob` is fitted over
/// [lower, upper] (rad for rotations, m for translations) instead of its full range.
struct FitRangeOverride {
  std::string glob;
  double lower = 0.0;
  double upper = 0.0;
  std::string label;  ///< how the caller wrote it, prefixed to messages ("--fit-range 'x=0,1'")
};

/// Applies the ranges in order (a later one overrides an earlier one for the same coordinate).
/// \throws InputError when a glob matches no coordinate (the label, the glob, a suggestion)
void narrowFitRanges(ModelDescription& model, const std::vector<FitRangeOverride>& ranges);

/// What the conversion does besides the import.
struct OsimConversion {
  std::string input;   ///< the .osim file
  std::string output;  ///< the model YAML written
  /// The command line recorded in the file's notes (the provenance of a shipped model file).
  std::string command;
  bool add_foot_contacts = false;  ///< the Jumper model's five spheres per foot
  std::string contacts_from;       ///< an .osim whose contact spheres are added ("" = none)
  std::vector<FitRangeOverride> fit_ranges;
  std::optional<double> fit_target;  ///< path_fitting.target_fraction, in (0, 1]
  /// A published set of passive joint moments added as coordinate_limits ("" = none;
  /// anderson1999, passive_moments.hpp).
  std::string passive_moments;
  bool fit = true;                   ///< fit the path surrogates (else the file has none)
};

/// Imports, adds contacts and notes, narrows the fitting ranges, fits the path surrogates and
/// writes `c.output`; returns the model written. `log` receives the import warnings and the
/// fit time as they happen. \throws InputError (nothing is written then)
ModelDescription convertOsimModel(const OsimConversion& c,
                                  const std::function<void(const std::string&)>& log);

}  // namespace dynopt::bodies
