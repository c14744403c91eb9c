// Name look-up (engine/core/names.hpp): globs and "did you mean" suggestions.
#include "engine/core/names.hpp"

#include <gtest/gtest.h>

using namespace dynopt;

TEST(Names, GlobAndSuggestions) {
  EXPECT_TRUE(globMatch("q/*", "q/hip_flexion_r"));
  EXPECT_TRUE(globMatch("*_r", "q/hip_flexion_r"));
  EXPECT_TRUE(globMatch("a?c", "abc"));
  EXPECT_FALSE(globMatch("q/*", "v/hip"));
  EXPECT_EQ(closestName("hip_flexon_r", {"hip_flexion_r", "knee_angle_r"}), "hip_flexion_r");
  EXPECT_EQ(closestName("zzzzzz", {"x", "v"}), "");
  EXPECT_EQ(didYouMean("powr", {"power", "x"}), " (did you mean 'power'?)");
  EXPECT_EQ(indexOf({"a", "b"}, "b"), 1);
  EXPECT_EQ(indexOf({"a", "b"}, "c"), -1);
}
