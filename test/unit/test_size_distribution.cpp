// Size distributions: analytic moments and medians, the sampler against them, mass <-> number
// conversion, determinism across standard libraries, validation messages.
#include "world/size_distribution.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace regolith;

namespace {

double Phi(double z) { return 0.5 * (1 + std::erf(z / std::sqrt(2.0))); }
double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * 3.14159265358979323846); }
// Independent inverse of Phi by bisection (the test must not trust the library's).
double Phi_inv(double u) {
  double a = -40, b = 40;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (a + b);
    (Phi(m) < u ? a : b) = m;
  }
  return 0.5 * (a + b);
}

struct Stats {
  double mean, var, median;
};
Stats stats(std::vector<double> d) {
  const double n = double(d.size());
  const double m = std::accumulate(d.begin(), d.end(), 0.0) / n;
  double v = 0;
  for (double x : d) v += (x - m) * (x - m);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return {m, v / (n - 1), d[d.size() / 2]};
}
// Mass-weighted median of a sample.
double mass_median(std::vector<double> d) {
  std::sort(d.begin(), d.end());
  double tot = 0;
  for (double x : d) tot += x * x * x;
  double acc = 0;
  for (double x : d) {
    acc += x * x * x;
    if (acc >= 0.5 * tot) return x;
  }
  return d.back();
}
constexpr std::size_t kN = 400000;

}  // namespace

TEST(NormalQuantile, InvertsTheCdf) {
  for (double u : {1e-12, 1e-6, 0.01, 0.02425, 0.2, 0.5, 0.7, 0.97575, 0.999, 1 - 1e-9}) {
    const double x = normal_quantile(u);
    EXPECT_NEAR(normal_cdf(x), u, 1e-14 * std::max(u, 1e-3)) << "u = " << u;
  }
  EXPECT_DOUBLE_EQ(normal_quantile(0.5), 0.0);
}

TEST(SizeDistribution, UniformMomentsMedianAndSampler) {
  const double a = 1e-3, b = 3e-3;
  auto s = SizeDistribution::uniform(a, b);
  EXPECT_NEAR(s.mean(), 2e-3, 1e-15);
  EXPECT_NEAR(s.d50(), 2e-3, 1e-15);
  EXPECT_NEAR(s.moment(3), (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a)), 1e-20);
  EXPECT_DOUBLE_EQ(s.min(), a);
  EXPECT_DOUBLE_EQ(s.max(), b);
  const Stats st = stats(s.sample(kN, 11));
  const double sd = (b - a) / std::sqrt(12.0);
  EXPECT_NEAR(st.mean, 2e-3, 4 * sd / std::sqrt(double(kN)));
  EXPECT_NEAR(st.var / (sd * sd), 1.0, 0.01);
  EXPECT_NEAR(st.median, 2e-3, 0.005 * 2e-3);
}

TEST(SizeDistribution, UniformMassBasisIsInverseCubeByNumber) {
  // Uniform mass per diameter on [1, 2]: number density ~ d^-3, number mean = 2 (1/a - 1/b) /
  // (1/a^2 - 1/b^2) = 4/3, mass median 1.5.
  auto s = SizeDistribution::uniform(1.0, 2.0, SizeBasis::Mass);
  EXPECT_NEAR(s.mean(SizeBasis::Number), 4.0 / 3.0, 1e-13);
  EXPECT_NEAR(s.d50(), 1.5, 1e-13);  // declared (mass) basis
  EXPECT_NEAR(mass_median(s.sample(kN, 3)), 1.5, 0.01);
}

TEST(SizeDistribution, TruncatedNormalMatchesAnalytic) {
  const double mu = 1e-3, sd = 0.2e-3, lo = 0.7e-3, hi = 1.5e-3;
  auto s = SizeDistribution::normal(mu, sd, lo, hi);
  const double al = (lo - mu) / sd, be = (hi - mu) / sd, Z = Phi(be) - Phi(al);
  const double mean = mu + sd * (phi(al) - phi(be)) / Z;
  const double var = sd * sd * (1 + (al * phi(al) - be * phi(be)) / Z - std::pow((phi(al) - phi(be)) / Z, 2));
  const double median = mu + sd * Phi_inv(0.5 * (Phi(al) + Phi(be)));
  EXPECT_NEAR(s.mean(), mean, 1e-12 * mean);
  EXPECT_NEAR(s.moment(2) - s.mean() * s.mean(), var, 1e-9 * var);
  EXPECT_NEAR(s.d50(), median, 1e-12 * median);
  EXPECT_NEAR(s.cdf(median), 0.5, 1e-12);
  const Stats st = stats(s.sample(kN, 5));
  EXPECT_NEAR(st.mean, mean, 4 * std::sqrt(var / kN));
  EXPECT_NEAR(st.var / var, 1.0, 0.01);
  EXPECT_NEAR(st.median, median, 0.002 * median);
  for (double x : s.sample(10000, 6)) {
    ASSERT_GE(x, lo);
    ASSERT_LE(x, hi);
  }
  // Mass median: the d with int_lo^d x^3 n dx = half, checked by its own CDF and the sample.
  const double dm = s.d50(SizeBasis::Mass);
  EXPECT_NEAR(s.cdf(dm, SizeBasis::Mass), 0.5, 1e-10);
  EXPECT_NEAR(mass_median(s.sample(kN, 7)), dm, 0.003 * dm);
}

TEST(SizeDistribution, LognormalMedianMeanAndHatchChoate) {
  const double med = 1e-3, sg = 0.3;
  auto s = SizeDistribution::lognormal(med, sg, med * std::exp(-3 * sg), med * std::exp(3 * sg));
  const double Z = Phi(3) - Phi(-3);
  const double mean = med * std::exp(0.5 * sg * sg) * (Phi(3 - sg) - Phi(-3 - sg)) / Z;
  EXPECT_NEAR(s.d50(), med, 1e-12 * med);  // symmetric truncation in ln d keeps the median
  EXPECT_NEAR(s.mean(), mean, 1e-12 * mean);
  const Stats st = stats(s.sample(kN, 9));
  EXPECT_NEAR(st.mean, mean, 4 * std::sqrt(st.var / kN));
  EXPECT_NEAR(st.median, med, 0.003 * med);
  // Declared on a mass basis: the mass median is the given one, the number median exp(-3 s^2) x it.
  auto m = SizeDistribution::lognormal(med, sg, med * std::exp(-8 * sg), med * std::exp(8 * sg), SizeBasis::Mass);
  EXPECT_NEAR(m.d50(), med, 1e-9 * med);
  EXPECT_NEAR(m.d50(SizeBasis::Number), med * std::exp(-3 * sg * sg), 1e-6 * med);
  EXPECT_NEAR(mass_median(m.sample(kN, 10)), med, 0.01 * med);
}

TEST(SizeDistribution, DiscreteMassFractionsBecomeNumberFractions) {
  // Equal mass at 1 and 2 mm: eight small grains for every large one.
  auto s = SizeDistribution::discrete({2e-3, 1e-3}, {0.5, 0.5}, SizeBasis::Mass);
  EXPECT_NEAR(s.cdf(1e-3), 8.0 / 9.0, 1e-14);
  EXPECT_NEAR(s.mean(), 10.0 / 9.0 * 1e-3, 1e-16);
  EXPECT_DOUBLE_EQ(s.d50(), 1e-3);  // mass median: the 50 % step is reached at 1 mm
  EXPECT_DOUBLE_EQ(s.d50(SizeBasis::Number), 1e-3);
  auto d = s.sample(kN, 4);
  const double big = double(std::count(d.begin(), d.end(), 2e-3)) / kN;
  EXPECT_NEAR(big, 1.0 / 9.0, 4 * std::sqrt(1.0 / 9 * 8.0 / 9 / kN));
  EXPECT_EQ(std::count(d.begin(), d.end(), 1e-3) + std::count(d.begin(), d.end(), 2e-3), long(kN));
}

TEST(SizeDistribution, SieveCurveD50AndPassing) {
  // Passing 0 / 40 / 100 % at 0.5 / 1 / 2 mm.
  const std::vector<double> d = {0.5e-3, 1e-3, 2e-3}, P = {0, 0.4, 1};
  auto lin = SizeDistribution::sieve(d, P, SizeBasis::Mass, false);
  auto lg = SizeDistribution::sieve(d, P, SizeBasis::Mass, true);
  EXPECT_NEAR(lin.d50(), 1e-3 * (1 + 0.1 / 0.6), 1e-15);
  EXPECT_NEAR(lg.d50(), 1e-3 * std::pow(2.0, 1.0 / 6.0), 1e-15);
  EXPECT_NEAR(lg.cdf(1e-3, SizeBasis::Mass), 0.4, 1e-13);
  EXPECT_NEAR(lin.cdf(1.5e-3, SizeBasis::Mass), 0.7, 1e-13);
  // The sample reproduces the mass passing at the middle sieve and the mass median.
  for (const auto* s : {&lin, &lg}) {
    auto x = s->sample(kN, 21);
    double below = 0, tot = 0;
    for (double v : x) {
      tot += v * v * v;
      if (v <= 1e-3) below += v * v * v;
    }
    EXPECT_NEAR(below / tot, 0.4, 0.006);
    EXPECT_NEAR(mass_median(x), s->d50(), 0.005 * s->d50());
  }
  // On a number basis with linear interpolation the first bin is uniform: median 0.5 + 0.5 * 5/4 mm... in bin 2.
  auto num = SizeDistribution::sieve(d, P, SizeBasis::Number, false);
  EXPECT_NEAR(num.d50(), 1e-3 + 1e-3 * (0.1 / 0.6), 1e-15);
  EXPECT_NEAR(num.mean(), 0.4 * 0.75e-3 + 0.6 * 1.5e-3, 1e-15);
}

TEST(SizeDistribution, SeededAndLibraryIndependent) {
  auto s = SizeDistribution::lognormal(1e-3, 0.4, 0.2e-3, 5e-3);
  EXPECT_EQ(s.sample(1000, 42), s.sample(1000, 42));
  EXPECT_NE(s.sample(1000, 42), s.sample(1000, 43));
  // mt19937_64 is fully specified: its 10000th output from the default seed is 9981545732273789042,
  // and the mapping to [0,1) is ours, so a uniform draw is fixed to the bit on every library.
  std::mt19937_64 g;
  g.discard(9999);
  auto u = SizeDistribution::uniform(1.0, 2.0);
  EXPECT_EQ(u.sample(g), 1.0 + (double(9981545732273789042ull >> 11) + 0.5) * 0x1.0p-53);
}

TEST(SizeDistribution, YamlParsingAndUnits) {
  auto s = SizeDistribution::from_yaml(YAML::Load("{type: lognormal, units: mm, median: 0.8, geometric_std: 1.5}"));
  EXPECT_NEAR(s.d50(), 0.8e-3, 1e-15);
  EXPECT_NEAR(s.max(), 0.8e-3 * std::pow(1.5, 3), 1e-15);
  auto v = SizeDistribution::from_yaml(
      YAML::Load("{type: sieve, units: mm, diameters: [0.5, 1, 2], passing_percent: [0, 40, 100]}"));
  EXPECT_NEAR(v.d50(), 1e-3 * std::pow(2.0, 1.0 / 6.0), 1e-15);
  auto m = SizeDistribution::from_yaml(YAML::Load("{type: monodisperse, diameter: 0.002}"));
  EXPECT_DOUBLE_EQ(m.sample(1, 1)[0], 0.002);
  auto n = SizeDistribution::from_yaml(YAML::Load("{type: normal, mean: 1.0e-3, std: 1.0e-4}"));
  EXPECT_NEAR(n.min(), 0.7e-3, 1e-15);
}

TEST(SizeDistribution, ValidationNamesTheField) {
  auto msg = [](const char* y) {
    try {
      SizeDistribution::from_yaml(YAML::Load(y), "psd");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg("{type: normal, mean: 1.0, std: -1}").find("psd.std"), std::string::npos);
  EXPECT_NE(msg("{type: sieve, diameters: [1, 0.5], passing: [0, 1]}").find("psd.diameters"), std::string::npos);
  EXPECT_NE(msg("{type: sieve, diameters: [1, 2], passing: [0, 0.9]}").find("psd.passing"), std::string::npos);
  EXPECT_NE(msg("{type: discrete, diameters: [1, 2], fractions: [1]}").find("psd.fractions"), std::string::npos);
  EXPECT_NE(msg("{type: uniform, min: 2, max: 1}").find("psd.max"), std::string::npos);
  EXPECT_NE(msg("{type: uniform, min: 1, max: 2, mean: 3}").find("psd.mean"), std::string::npos);
  EXPECT_NE(msg("{type: gamma}").find("psd.type"), std::string::npos);
  EXPECT_NE(msg("{type: monodisperse, diameter: 1, units: in}").find("psd.units"), std::string::npos);
  EXPECT_NE(msg("{type: normal, mean: 1.0, std: 0.5}").find("psd.min"), std::string::npos);
  EXPECT_NE(msg("{type: lognormal, median: 1.0}").find("psd.sigma"), std::string::npos);
}
