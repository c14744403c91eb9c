// ProblemBuilder and Problem::validate (engine/ocp/problem.hpp): bounds by glob on the whole
// motion and its ends, guesses, the time horizon, and the errors of inconsistent problems.
#include "engine/ocp/problem.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/core/error.hpp"
#include "engine/ocp/functions.hpp"
#include "tasks/examples/example_plants.hpp"

using namespace dynopt;

namespace {

std::string errorOf(const ProblemBuilder& b) {
  try {
    b.build();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ProblemBuilder, BoundsAndGuessesByGlob) {
  ProblemBuilder b(tasks::makeDoubleIntegrator(2.0));
  EXPECT_EQ(b.setBounds("?", {-1.0, 1.0}), 3);  // x, v and u
  EXPECT_EQ(b.setBounds("x", {0.0, 0.0}, BoundsPart::Initial), 1);
  EXPECT_EQ(b.setBounds("v", {0.5, 0.7}, BoundsPart::Final), 1);
  EXPECT_EQ(b.setGuess("*", 0.25), 3);
  b.setTime({0.0, {1.0, 3.0}, 2.0});
  const Problem p = b.build();
  ASSERT_EQ(p.nx(), 2);
  ASSERT_EQ(p.nu(), 1);
  EXPECT_EQ(p.states[0].bounds.lower, -1.0);
  EXPECT_EQ(p.states[0].initial.upper, 0.0);
  EXPECT_EQ(p.states[1].final.lower, 0.5);
  EXPECT_EQ(p.controls[0].bounds.upper, 1.0);
  EXPECT_EQ(p.controls[0].guess, 0.25);
  EXPECT_TRUE(p.time.isFree());
  EXPECT_EQ(p.time.guess(), 2.0);
  EXPECT_THROW(b.setBounds("w*", {0.0, 1.0}), InputError);
}

TEST(ProblemBuilder, InconsistentProblemsAreRejected) {
  const auto plant = tasks::makeDoubleIntegrator();
  {
    ProblemBuilder b(plant);
    b.setBounds("x", {-1.0, 1.0});
    b.setBounds("x", {2.0, 3.0}, BoundsPart::Initial);
    EXPECT_NE(errorOf(b).find("variable 'x': initial bounds"), std::string::npos) << errorOf(b);
  }
  {
    ProblemBuilder b(plant);
    b.setTime({1.0, {0.5, 0.5}});
    EXPECT_NE(errorOf(b).find("must exceed the initial time"), std::string::npos);
  }
  {
    ProblemBuilder b(plant);
    const auto pl = plant->pointLayout();
    b.addPointConstraint(
        {"late", 1.5, makeLinearFunction(pl.size(), {{0.0, {{pl.x(0), 1.0}}}}, "x"), {0.0}, {1.0}});
    EXPECT_NE(errorOf(b).find("normalised time must be in [0, 1]"), std::string::npos);
  }
  {
    ProblemBuilder b(plant);
    const auto pl = plant->pointLayout();
    b.addPathConstraint({"x", makeLinearFunction(pl.size(), {{0.0, {{pl.x(0), 1.0}}}}, "x"),
                         {0.0, 0.0}, {1.0}});
    EXPECT_NE(errorOf(b).find("bounds size mismatch"), std::string::npos);
  }
}
