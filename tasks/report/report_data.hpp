#pragma once
/// \file report_data.hpp
/// The data of an HTML report (report_html.hpp renders it), as one JSON object.
///
/// **Run folder** (`kind: "run"`): `summary` (summary.json as written), `metrics` (every
/// `*_metrics.json` of the folder, e.g. jump_metrics.json, walk_metrics.json,
/// speech_metrics.json), `time` (s, the trajectory rows) and `plots`: a list of
/// `{id, title, unit, series: [{name, data}]}` time plots in SI-derived display units (angles
/// in degrees, translations in m, forces in N with `body_weight_N` for a second axis in body
/// weights, power in W), plus `{type: "heatmap", of: ID}` for a heat map of another plot's
/// series. Any plant gets its states and controls (grouped by unit); a musculoskeletal plant
/// gets coordinates, ground reaction forces per contact group, excitations, activations (and
/// their heat map), muscle forces, metabolic rate per term and per muscle, marker paths, and
/// `skeleton`: the animation's points and frames (report_kinematics.hpp), values rounded to
/// 10 um.
///
/// **Sweep folder** (`kind: "sweep"`, a folder with table.json): the axes, the table's
/// columns and rows, and for each point the relative link to its report.html.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/config/registry.hpp"

namespace dynopt::tasks {

/// Report data of one run folder (any plant type). \throws InputError
nlohmann::ordered_json runReportData(const std::filesystem::path& dir, const RegistrySet& reg);

/// True if `dir` is a sweep folder (has table.json).
bool isSweepFolder(const std::filesystem::path& dir);

/// Report data of a sweep folder; `report_of(point_dir)` returns the point's report file (or
/// an empty path when it has none), relative links are made from `dir`. \throws InputError
nlohmann::ordered_json sweepReportData(
    const std::filesystem::path& dir,
    const std::function<std::filesystem::path(const std::filesystem::path&)>& report_of);

/// v rounded to `digits` significant digits (0 stays 0; non-finite values unchanged).
double roundSignificant(double v, int digits);

}  // namespace dynopt::tasks
