#pragma once
/// \file names.hpp
/// Name look-up helpers: glob patterns over variable names and "did you mean" suggestions.
#include <optional>
#include <string>
#include <vector>

namespace dynopt {

/// Shell-style glob match: `*` any run of characters, `?` one character. Case-sensitive.
bool globMatch(const std::string& pattern, const std::string& name);

/// The text the one `*` of `pattern` stands for in `name` ("" for a pattern without a star:
/// then `name` must equal it), or nothing when `name` does not match. The pattern holds at most
/// one `*` and no `?` (checked by the caller); this pairs names such as `q/hip_r` and `q/hip_l`
/// through `*_r` and `*_l` (tied controls, periodic maps).
std::optional<std::string> starValue(const std::string& pattern, const std::string& name);

/// Edit distance (Levenshtein), for suggestions.
int editDistance(const std::string& a, const std::string& b);

/// The candidate closest to `name` (empty if none is reasonably close).
std::string closestName(const std::string& name, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" or "" — ready to append to a message.
std::string didYouMean(const std::string& name, const std::vector<std::string>& candidates);

/// Index of `name` in `names`, or -1.
int indexOf(const std::vector<std::string>& names, const std::string& name);

}  // namespace dynopt
