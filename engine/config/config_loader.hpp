#pragma once
/// \file config_loader.hpp
/// Loading a task file into one `ConfigNode` tree: YAML parsing with marks, `include:` of
/// fragments and `--set key.path=value` overrides.
///
/// **Includes.** Any map may hold `include: FILE` or `include: [FILE, ...]`. Paths are relative to
/// the file that contains the `include` key. The fragments (which must be maps, and may include
/// further fragments) are merged in order, then the map's own keys are merged over them, so later
/// keys override earlier ones. Maps merge key by key; values and lists are replaced whole. A file
/// that includes itself, directly or through other fragments, is an error (include cycle).
///
/// **Overrides.** `--set problem.time.final=2.0` replaces (or adds) the value at a key path after
/// all includes are merged. Paths use `.` between keys, `[N]` for list items
/// (`problem.costs[0].weight`) and `["..."]` for keys that are not plain words
/// (`problem.bounds["v/*"]`). The value is parsed as a YAML scalar or flow collection
/// (`[0, 1]`, `{type: final_time}`). Missing keys are created, so a misspelt key is reported by the
/// typed reader like any unknown key, marked `--set[K]:1:COL` (K-th override, column in it).
#include <filesystem>
#include <string>
#include <vector>

#include "engine/config/config_node.hpp"

namespace dynopt {

/// Reads and parses one YAML file and resolves its includes. Throws ConfigError.
ConfigNode loadConfigFile(const std::filesystem::path& file);

/// Applies one `KEY.PATH=VALUE` override; `index` (1-based) names it in marks (`--set[index]`).
void applyOverride(ConfigNode& root, const std::string& assignment, int index);

/// `loadConfigFile` followed by every override, in order.
ConfigNode loadConfig(const std::filesystem::path& file, const std::vector<std::string>& overrides);

/// Splits an override path into segments: keys as written, list indices as "[N]".
/// Throws ConfigError (marked with `mark`) on malformed paths.
std::vector<std::string> splitKeyPath(const std::string& path, const SourceMark& mark);

}  // namespace dynopt
