#pragma once
/// \file model_summary.hpp
/// Human-readable summary of a model for `dynopt check` and `dynopt import-osim`.
#include <string>

#include "bodies/models/model_description.hpp"

namespace dynopt::bodies {

/// Counts and checks of a model, several lines of text: name; bodies, coordinates, muscles
/// (right / left / other by the name suffix _r / _l), contacts, coordinate limits; total mass
/// (kg); the path surrogates' worst max and RMS length errors on their test samples (m and
/// mm, with the muscle) or "not fitted". \throws InputError when the skeleton is invalid.
std::string modelSummary(const ModelDescription& model);

}  // namespace dynopt::bodies
