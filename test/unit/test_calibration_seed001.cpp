// Seed 001 (JSC-1A): Morris screening and stepwise regression on the 49 runs of its Table 7
// (test/data/calibration/seed001_table7.csv, transcribed row by row as printed).
//
// The box: Table 5 gives friction 0.2-0.5, but Table 7's friction values are
// {0.2, 0.32, 0.44, 0.56, 0.68, 0.8}, the six-level grid of 0.2-0.8 (the same grid as rolling
// resistance), and eq. 25 only fits the data with 0.2-0.8 (checked below). So Table 5's upper
// friction limit is taken as a misprint and 0.2-0.8 is used. The other five ranges agree with
// Table 5 and with Table 7's levels (adhesive distance uses four of its six levels).
#include <gtest/gtest.h>

#include <iostream>
#include <set>
#include <string>

#include "calibration/csv_table.hpp"
#include "calibration/morris.hpp"
#include "calibration/response_model.hpp"
#include "calibration/stepwise.hpp"

using namespace regolith::calibration;

namespace {

const std::vector<std::string> kColumns{"friction_coefficient",    "adhesive_distance_m", "force_fraction",
                                        "restitution_coefficient", "rolling_resistance",  "tangential_stiffness_ratio"};

ParameterSpace table7_box(double friction_hi = 0.8) {
  return ParameterSpace({{kColumns[0], 0.2, friction_hi},
                         {kColumns[1], 0.0005, 0.0015},
                         {kColumns[2], 0.1, 0.4},
                         {kColumns[3], 0.1, 0.4},
                         {kColumns[4], 0.2, 0.8},
                         {kColumns[5], 0.2, 1.0}});
}

CsvTable table7() {
  return read_csv_table(std::string(REGOLITH_SOURCE_DIR) + "/test/data/calibration/seed001_table7.csv");
}

}  // namespace

TEST(CalibrationSeed001, Table7IsComplete) {
  const CsvTable t = table7();
  EXPECT_EQ(t.values.rows(), 49);  // 7 trajectories x (6 + 1) runs
  ASSERT_EQ(t.columns.size(), 7u);
  EXPECT_EQ(t.columns.back(), "angle_of_repose_deg");
  EXPECT_DOUBLE_EQ(t.values(0, 6), 33.84);   // first printed row
  EXPECT_DOUBLE_EQ(t.values(48, 6), 64.06);  // last printed row
  EXPECT_TRUE(table7_box().contains(t.values.row(0).head(6).transpose()));
}

TEST(CalibrationSeed001, MorrisRanksRollingResistanceAndFrictionFirst) {
  const CsvTable t = table7();
  const ParameterSpace box = table7_box();
  const MorrisDesign d = morris_from_table(box, t.columns_of(kColumns), 6);
  // The table's rows link up into exactly the 7 trajectories of the paper's 6-level design.
  ASSERT_EQ(d.trajectories.size(), 7u);
  const MorrisResult m = analyze_morris(d, t.column("angle_of_repose_deg"));
  const std::vector<std::size_t> rank = m.ranking_by_mu_star();
  // Paper (Fig. 5): rolling resistance most important, then friction; tangential stiffness ratio
  // the only parameter without a sensible effect.
  EXPECT_EQ(m.factors[rank[0]].name, "rolling_resistance") << m.table();
  EXPECT_EQ(m.factors[rank[1]].name, "friction_coefficient") << m.table();
  EXPECT_EQ(m.factors[rank.back()].name, "tangential_stiffness_ratio") << m.table();
  // "the rolling resistance appears to be more linearly correlated with AR than the friction
  // coefficient": smaller sigma relative to mu*.
  EXPECT_LT(m.factor("rolling_resistance").sigma, m.factor("friction_coefficient").sigma);
  // Values cross-checked with an independent NumPy computation on the same rows (deg per unit
  // coded change): mu* = 14.88 (f_r), 13.95 (f), 11.70 (delta_adh), 8.63 (f_adh), 7.06 (eps),
  // 3.09 (r_K); sigma = 6.26, 14.50, 8.34, 10.69, 9.68, 4.50.
  EXPECT_NEAR(m.factor("rolling_resistance").mu_star, 14.88, 0.01);
  EXPECT_NEAR(m.factor("friction_coefficient").mu_star, 13.95, 0.01);
  EXPECT_NEAR(m.factor("tangential_stiffness_ratio").mu_star, 3.09, 0.01);
  EXPECT_NEAR(m.factor("friction_coefficient").sigma, 14.50, 0.01);
  EXPECT_NEAR(m.factor("rolling_resistance").sigma, 6.26, 0.01);
  std::cout << m.table();
}

TEST(CalibrationSeed001, StepwiseRegressionMatchesEquation25) {
  const CsvTable t = table7();
  const ParameterSpace box = table7_box();
  StepwiseOptions o;
  o.coding = Coding::Unit;  // the paper's coded variables are on [0, 1]
  o.response_name = "AR";
  const StepwiseResult r = stepwise_regression(box, t.columns_of(kColumns), t.column("angle_of_repose_deg"), o);
  std::cout << r.log() << r.model;
  // Paper: R^2 = 0.86.
  EXPECT_NEAR(r.model.statistics.r2, 0.86, 0.005);
  // The dominant terms of eq. 25.
  EXPECT_TRUE(r.model.has_term("x1"));
  EXPECT_TRUE(r.model.has_term("x5"));
  EXPECT_TRUE(r.model.has_term("x1^2"));
  // The selected set is eq. 25's own (the paper's reference). Observed with the defaults (p_enter
  // 0.05, p_remove 0.10, hierarchical; the order and the coefficients below are not asserted):
  // {x1, x2, x3, x5, x1*x5, x1^2}, entering in the order x1, x5, x1^2, x2, x3,
  // x1*x5, with R^2 = 0.858. Coefficients are close to, not equal to, eq. 25's:
  //   here   27.74 + 24.22 x1 + 8.72 x2 + 6.16 x3 + 6.09 x5 + 15.56 x1x5 - 18.34 x1^2
  //   eq. 25 30.1  + 22.1  x1 + 7.2  x2 + 5.9  x3 + 5.4  x5 + 13    x1x5 - 17.3  x1^2
  // (eq. 25 itself scores R^2 = 0.84 on these rows, see below; the paper's fit may have used
  // different software defaults or unrounded inputs). Without the hierarchy rule the same data
  // give x1*x5 + x2*x3 only (R^2 = 0.80), and in [-1,1] coding with the hierarchy the same six
  // terms are selected.
  const std::vector<std::string> sel = r.selected_terms();
  EXPECT_EQ(std::set<std::string>(sel.begin(), sel.end()),
            (std::set<std::string>{"x1", "x2", "x3", "x5", "x1*x5", "x1^2"}));
  // Signs as in eq. 25: rising and saturating in friction, synergy of friction and rolling.
  EXPECT_GT(r.model.coefficient("x1"), 0.0);
  EXPECT_LT(r.model.coefficient("x1^2"), 0.0);
  EXPECT_GT(r.model.coefficient("x1*x5"), 0.0);
  EXPECT_GT(r.model.coefficient("x5"), 0.0);
  EXPECT_FALSE(r.model.has_term("x6")) << "the tangential stiffness ratio is not selected";
}

TEST(CalibrationSeed001, Equation25FitsTable7OnlyWithFrictionUpTo0_8) {
  const CsvTable t = table7();
  const Eigen::VectorXd y = t.column("angle_of_repose_deg");
  const std::vector<Term> terms{Term::intercept(), Term::linear(0), Term::linear(1), Term::linear(2),
                                Term::linear(4),   Term::interaction(0, 4), Term::square(0)};
  Eigen::VectorXd b(7);
  b << 30.1, 22.1, 7.2, 5.9, 5.4, 13, -17.3;
  auto r2 = [&](double friction_hi) {
    const ResponseModel eq25(table7_box(friction_hi), Coding::Unit, terms, b, "AR");
    const Eigen::VectorXd res = y - eq25.predict_rows(t.columns_of(kColumns));
    return 1.0 - res.squaredNorm() / (y.array() - y.mean()).square().sum();
  };
  // r2() is computed here from the paper's coefficients and its Table 7, not by the code under test.
  EXPECT_NEAR(r2(0.8), 0.841, 0.002);  // close to the paper's 0.86
  EXPECT_LT(r2(0.5), 0.0);             // Table 5's 0.5 would make eq. 25 worse than the mean
  // Refitting eq. 25's terms by least squares can only fit Table 7 better than eq. 25's rounded
  // coefficients (least squares minimises exactly that residual), and lands near the paper's 0.86.
  const ResponseModel refit = fit_response_model(table7_box(), t.columns_of(kColumns), y, terms, Coding::Unit, "AR");
  EXPECT_GE(refit.statistics.r2, r2(0.8));
  EXPECT_NEAR(refit.statistics.r2, 0.86, 0.005);
  // Regression value (the code's own earlier output, kept to catch a change, not as a reference):
  EXPECT_NEAR(refit.statistics.r2, 0.8576, 0.0005);
}

TEST(CalibrationCsvTable, RejectsMalformedTables) {
  const CsvTable ok = parse_csv_table("# comment\na, b\n1, 2.5\n\n3,4\n");
  ASSERT_EQ(ok.values.rows(), 2);
  EXPECT_DOUBLE_EQ(ok.column("b")[0], 2.5);
  EXPECT_THROW(ok.column("c"), std::invalid_argument);
  try {
    parse_csv_table("a,b\n1,2\n3,x\n", "t.csv");
    FAIL() << "non-number accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:3: column 'b'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_csv_table("a,b\n1\n"), std::invalid_argument);       // short row
  EXPECT_THROW(parse_csv_table("a,a\n1,2\n"), std::invalid_argument);     // repeated column
  EXPECT_THROW(parse_csv_table("a,b\n1,nan\n"), std::invalid_argument);   // not finite
  EXPECT_THROW(read_csv_table("/nonexistent/table.csv"), std::runtime_error);
}
