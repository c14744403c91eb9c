#pragma once
/// \file svg_plot.hpp
/// Static SVG line plots (the sweep's metric plots): nice axis ticks, short tick labels, axis
/// labels clear of the tick labels, one line per series with its minimum marked.
///
/// **Ticks** (`niceTicks`): the step is 1, 2 or 5 times a power of ten, chosen so that about
/// `target` steps cover the data range; the axis runs from the multiple of the step at or
/// below the minimum to the one at or above the maximum, so both ends carry a tick. Labels
/// (`tickLabel`) have the step's decimals and at most 4 significant digits: when the ticks
/// are 10^4 or more, or all below 10^-2, the axis shows them in units of 10^k, and a range
/// narrow against its distance from zero (labels of 5 or more digits) is labelled as the
/// distance from its first tick; the axis label says so (`axisNote`: "(ticks x 1e-3)",
/// "(ticks +0.9608)").
///
/// **Layout.** The left margin is the widest tick label plus room for the rotated y label, so
/// the two never overlap; the legend's width is the longest series name. Text is escaped.
///
/// **Heat maps** (`renderSvgHeatMap`): a value per cell of a grid, coloured on a sequential
/// scale whose colour bar carries the same 1-2-5 ticks, with marked cells (see SvgHeatMap).
#include <string>
#include <utility>
#include <vector>

namespace dynopt {

/// Ticks of one axis.
struct AxisTicks {
  double lo = 0.0, hi = 1.0;   ///< axis range (multiples of step)
  double step = 0.2;           ///< 1, 2 or 5 x 10^n
  std::vector<double> values;  ///< lo, lo + step, ..., hi
  double offset = 0.0;         ///< labels are (value - offset) / 10^exponent
  int exponent = 0;
  int decimals = 0;            ///< digits after the point in the labels
};

/// What the axis label must add for `t`: "" or "  (ticks x 1e-3)", "  (ticks +0.96)".
std::string axisNote(const AxisTicks& t);

/// Nice ticks covering [lo, hi] with about `target` steps (lo == hi or non-finite input: a
/// unit range around the value).
AxisTicks niceTicks(double lo, double hi, int target = 5);

/// The label of tick value v of the axis `t` (in units of 10^t.exponent).
std::string tickLabel(double v, const AxisTicks& t);

/// Text with & < > ' " escaped for XML and HTML.
std::string xmlEscape(const std::string& s);

/// v with at most `digits` significant digits, without trailing zeros ("0.9609", "12.5").
std::string formatSignificant(double v, int digits = 4);

struct SvgSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;  ///< (x, y); non-finite y are gaps
};

struct SvgPlot {
  std::string title, xlabel, ylabel;  ///< labels should name their units: "f (Hz)"
  std::vector<SvgSeries> series;
  bool mark_min = true;  ///< circle and label each series' minimum
};

/// The SVG document.
std::string renderSvgPlot(const SvgPlot& plot);

/// A mark drawn on a heat-map cell.
struct SvgHeatMark {
  int col = 0, row = 0;          ///< cell (indices into x and y)
  int style = 0;                 ///< index into SvgHeatMap::mark_names (0: circle, 1: square)
};

/// A heat map of z over a grid of x (columns) and y (rows) values: one cell per grid point,
/// coloured on a sequential scale (dark blue -> yellow) whose colour bar has 1-2-5 ticks
/// (niceTicks); each cell is labelled with its value (4 significant digits); non-finite z are
/// grey "no result" cells. Axis tick labels are the grid values (formatSignificant).
struct SvgHeatMap {
  std::string title, xlabel, ylabel, zlabel;  ///< labels should name their units
  std::vector<double> x, y;                   ///< column and row values
  std::vector<std::vector<double>> z;         ///< z[row][col]
  std::vector<SvgHeatMark> marks;
  std::vector<std::string> mark_names = {"minimum", "marked"};  ///< legend of the two styles
  /// Logarithmic colour scale (positive z only): the bar runs between 1-2-5 values bracketing
  /// the data and is ticked at every 1, 2 and 5 x 10^k in between.
  bool log_scale = false;
};

std::string renderSvgHeatMap(const SvgHeatMap& map);

}  // namespace dynopt
