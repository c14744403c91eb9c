// Replays the committed fuzz corpus (tests/fuzz/corpus/<target>/: the inputs that once crashed,
// hung or leaked under scripts/fuzz.sh, and a few seeds) through the harnesses' own entry
// point, app/fuzz_inputs.hpp: every input must be accepted (0) or rejected as bad input (2)
// with nothing but an InputError, within a second; the hand-written seeds (seed-*) must be
// accepted.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "app/fuzz_inputs.hpp"
#include "tests/support/test_files.hpp"

namespace dynopt::app {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(DYNOPT_SOURCE_DIR) / "tests/fuzz/corpus";

class FuzzCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzCorpus, EveryInputIsAcceptedOrRejectedCleanly) {
  const std::string target = GetParam();
  const fs::path folder = kCorpus / target;
  ASSERT_TRUE(fs::is_directory(folder)) << folder << " is missing";
  testing::TempDir tmp("dynopt_fuzz_replay");
  int inputs = 0;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    const std::string data = testing::slurp(e.path());
    const auto t0 = std::chrono::steady_clock::now();
    int code = -1;
    std::string why;
    try {
      code = fuzzOne(target, data, tmp.path / "in", &why);
    } catch (const std::exception& ex) {
      ADD_FAILURE() << e.path() << ": escaped with " << ex.what();
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(code == 0 || code == 2) << e.path() << ": returned " << code;
    if (e.path().filename().string().starts_with("seed-")) {
      EXPECT_EQ(code, 0) << e.path() << ": a seed must be a valid input: " << why;
    }
    EXPECT_LT(s, 1.0) << e.path() << " took " << s << " s";
    ++inputs;
  }
  EXPECT_GT(inputs, 0) << "no inputs in " << folder;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus, ::testing::ValuesIn(fuzzTargets()),
                         [](const auto& info) { return info.param; });

TEST(FuzzInputs, UnknownTargetIsAnInputError) {
  testing::TempDir tmp("dynopt_fuzz_replay");
  EXPECT_THROW(fuzzOne("nope", "", tmp.path / "in"), InputError);
}

TEST(FuzzInputs, TaskFragmentsAndOverridesAreApplied) {
  // a valid task whose final time comes from a fragment, then an override that breaks it
  testing::TempDir tmp("dynopt_fuzz_replay");
  const std::string task = testing::doubleIntegratorTask("") + "include: t.yaml\n";
  EXPECT_EQ(fuzzOne("task", task + "%%file t.yaml\nname: frag\n", tmp.path / "in"), 0);
  EXPECT_EQ(fuzzOne("task", task + "%%file t.yaml\nname: [1\n", tmp.path / "in"), 2);
  EXPECT_EQ(fuzzOne("task", task + "%%file t.yaml\nname: x\n%%set problem.time.final=-1\n",
                    tmp.path / "in"),
            2);
}

TEST(FuzzInputs, ReadsStayInsideTheScratchFolder) {
  // a file beside the scratch folder, which a fuzzed include, sweep task or guess file names
  testing::TempDir tmp("dynopt_fuzz_replay");
  tmp.write("outside.yaml", "name: outside\n");
  tmp.write("outside.csv", "time,x,v,u\n0,0,0,0\n1,1,0,0\n");
  const std::string task = testing::doubleIntegratorTask("");
  auto expectConfined = [&](const std::string& target, const std::string& input) {
    std::string why;
    EXPECT_EQ(fuzzOne(target, input, tmp.path / "in", &why), 2) << input;
    EXPECT_NE(why.find("outside the folder reads are confined to"), std::string::npos) << why;
  };
  expectConfined("task", task + "include: ../outside.yaml\n");
  expectConfined("task", task + "include: " + (tmp.path / "outside.yaml").string() + "\n");
  expectConfined("task", "include: /etc/passwd\n" + task);
  expectConfined("task", task + "  guess: { file: ../outside.csv }\n");
  expectConfined("sweep", "task: ../outside.yaml\naxes: [{ key: name, values: [a, b] }]\n");
  // a plant's model file, read by bodies/models (the name need not exist to be refused)
  const std::string body = task.substr(task.find("problem:"));
  const std::string absolute = (tmp.path / "outside.yaml").string();
  for (const std::string& model : {std::string("../outside.yaml"), absolute})
    expectConfined("task", "name: ms\nplant: { type: musculoskeletal, model: " + model + " }\n" +
                               body);
  // inside the folder, the same include is read
  EXPECT_EQ(fuzzOne("task", task + "include: f.yaml\n%%file f.yaml\nname: inside\n",
                    tmp.path / "in"),
            0);
}

}  // namespace
}  // namespace dynopt::app
