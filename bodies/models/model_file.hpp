#pragma once
/// \file model_file.hpp
/// The dynopt model YAML format: strict reader and exact writer of ModelDescription.
///
/// The format (documented field by field, with units, in configs/models/README.md) has the
/// top-level keys `name`, `credit`, `notes`, `gravity`, `bodies` (each with its `joint`),
/// `muscle_defaults`, `muscles`, `contact_defaults`, `contacts`, `coordinate_limits`,
/// `metabolics`, `path_fitting` and `path_surrogates`. Reading is strict: unknown keys (with
/// the closest valid key), wrong types, out-of-range values and references to unknown bodies or
/// coordinates fail with an InputError (ConfigError) `FILE:LINE:COL: key.path: message`.
/// Writing then reading gives back an identical ModelDescription (numbers are written in their
/// shortest exact form).
#include <string>

#include "bodies/models/model_description.hpp"
#include "bodies/models/model_paths.hpp"

namespace dynopt::bodies {

struct ModelLoadOptions {
  /// Fit the path surrogates that are missing or stale (geometry hash mismatch) after reading.
  bool fit_paths = true;
};

/// Reads a model YAML file and fits missing or stale path surrogates.
/// \throws InputError (ConfigError) with file:line:col
ModelDescription loadModelFile(const std::string& path);
/// Same with options; `report` (optional) receives what the fit did.
ModelDescription loadModelFile(const std::string& path, const ModelLoadOptions& options,
                               PathFitReport* report = nullptr);

/// Parses model YAML text (`file` labels the messages); no fitting.
ModelDescription parseModelYaml(const std::string& text, const std::string& file);

/// The YAML text of a model, with a comment header holding the name, the credit line and the
/// notes.
std::string modelToYaml(const ModelDescription& model);

/// Writes modelToYaml(model) to `path`. \throws InputError when the file cannot be written
void writeModelFile(const ModelDescription& model, const std::string& path);

/// Empty when a and b are identical in every field; else a description of the first
/// difference (for tests and the converter's consistency checks).
std::string modelDifference(const ModelDescription& a, const ModelDescription& b);

}  // namespace dynopt::bodies
