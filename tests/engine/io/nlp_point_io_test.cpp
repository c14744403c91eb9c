// nlp_point.csv (engine/io/nlp_point_io.hpp): bit-exact round trip, names with commas, and
// every malformed file refused with its line.
#include "engine/io/nlp_point_io.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using dynopt::testing::TempDir;

TEST(NlpPointIo, RoundTripIsBitExact) {
  NamedNlpPoint p;
  p.variables = {"x@0", "v@0", "u, with a comma@3"};
  p.constraints = {"defect x@0", "path bounds[0] u@1"};
  p.point.x = {0.1, -1.0 / 3.0, 1e-300};
  p.point.z_lower = {0.0, 2.5e-9, 1.0 / 7.0};
  p.point.z_upper = {3.0, 0.0, std::nextafter(1.0, 2.0)};
  p.point.lambda = {-0.7, 123456.789};
  TempDir t;
  const auto f = t.write("nlp_point.csv", nlpPointCsv(p, "task"));
  const NamedNlpPoint q = readNlpPoint(f);
  EXPECT_EQ(q.variables, p.variables);
  EXPECT_EQ(q.constraints, p.constraints);
  EXPECT_EQ(q.point.x, p.point.x);  // exact: 17 significant digits
  EXPECT_EQ(q.point.z_lower, p.point.z_lower);
  EXPECT_EQ(q.point.z_upper, p.point.z_upper);
  EXPECT_EQ(q.point.lambda, p.point.lambda);
}

TEST(NlpPointIo, MalformedFilesNameTheirLine) {
  const std::string head = "kind,value,z_lower,z_upper,name\n";
  struct Case {
    std::string text, where, what;
  };
  const std::vector<Case> cases = {
      {"", ":1:", "no variable rows"},
      {"kind,value\n", ":1:", "expected the header"},
      {head + "x,1,0,0,a\ny,1,,,b\n", ":3:", "unknown row kind 'y'"},
      {head + "x,nan,0,0,a\n", ":2:", "'nan' is not a finite number"},
      {head + "x,1,-1,0,a\n", ":2:", "bound multipliers must be >= 0"},
      {head + "x,1,0,0,\n", ":2:", "no name"},
      {head + "x,1,0\n", ":2:", "expected kind,value"},
      {head + "x,1,0,0,a\ng,2,,,c\nx,1,0,0,b\n", ":4:", "after the constraint rows"},
      {head + "g,2,,,c\n", ":2:", "no variable rows"},
  };
  for (const auto& c : cases) {
    TempDir t;
    const auto f = t.write("p.csv", c.text);
    try {
      readNlpPoint(f);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("p.csv" + c.where), std::string::npos) << c.text << " -> " << m;
      EXPECT_NE(m.find(c.what), std::string::npos) << c.text << " -> " << m;
    }
  }
}
