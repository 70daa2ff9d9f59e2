// Parameter boxes, coded variables and run plans (full factorial, Latin hypercube, Morris).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "calibration/design.hpp"
#include "calibration/morris.hpp"
#include "calibration/parameter_space.hpp"
#include "calibration/random.hpp"

using namespace regolith::calibration;

namespace {

ParameterSpace four_params() {
  return ParameterSpace({{"friction", 0.2, 0.8},
                         {"adhesive_distance", 0.0005, 0.0015},
                         {"restitution", 0.1, 0.4},
                         {"stiffness_ratio", 0.2, 1.0}});
}

// The message of the std::invalid_argument thrown by f, or "" if none was thrown.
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

TEST(CalibrationRng, MatchesTheStandardMt19937_64Sequence) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64 (seed 5489) is
  // 9981545732273789042. Our own mappings start from the same words on every library.
  Rng a(5489);
  for (int i = 0; i < 9999; ++i) a.next();
  EXPECT_EQ(a.next(), 9981545732273789042ULL);
  Rng b(5489);
  for (int i = 0; i < 9999; ++i) b.next();
  EXPECT_EQ(b.uniform01(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(CalibrationRng, BelowAndShuffleStayInRangeAndPermute) {
  Rng r(3);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 7000; ++i) ++counts[r.below(7)];
  for (int c : counts) EXPECT_GT(c, 800);  // ~1000 each; a gross bias would show
  std::vector<int> v{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  r.shuffle(v);
  EXPECT_EQ(std::set<int>(v.begin(), v.end()).size(), 10u);
  EXPECT_THROW(r.below(0), std::invalid_argument);
}

TEST(CalibrationParameterSpace, RejectsBadRangesNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::string m = invalid_argument_message([] { ParameterSpace({{"a", 0.0, 1.0}, {"mu", 0.5, 0.1}}); });
  EXPECT_NE(m.find("'mu'"), std::string::npos) << m;
  EXPECT_NE(m.find("'lo'"), std::string::npos) << m;
  EXPECT_NE(m.find("'hi'"), std::string::npos) << m;

  m = invalid_argument_message([&] { ParameterSpace({{"mu", nan, 1.0}}); });
  EXPECT_NE(m.find("field 'lo' is not finite"), std::string::npos) << m;
  m = invalid_argument_message([&] { ParameterSpace({{"mu", 0.0, nan}}); });
  EXPECT_NE(m.find("field 'hi' is not finite"), std::string::npos) << m;
  m = invalid_argument_message([&] { ParameterSpace({{"mu", 0.0, inf}}); });
  EXPECT_NE(m.find("field 'hi' is not finite"), std::string::npos) << m;

  m = invalid_argument_message([] { ParameterSpace({{"mu", 0.0, 1.0}, {"e", 0.0, 1.0}, {"mu", 0.0, 2.0}}); });
  EXPECT_NE(m.find("ParameterRange[2] 'mu'"), std::string::npos) << m;
  EXPECT_NE(m.find("field 'name' duplicates ParameterRange[0]"), std::string::npos) << m;

  m = invalid_argument_message([] { ParameterSpace({{"", 0.0, 1.0}}); });
  EXPECT_NE(m.find("field 'name' is empty"), std::string::npos) << m;

  EXPECT_NO_THROW(ParameterSpace({{"fixed", 0.3, 0.3}}));  // lo == hi is a held parameter
}

TEST(CalibrationParameterSpace, CodedVariablesRoundTrip) {
  const ParameterSpace s = four_params();
  const Eigen::VectorXd lo = s.lower(), hi = s.upper(), c = s.centre();
  EXPECT_TRUE(s.to_coded(lo, Coding::Symmetric).isApprox(Eigen::VectorXd::Constant(4, -1.0)));
  EXPECT_TRUE(s.to_coded(hi, Coding::Symmetric).isApprox(Eigen::VectorXd::Constant(4, 1.0)));
  EXPECT_NEAR(s.to_coded(c, Coding::Symmetric).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.to_coded(lo, Coding::Unit).norm(), 0.0, 1e-12);
  EXPECT_TRUE(s.to_coded(hi, Coding::Unit).isApprox(Eigen::VectorXd::Ones(4)));
  EXPECT_TRUE(s.to_coded(c, Coding::Physical) == c);

  Eigen::VectorXd p(4);
  p << 0.35, 0.0012, 0.13, 0.9;
  for (Coding k : {Coding::Symmetric, Coding::Unit, Coding::Physical})
    EXPECT_TRUE(s.to_physical(s.to_coded(p, k), k).isApprox(p, 1e-14)) << coding_name(k);
  // Friction 0.35 in [0.2, 0.8] is a quarter of the way: -0.5 symmetric, 0.25 unit.
  EXPECT_NEAR(s.to_coded(p, Coding::Symmetric)[0], -0.5, 1e-14);
  EXPECT_NEAR(s.to_coded(p, Coding::Unit)[0], 0.25, 1e-14);

  EXPECT_THROW(s.to_coded(Eigen::VectorXd::Zero(3), Coding::Unit), std::invalid_argument);
  EXPECT_EQ(s.index_of("restitution"), 2u);
  EXPECT_THROW(s.index_of("nope"), std::invalid_argument);
  EXPECT_TRUE(s.contains(p));
  p[0] = 0.81;
  EXPECT_FALSE(s.contains(p));
  EXPECT_DOUBLE_EQ(s.clamp(p)[0], 0.8);

  const ParameterSpace fixed({{"held", 2.0, 2.0}});
  EXPECT_DOUBLE_EQ(fixed.to_coded(Eigen::VectorXd::Constant(1, 2.0), Coding::Symmetric)[0], 0.0);
  EXPECT_DOUBLE_EQ(fixed.to_physical(Eigen::VectorXd::Constant(1, 0.7), Coding::Symmetric)[0], 2.0);
}

TEST(CalibrationFullFactorial, ThreeByThreeOfSeed000) {
  // Seed 000: mu1 (static friction) and mu2 (rolling friction) on 3 levels each, 9 runs.
  const ParameterSpace s({{"mu1", 0.2, 0.4}, {"mu2", 0.01, 0.15}});
  const Design d = full_factorial(s, 3);
  ASSERT_EQ(d.runs(), 9);
  const double mu1[] = {0.2, 0.3, 0.4}, mu2[] = {0.01, 0.08, 0.15};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {  // last parameter fastest
      EXPECT_NEAR(d.points(3 * a + b, 0), mu1[a], 1e-15);
      EXPECT_NEAR(d.points(3 * a + b, 1), mu2[b], 1e-15);
    }
  EXPECT_EQ(d.points(8, 0), 0.4);  // upper bounds are hit exactly
  EXPECT_EQ(d.points(8, 1), 0.15);
}

TEST(CalibrationFullFactorial, MixedLevelsAndBadCounts) {
  const ParameterSpace s = four_params();
  const Design d = full_factorial(s, {2, 3, 1, 4});
  ASSERT_EQ(d.runs(), 24);
  std::set<std::vector<double>> unique;
  for (Eigen::Index r = 0; r < d.runs(); ++r)
    unique.insert({d.points(r, 0), d.points(r, 1), d.points(r, 2), d.points(r, 3)});
  EXPECT_EQ(unique.size(), 24u);
  for (Eigen::Index r = 0; r < d.runs(); ++r) EXPECT_NEAR(d.points(r, 2), 0.25, 1e-15);  // one level = centre
  const std::string m = invalid_argument_message([&] { full_factorial(s, {2, 0, 2, 2}); });
  EXPECT_NE(m.find("levels[1]"), std::string::npos) << m;
  EXPECT_THROW(full_factorial(s, {2, 2}), std::invalid_argument);
}

TEST(CalibrationLatinHypercube, OnePointPerStratumAndDeterministic) {
  const ParameterSpace s = four_params();
  const int n = 37;
  const Design d = latin_hypercube(s, n, 11);
  ASSERT_EQ(d.runs(), n);
  const Eigen::MatrixXd u = d.coded(Coding::Unit);
  for (Eigen::Index i = 0; i < u.cols(); ++i) {
    std::vector<int> hits(n, 0);
    for (Eigen::Index r = 0; r < n; ++r) {
      ASSERT_GE(u(r, i), 0.0);
      ASSERT_LT(u(r, i), 1.0);
      ++hits[static_cast<int>(std::floor(u(r, i) * n))];
    }
    for (int h : hits) EXPECT_EQ(h, 1) << "parameter " << i;
  }
  EXPECT_TRUE(latin_hypercube(s, n, 11).points == d.points);
  EXPECT_FALSE(latin_hypercube(s, n, 12).points == d.points);
  const Eigen::MatrixXd c = latin_hypercube(s, 4, 5, true).coded(Coding::Unit);
  for (Eigen::Index r = 0; r < 4; ++r) {
    const double cell = c(r, 0) * 4 - 0.5;  // centred: at stratum middles
    EXPECT_NEAR(cell, std::round(cell), 1e-12);
  }
  EXPECT_THROW(latin_hypercube(s, 0, 1), std::invalid_argument);
}

TEST(CalibrationMorrisDesign, TrajectoriesStepOneFactorByDeltaOnTheGrid) {
  const ParameterSpace s = four_params();
  for (int p : {2, 4, 6}) {
    const int r = 12, k = 4;
    const MorrisDesign d = morris_design(s, p, r, 2024);
    ASSERT_EQ(d.runs(), r * (k + 1));
    ASSERT_EQ(static_cast<int>(d.trajectories.size()), r);
    EXPECT_DOUBLE_EQ(d.delta, p / (2.0 * (p - 1)));
    const Eigen::MatrixXd u = d.coded(Coding::Unit);
    for (Eigen::Index row = 0; row < d.runs(); ++row)
      for (int i = 0; i < k; ++i) {
        const double g = u(row, i) * (p - 1);  // on the grid {0, 1/(p-1), ..., 1}
        EXPECT_NEAR(g, std::round(g), 1e-9);
        EXPECT_GE(std::round(g), 0.0);
        EXPECT_LE(std::round(g), p - 1.0);
        EXPECT_EQ(d.grid(row, i), static_cast<int>(std::round(g)));
      }
    for (const std::vector<int>& t : d.trajectories) {
      ASSERT_EQ(static_cast<int>(t.size()), k + 1);
      std::set<int> stepped;
      for (int m = 1; m <= k; ++m) {
        int changed = -1, count = 0;
        for (int i = 0; i < k; ++i)
          if (std::abs(u(t[m], i) - u(t[m - 1], i)) > 1e-12) {
            ++count;
            changed = i;
            EXPECT_NEAR(std::abs(u(t[m], i) - u(t[m - 1], i)), d.delta, 1e-12);
          }
        EXPECT_EQ(count, 1);
        stepped.insert(changed);
      }
      EXPECT_EQ(stepped.size(), static_cast<std::size_t>(k)) << "every factor stepped once";
    }
  }
}

TEST(CalibrationMorrisDesign, VisitsEveryLevelAndIsSeeded) {
  const ParameterSpace s = four_params();
  const MorrisDesign d = morris_design(s, 6, 60, 9);
  for (int i = 0; i < 4; ++i) {
    std::set<int> levels;
    for (Eigen::Index r = 0; r < d.runs(); ++r) levels.insert(d.grid(r, i));
    EXPECT_EQ(levels.size(), 6u) << "parameter " << i;
  }
  EXPECT_TRUE(morris_design(s, 6, 60, 9).points == d.points);
  EXPECT_FALSE(morris_design(s, 6, 60, 10).points == d.points);
}

TEST(CalibrationMorrisDesign, RejectsBadSettings) {
  const ParameterSpace s = four_params();
  EXPECT_NE(invalid_argument_message([&] { morris_design(s, 5, 7, 1); }).find("levels"), std::string::npos);
  EXPECT_THROW(morris_design(s, 0, 7, 1), std::invalid_argument);
  EXPECT_NE(invalid_argument_message([&] { morris_design(s, 6, 0, 1); }).find("trajectories"), std::string::npos);
  EXPECT_THROW(morris_design(ParameterSpace({{"a", 1.0, 1.0}}), 4, 3, 1), std::invalid_argument);
}
