/// \file task_args.cpp
#include "app/task_args.hpp"

#include <cmath>

#include "engine/core/error.hpp"
#include "engine/core/names.hpp"

namespace dynopt::app {

TaskArgs parseTaskArgs(const std::vector<std::string>& a, bool allow_run_options) {
  TaskArgs t;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string& s = a[i];
    auto value = [&](const std::string& opt) -> std::string {
      if (i + 1 >= a.size()) throw InputError("option " + opt + " needs a value");
      return a[++i];
    };
    if (s == "-h" || s == "--help") {
      t.help = true;
    } else if (s == "--set") {
      t.sets.push_back(value(s));
    } else if (s.rfind("--set=", 0) == 0) {
      t.sets.push_back(s.substr(6));
    } else if (s == "--check-derivatives") {
      t.check_derivatives = true;
    } else if (allow_run_options && (s == "-o" || s == "--output")) {
      t.output = value(s);
    } else if (allow_run_options && s.rfind("--output=", 0) == 0) {
      t.output = s.substr(9);
    } else if (allow_run_options && s == "--force") {
      t.force = true;
    } else if (!s.empty() && s[0] == '-' && s != "-") {
      std::vector<std::string> opts = {"--set", "--check-derivatives", "--help"};
      if (allow_run_options) opts.insert(opts.end(), {"--output", "--force"});
      throw InputError("unknown option '" + s + "'" + didYouMean(s, opts));
    } else if (t.file.empty()) {
      t.file = s;
    } else {
      throw InputError("unexpected argument '" + s + "' (one task file only)");
    }
  }
  if (!t.help && t.file.empty()) throw InputError("missing the task file (TASK.yaml)");
  return t;
}

std::optional<double> parseFiniteNumber(const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace dynopt::app
