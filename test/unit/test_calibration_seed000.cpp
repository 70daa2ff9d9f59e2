// Seed 000 (FJS-1): 3x3 factorial calibration of static (mu1) and rolling (mu2) friction,
// regression eq. 2  AoR = 103 mu1 + 25.4762 mu2 + 0.2619, and the inverse problem for the
// measured AoR 40.9 +- 1.17 deg.
//
// Levels: the paper's text says mu1 from 0.2 to 0.5 in steps of 0.1 (four levels) but also
// "a total of 9 simulations" and Table 1 gives 0.2-0.4; a 3x3 design with 9 runs is
// {0.2, 0.3, 0.4} x {0.01, 0.08, 0.15}, which is what is used here.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "calibration/design.hpp"
#include "calibration/inverse.hpp"
#include "calibration/random.hpp"
#include "calibration/response_model.hpp"

using namespace regolith::calibration;

namespace {

const ParameterSpace kBox({{"static_friction", 0.2, 0.4}, {"rolling_friction", 0.01, 0.15}});

double equation2(double mu1, double mu2) { return 103.0 * mu1 + 25.4762 * mu2 + 0.2619; }

const std::vector<Term> kLinear{Term::intercept(), Term::linear(0), Term::linear(1)};

ResponseModel fitted_equation2() {
  const Design d = full_factorial(kBox, 3);
  Eigen::VectorXd y(d.runs());
  for (Eigen::Index r = 0; r < d.runs(); ++r) y[r] = equation2(d.points(r, 0), d.points(r, 1));
  return fit_response_model(kBox, d.points, y, kLinear, Coding::Physical, "AoR");
}

}  // namespace

TEST(CalibrationSeed000, FactorialRegressionRecoversEquation2) {
  const ResponseModel m = fitted_equation2();
  EXPECT_NEAR(m.coefficient("1"), 0.2619, 1e-10);
  EXPECT_NEAR(m.coefficient("x1"), 103.0, 1e-10);
  EXPECT_NEAR(m.coefficient("x2"), 25.4762, 1e-10);
  EXPECT_NEAR(m.statistics.r2, 1.0, 1e-12);
  EXPECT_EQ(m.statistics.runs, 9);
  EXPECT_EQ(m.statistics.dof, 6);
  EXPECT_EQ(m.equation(6), "AoR = 0.2619 + 103*x1 + 25.4762*x2");
  // The paper's best run, (0.4, 0.01), simulated 41.1 deg; eq. 2 gives 41.72 there.
  Eigen::Vector2d best(0.4, 0.01);
  EXPECT_NEAR(m.predict(best), 41.716662, 1e-9);
}

TEST(CalibrationSeed000, NoisyFactorialRecoversEquation2WithinItsErrors) {
  const Design d = full_factorial(kBox, 3);
  Rng rng(3);
  Eigen::VectorXd y(d.runs());
  for (Eigen::Index r = 0; r < d.runs(); ++r) y[r] = equation2(d.points(r, 0), d.points(r, 1)) + 0.5 * rng.normal();
  const ResponseModel m = fit_response_model(kBox, d.points, y, kLinear, Coding::Physical, "AoR");
  ASSERT_EQ(m.standard_errors.size(), 3);
  // Textbook: se(b1) = s / sqrt(Sxx) with Sxx = 3 * 3 * (0.1^2 * 2 / 3) = 0.06 for mu1's levels.
  EXPECT_NEAR(m.standard_errors[1], m.statistics.residual_std / std::sqrt(0.06), 1e-9);
  EXPECT_LT(std::abs(m.coefficient("x1") - 103.0), 4 * m.standard_errors[1]);
  EXPECT_LT(std::abs(m.coefficient("x2") - 25.4762), 4 * m.standard_errors[2]);
  EXPECT_LT(std::abs(m.coefficient("1") - 0.2619), 4 * m.standard_errors[0]);
  // The same data in [-1,1] coded variables: slopes scale by the half-widths (0.1 and 0.07).
  const ResponseModel c = fit_response_model(kBox, d.points, y, kLinear, Coding::Symmetric, "AoR");
  EXPECT_NEAR(c.coefficient("x1"), 0.1 * m.coefficient("x1"), 1e-9);
  EXPECT_NEAR(c.coefficient("x2"), 0.07 * m.coefficient("x2"), 1e-9);
  EXPECT_NEAR(c.statistics.r2, m.statistics.r2, 1e-12);
}

TEST(CalibrationSeed000, InverseReproducesTheMeasuredAngle) {
  const ResponseModel m = fitted_equation2();
  const InverseResult r = solve_inverse(m, {40.9, 1.17});
  EXPECT_TRUE(r.reachable) << r.message;
  EXPECT_LE(std::abs(r.predicted[0] - 40.9), 1.17);
  EXPECT_NEAR(r.predicted[0], 40.9, 1e-4);  // the data term is driven to ~0
  EXPECT_TRUE(kBox.contains(r.point));
  // One target, two parameters: the solutions form the line eq2 = 40.9; the regulariser picks the
  // point of that line nearest the box centre in [-1,1] coded units. In those units
  // AoR = c + a1 s1 + a2 s2 with a1 = 103 * 0.1, a2 = 25.4762 * 0.07, c = eq2(centre).
  const double a1 = 10.3, a2 = 25.4762 * 0.07, c = equation2(0.3, 0.08);
  const double scale = (40.9 - c) / (a1 * a1 + a2 * a2);
  EXPECT_NEAR(r.point[0], 0.3 + 0.1 * a1 * scale, 1e-5);
  EXPECT_NEAR(r.point[1], 0.08 + 0.07 * a2 * scale, 1e-5);
  // Uncertainty: eq2 within 40.9 +- 1.17 inside the box means mu1 from
  // (39.73 - 0.2619 - 25.4762 * 0.15) / 103 = 0.3461 up to the bound 0.4, and any mu2.
  EXPECT_LE(r.lower[0], r.point[0]);
  EXPECT_GE(r.upper[0], r.point[0]);
  EXPECT_NEAR(r.lower[0], (40.9 - 1.17 - 0.2619 - 25.4762 * 0.15) / 103.0, 0.004);
  EXPECT_GT(r.upper[0], 0.397);
  EXPECT_LT(r.lower[1], 0.015);
  EXPECT_GT(r.upper[1], 0.145);
  EXPECT_GT(r.consistent_samples, 1000);
  EXPECT_NEAR(r.model_min[0], equation2(0.2, 0.01), 1e-6);
  EXPECT_NEAR(r.model_max[0], equation2(0.4, 0.15), 1e-6);
}

TEST(CalibrationSeed000, NinetyDegreesIsFlaggedUnreachable) {
  const ResponseModel m = fitted_equation2();
  const InverseResult r = solve_inverse(m, {90.0, 1.17});
  EXPECT_FALSE(r.reachable);
  ASSERT_EQ(r.in_range.size(), 1u);
  EXPECT_FALSE(r.in_range[0]);
  EXPECT_NE(r.message.find("outside the model's reachable range"), std::string::npos) << r.message;
  // The closest point is the corner of largest AoR, and it is reported.
  EXPECT_NEAR(r.point[0], 0.4, 1e-9);
  EXPECT_NEAR(r.point[1], 0.15, 1e-9);
  EXPECT_NEAR(r.predicted[0], equation2(0.4, 0.15), 1e-6);
  EXPECT_EQ(r.consistent_samples, 0);
  EXPECT_EQ(r.lower, r.point);
  EXPECT_EQ(r.upper, r.point);
}

TEST(CalibrationInverse, TwoTargetsDetermineTwoParameters) {
  const ParameterSpace s({{"a", 0.0, 1.0}, {"b", 0.0, 1.0}});
  const ResponseModel sum(s, Coding::Physical, {Term::linear(0), Term::linear(1)}, Eigen::Vector2d(1, 1), "a+b");
  const ResponseModel diff(s, Coding::Physical, {Term::linear(0), Term::linear(1)}, Eigen::Vector2d(1, -1), "a-b");
  const InverseResult r = solve_inverse({sum, diff}, {{1.0, 0.01}, {0.2, 0.01}});
  EXPECT_TRUE(r.reachable) << r.message;
  EXPECT_NEAR(r.point[0], 0.6, 1e-5);
  EXPECT_NEAR(r.point[1], 0.4, 1e-5);
  // 1-std set is a small square rotated 45 deg: |da| + |db| <= 0.01 roughly; ranges are tight.
  EXPECT_LT(r.upper[0] - r.lower[0], 0.025);
  EXPECT_LT(r.upper[1] - r.lower[1], 0.025);

  // Each target alone is reachable, together they are not: flagged, with the compromise.
  const InverseResult j = solve_inverse({sum, sum}, {{1.0, 0.1}, {1.5, 0.1}});
  EXPECT_FALSE(j.reachable);
  EXPECT_TRUE(j.in_range[0] && j.in_range[1]);
  EXPECT_NE(j.message.find("cannot all be met"), std::string::npos) << j.message;
  EXPECT_NEAR(j.predicted[0], 1.25, 1e-4);
}

TEST(CalibrationInverse, QuadraticModelWithInteriorOptimum) {
  // y = -(x1 - 0.3)^2 - (x2 + 0.5)^2 in [-1,1] codes: maximum 0 inside the box.
  const ParameterSpace s({{"p", 0.0, 2.0}, {"q", -1.0, 1.0}});
  const std::vector<Term> t{Term::intercept(), Term::linear(0), Term::linear(1), Term::square(0), Term::square(1)};
  Eigen::VectorXd b(5);
  b << -(0.09 + 0.25), 0.6, -1.0, -1.0, -1.0;
  const ResponseModel m(s, Coding::Symmetric, t, b, "y");
  const InverseResult top = solve_inverse(m, {5.0, 0.1});
  EXPECT_FALSE(top.reachable);
  EXPECT_NEAR(top.model_max[0], 0.0, 1e-8);
  EXPECT_NEAR(s.to_coded(top.point, Coding::Symmetric)[0], 0.3, 1e-4);
  EXPECT_NEAR(s.to_coded(top.point, Coding::Symmetric)[1], -0.5, 1e-4);
  EXPECT_NEAR(top.model_min[0], -(1.3 * 1.3 + 1.5 * 1.5), 1e-8);  // the far corner (-1, 1)
  const InverseResult ok = solve_inverse(m, {-0.5, 0.05});
  EXPECT_TRUE(ok.reachable) << ok.message;
  EXPECT_NEAR(ok.predicted[0], -0.5, 1e-4);
}

TEST(CalibrationInverse, RejectsBadTargetsAndMismatchedModels) {
  const ResponseModel m = fitted_equation2();
  try {
    solve_inverse(m, {40.9, 0.0});
    FAIL() << "std 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("targets[0].std"), std::string::npos) << e.what();
  }
  EXPECT_THROW(solve_inverse(m, {std::nan(""), 1.0}), std::invalid_argument);
  const ParameterSpace other({{"static_friction", 0.2, 0.5}, {"rolling_friction", 0.01, 0.15}});
  const ResponseModel n(other, Coding::Physical, kLinear, Eigen::Vector3d(0.2619, 103, 25.4762));
  EXPECT_THROW(solve_inverse({m, n}, {{40.9, 1.0}, {40.9, 1.0}}), std::invalid_argument);
  EXPECT_THROW(solve_inverse({m}, {{40.9, 1.0}, {40.9, 1.0}}), std::invalid_argument);
}
