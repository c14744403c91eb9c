/// \file nlp_point_io.cpp
#include "engine/io/nlp_point_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "engine/core/error.hpp"
#include "engine/io/read_root.hpp"

namespace dynopt {

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string nlpPointCsv(const NamedNlpPoint& p, const std::string& task_name) {
  const NlpPoint& q = p.point;
  if (p.variables.size() != q.x.size() || q.z_lower.size() != q.x.size() ||
      q.z_upper.size() != q.x.size() || p.constraints.size() != q.lambda.size())
    throw InternalError("nlpPointCsv: names and values differ in size");
  std::string s = "# dynopt NLP point of task " + task_name + ": " +
                  std::to_string(q.x.size()) + " variables, " + std::to_string(q.lambda.size()) +
                  " constraints (solver variables; problem.guess.nlp_point warm-starts from it)\n"
                  "kind,value,z_lower,z_upper,name\n";
  s.reserve(s.size() + 80 * (q.x.size() + q.lambda.size()));
  for (size_t j = 0; j < q.x.size(); ++j)
    s += "x," + num(q.x[j]) + "," + num(q.z_lower[j]) + "," + num(q.z_upper[j]) + "," +
         p.variables[j] + "\n";
  for (size_t i = 0; i < q.lambda.size(); ++i)
    s += "g," + num(q.lambda[i]) + ",,," + p.constraints[i] + "\n";
  return s;
}

NamedNlpPoint readNlpPoint(const std::filesystem::path& file) {
  if (!readAllowed(file))
    throw InputError(file.string() + ": outside the folder reads are confined to (" +
                     readRoot()->string() + ")");
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the NLP point file");
  NamedNlpPoint p;
  std::string line;
  int ln = 0;
  bool header = false;
  auto fail = [&](const std::string& what) -> void {
    throw InputError(file.string() + ":" + std::to_string(ln) + ": " + what);
  };
  auto field = [&](std::string& rest, bool allow_empty) {
    const auto c = rest.find(',');
    if (c == std::string::npos) fail("expected kind,value,z_lower,z_upper,name");
    std::string f = rest.substr(0, c);
    rest.erase(0, c + 1);
    if (f.empty()) {
      if (!allow_empty) fail("a value is missing");
      return 0.0;
    }
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(f, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != f.size() || !std::isfinite(v)) fail("'" + f + "' is not a finite number");
    return v;
  };
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "kind,value,z_lower,z_upper,name")
        fail("expected the header 'kind,value,z_lower,z_upper,name'");
      header = true;
      continue;
    }
    const auto c = line.find(',');
    const std::string kind = c == std::string::npos ? line : line.substr(0, c);
    std::string rest = c == std::string::npos ? "" : line.substr(c + 1);
    if (kind == "x") {
      if (!p.constraints.empty()) fail("a variable row (x) after the constraint rows (g)");
      const double x = field(rest, false), zl = field(rest, false), zu = field(rest, false);
      if (zl < 0.0 || zu < 0.0) fail("bound multipliers must be >= 0");
      if (rest.empty()) fail("the variable has no name");
      p.point.x.push_back(x);
      p.point.z_lower.push_back(zl);
      p.point.z_upper.push_back(zu);
      p.variables.push_back(rest);
    } else if (kind == "g") {
      const double lam = field(rest, false);
      field(rest, true);
      field(rest, true);
      if (rest.empty()) fail("the constraint has no name");
      p.point.lambda.push_back(lam);
      p.constraints.push_back(rest);
    } else {
      fail("unknown row kind '" + kind + "' (x or g)");
    }
  }
  if (p.point.x.empty()) {
    ln = std::max(ln, 1);
    fail("no variable rows");
  }
  return p;
}

std::string nlpPointMismatch(const NamedNlpPoint& p, const Nlp& nlp) {
  const int n = nlp.numVariables();
  if (static_cast<int>(p.variables.size()) != n)
    return "it has " + std::to_string(p.variables.size()) + " variables, this NLP " +
           std::to_string(n) + " (another mesh or task?)";
  for (int j = 0; j < n; ++j)
    if (p.variables[j] != nlp.variableName(j))
      return "variable " + std::to_string(j) + " is '" + p.variables[j] + "' there and '" +
             nlp.variableName(j) + "' here";
  return "";
}

int alignConstraints(NamedNlpPoint& p, const Nlp& nlp) {
  const int m = nlp.numConstraints();
  std::unordered_map<std::string, double> by_name;
  for (size_t i = 0; i < p.constraints.size(); ++i)
    by_name.emplace(p.constraints[i], p.point.lambda[i]);
  std::vector<double> lambda(m, 0.0);
  std::vector<std::string> names(m);
  int matched = 0;
  for (int i = 0; i < m; ++i) {
    names[i] = nlp.constraintName(i);
    if (auto it = by_name.find(names[i]); it != by_name.end()) {
      lambda[i] = it->second;
      ++matched;
    }
  }
  p.point.lambda = std::move(lambda);
  p.constraints = std::move(names);
  return matched;
}

}  // namespace dynopt
