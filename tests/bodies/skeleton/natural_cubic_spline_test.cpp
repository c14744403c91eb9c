#include "bodies/skeleton/natural_cubic_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"

namespace dynopt::bodies {
namespace {

const std::vector<double> kX{-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149, 2.0944};
const std::vector<double> kY{-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264, -0.396};

TEST(NaturalCubicSpline, InterpolatesKnotsAndIsC2WithNaturalEnds) {
  const NaturalCubicSpline s(kX, kY);
  for (std::size_t i = 0; i < kX.size(); ++i) EXPECT_NEAR(s(kX[i]), kY[i], 1e-15);
  const double e = 1e-9;
  for (std::size_t i = 1; i + 1 < kX.size(); ++i) {
    double fl, dl, ddl, fr, dr, ddr;
    s.evaluate(kX[i] - e, fl, dl, ddl);
    s.evaluate(kX[i] + e, fr, dr, ddr);
    EXPECT_NEAR(fl, fr, 1e-10);
    EXPECT_NEAR(dl, dr, 1e-7) << "slope jump at knot " << i;
    EXPECT_NEAR(ddl, ddr, 1e-6) << "curvature jump at knot " << i;
  }
  double f, d, dd;
  s.evaluate(kX.front(), f, d, dd);
  EXPECT_NEAR(dd, 0.0, 1e-12);
  s.evaluate(kX.back() - 1e-12, f, d, dd);
  EXPECT_NEAR(dd, 0.0, 1e-9);
}

TEST(NaturalCubicSpline, DerivativesMatchFiniteDifferencesAndExtrapolationIsLinear) {
  const NaturalCubicSpline s(kX, kY);
  const double h = 1e-6;
  for (double x = -2.5; x <= 2.5; x += 0.0917) {
    double f, d, dd, fp, dp, ddp, fm, dm, ddm;
    s.evaluate(x, f, d, dd);
    s.evaluate(x + h, fp, dp, ddp);
    s.evaluate(x - h, fm, dm, ddm);
    EXPECT_NEAR(d, (fp - fm) / (2 * h), 1e-8) << x;
    EXPECT_NEAR(dd, (dp - dm) / (2 * h), 1e-6) << x;
  }
  double f1, d1, dd1, f2, d2, dd2;
  s.evaluate(3.0, f1, d1, dd1);
  s.evaluate(4.0, f2, d2, dd2);
  EXPECT_NEAR(f2 - f1, d1, 1e-14);
  EXPECT_EQ(dd1, 0.0);
}

TEST(NaturalCubicSpline, ReproducesLinesAndSolvesTheTridiagonalSystem) {
  const NaturalCubicSpline line({0.0, 0.3, 1.0, 2.5}, {1.0, 1.6, 3.0, 6.0});
  for (double x = -1; x < 3; x += 0.13) EXPECT_NEAR(line(x), 1.0 + 2.0 * x, 1e-14);
  // three equal intervals of data (0,0),(1,1),(2,0),(3,1): M1, M2 solve
  // 4 M1 + M2 = -12, M1 + 4 M2 = 12  =>  M1 = -4, M2 = 4
  const NaturalCubicSpline s({0, 1, 2, 3}, {0, 1, 0, 1});
  double f, d, dd;
  s.evaluate(1.0, f, d, dd);
  EXPECT_NEAR(dd, -4.0, 1e-13);
  s.evaluate(2.0, f, d, dd);
  EXPECT_NEAR(dd, 4.0, 1e-13);
}

TEST(NaturalCubicSpline, RejectsBadKnots) {
  EXPECT_THROW(NaturalCubicSpline({0.0}, {1.0}), InputError);
  EXPECT_THROW(NaturalCubicSpline({0.0, 0.0}, {1.0, 2.0}), InputError);
  EXPECT_THROW(NaturalCubicSpline({0.0, 1.0}, {1.0}), InputError);
}

}  // namespace
}  // namespace dynopt::bodies
