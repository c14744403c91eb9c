// `dynopt import-osim` (app/cmd_import_osim.cpp over bodies/models/osim_conversion.hpp): its
// option checks (bad values exit 2 and write nothing), and the shipped model files equal a
// fresh conversion with the arguments recorded in their headers (needs ../shared/data).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "app/commands.hpp"
#include "tests/support/model_files.hpp"
#include "tests/support/test_files.hpp"

namespace dynopt {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

using testing::kGait10;
using testing::kGait2354;
using testing::kJumper;
using testing::kModels;

/// The exact arguments the shipped files were made with (see their headers).
const std::vector<std::string> kFullbodyArgs = {
    "--contacts-from", kJumper,
    "--fit-range-deg", "hip_flexion_?=-30,90",
    "--fit-range-deg", "hip_adduction_?=-50,30",
    "--fit-range-deg", "hip_rotation_?=-45,45",
    "--fit-range-deg", "lumbar_extension=-75,25",
    "--fit-range-deg", "lumbar_bending=-45,45",
    "--fit-range-deg", "lumbar_rotation=-45,45",
    "--fit-target", "0.8",
    "--passive-moments", "anderson1999"};
const std::vector<std::string> kPlanarArgs = {"--contacts-from", kJumper, "--fit-range-deg",
                                              "hip_flexion_?=-30,90", "--passive-moments",
                                              "anderson1999"};

/// `dynopt import-osim IN -o OUT EXTRA...`, in this process.
int runImport(const std::string& in, const std::string& out, std::vector<std::string> extra) {
  std::vector<std::string> args = {in, "-o", out};
  args.insert(args.end(), extra.begin(), extra.end());
  return app::cmdImportOsim(args);
}

TEST(OsimImport, FitTargetMustBeAFractionInZeroOne) {
  // checked before the input is read: bad values exit 2 and write nothing
  const std::string out = (fs::temp_directory_path() / "dynopt_fit_target.yaml").string();
  fs::remove(out);
  for (const char* bad : {"abc", "0", "-0.5", "1.5", "0.8x", ""})
    EXPECT_EQ(runImport("no_such_model.osim", out, {"--fit-target", bad}), 2) << bad;
  EXPECT_EQ(runImport("no_such_model.osim", out, {"--fit-target"}), 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(ShippedModels, EqualFreshConversions) {
  SKIP_WITHOUT_SHARED();
  const fs::path dir = fs::temp_directory_path() / "dynopt_fresh_models";
  fs::create_directories(dir);
  for (const auto& [name, in, args] :
       {std::tuple{std::string("fullbody_23dof_54mus.yaml"), kGait2354, kFullbodyArgs},
        std::tuple{std::string("planar_10dof_18mus.yaml"), kGait10, kPlanarArgs}}) {
    const std::string out = (dir / name).string();
    ASSERT_EQ(runImport(in, out, args), 0);
    const std::string fresh = slurp(out), shipped = slurp(kModels + "/" + name);
    if (fresh != shipped) {
      std::istringstream a(fresh), b(shipped);
      std::string la, lb;
      int line = 1;
      while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
      ADD_FAILURE() << name << " differs from a fresh conversion at line " << line;
    }
  }
}

}  // namespace
}  // namespace dynopt
