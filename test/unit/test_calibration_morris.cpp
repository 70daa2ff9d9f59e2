// Morris elementary effects on functions whose true influence is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "calibration/morris.hpp"
#include "calibration/random.hpp"

using namespace regolith::calibration;

namespace {

// Six parameters with deliberately unlike physical scales; the test function is written in
// unit-coded u so each factor's true influence is known exactly:
//   y = 10 u1 + 5 u2^2 - 3 u6 + u3 + 0.2 u3 u4 + 0 * u5
// |EE| per factor: u1 = 10 (linear, sigma 0), u2 = 5 (2b + delta) in [3.3, 6.7] for p = 4 (b the
// lower level), u6 = 3 (linear, negative), u3 in [1, 1.2], u4 in [0, 0.2], u5 = 0. So the ranking
// by mu* is u1 > u2 > u6 > u3 > u4 > u5 for every possible trajectory set.
ParameterSpace six_params() {
  return ParameterSpace({{"u1", 0.2, 0.8},
                         {"u2", 0.0005, 0.0015},
                         {"u3", 10.0, 20.0},
                         {"u4", -1.0, 1.0},
                         {"u5", 0.0, 1e6},
                         {"u6", 0.2, 1.0}});
}

double test_function(const Eigen::VectorXd& u) {
  return 10 * u[0] + 5 * u[1] * u[1] - 3 * u[5] + u[2] + 0.2 * u[2] * u[3];
}

Eigen::VectorXd responses(const Design& d) {
  const Eigen::MatrixXd u = d.coded(Coding::Unit);
  Eigen::VectorXd y(d.runs());
  for (Eigen::Index r = 0; r < d.runs(); ++r) y[r] = test_function(u.row(r).transpose());
  return y;
}

}  // namespace

TEST(CalibrationMorris, RanksFactorsByTrueInfluence) {
  for (int p : {4, 6}) {
    const MorrisDesign d = morris_design(six_params(), p, 10, 77);
    const MorrisResult m = analyze_morris(d, responses(d));
    const std::vector<std::size_t> rank = m.ranking_by_mu_star();
    const std::vector<std::size_t> expected{0, 1, 5, 2, 3, 4};
    EXPECT_EQ(rank, expected) << m.table();
    for (const MorrisFactor& f : m.factors) EXPECT_EQ(f.effects.size(), 10u) << f.name;

    const MorrisFactor& u1 = m.factor("u1");
    EXPECT_NEAR(u1.mu, 10.0, 1e-9);
    EXPECT_NEAR(u1.mu_star, 10.0, 1e-9);
    EXPECT_NEAR(u1.sigma, 0.0, 1e-9) << "a linear factor has no spread of effects";
    EXPECT_DOUBLE_EQ(u1.mu_star_normalised, 1.0);

    const MorrisFactor& u6 = m.factor("u6");
    EXPECT_NEAR(u6.mu, -3.0, 1e-9);  // mu keeps the sign, mu* does not
    EXPECT_NEAR(u6.mu_star, 3.0, 1e-9);
    EXPECT_NEAR(u6.sigma, 0.0, 1e-9);

    EXPECT_GT(m.factor("u2").sigma, 0.5) << "the quadratic factor's effect depends on where it is taken";
    EXPECT_GT(m.factor("u2").sigma_normalised, 0.99);  // the largest spread of all
    EXPECT_EQ(m.factor("u5").mu_star, 0.0);
    EXPECT_EQ(m.factor("u5").sigma, 0.0);
  }
}

TEST(CalibrationMorris, EffectsArePerUnitCodedChange) {
  // y = 2 * physical: over a range of width 5, a unit-coded change of 1 changes y by 10.
  const ParameterSpace s({{"a", 0.0, 5.0}, {"b", 1.0, 2.0}});
  const MorrisDesign d = morris_design(s, 4, 5, 1);
  Eigen::VectorXd y(d.runs());
  for (Eigen::Index r = 0; r < d.runs(); ++r) y[r] = 2.0 * d.points(r, 0);
  const MorrisResult m = analyze_morris(d, y);
  EXPECT_NEAR(m.factors[0].mu, 10.0, 1e-9);
  EXPECT_NEAR(m.factors[1].mu_star, 0.0, 1e-12);
}

TEST(CalibrationMorris, RecoversTrajectoriesFromAShuffledTable) {
  // A results table usually comes back sorted by something else (seed 001 Table 7 is sorted by
  // AoR); the trajectories, hence the effects, must be recovered from the rows alone.
  const ParameterSpace s = six_params();
  const MorrisDesign d = morris_design(s, 6, 7, 4321);
  const Eigen::VectorXd y = responses(d);
  std::vector<int> order(static_cast<std::size_t>(d.runs()));
  std::iota(order.begin(), order.end(), 0);
  Rng rng(99);
  rng.shuffle(order);
  Eigen::MatrixXd shuffled(d.runs(), 6);
  Eigen::VectorXd y_shuffled(d.runs());
  for (Eigen::Index r = 0; r < d.runs(); ++r) {
    shuffled.row(r) = d.points.row(order[r]);
    y_shuffled[r] = y[order[r]];
  }
  const MorrisDesign back = morris_from_table(s, shuffled, 6);
  ASSERT_EQ(back.trajectories.size(), 7u);
  const MorrisResult a = analyze_morris(d, y), b = analyze_morris(back, y_shuffled);
  for (std::size_t i = 0; i < 6; ++i) {
    std::vector<double> ea = a.factors[i].effects, eb = b.factors[i].effects;
    std::sort(ea.begin(), ea.end());
    std::sort(eb.begin(), eb.end());
    ASSERT_EQ(ea.size(), eb.size());
    for (std::size_t j = 0; j < ea.size(); ++j) EXPECT_NEAR(ea[j], eb[j], 1e-9) << a.factors[i].name;
    EXPECT_NEAR(a.factors[i].mu_star, b.factors[i].mu_star, 1e-9);
    EXPECT_NEAR(a.factors[i].sigma, b.factors[i].sigma, 1e-9);
  }
}

TEST(CalibrationMorris, RejectsTablesThatAreNotMorrisDesigns) {
  const ParameterSpace s({{"a", 0.0, 1.0}, {"b", 0.0, 1.0}});
  Eigen::MatrixXd off_grid(3, 2);
  off_grid << 0, 0, 0.5, 0, 0.5, 0.5;  // 0.5 is not a level of the 4-level grid {0,1/3,2/3,1}
  EXPECT_THROW(morris_from_table(s, off_grid, 4), std::invalid_argument);
  Eigen::MatrixXd two_steps(3, 2);
  two_steps << 0, 0, 2.0 / 3, 0, 1.0 / 3, 1.0 / 3;  // the third run is one step from neither other
  EXPECT_THROW(morris_from_table(s, two_steps, 4), std::invalid_argument);
  Eigen::MatrixXd reordered(3, 2);
  reordered << 0, 0, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0;  // a valid trajectory in another row order
  EXPECT_EQ(morris_from_table(s, reordered, 4).trajectories.size(), 1u);
  Eigen::MatrixXd short_table(2, 2);
  short_table << 0, 0, 2.0 / 3, 0;  // not a multiple of k+1 = 3 rows
  EXPECT_THROW(morris_from_table(s, short_table, 4), std::invalid_argument);

  const MorrisDesign d = morris_design(s, 4, 3, 1);
  EXPECT_THROW(analyze_morris(d, Eigen::VectorXd::Zero(d.runs() - 1)), std::invalid_argument);
  Eigen::VectorXd bad = Eigen::VectorXd::Zero(d.runs());
  bad[2] = std::nan("");
  EXPECT_THROW(analyze_morris(d, bad), std::invalid_argument);
}
