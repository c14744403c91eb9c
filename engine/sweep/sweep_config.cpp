/// \file sweep_config.cpp
/// Sweep files (sweep.hpp): their checks, loading through the config reader, the grid's chains
/// and each point's overrides.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "engine/config/config_loader.hpp"
#include "engine/core/error.hpp"
#include "engine/sweep/sweep.hpp"

namespace fs = std::filesystem;

namespace dynopt {

namespace {

std::string pointName(const SweepConfig& cfg, const std::vector<int>& idx) {
  std::string s = "point";
  for (size_t a = 0; a < idx.size(); ++a) {
    std::string v = cfg.axes[a].values[idx[a]];
    for (auto& c : v)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
    s += "_" + std::to_string(idx[a]) + "-" + v;
  }
  return s;
}

}  // namespace

void SweepAxis::validate(const ConfigChecker& c) const {
  if (values.empty()) c.fail("values", "expected a non-empty list");
  if (transform == AxisTransform::Reciprocal)
    for (size_t k = 0; k < values.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(values[k].c_str(), &end);
      if (!end || *end || v == 0.0 || !std::isfinite(v))
        c.fail("values", "a reciprocal axis needs finite non-zero numbers (values[" +
                             std::to_string(k) + "] = '" + values[k] + "')");
    }
  // the axis' own path is "axes[I]": only the first axis chains
  if (chain_from_value && c.path().size() > 3 && c.path().compare(c.path().size() - 3, 3, "[0]"))
    c.fail("chain_from", "only the first (chain) axis has warm-start chains");
  if (chain_from_value &&
      std::find(values.begin(), values.end(), *chain_from_value) == values.end())
    c.fail("chain_from", "'" + *chain_from_value + "' is not one of the axis values");
}

void SweepPost::validate(const ConfigChecker& c) const {
  if (command.empty())
    c.fail("command", "expected a non-empty list (argv; {dynopt} and {dir} are substituted)");
  if (creates.empty())
    c.fail("creates", "missing (the file the command writes in the point folder)");
}

void SweepFinish::validate(const ConfigChecker& c) const {
  if (command.empty())
    c.fail("command", "expected a non-empty list (argv; {dynopt} and {dir} are substituted)");
}

void SweepConfig::validate(const ConfigChecker& c) const {
  if (axes.empty()) c.fail("axes", "expected a non-empty list");
  size_t points = 1;  // (the product stops at the limit, so it cannot overflow)
  for (const auto& ax : axes) points = std::min(points * ax.values.size(), kMaxSweepPoints + 1);
  if (points > kMaxSweepPoints)
    c.fail("axes", "the grid has more than " + std::to_string(kMaxSweepPoints) +
                       " points (the product of the axes' lengths; each point is one solve)");
  // the error_code form: a name the system refuses (too long, a loop) is bad input, not a throw
  std::error_code ec;
  if (!fs::exists(task.path, ec))
    c.fail("task", ec ? "cannot read " + task.path + " (" + ec.message() + ")"
                      : "file not found: " + task.path);
}

SweepConfig loadSweepConfig(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw InputError(path + (ec ? ": cannot read (" + ec.message() + ")" : ": file not found"));
  const ConfigNode root = loadConfigFile(path);
  ReadContext ctx;
  SweepConfig cfg = readConfig<SweepConfig>(root, ctx);
  cfg.file = path;
  cfg.overrides = overrides;
  cfg.starts.enabled = root.find("starts") != nullptr;
  cfg.starts.both = cfg.starts.chains == StartChains::Both;
  if (cfg.output.empty()) cfg.output = "results/" + fs::path(path).stem().string();
  for (auto& ax : cfg.axes) {
    if (ax.label.empty()) ax.label = ax.key;
    ax.reciprocal = ax.transform == AxisTransform::Reciprocal;
    if (ax.chain_from_value)
      ax.chain_from = static_cast<int>(
          std::find(ax.values.begin(), ax.values.end(), *ax.chain_from_value) - ax.values.begin());
  }
  for (auto& pl : cfg.plots)
    if (pl.label.empty()) pl.label = pl.y;
  return cfg;
}

std::vector<std::vector<SweepPoint>> sweepChains(const SweepConfig& cfg) {
  std::vector<std::vector<SweepPoint>> chains;
  const int na = static_cast<int>(cfg.axes.size());
  std::vector<int> rest(na, 0);  // indices of axes 1..na-1
  const int n0 = static_cast<int>(cfg.axes[0].values.size());
  const int c0 = cfg.axes[0].chain_from;
  auto point = [&](int i) {
    SweepPoint p;
    p.index = rest;
    p.index[0] = i;
    p.dir = (fs::path(cfg.output) / "points" / pointName(cfg, p.index)).string();
    return p;
  };
  while (true) {
    std::vector<SweepPoint> up, down;
    for (int i = c0; i < n0; ++i) up.push_back(point(i));
    for (int i = c0 - 1; i >= 0; --i) down.push_back(point(i));
    chains.push_back(std::move(up));
    if (!down.empty()) chains.push_back(std::move(down));
    int a = 1;
    for (; a < na; ++a) {
      if (++rest[a] < static_cast<int>(cfg.axes[a].values.size())) break;
      rest[a] = 0;
    }
    if (a >= na) break;
  }
  return chains;
}

std::vector<std::vector<int>> sweepCorners(const SweepConfig& cfg) {
  // only the axes with two or more values double the corners (looping over 2^axes instead
  // hung on 40 one-value axes, found by fuzz_sweep)
  std::vector<size_t> multi;
  for (size_t a = 0; a < cfg.axes.size(); ++a)
    if (cfg.axes[a].values.size() > 1) multi.push_back(a);
  std::vector<std::vector<int>> corners;
  for (size_t corner = 0; corner < (size_t{1} << multi.size()); ++corner) {
    std::vector<int> index(cfg.axes.size(), 0);
    for (size_t k = 0; k < multi.size(); ++k)
      if ((corner >> k) & 1u)
        index[multi[k]] = static_cast<int>(cfg.axes[multi[k]].values.size()) - 1;
    corners.push_back(std::move(index));
  }
  return corners;
}

std::vector<std::string> pointOverrides(const SweepConfig& cfg, const std::vector<int>& index) {
  std::vector<std::string> sets;
  for (size_t a = 0; a < cfg.axes.size(); ++a) {
    std::string v = cfg.axes[a].values[index[a]];
    if (cfg.axes[a].reciprocal) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", 1.0 / std::strtod(v.c_str(), nullptr));
      v = buf;
    }
    sets.push_back(cfg.axes[a].key + "=" + v);
  }
  for (const auto& [key, value] : cfg.set.items) sets.push_back(key + "=" + value);
  sets.insert(sets.end(), cfg.overrides.begin(), cfg.overrides.end());
  return sets;
}

}  // namespace dynopt
