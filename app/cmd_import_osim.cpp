/// \file cmd_import_osim.cpp
/// `dynopt import-osim IN.osim -o OUT.yaml [--add-foot-contacts] [--contacts-from OTHER.osim]
/// [--fit-range-deg GLOB=MIN,MAX ...] [--fit-range GLOB=MIN,MAX ...] [--fit-target FRACTION]
/// [--passive-moments SET] [--no-fit]`: the options of bodies::convertOsimModel
/// (bodies/models/osim_conversion.hpp), the command line recorded in the file, and the printed
/// summary. Errors print "import-osim: ..." and exit 2.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/commands.hpp"
#include "bodies/models/model_summary.hpp"
#include "bodies/models/osim_conversion.hpp"
#include "engine/core/error.hpp"

namespace dynopt::app {

namespace {

const char* const kUsage =
    "usage: dynopt import-osim IN.osim -o OUT.yaml [--add-foot-contacts] "
    "[--contacts-from OTHER.osim] [--fit-range-deg GLOB=MIN,MAX ...] [--fit-range GLOB=MIN,MAX "
    "...] [--fit-target FRACTION] [--passive-moments SET] [--no-fit]\n"
    "  --fit-target: the path surrogates' validation error must stay below FRACTION x the\n"
    "  fit tolerance (path_fitting.target_fraction, default 0.5; in (0, 1])\n"
    "  --passive-moments: add published passive joint moments as coordinate_limits\n"
    "  (SET: anderson1999, the Anderson & Pandy model's; see passive_moments.hpp)\n";

/// "GLOB=MIN,MAX" (rad, or deg when `deg`) as a fitting range. \throws InputError
bodies::FitRangeOverride parseFitRange(const std::string& text, bool deg) {
  const std::string label = "--fit-range '" + text + "'";
  const auto eq = text.find('='), comma = text.find(',');
  if (eq == std::string::npos || comma == std::string::npos || comma < eq)
    throw InputError(label + ": expected GLOB=MIN,MAX");
  char* end = nullptr;
  const std::string a = text.substr(eq + 1, comma - eq - 1), b = text.substr(comma + 1);
  const double lo = std::strtod(a.c_str(), &end);
  if (end == a.c_str() || *end) throw InputError(label + ": bad MIN");
  const double hi = std::strtod(b.c_str(), &end);
  if (end == b.c_str() || *end) throw InputError(label + ": bad MAX");
  if (!(hi > lo)) throw InputError(label + ": MIN must be below MAX");
  const double k = deg ? M_PI / 180.0 : 1.0;
  return {text.substr(0, eq), lo * k, hi * k, label};
}

}  // namespace

int cmdImportOsim(const Args& args) {
  std::string in, out, contacts_from;
  std::vector<std::pair<std::string, bool>> fit_ranges;  // (text, degrees)
  bool add_feet = false, fit = true;
  std::string fit_target;  // as given (recorded in the file's provenance line)
  std::string passive;     // passive-moment set, "" = none
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&](std::string& v) {
      if (++i >= args.size()) return false;
      v = args[i];
      return true;
    };
    if (a == "-o" || a == "--output") {
      if (!value(out)) {
        std::cerr << kUsage;
        return kExitInput;
      }
    } else if (a == "--add-foot-contacts") {
      add_feet = true;
    } else if (a == "--contacts-from") {
      if (!value(contacts_from)) {
        std::cerr << kUsage;
        return kExitInput;
      }
    } else if (a == "--fit-range" || a == "--fit-range-deg") {
      std::string text;
      if (!value(text)) {
        std::cerr << kUsage;
        return kExitInput;
      }
      fit_ranges.emplace_back(text, a == "--fit-range-deg");
    } else if (a == "--fit-target") {
      if (!value(fit_target)) {
        std::cerr << kUsage;
        return kExitInput;
      }
      char* end = nullptr;
      const double f = std::strtod(fit_target.c_str(), &end);
      if (end == fit_target.c_str() || *end != '\0' || !(f > 0.0 && f <= 1.0)) {
        std::cerr << "import-osim: --fit-target '" << fit_target
                  << "': expected a number in (0, 1]\n";
        return kExitInput;
      }
    } else if (a == "--passive-moments") {
      if (!value(passive)) {
        std::cerr << kUsage;
        return kExitInput;
      }
      if (passive != "anderson1999") {
        std::cerr << "import-osim: --passive-moments '" << passive
                  << "': unknown set; expected anderson1999\n";
        return kExitInput;
      }
    } else if (a == "--no-fit") {
      fit = false;
    } else if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return kExitOk;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "import-osim: unknown option '" << a << "'\n" << kUsage;
      return kExitInput;
    } else if (in.empty()) {
      in = a;
    } else {
      std::cerr << "import-osim: more than one input file\n" << kUsage;
      return kExitInput;
    }
  }
  if (in.empty() || out.empty()) {
    std::cerr << kUsage;
    return kExitInput;
  }
  try {
    namespace fs = std::filesystem;
    bodies::OsimConversion c;
    c.input = in;
    c.output = out;
    c.add_foot_contacts = add_feet;
    c.contacts_from = contacts_from;
    c.fit = fit;
    c.command = "dynopt import-osim " + fs::path(in).filename().string() + " -o " +
                fs::path(out).filename().string();
    if (add_feet) c.command += " --add-foot-contacts";
    if (!contacts_from.empty())
      c.command += " --contacts-from " + fs::path(contacts_from).filename().string();
    for (const auto& [t, deg] : fit_ranges) {
      c.command += (deg ? " --fit-range-deg " : " --fit-range ") + t;
      c.fit_ranges.push_back(parseFitRange(t, deg));
    }
    if (!fit_target.empty()) {
      c.command += " --fit-target " + fit_target;
      c.fit_target = std::strtod(fit_target.c_str(), nullptr);
    }
    if (!passive.empty()) c.command += " --passive-moments " + passive;
    c.passive_moments = passive;
    const bodies::ModelDescription d =
        bodies::convertOsimModel(c, [](const std::string& l) {
          std::cerr << "import-osim: " << l << "\n";
        });
    std::cout << bodies::modelSummary(d);
    std::cout << "wrote " << out << "\n";
  } catch (const InputError& e) {
    std::cerr << "import-osim: " << e.what() << "\n";
    return kExitInput;
  }
  return kExitOk;
}

}  // namespace dynopt::app
