#pragma once
/// \file fit_paths.hpp
/// `dynopt model fit-paths MODEL.yaml`: caches a model file's path surrogates in the file, for
/// any model file (hand-written like configs/models/jaw_hyoid.yaml, or written by
/// `dynopt import-osim`).
///
/// The model is read with its cached surrogates; those whose geometry hash no longer matches
/// (or that are missing) are fitted (bodies/models/model_paths.hpp). If any was fitted, the
/// file's `path_surrogates:` section (a top-level key, up to the next top-level key or the end)
/// is replaced by the new one, headed by a generated-section comment, and the rest of the file,
/// comments included, is kept; the file is replaced atomically and reloaded to check that every
/// surrogate is now reused. A file whose surrogates are all current is left untouched.
#include <filesystem>
#include <string>

#include "bodies/models/model_paths.hpp"

namespace dynopt::tasks {

struct FitPathsOutcome {
  bodies::PathFitReport fit;  ///< what fitting did (fitted == 0: the file was current)
  int surrogates = 0;         ///< surrogates in the file now
  bool written = false;       ///< the file was rewritten
};

/// \throws InputError (ConfigError with FILE:LINE:COL for a malformed model file)
FitPathsOutcome fitPathsInFile(const std::filesystem::path& model_file);

}  // namespace dynopt::tasks
