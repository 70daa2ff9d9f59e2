// Tail probabilities, ordinary least squares, terms, response models and stepwise selection.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "calibration/design.hpp"
#include "calibration/distributions.hpp"
#include "calibration/random.hpp"
#include "calibration/regression.hpp"
#include "calibration/response_model.hpp"
#include "calibration/stepwise.hpp"

using namespace regolith::calibration;

namespace {

template <class F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CalibrationDistributions, MatchReferenceValues) {
  // Reference values from SciPy 1.10 (special.betainc, stats.t.sf, stats.f.sf).
  EXPECT_NEAR(incomplete_beta(2.5, 3.5, 0.3), 0.2967529892956661, 1e-13);
  EXPECT_NEAR(incomplete_beta(0.5, 7, 0.9), 0.9999999780702158, 1e-13);
  EXPECT_NEAR(incomplete_beta(30, 40, 0.45), 0.6447480085585666, 1e-12);
  EXPECT_NEAR(student_t_two_sided_p(2.1, 10), 0.06207724420221853, 1e-13);
  EXPECT_NEAR(student_t_two_sided_p(-0.3, 3), 0.783763292039919, 1e-13);
  EXPECT_NEAR(student_t_two_sided_p(8, 42), 5.595552168815854e-10, 1e-20);
  EXPECT_NEAR(f_upper_tail(4.2, 1, 20), 0.05376990630921507, 1e-13);
  EXPECT_NEAR(f_upper_tail(0.7, 3, 12), 0.5699019636452239, 1e-13);
  EXPECT_NEAR(f_upper_tail(25, 2, 40), 9.043772683816618e-08, 1e-18);
  // A single-df F test is the square of a t test.
  EXPECT_NEAR(f_upper_tail(2.1 * 2.1, 1, 10), student_t_two_sided_p(2.1, 10), 1e-13);
}

TEST(CalibrationTerm, NamesParseAndOrder) {
  EXPECT_EQ(Term::linear(0).name(), "x1");
  EXPECT_EQ(Term::square(0).name(), "x1^2");
  EXPECT_EQ(Term::interaction(4, 0).name(), "x1*x5");
  EXPECT_EQ(Term::intercept().name(), "1");
  for (const char* n : {"1", "x1", "x12", "x3^2", "x2*x7"}) EXPECT_EQ(Term::parse(n).name(), n);
  EXPECT_EQ(Term::parse("x5*x1"), Term::interaction(0, 4));
  EXPECT_EQ(Term::parse("x3*x3"), Term::square(2));
  for (const char* bad : {"", "x0", "y1", "x1^3", "x1*", "x1*x2*"})
    EXPECT_THROW(Term::parse(bad), std::invalid_argument) << bad;
  EXPECT_TRUE(Term::intercept() < Term::linear(3));
  EXPECT_TRUE(Term::linear(3) < Term::square(0));
  EXPECT_TRUE(Term::square(5) < Term::interaction(0, 1));
  EXPECT_EQ(candidate_terms(6, true, true, true).size(), 6u + 6u + 15u);

  Eigen::VectorXd x(3);
  x << 2.0, 3.0, 5.0;
  EXPECT_DOUBLE_EQ(Term::interaction(0, 2).evaluate(x), 10.0);
  EXPECT_DOUBLE_EQ(Term::square(1).gradient(x)[1], 6.0);
  EXPECT_DOUBLE_EQ(Term::interaction(0, 2).gradient(x)[0], 5.0);
}

TEST(CalibrationOls, RecoversKnownCoefficientsExactly) {
  Rng rng(1);
  const int n = 30;
  Eigen::MatrixXd x(n, 4);
  Eigen::VectorXd b(4), y(n);
  b << 1.5, -2.0, 0.25, 7.0;
  for (int r = 0; r < n; ++r) {
    x(r, 0) = 1.0;
    for (int c = 1; c < 4; ++c) x(r, c) = rng.uniform01() * (c == 3 ? 1e-3 : 10.0);  // mixed scales
  }
  y = x * b;
  const OlsFit f = ordinary_least_squares(x, y);
  EXPECT_TRUE(f.coefficients.isApprox(b, 1e-10)) << f.coefficients.transpose();
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_EQ(f.dof, n - 4);
}

TEST(CalibrationOls, StandardErrorsMatchSimpleRegressionFormulas) {
  Rng rng(2);
  const int n = 25;
  Eigen::MatrixXd x(n, 2);
  Eigen::VectorXd y(n);
  for (int r = 0; r < n; ++r) {
    x(r, 0) = 1.0;
    x(r, 1) = r * 0.4;
    y[r] = 3.0 + 0.8 * x(r, 1) + 0.5 * rng.normal();
  }
  const OlsFit f = ordinary_least_squares(x, y);
  const double xbar = x.col(1).mean();
  const double sxx = (x.col(1).array() - xbar).square().sum();
  const double sxy = ((x.col(1).array() - xbar) * (y.array() - y.mean())).sum();
  const double slope = sxy / sxx, intercept = y.mean() - slope * xbar;
  const double s = std::sqrt(((y.array() - intercept - slope * x.col(1).array()).square().sum()) / (n - 2));
  EXPECT_NEAR(f.coefficients[1], slope, 1e-12);
  EXPECT_NEAR(f.coefficients[0], intercept, 1e-12);
  EXPECT_NEAR(f.residual_std, s, 1e-12);
  EXPECT_NEAR(f.standard_errors[1], s / std::sqrt(sxx), 1e-12);
  EXPECT_NEAR(f.standard_errors[0], s * std::sqrt(1.0 / n + xbar * xbar / sxx), 1e-12);
  const double r = sxy / std::sqrt(sxx * (y.array() - y.mean()).square().sum());
  EXPECT_NEAR(f.r2, r * r, 1e-12);
  EXPECT_NEAR(f.adjusted_r2, 1.0 - (1.0 - r * r) * (n - 1) / (n - 2), 1e-12);
  EXPECT_NEAR(f.p_values[1], student_t_two_sided_p(slope / f.standard_errors[1], n - 2), 1e-15);
  // The true coefficients lie within a few standard errors.
  EXPECT_LT(std::abs(f.coefficients[1] - 0.8), 4 * f.standard_errors[1]);
  EXPECT_LT(std::abs(f.coefficients[0] - 3.0), 4 * f.standard_errors[0]);
}

TEST(CalibrationOls, RejectsTooFewRunsCollinearColumnsAndNaN) {
  Eigen::MatrixXd x(3, 3);
  x << 1, 0, 0, 1, 1, 0, 1, 0, 1;
  std::string m = invalid_argument_message([&] { ordinary_least_squares(x, Eigen::VectorXd::Ones(3)); });
  EXPECT_NE(m.find("3 runs are too few for 3 terms"), std::string::npos) << m;

  Eigen::MatrixXd c(5, 3);
  c << 1, 1, 2, 1, 2, 4, 1, 3, 6, 1, 4, 8, 1, 5, 10;  // column 2 = 2 * column 1
  m = invalid_argument_message(
      [&] { ordinary_least_squares(c, Eigen::VectorXd::LinSpaced(5, 0, 1), true, {"1", "x1", "x2"}); });
  EXPECT_NE(m.find("collinear"), std::string::npos) << m;
  EXPECT_TRUE(m.find("'x1'") != std::string::npos || m.find("'x2'") != std::string::npos) << m;

  Eigen::VectorXd y = Eigen::VectorXd::Ones(5);
  y[3] = std::nan("");
  m = invalid_argument_message([&] { ordinary_least_squares(c.leftCols(2), y); });
  EXPECT_NE(m.find("y[3]"), std::string::npos) << m;

  // Through the model API the message names the runs and the terms.
  const ParameterSpace s({{"a", 0.0, 1.0}, {"b", 0.0, 1.0}});
  const Design d = full_factorial(s, 2);  // 4 runs
  m = invalid_argument_message([&] {
    fit_response_model(s, d.points, Eigen::VectorXd::Ones(4),
                       {Term::intercept(), Term::linear(0), Term::linear(1), Term::interaction(0, 1)},
                       Coding::Symmetric);
  });
  EXPECT_NE(m.find("4 runs are too few for 4 terms"), std::string::npos) << m;
  m = invalid_argument_message([&] {
    fit_response_model(s, d.points, Eigen::VectorXd::Ones(4), {Term::intercept(), Term::square(0)},
                       Coding::Symmetric);  // x1^2 == 1 on a two-level design
  });
  EXPECT_NE(m.find("collinear"), std::string::npos) << m;
}

TEST(CalibrationResponseModel, PredictsAndPrintsEquation25) {
  // Seed 001 eq. 25, transcribed, on [0,1]-coded variables of the Table 7 box.
  const ParameterSpace s({{"friction", 0.2, 0.8},
                          {"adhesive_distance", 0.0005, 0.0015},
                          {"force_fraction", 0.1, 0.4},
                          {"restitution", 0.1, 0.4},
                          {"rolling_resistance", 0.2, 0.8},
                          {"stiffness_ratio", 0.2, 1.0}});
  std::vector<Term> t{Term::intercept(), Term::linear(0), Term::linear(1), Term::linear(2),
                      Term::linear(4),   Term::interaction(0, 4), Term::square(0)};
  Eigen::VectorXd b(7);
  b << 30.1, 22.1, 7.2, 5.9, 5.4, 13, -17.3;
  const ResponseModel m(s, Coding::Unit, t, b, "AR");
  EXPECT_EQ(m.equation(), "AR = 30.1 + 22.1*x1 + 7.2*x2 + 5.9*x3 + 5.4*x5 + 13*x1*x5 - 17.3*x1^2");
  EXPECT_NEAR(m.predict(s.lower()), 30.1, 1e-12);
  EXPECT_NEAR(m.predict(s.upper()), 30.1 + 22.1 + 7.2 + 5.9 + 5.4 + 13 - 17.3, 1e-12);
  EXPECT_TRUE(m.has_term("x5*x1"));
  EXPECT_FALSE(m.has_term("x4"));
  EXPECT_DOUBLE_EQ(m.coefficient("x1^2"), -17.3);
  EXPECT_THROW(m.coefficient("x6"), std::invalid_argument);
  const std::string d = m.describe();
  EXPECT_NE(d.find("x5 = rolling_resistance (coded [0,1], range [0.2, 0.8])"), std::string::npos) << d;

  // Analytic gradient against central differences, in physical units.
  Eigen::VectorXd p = s.centre();
  const Eigen::VectorXd g = m.gradient(p);
  for (int i = 0; i < 6; ++i) {
    const double h = 1e-6 * (s[i].hi - s[i].lo);
    Eigen::VectorXd a = p, c = p;
    a[i] += h;
    c[i] -= h;
    EXPECT_NEAR(g[i], (m.predict(a) - m.predict(c)) / (2 * h), 1e-6 * (1 + std::abs(g[i]))) << i;
  }
  EXPECT_THROW(ResponseModel(s, Coding::Unit, {Term::linear(6)}, Eigen::VectorXd::Ones(1)), std::invalid_argument);
  EXPECT_THROW(ResponseModel(s, Coding::Unit, {Term::linear(0)}, Eigen::VectorXd::Ones(2)), std::invalid_argument);
}

namespace {

// y = 5 + 2 x1 - 1.5 x2 + x4 + 1.2 x1 x2 + 0.9 x4^2 + noise, x in [-1,1]; x3 and x5 are inert.
struct Synthetic {
  ParameterSpace space{{{"a", 0.0, 1.0}, {"b", -3.0, 3.0}, {"c", 10.0, 20.0}, {"d", 0.1, 0.2}, {"e", 1.0, 5.0}}};
  Design design = latin_hypercube(space, 60, 5150);
  Eigen::VectorXd y;
  Synthetic() {
    const Eigen::MatrixXd x = design.coded(Coding::Symmetric);
    Rng rng(8);
    y.resize(design.runs());
    for (Eigen::Index r = 0; r < design.runs(); ++r)
      y[r] = 5 + 2 * x(r, 0) - 1.5 * x(r, 1) + x(r, 3) + 1.2 * x(r, 0) * x(r, 1) + 0.9 * x(r, 3) * x(r, 3) +
             0.05 * rng.normal();
  }
};

const std::set<std::string> kTrueTerms{"x1", "x2", "x4", "x1*x2", "x4^2"};

}  // namespace

TEST(CalibrationStepwise, RecoversTheTrueTermsByPValue) {
  const Synthetic s;
  const StepwiseResult r = stepwise_regression(s.space, s.design.points, s.y);
  const std::vector<std::string> sel = r.selected_terms();
  EXPECT_EQ(std::set<std::string>(sel.begin(), sel.end()), kTrueTerms) << r.log() << r.model;
  EXPECT_GT(r.model.statistics.r2, 0.999);
  EXPECT_NEAR(r.model.coefficient("1"), 5.0, 0.05);
  EXPECT_NEAR(r.model.coefficient("x1"), 2.0, 0.05);
  EXPECT_NEAR(r.model.coefficient("x2"), -1.5, 0.05);
  EXPECT_NEAR(r.model.coefficient("x1*x2"), 1.2, 0.05);
  EXPECT_NEAR(r.model.coefficient("x4^2"), 0.9, 0.05);
  EXPECT_NEAR(r.model.statistics.residual_std, 0.05, 0.015);
  EXPECT_EQ(r.model.terms().front(), Term::intercept());
}

TEST(CalibrationStepwise, RecoversTheTrueTermsByBicAndAic) {
  const Synthetic s;
  StepwiseOptions o;
  o.criterion = SelectionCriterion::BIC;
  StepwiseResult r = stepwise_regression(s.space, s.design.points, s.y, o);
  std::vector<std::string> sel = r.selected_terms();
  EXPECT_EQ(std::set<std::string>(sel.begin(), sel.end()), kTrueTerms) << r.log();
  o.criterion = SelectionCriterion::AIC;  // the weaker penalty may keep a spurious term; the true ones must be in
  r = stepwise_regression(s.space, s.design.points, s.y, o);
  for (const std::string& t : kTrueTerms) EXPECT_TRUE(r.model.has_term(t)) << t << "\n" << r.log();
}

TEST(CalibrationStepwise, PureNoiseSelectsLittle) {
  const Synthetic s;
  Rng rng(17);
  Eigen::VectorXd noise(s.design.runs());
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise[i] = rng.normal();
  StepwiseOptions o;
  o.criterion = SelectionCriterion::BIC;
  const StepwiseResult r = stepwise_regression(s.space, s.design.points, noise, o);
  EXPECT_LE(r.selected_terms().size(), 1u) << r.log();
}

TEST(CalibrationStepwise, RejectsBadInputs) {
  const Synthetic s;
  std::string m = invalid_argument_message(
      [&] { stepwise_regression(s.space, s.design.points.topRows(2), s.y.head(2)); });
  EXPECT_NE(m.find("runs"), std::string::npos) << m;
  EXPECT_THROW(stepwise_regression(s.space, s.design.points, s.y.head(10)), std::invalid_argument);
  StepwiseOptions o;
  o.p_enter = 0.2;
  o.p_remove = 0.1;
  m = invalid_argument_message([&] { stepwise_regression(s.space, s.design.points, s.y, o); });
  EXPECT_NE(m.find("p_enter"), std::string::npos) << m;
}
