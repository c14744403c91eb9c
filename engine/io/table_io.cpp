#include "engine/io/table_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"
#include "engine/io/read_root.hpp"

namespace dynopt {

namespace fs = std::filesystem;

std::string formatValue(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

void writeRows(std::ostream& os, const Table& t, char sep) {
  for (size_t c = 0; c < t.columns.size(); ++c)
    os << (c ? std::string(1, sep) : "") << t.columns[c];
  os << '\n';
  for (int r = 0; r < t.rows(); ++r) {
    for (int c = 0; c < t.data.cols(); ++c)
      os << (c ? std::string(1, sep) : "") << formatValue(t.data(r, c));
    os << '\n';
  }
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

/// Splits a line; returns the fields and their 1-based start columns.
std::vector<std::pair<std::string, int>> split(const std::string& line, char sep) {
  std::vector<std::pair<std::string, int>> out;
  if (sep == ' ') {
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
      if (i >= line.size()) break;
      size_t j = i;
      while (j < line.size() && !(line[j] == ' ' || line[j] == '\t' || line[j] == '\r')) ++j;
      out.emplace_back(line.substr(i, j - i), static_cast<int>(i) + 1);
      i = j;
    }
    return out;
  }
  size_t start = 0;
  while (true) {
    const size_t k = line.find(sep, start);
    const std::string f =
        line.substr(start, k == std::string::npos ? std::string::npos : k - start);
    const size_t lead = f.find_first_not_of(" \t\r");
    out.emplace_back(trim(f), static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1);
    if (k == std::string::npos) break;
    start = k + 1;
  }
  return out;
}

[[noreturn]] void bad(const fs::path& f, int line, int col, const std::string& what) {
  throw InputError(f.string() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " +
                   what);
}

}  // namespace

void writeCsv(std::ostream& os, const Table& t) { writeRows(os, t, ','); }

void writeSto(std::ostream& os, const Table& t, const std::string& name) {
  os << name << '\n'
     << "version=1\n"
     << "nRows=" << t.rows() << '\n'
     << "nColumns=" << t.columns.size() << '\n'
     << "inDegrees=no\n"
     << "endheader\n";
  writeRows(os, t, '\t');
}

Table readTable(const fs::path& file) {
  if (!readAllowed(file))
    throw InputError(file.string() + ": outside the folder reads are confined to (" +
                     readRoot()->string() + ")");
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the file");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  size_t first = 0;
  // .sto: header up to "endheader"
  const auto eh = std::find_if(lines.begin(), lines.end(),
                               [](const std::string& l) { return trim(l) == "endheader"; });
  if (eh != lines.end()) {
    for (auto it = lines.begin(); it != eh; ++it)
      if (trim(*it) == "inDegrees=yes")
        bad(file, static_cast<int>(it - lines.begin()) + 1, 1,
            "inDegrees=yes is not supported (dynopt uses radians); convert the file");
    first = static_cast<size_t>(eh - lines.begin()) + 1;
  }
  // header: first non-empty, non-comment line
  while (first < lines.size() && (trim(lines[first]).empty() || trim(lines[first])[0] == '#'))
    ++first;
  if (first >= lines.size()) throw InputError(file.string() + ": no column header found");
  const std::string& header = lines[first];
  const char sep = header.find(',') != std::string::npos    ? ','
                   : header.find('\t') != std::string::npos ? '\t'
                                                            : ' ';
  Table t;
  for (const auto& [name, col] : split(header, sep)) {
    if (name.empty()) bad(file, static_cast<int>(first) + 1, col, "empty column name");
    if (indexOf(t.columns, name) >= 0)
      bad(file, static_cast<int>(first) + 1, col, "duplicate column '" + name + "'");
    t.columns.push_back(name);
  }
  std::string c0 = t.columns.front();
  std::transform(c0.begin(), c0.end(), c0.begin(), ::tolower);
  if (c0 != "time")
    bad(file, static_cast<int>(first) + 1, 1,
        "the first column must be 'time', got '" + t.columns.front() + "'");
  std::vector<std::vector<double>> rows;
  for (size_t i = first + 1; i < lines.size(); ++i) {
    const std::string tl = trim(lines[i]);
    if (tl.empty() || tl[0] == '#') continue;
    const auto f = split(lines[i], sep);
    const int ln = static_cast<int>(i) + 1;
    if (f.size() != t.columns.size())
      bad(file, ln, 1,
          "expected " + std::to_string(t.columns.size()) + " values, got " +
              std::to_string(f.size()));
    std::vector<double> r;
    for (const auto& [text, col] : f) {
      double v = 0.0;
      const char* b = text.data();
      const char* e = text.data() + text.size();
      if (b != e && *b == '+') ++b;
      const auto res = std::from_chars(b, e, v);
      if (res.ec != std::errc() || res.ptr != e || b == e || !std::isfinite(v))
        bad(file, ln, col, "'" + text + "' is not a finite number");
      r.push_back(v);
    }
    if (!rows.empty() && !(r[0] > rows.back()[0]))
      bad(file, ln, f[0].second, "time must be strictly increasing");
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw InputError(file.string() + ": the table has no data rows");
  t.data.resize(static_cast<int>(rows.size()), static_cast<int>(t.columns.size()));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) t.data(r, c) = rows[r][c];
  return t;
}

namespace {
Table tableOf(const Trajectory& tr, const std::vector<std::string>& names,
              const Eigen::MatrixXd& m) {
  Table t;
  t.columns.push_back("time");
  for (const auto& n : names) t.columns.push_back(n);
  t.data.resize(tr.size(), 1 + static_cast<int>(names.size()));
  for (int r = 0; r < tr.size(); ++r) {
    t.data(r, 0) = tr.time[r];
    for (int c = 0; c < static_cast<int>(names.size()); ++c) t.data(r, 1 + c) = m(r, c);
  }
  return t;
}
}  // namespace

Table stateTable(const Trajectory& tr) { return tableOf(tr, tr.state_names, tr.states); }
Table controlTable(const Trajectory& tr) { return tableOf(tr, tr.control_names, tr.controls); }
Table fullTable(const Trajectory& tr) {
  std::vector<std::string> names = tr.state_names;
  names.insert(names.end(), tr.control_names.begin(), tr.control_names.end());
  Eigen::MatrixXd m(tr.size(), names.size());
  if (tr.states.cols()) m.leftCols(tr.states.cols()) = tr.states;
  if (tr.controls.cols()) m.rightCols(tr.controls.cols()) = tr.controls;
  return tableOf(tr, names, m);
}

Trajectory trajectoryFromTables(const std::vector<Table>& tables,
                                const std::vector<std::string>& state_names,
                                const std::vector<std::string>& control_names,
                                int* matched_columns) {
  Trajectory tr;
  int matched = 0;
  if (tables.empty()) return tr;
  const Table& base = tables.front();
  tr.time.assign(base.data.col(0).data(), base.data.col(0).data() + base.rows());
  std::vector<std::vector<double>> scols, ccols;
  auto take = [&](const std::vector<std::string>& names, std::vector<std::string>& out_names,
                  std::vector<std::vector<double>>& cols) {
    for (const auto& n : names)
      for (const auto& t : tables) {
        const int c = indexOf(t.columns, n);
        if (c <= 0) continue;
        std::vector<double> tt(t.data.col(0).data(), t.data.col(0).data() + t.rows());
        std::vector<double> v(tr.time.size());
        for (size_t i = 0; i < tr.time.size(); ++i)
          v[i] = Trajectory::interpolate(tt, t.data, c, tr.time[i]);
        out_names.push_back(n);
        cols.push_back(std::move(v));
        ++matched;
        break;
      }
  };
  take(state_names, tr.state_names, scols);
  take(control_names, tr.control_names, ccols);
  tr.states.resize(tr.size(), static_cast<int>(scols.size()));
  tr.controls.resize(tr.size(), static_cast<int>(ccols.size()));
  for (size_t c = 0; c < scols.size(); ++c)
    for (int r = 0; r < tr.size(); ++r) tr.states(r, c) = scols[c][r];
  for (size_t c = 0; c < ccols.size(); ++c)
    for (int r = 0; r < tr.size(); ++r) tr.controls(r, c) = ccols[c][r];
  if (matched_columns) *matched_columns = matched;
  return tr;
}

}  // namespace dynopt
