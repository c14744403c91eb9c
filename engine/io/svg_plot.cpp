/// \file svg_plot.cpp
#include "engine/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace dynopt {

namespace {

/// Digits 0-9 in a label, not counting leading zeros.
int significantDigits(const std::string& s) {
  int n = 0;
  bool lead = true;
  for (char c : s) {
    if (c == 'e' || c == 'E') break;
    if (c < '0' || c > '9') continue;
    if (lead && c == '0') continue;
    lead = false;
    ++n;
  }
  return n;
}

/// Coordinates in the SVG (pixels, 1 decimal).
std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

/// Approximate width (px) of text in the 12 px sans-serif the plot uses.
double textWidth(const std::string& s) { return 6.8 * static_cast<double>(s.size()); }

}  // namespace

std::string xmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '\'': o += "&apos;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string axisNote(const AxisTicks& t) {
  std::string n;
  if (t.exponent) n += "x 1e" + std::to_string(t.exponent);
  if (t.offset != 0.0)
    n += std::string(n.empty() ? "" : ", ") + (t.offset > 0 ? "+" : "") +
         formatSignificant(t.offset, 10);
  return n.empty() ? n : "  (ticks " + n + ")";
}

std::string formatSignificant(double v, int digits) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (v == 0.0) return "0";
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  std::string s = b;
  // drop trailing zeros of a fraction ("%g" keeps none, but be safe with exponents)
  const size_t e = s.find_first_of("eE");
  std::string mant = s.substr(0, e), ex = e == std::string::npos ? "" : s.substr(e);
  if (mant.find('.') != std::string::npos) {
    while (!mant.empty() && mant.back() == '0') mant.pop_back();
    if (!mant.empty() && mant.back() == '.') mant.pop_back();
  }
  if (!ex.empty()) {  // "e-05" -> "e-5"
    std::string sign = ex.size() > 1 && (ex[1] == '-' || ex[1] == '+') ? ex.substr(1, 1) : "";
    std::string digs = ex.substr(1 + sign.size());
    while (digs.size() > 1 && digs[0] == '0') digs.erase(0, 1);
    ex = "e" + (sign == "-" ? sign : "") + digs;
  }
  return mant + ex;
}

AxisTicks niceTicks(double lo, double hi, int target) {
  AxisTicks t;
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {  // one value: unit range around it
    const double a = lo == 0.0 ? 1.0 : std::pow(10.0, std::floor(std::log10(std::abs(lo))));
    lo -= 0.5 * a;
    hi += 0.5 * a;
  }
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  t.step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * mag;
  // ends at multiples of the step (a little slack against rounding of lo / step)
  const double k0 = std::floor(lo / t.step + 1e-9), k1 = std::ceil(hi / t.step - 1e-9);
  t.lo = k0 * t.step;
  t.hi = k1 * t.step;
  for (double k = k0; k <= k1 + 0.5; k += 1.0) {
    const double v = k * t.step;
    t.values.push_back(std::abs(v) < 1e-9 * t.step ? 0.0 : v);
  }
  // a range narrow against its distance from 0 would need 5 or more digits per label: label
  // the distance from the first tick instead (the axis label gives the offset)
  // (a label has floor(log10 |v|) - floor(log10 step) + 1 significant digits)
  const double far = std::max(std::abs(t.lo), std::abs(t.hi));
  if (std::floor(std::log10(far) + 1e-9) - std::floor(std::log10(t.step) + 1e-9) >= 4)
    t.offset = t.lo;
  // common power of ten (multiple of 3) for very large or very small ticks
  const double top = std::max(std::abs(t.lo - t.offset), std::abs(t.hi - t.offset));
  if (top >= 1e4 || top < 1e-2)
    t.exponent = static_cast<int>(std::floor(std::log10(top) / 3.0)) * 3;
  const double s = t.step / std::pow(10.0, t.exponent);
  t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(s) + 1e-9)));
  return t;
}

std::string tickLabel(double v, const AxisTicks& t) {
  const double x = (v - t.offset) / std::pow(10.0, t.exponent);
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", t.decimals, x);
  std::string s = b;
  if (s == "-0" || (s.rfind("-0.", 0) == 0 && s.find_first_not_of("-0.") == std::string::npos))
    s.erase(0, 1);
  if (significantDigits(s) > 4) s = formatSignificant(x, 4);
  return s;
}

std::string renderSvgPlot(const SvgPlot& plot) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& sr : plot.series)
    for (const auto& [x, y] : sr.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  const AxisTicks tx = niceTicks(x0, x1, 6), ty = niceTicks(y0, y1, 5);
  std::vector<std::string> ylabels, xlabels;
  double ywidth = 0.0;
  for (double v : ty.values) {
    ylabels.push_back(tickLabel(v, ty));
    ywidth = std::max(ywidth, textWidth(ylabels.back()));
  }
  for (double v : tx.values) xlabels.push_back(tickLabel(v, tx));
  double legend = 0.0;
  for (const auto& sr : plot.series) legend = std::max(legend, textWidth(sr.name));
  const std::string ylab = plot.ylabel + axisNote(ty), xlab = plot.xlabel + axisNote(tx);
  // margins: y label band (rotated, 16 px) + gap + tick labels + tick marks
  const double L = 16 + 10 + ywidth + 10, R = 30 + 30 + legend, T = 44, B = 56;
  const double W = std::max(640.0, L + 460 + R), H = 440;
  const auto X = [&](double x) { return L + (x - tx.lo) / (tx.hi - tx.lo) * (W - L - R); };
  const auto Y = [&](double y) { return H - B - (y - ty.lo) / (ty.hi - ty.lo) * (H - T - B); };
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                  "#8c564b", "#e377c2", "#17becf"};
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << px(W) << "' height='" << px(H)
    << "' viewBox='0 0 " << px(W) << " " << px(H)
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n";
  s << "<text x='" << px((L + W - R) / 2) << "' y='24' text-anchor='middle' font-size='15'>"
    << xmlEscape(plot.title) << "</text>\n";
  for (size_t k = 0; k < ty.values.size(); ++k) {
    const double y = Y(ty.values[k]);
    s << "<line x1='" << px(L) << "' y1='" << px(y) << "' x2='" << px(W - R) << "' y2='" << px(y)
      << "' stroke='#e3e3e3'/>\n<line x1='" << px(L - 5) << "' y1='" << px(y) << "' x2='"
      << px(L) << "' y2='" << px(y) << "' stroke='black'/>\n<text x='" << px(L - 8) << "' y='"
      << px(y + 4) << "' text-anchor='end'>" << ylabels[k] << "</text>\n";
  }
  for (size_t k = 0; k < tx.values.size(); ++k) {
    const double x = X(tx.values[k]);
    s << "<line x1='" << px(x) << "' y1='" << px(T) << "' x2='" << px(x) << "' y2='"
      << px(H - B) << "' stroke='#f0f0f0'/>\n<line x1='" << px(x) << "' y1='" << px(H - B)
      << "' x2='" << px(x) << "' y2='" << px(H - B + 5) << "' stroke='black'/>\n<text x='"
      << px(x) << "' y='" << px(H - B + 19) << "' text-anchor='middle'>" << xlabels[k]
      << "</text>\n";
  }
  s << "<rect x='" << px(L) << "' y='" << px(T) << "' width='" << px(W - L - R) << "' height='"
    << px(H - T - B) << "' fill='none' stroke='black'/>\n";
  s << "<text x='" << px((L + W - R) / 2) << "' y='" << px(H - 14)
    << "' text-anchor='middle'>" << xmlEscape(xlab) << "</text>\n";
  s << "<text transform='translate(18," << px((T + H - B) / 2)
    << ") rotate(-90)' text-anchor='middle'>" << xmlEscape(ylab) << "</text>\n";
  for (size_t li = 0; li < plot.series.size(); ++li) {
    const auto& sr = plot.series[li];
    const char* col = colours[li % 8];
    std::string d;  // one "M ... L ..." run per stretch of finite points (gaps stay open)
    bool pen = false;
    int best = -1;
    for (size_t k = 0; k < sr.points.size(); ++k) {
      const auto [x, y] = sr.points[k];
      if (!std::isfinite(x) || !std::isfinite(y)) {
        pen = false;
        continue;
      }
      d += std::string(d.empty() ? "" : " ") + (pen ? "L" : "M") + px(X(x)) + "," + px(Y(y));
      pen = true;
      if (best < 0 || y < sr.points[best].second) best = static_cast<int>(k);
      s << "<circle cx='" << px(X(x)) << "' cy='" << px(Y(y)) << "' r='2.5' fill='" << col
        << "'/>\n";
    }
    if (!d.empty())
      s << "<path d='" << d << "' fill='none' stroke='" << col << "' stroke-width='2'/>\n";
    if (plot.mark_min && best >= 0) {
      const auto [bx, by] = sr.points[best];
      s << "<circle cx='" << px(X(bx)) << "' cy='" << px(Y(by)) << "' r='7' fill='none' stroke='"
        << col << "' stroke-width='2'/>\n<text x='" << px(X(bx)) << "' y='" << px(Y(by) - 11)
        << "' text-anchor='middle' fill='" << col << "'>min at " << formatSignificant(bx)
        << "</text>\n";
    }
    const double ly = T + 18.0 * static_cast<double>(li) + 10;
    s << "<line x1='" << px(W - R + 14) << "' y1='" << px(ly) << "' x2='" << px(W - R + 34)
      << "' y2='" << px(ly) << "' stroke='" << col << "' stroke-width='2'/>\n<text x='"
      << px(W - R + 38) << "' y='" << px(ly + 4) << "'>" << xmlEscape(sr.name) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}


namespace {

/// Sequential colour for t in [0, 1]: piecewise-linear through five anchors (dark blue, blue,
/// teal, green, yellow).
std::string heatColour(double t) {
  static const double a[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98},
                                 {253, 231, 37}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x",
                static_cast<int>(std::lround(a[i][0] + f * (a[i + 1][0] - a[i][0]))),
                static_cast<int>(std::lround(a[i][1] + f * (a[i + 1][1] - a[i][1]))),
                static_cast<int>(std::lround(a[i][2] + f * (a[i + 1][2] - a[i][2]))));
  return buf;
}

}  // namespace

std::string renderSvgHeatMap(const SvgHeatMap& m) {
  const int nc = static_cast<int>(m.x.size()), nr = static_cast<int>(m.y.size());
  double z0 = 1e300, z1 = -1e300;
  for (const auto& row : m.z)
    for (double v : row)
      if (std::isfinite(v)) z0 = std::min(z0, v), z1 = std::max(z1, v);
  if (z0 > z1) z0 = 0.0, z1 = 1.0;
  AxisTicks tz = niceTicks(z0, z1, 5);
  const bool log = m.log_scale && z0 > 0.0;
  if (log) {  // 1-2-5 values bracketing [z0, z1]
    auto below = [](double v) {
      const double e = std::pow(10.0, std::floor(std::log10(v)));
      for (double k : {5.0, 2.0, 1.0})
        if (k * e <= v * (1 + 1e-12)) return k * e;
      return e;
    };
    auto above = [](double v) {
      const double e = std::pow(10.0, std::floor(std::log10(v)));
      for (double k : {1.0, 2.0, 5.0, 10.0})
        if (k * e >= v * (1 - 1e-12)) return k * e;
      return 10.0 * e;
    };
    tz.lo = below(z0);
    tz.hi = above(z1);
    if (tz.hi <= tz.lo) tz.hi = 2.0 * tz.lo;
    tz.values.clear();
    for (double e = std::pow(10.0, std::floor(std::log10(tz.lo))); e <= tz.hi * 1.0001; e *= 10.0)
      for (double k : {1.0, 2.0, 5.0})
        if (k * e >= tz.lo * (1 - 1e-9) && k * e <= tz.hi * (1 + 1e-9)) tz.values.push_back(k * e);
  }
  // position of a value along the bar, in [0, 1]
  const auto frac = [&](double v) {
    return log ? (std::log(v) - std::log(tz.lo)) / (std::log(tz.hi) - std::log(tz.lo))
               : (v - tz.lo) / (tz.hi - tz.lo);
  };
  const auto label = [&](double v) { return log ? formatSignificant(v, 3) : tickLabel(v, tz); };
  double ywidth = 0.0;
  for (double v : m.y) ywidth = std::max(ywidth, textWidth(formatSignificant(v)));
  double zwidth = 0.0;
  for (double v : tz.values) zwidth = std::max(zwidth, textWidth(label(v)));
  const double cw = std::max(52.0, 560.0 / std::max(1, nc));
  const double ch = std::max(34.0, 300.0 / std::max(1, nr));
  const double L = 16 + 10 + ywidth + 10, T = 44, B = 80;
  const double gw = cw * nc, gh = ch * nr;
  const double barx = L + gw + 24, R = 24 + 18 + 8 + zwidth + 30;
  const double W = L + gw + R, H = T + gh + B;
  const auto colour = [&](double v) { return heatColour(frac(v)); };
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << px(W) << "' height='" << px(H)
    << "' viewBox='0 0 " << px(W) << " " << px(H)
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n";
  s << "<text x='" << px(L + gw / 2) << "' y='24' text-anchor='middle' font-size='15'>"
    << xmlEscape(m.title) << "</text>\n";
  // cells: row 0 at the bottom
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < nc; ++c) {
      const double v = r < static_cast<int>(m.z.size()) && c < static_cast<int>(m.z[r].size())
                           ? m.z[r][c]
                           : std::nan("");
      const double x = L + c * cw, y = T + (nr - 1 - r) * ch;
      const bool ok = std::isfinite(v);
      s << "<rect x='" << px(x) << "' y='" << px(y) << "' width='" << px(cw) << "' height='"
        << px(ch) << "' fill='" << (ok ? colour(v) : std::string("#d0d0d0"))
        << "' stroke='white'/>\n";
      const double t = ok ? frac(v) : 1.0;
      s << "<text x='" << px(x + cw / 2) << "' y='" << px(y + ch / 2 + 4)
        << "' text-anchor='middle' font-size='10' fill='" << (t < 0.6 ? "white" : "black")
        << "'>" << (ok ? formatSignificant(v, 3) : std::string("no result")) << "</text>\n";
    }
  for (const auto& mk : m.marks) {
    if (mk.col < 0 || mk.col >= nc || mk.row < 0 || mk.row >= nr) continue;
    const double cx = L + (mk.col + 0.5) * cw, cy = T + (nr - 1 - mk.row + 0.5) * ch;
    if (mk.style == 0)
      s << "<circle cx='" << px(cx) << "' cy='" << px(cy) << "' r='" << px(std::min(cw, ch) * 0.42)
        << "' fill='none' stroke='#d62728' stroke-width='3'/>\n";
    else
      s << "<rect x='" << px(cx - cw / 2 + 3) << "' y='" << px(cy - ch / 2 + 3) << "' width='"
        << px(cw - 6) << "' height='" << px(ch - 6)
        << "' fill='none' stroke='white' stroke-width='2' stroke-dasharray='5,3'/>\n";
  }
  // axes: grid values as tick labels
  for (int c = 0; c < nc; ++c)
    s << "<text x='" << px(L + (c + 0.5) * cw) << "' y='" << px(T + gh + 18)
      << "' text-anchor='middle'>" << xmlEscape(formatSignificant(m.x[c])) << "</text>\n";
  for (int r = 0; r < nr; ++r)
    s << "<text x='" << px(L - 8) << "' y='" << px(T + (nr - 1 - r + 0.5) * ch + 4)
      << "' text-anchor='end'>" << xmlEscape(formatSignificant(m.y[r])) << "</text>\n";
  s << "<rect x='" << px(L) << "' y='" << px(T) << "' width='" << px(gw) << "' height='"
    << px(gh) << "' fill='none' stroke='black'/>\n";
  s << "<text x='" << px(L + gw / 2) << "' y='" << px(T + gh + 38)
    << "' text-anchor='middle'>" << xmlEscape(m.xlabel) << "</text>\n";
  s << "<text transform='translate(18," << px(T + gh / 2) << ") rotate(-90)' text-anchor='middle'>"
    << xmlEscape(m.ylabel) << "</text>\n";
  // legend of the marks, below the axis label
  const double ly = T + gh + 62;
  s << "<circle cx='" << px(L + 8) << "' cy='" << px(ly - 4)
    << "' r='6' fill='none' stroke='#d62728' stroke-width='3'/>\n<text x='" << px(L + 20)
    << "' y='" << px(ly) << "'>" << xmlEscape(m.mark_names.size() > 0 ? m.mark_names[0] : "")
    << "</text>\n";
  const double lx2 = L + 30 + textWidth(m.mark_names.size() > 0 ? m.mark_names[0] : "");
  s << "<rect x='" << px(lx2) << "' y='" << px(ly - 11) << "' width='16' height='14' "
       "fill='#21918c' stroke='white' stroke-width='2' stroke-dasharray='5,3'/>\n<text x='"
    << px(lx2 + 22) << "' y='" << px(ly) << "'>"
    << xmlEscape(m.mark_names.size() > 1 ? m.mark_names[1] : "") << "</text>\n";
  // colour bar with 1-2-5 ticks
  const int steps = 40;
  for (int k = 0; k < steps; ++k) {
    const double t0 = static_cast<double>(k) / steps;
    s << "<rect x='" << px(barx) << "' y='" << px(T + gh * (1.0 - t0 - 1.0 / steps))
      << "' width='18' height='" << px(gh / steps + 0.5) << "' fill='"
      << heatColour(t0 + 0.5 / steps) << "'/>\n";
  }
  s << "<rect x='" << px(barx) << "' y='" << px(T) << "' width='18' height='" << px(gh)
    << "' fill='none' stroke='black'/>\n";
  for (double v : tz.values) {
    const double y = T + gh * (1.0 - frac(v));
    s << "<line x1='" << px(barx + 18) << "' y1='" << px(y) << "' x2='" << px(barx + 23)
      << "' y2='" << px(y) << "' stroke='black'/>\n<text x='" << px(barx + 26) << "' y='"
      << px(y + 4) << "'>" << label(v) << "</text>\n";
  }
  s << "<text transform='translate(" << px(W - 10) << "," << px(T + gh / 2)
    << ") rotate(-90)' text-anchor='middle'>"
    << xmlEscape(m.zlabel + (log ? std::string("  (log scale)") : axisNote(tz)))
    << "</text>\n";
  s << "</svg>\n";
  return s.str();
}

}  // namespace dynopt
