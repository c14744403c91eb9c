// Static SVG plots (engine/io/svg_plot.hpp): ticks are 1-2-5 steps covering the data with a
// tick at each end, labels have at most 4 significant digits and are distinct, the y label
// stays clear of the tick labels, text is escaped.
#include "engine/io/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>
#include <map>
#include <set>

using namespace dynopt;

namespace {

/// Significant digits of a label ("0.0050" -> 2, "12.5" -> 3, "1e-5" -> 1).
int digits(const std::string& s) {
  int n = 0, trailing = 0;
  bool lead = true;
  for (char c : s) {
    if (c == 'e') break;
    if (c < '0' || c > '9') continue;
    if (lead && c == '0') continue;
    lead = false;
    ++n;
  }
  (void)trailing;
  return n;
}

bool niceStep(double step) {
  const double mag = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / mag;
  return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

}  // namespace

TEST(SvgTicks, KnownRanges) {
  AxisTicks t = niceTicks(0.0, 1.0);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  EXPECT_EQ(t.values.size(), 6u);
  EXPECT_EQ(tickLabel(t.values[1], t), "0.2");
  EXPECT_EQ(tickLabel(t.values[5], t), "1.0");
  // the example: 1..10 Hz plotted with ticks at 2.8, 4.6, 6.4 - now 2, 4, 6, 8, 10
  t = niceTicks(1.0, 10.0);
  EXPECT_DOUBLE_EQ(t.step, 2.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 10.0);
  EXPECT_EQ(tickLabel(4.0, t), "4");
  // a narrow range near 0.96 (labels were like 0.9608943191)
  t = niceTicks(0.9608943191, 0.9691);
  EXPECT_TRUE(niceStep(t.step)) << t.step;
  EXPECT_LE(t.lo, 0.9608943191);
  EXPECT_GE(t.hi, 0.9691);
  for (double v : t.values) EXPECT_LE(digits(tickLabel(v, t)), 4) << tickLabel(v, t);
  EXPECT_EQ(tickLabel(t.values.front(), t), "0.960");
  // large and small magnitudes get a common power of ten
  t = niceTicks(12000.0, 87000.0);
  EXPECT_EQ(t.exponent, 3);
  EXPECT_EQ(tickLabel(20000.0, t), "20");
  t = niceTicks(0.0001, 0.0042);
  EXPECT_EQ(t.exponent, -3);
  EXPECT_EQ(tickLabel(0.002, t), "2");
  EXPECT_EQ(axisNote(t), "  (ticks x 1e-3)");
  // a narrow range far from zero: distances from the first tick
  t = niceTicks(1000.1, 1000.5);
  EXPECT_DOUBLE_EQ(t.offset, 1000.1);
  EXPECT_EQ(tickLabel(1000.3, t), "0.2");
  EXPECT_EQ(axisNote(t), "  (ticks +1000.1)");
  // negative ranges, zero exactly, one value, bad input
  t = niceTicks(-3.7, 2.2);
  EXPECT_EQ(tickLabel(0.0, t), "0");
  EXPECT_EQ(tickLabel(t.values.front(), t), "-4");
  t = niceTicks(5.0, 5.0);
  EXPECT_LT(t.lo, 5.0);
  EXPECT_GT(t.hi, 5.0);
  t = niceTicks(std::nan(""), 1.0);
  EXPECT_EQ(t.values.front(), 0.0);
}

TEST(SvgTicks, RandomRangesGiveNiceDistinctShortLabels) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> mag(-7.0, 7.0), u(-1.0, 1.0), w(0.001, 3.0);
  for (int trial = 0; trial < 3000; ++trial) {
    const double scale = std::pow(10.0, mag(rng));
    const double a = u(rng) * scale, b = a + w(rng) * scale;
    const AxisTicks t = niceTicks(a, b);
    ASSERT_TRUE(niceStep(t.step)) << a << " " << b << " step " << t.step;
    ASSERT_LE(t.lo, a);
    ASSERT_GE(t.hi, b);
    ASSERT_GE(t.values.size(), 3u) << a << " " << b;
    ASSERT_LE(t.values.size(), 12u) << a << " " << b;
    std::set<std::string> labels;
    for (double v : t.values) {
      const std::string l = tickLabel(v, t);
      ASSERT_LE(digits(l), 4) << l << " for " << v << " on [" << a << ", " << b << "]";
      labels.insert(l);
    }
    ASSERT_EQ(labels.size(), t.values.size()) << "repeated labels on [" << a << ", " << b << "]";
  }
}

TEST(SvgTicks, FormatSignificant) {
  EXPECT_EQ(formatSignificant(0.9608943191), "0.9609");
  EXPECT_EQ(formatSignificant(5.0), "5");
  EXPECT_EQ(formatSignificant(12.5), "12.5");
  EXPECT_EQ(formatSignificant(1.0e-5), "1e-5");
  EXPECT_EQ(formatSignificant(123456.0), "1.235e5");
  EXPECT_EQ(formatSignificant(-0.000123456, 3), "-0.000123");
}

TEST(SvgPlot, LabelsClearOfTicksEscapedAndMinimaMarked) {
  SvgPlot p;
  p.title = "energy <per> cycle";
  p.xlabel = "f (Hz)";
  p.ylabel = "energy per cycle (J)";
  p.series.push_back({"A = 5 mm", {{1, 0.123456}, {2, 0.0961}, {3, std::nan("")}, {4, 0.2}}});
  p.series.push_back({"A = 10 mm & more", {{1, 0.3}, {2, 0.25}, {3, 0.27}, {4, 0.31}}});
  const std::string svg = renderSvgPlot(p);
  EXPECT_NE(svg.find("energy &lt;per&gt; cycle"), std::string::npos);
  EXPECT_NE(svg.find("A = 10 mm &amp; more"), std::string::npos);
  EXPECT_NE(svg.find(">min at 2<"), std::string::npos);
  EXPECT_EQ(svg.find("0.123456"), std::string::npos);  // data never printed as labels
  // the NaN point leaves a gap: the first series' path has two runs
  const std::regex path("<path d='([^']*)'");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, path));
  EXPECT_EQ(std::count(m[1].first, m[1].second, 'M'), 2);
  // y tick labels end left of the plot area, the rotated y label lies left of the longest
  std::regex tick("<text x='([0-9.]+)' y='[0-9.]+' text-anchor='end'>([^<]*)</text>");
  double longest = 0.0, right = 0.0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tick); it != std::sregex_iterator();
       ++it) {
    right = std::stod((*it)[1]);
    longest = std::max(longest, 6.8 * (*it)[2].length());
    EXPECT_LE(digits((*it)[2]), 4);
  }
  ASSERT_GT(right, 0.0);
  const double label_x = 18.0 + 8.0;  // the rotated label's centre line plus half its height
  EXPECT_LT(label_x, right - longest) << "y label overlaps the tick labels";
}

TEST(SvgHeatMap, CellsValuesMarksAndAColourBarWithNiceTicks) {
  SvgHeatMap h;
  h.title = "energy <map>";
  h.xlabel = "f (Hz)";
  h.ylabel = "A (mm)";
  h.zlabel = "energy per cycle (J)";
  h.x = {1, 2, 3};
  h.y = {5, 10};
  h.z = {{0.05, 0.041, 0.043}, {0.19, std::nan(""), 0.161}};
  h.marks = {{1, 0, 0}, {2, 1, 0}, {0, 1, 1}};
  h.mark_names = {"least per A", "largest A within 1 W"};
  const std::string svg = renderSvgHeatMap(h);
  EXPECT_NE(svg.find("energy &lt;map&gt;"), std::string::npos);
  // one filled cell per grid point; the missing one grey and labelled
  const std::regex cell("<rect x='[0-9.]+' y='[0-9.]+' width='[0-9.]+' height='[0-9.]+' "
                        "fill='(#[0-9a-f]{6})' stroke='white'/>");
  std::vector<std::string> fills;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), cell); it != std::sregex_iterator();
       ++it)
    fills.push_back((*it)[1]);
  ASSERT_EQ(fills.size(), 6u);
  EXPECT_EQ(fills[1 * 3 + 1], "#d0d0d0");  // rows in order (row 0 at the bottom)
  EXPECT_NE(svg.find(">no result<"), std::string::npos);
  // the smallest and largest values get the two ends of the scale (dark blue, yellow side)
  EXPECT_NE(fills[0 * 3 + 1], fills[1 * 3 + 0]);
  for (const char* v : {">0.041<", ">0.19<", ">0.161<"})
    EXPECT_NE(svg.find(v), std::string::npos) << v;
  // marks: two circles (minima) and one dashed outline, and the legend names them
  const std::regex circle("<circle [^>]*stroke='#d62728' stroke-width='3'/>");
  EXPECT_EQ(std::distance(std::sregex_iterator(svg.begin(), svg.end(), circle),
                          std::sregex_iterator()),
            3);  // two marks + the legend's
  EXPECT_NE(svg.find("stroke-dasharray='5,3'/>"), std::string::npos);
  EXPECT_NE(svg.find(">largest A within 1 W<"), std::string::npos);
  // colour-bar ticks: a 1-2-5 step covering [0.041, 0.19], labels short and distinct
  const AxisTicks t = niceTicks(0.041, 0.19, 5);
  EXPECT_TRUE(niceStep(t.step));
  for (double v : t.values)
    EXPECT_NE(svg.find(">" + tickLabel(v, t) + "</text>"), std::string::npos) << v;
  // axis tick labels are the grid values
  for (const char* v : {">1<", ">2<", ">3<", ">5<", ">10<"})
    EXPECT_NE(svg.find(v), std::string::npos) << v;
}

TEST(SvgHeatMap, LogScaleBarIsTickedAtEvery125Value) {
  SvgHeatMap h;
  h.zlabel = "energy (J)";
  h.x = {3, 4};
  h.y = {6, 15};
  h.z = {{0.04, 0.05}, {0.5, 1.15}};
  h.log_scale = true;
  const std::string svg = renderSvgHeatMap(h);
  // the bar runs from 0.02 to 2 (the 1-2-5 values bracketing the data)
  for (const char* v : {">0.02<", ">0.05<", ">0.1<", ">0.2<", ">0.5<", ">1<", ">2<"})
    EXPECT_NE(svg.find(v), std::string::npos) << v;
  EXPECT_EQ(svg.find(">0.01<"), std::string::npos);
  EXPECT_EQ(svg.find(">5<"), std::string::npos);
  EXPECT_NE(svg.find("energy (J)  (log scale)"), std::string::npos);
  // equal ratios get equal distances: 0.1 -> 1 spans the same height as 0.02 -> 0.2
  const std::regex tick("<text x='[0-9.]+' y='([0-9.]+)'>([0-9.]+)</text>");
  std::map<std::string, double> y;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tick); it != std::sregex_iterator();
       ++it)
    y[(*it)[2]] = std::stod((*it)[1]);
  ASSERT_TRUE(y.count("0.1") && y.count("1") && y.count("0.02") && y.count("0.2"));
  EXPECT_NEAR(y["0.1"] - y["1"], y["0.02"] - y["0.2"], 0.15);
}
