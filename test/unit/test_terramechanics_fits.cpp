// The terramechanics fits on synthetic curves whose parameters are known: Bekker's
// pressure-sinkage relation (k_c, k_phi, n), Janosi-Hanamoto's shear deformation modulus K, and
// the Mohr-Coulomb line of direct shear; with and without small noise, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "protocols/bekker_fit.hpp"
#include "protocols/janosi_fit.hpp"

using namespace regolith;

namespace {

// Curves p = (kc / b + kphi) z^n at the sinkages z_k = z0 + k dz, with relative Gaussian noise.
PressureSinkageCurve bekker_curve(double b, double kc, double kphi, double n, double noise, std::mt19937_64& rng,
                                  int points = 40, double z0 = 1e-3, double z1 = 0.04) {
  PressureSinkageCurve c;
  c.label = "b=" + std::to_string(b);
  c.b = b;
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < points; ++k) {
    const double z = z0 + (z1 - z0) * k / (points - 1);
    c.sinkage.push_back(z);
    c.pressure.push_back((kc / b + kphi) * std::pow(z, n) * (1 + noise * g(rng)));
  }
  return c;
}

void expect_rel(double got, double want, double tol, const char* what) {
  EXPECT_LE(std::fabs(got - want), tol * std::fabs(want)) << what << ": got " << got << ", want " << want;
}

std::string thrown(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

}  // namespace

TEST(BekkerFit, PlateSizeConvention) {
  EXPECT_DOUBLE_EQ(bekker_plate_size("circle", 0.1016), 0.0508);  // radius
  EXPECT_DOUBLE_EQ(bekker_plate_size("square", 0.05), 0.05);
  EXPECT_DOUBLE_EQ(bekker_plate_size("rectangle", 0.05), 0.05);   // the smaller side
  EXPECT_NE(thrown([] { bekker_plate_size("hexagon", 0.05); }).find("hexagon"), std::string::npos);
  EXPECT_NE(thrown([] { bekker_plate_size("circle", -1); }).find("positive"), std::string::npos);
}

TEST(BekkerFit, RecoversKnownParametersExactly) {
  std::mt19937_64 rng(1);
  // Parameters of the order of a DEM bed: k_c / b and k_phi of the same order, so both matter.
  for (double n : {0.6, 1.0, 1.3}) {
    const double kc = 2.0e4, kphi = 5.0e5;
    const std::vector<PressureSinkageCurve> curves{bekker_curve(0.025, kc, kphi, n, 0, rng),
                                                   bekker_curve(0.05, kc, kphi, n, 0, rng)};
    const BekkerFit f = fit_bekker(curves);
    expect_rel(f.k_c, kc, 1e-5, "k_c");
    expect_rel(f.k_phi, kphi, 1e-5, "k_phi");
    expect_rel(f.n, n, 1e-6, "n");
    EXPECT_GT(f.r_squared, 1 - 1e-10);
    EXPECT_EQ(f.points, 80u);
    ASSERT_EQ(f.plates.size(), 2u);
    expect_rel(f.plates[0].k, kc / 0.025 + kphi, 1e-5, "single plate k");
    expect_rel(f.plates[1].n, n, 1e-6, "single plate n");
    EXPECT_TRUE(f.warnings.empty());
  }
}

TEST(BekkerFit, RecoversKnownParametersWithNoiseWithin2Percent) {
  std::mt19937_64 rng(42);
  const double kc = 1.5e4, kphi = 8.0e5, n = 0.9;
  const std::vector<PressureSinkageCurve> curves{bekker_curve(0.02, kc, kphi, n, 0.005, rng, 60),
                                                 bekker_curve(0.04, kc, kphi, n, 0.005, rng, 60),
                                                 bekker_curve(0.08, kc, kphi, n, 0.005, rng, 60)};
  const BekkerFit f = fit_bekker(curves);
  expect_rel(f.k_c, kc, 0.02, "k_c");
  expect_rel(f.k_phi, kphi, 0.02, "k_phi");
  expect_rel(f.n, n, 0.02, "n");
  // The standard errors describe the scatter: the error is within 4 of them, and they are not 0.
  EXPECT_GT(f.k_c_std_error, 0);
  EXPECT_LT(std::fabs(f.k_c - kc), 4 * f.k_c_std_error);
  EXPECT_LT(std::fabs(f.n - n), 4 * f.n_std_error);
  EXPECT_GT(f.r_squared, 0.999);
  EXPECT_GT(f.rms_pa, 0);
}

TEST(BekkerFit, FitRangeDropsPoints) {
  std::mt19937_64 rng(3);
  std::vector<PressureSinkageCurve> curves{bekker_curve(0.025, 2e4, 5e5, 1.0, 0, rng),
                                           bekker_curve(0.05, 2e4, 5e5, 1.0, 0, rng)};
  // Spoil the deep end of both; a fit range below it still recovers the parameters.
  for (auto& c : curves)
    for (std::size_t i = 0; i < c.sinkage.size(); ++i)
      if (c.sinkage[i] > 0.03) c.pressure[i] *= 3;
  BekkerFitOptions o;
  o.z_max = 0.03;
  const BekkerFit f = fit_bekker(curves, o);
  expect_rel(f.n, 1.0, 1e-6, "n");
  expect_rel(f.k_c, 2e4, 1e-5, "k_c");
}

TEST(BekkerFit, RefusesDegenerateInput) {
  std::mt19937_64 rng(5);
  const PressureSinkageCurve a = bekker_curve(0.025, 2e4, 5e5, 1.0, 0, rng);
  PressureSinkageCurve b = bekker_curve(0.05, 2e4, 5e5, 1.0, 0, rng);
  EXPECT_NE(thrown([&] { fit_bekker({a}); }).find("at least two plate sizes"), std::string::npos);
  PressureSinkageCurve same = a;
  same.label = "again";
  EXPECT_NE(thrown([&] { fit_bekker({a, same}); }).find("same plate size"), std::string::npos);
  PressureSinkageCurve two = b;
  two.sinkage.resize(2);
  two.pressure.resize(2);
  EXPECT_NE(thrown([&] { fit_bekker({a, two}); }).find("at least 3 points"), std::string::npos);
  PressureSinkageCurve zero = b;
  zero.sinkage[4] = 0.0;
  const std::string m = thrown([&] { fit_bekker({a, zero}); });
  EXPECT_NE(m.find("sinkage[4]"), std::string::npos) << m;
  EXPECT_NE(m.find("curve 1"), std::string::npos) << m;
  PressureSinkageCurve neg = b;
  neg.sinkage[0] = -1e-3;
  EXPECT_NE(thrown([&] { fit_bekker({a, neg}); }).find("positive"), std::string::npos);
  PressureSinkageCurve nb = b;
  nb.b = 0;
  EXPECT_NE(thrown([&] { fit_bekker({a, nb}); }).find("b must be > 0"), std::string::npos);
  PressureSinkageCurve mism = b;
  mism.pressure.pop_back();
  EXPECT_NE(thrown([&] { fit_bekker({a, mism}); }).find("points but pressure"), std::string::npos);
  EXPECT_NE(thrown([&] { fit_power_law(two); }).find("at least 3 points"), std::string::npos);
}

namespace {
ShearCurve janosi_curve(double tau_max, double k, double noise, std::mt19937_64& rng, double j1 = 0.01,
                        int points = 50) {
  ShearCurve c;
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < points; ++i) {
    const double j = j1 * i / (points - 1);
    c.displacement.push_back(j);
    c.shear_stress.push_back(tau_max * (1 - std::exp(-j / k)) + noise * tau_max * g(rng));
  }
  return c;
}
}  // namespace

TEST(JanosiFit, RecoversKAndTauMax) {
  std::mt19937_64 rng(7);
  for (double k : {2e-4, 1e-3, 3e-3}) {
    const JanosiFit f = fit_janosi(janosi_curve(2.0e4, k, 0, rng));
    expect_rel(f.k, k, 1e-6, "K");
    ASSERT_EQ(f.tau_max.size(), 1u);
    expect_rel(f.tau_max[0], 2.0e4, 1e-6, "tau_max");
    EXPECT_GT(f.r_squared, 1 - 1e-10);
  }
  const JanosiFit noisy = fit_janosi(janosi_curve(2.0e4, 1.2e-3, 0.005, rng, 0.012, 80));
  expect_rel(noisy.k, 1.2e-3, 0.02, "K (noise)");
  expect_rel(noisy.tau_max[0], 2.0e4, 0.02, "tau_max (noise)");
  EXPECT_GT(noisy.k_std_error, 0);
  EXPECT_LT(std::fabs(noisy.k - 1.2e-3), 4 * noisy.k_std_error);
}

TEST(JanosiFit, FixedTauMaxAndSharedK) {
  std::mt19937_64 rng(9);
  JanosiFitOptions fixed;
  fixed.tau_max = 1.5e4;
  const JanosiFit f = fit_janosi(janosi_curve(1.5e4, 8e-4, 0.003, rng), fixed);
  expect_rel(f.k, 8e-4, 0.02, "K with tau_max given");
  EXPECT_TRUE(f.tau_max_fixed);
  EXPECT_DOUBLE_EQ(f.tau_max[0], 1.5e4);

  // Three normal stresses, one K: each tau_max and the common K come back.
  std::vector<ShearCurve> curves;
  for (double t : {1e4, 2e4, 4e4}) curves.push_back(janosi_curve(t, 1.5e-3, 0.004, rng));
  const JanosiFit s = fit_janosi_shared(curves);
  expect_rel(s.k, 1.5e-3, 0.02, "shared K");
  EXPECT_GT(s.k_std_error, 0);  // well-scaled Jacobian: K's scale (mm) and tau's (kPa) differ by 1e7
  EXPECT_LT(std::fabs(s.k - 1.5e-3), 4 * s.k_std_error);
  EXPECT_GT(s.tau_max_std_error[2], 0);
  ASSERT_EQ(s.tau_max.size(), 3u);
  expect_rel(s.tau_max[0], 1e4, 0.02, "tau_max 0");
  expect_rel(s.tau_max[2], 4e4, 0.02, "tau_max 2");
  EXPECT_EQ(s.points, 150u);
}

TEST(JanosiFit, UpToPeakIgnoresSoftening) {
  std::mt19937_64 rng(11);
  ShearCurve c = janosi_curve(2e4, 5e-4, 0, rng, 0.004, 40);
  // After the last point a strongly softening tail: with up_to_peak the fit sees none of it.
  const double jl = c.displacement.back();
  for (int i = 1; i <= 20; ++i) {
    c.displacement.push_back(jl + 2e-4 * i);
    c.shear_stress.push_back(c.shear_stress.back() * 0.97);
  }
  JanosiFitOptions o;
  o.up_to_peak = true;
  const JanosiFit f = fit_janosi(c, o);
  expect_rel(f.k, 5e-4, 1e-3, "K up to the peak");
  const JanosiFit all = fit_janosi(c);
  EXPECT_GT(std::fabs(all.k - 5e-4), 0.02 * 5e-4);  // the whole curve is not Janosi's form
}

TEST(JanosiFit, RefusesDegenerateInput) {
  ShearCurve c;
  c.displacement = {0, 1e-4, 2e-4};
  c.shear_stress = {0, 1e3, 1.8e3};
  EXPECT_NE(thrown([&] { fit_janosi(c); }).find("at least 3 points"), std::string::npos);
  c.displacement = {0, -1e-4, 2e-4, 3e-4};
  c.shear_stress = {0, 1e3, 1.8e3, 2e3};
  EXPECT_NE(thrown([&] { fit_janosi(c); }).find("displacement[1]"), std::string::npos);
  c.displacement = {1e-4, 2e-4, 3e-4};
  c.shear_stress = {-1, -2, -3};
  EXPECT_NE(thrown([&] { fit_janosi(c); }).find("no positive shear stress"), std::string::npos);
  JanosiFitOptions o;
  o.k_min = 0;
  c.shear_stress = {1, 2, 3};
  EXPECT_NE(thrown([&] { fit_janosi(c, o); }).find("K range"), std::string::npos);
  EXPECT_NE(thrown([&] { fit_janosi_shared({}); }).find("no curves"), std::string::npos);
}

TEST(ShearEnvelope, RecoversCohesionAndFrictionAngle) {
  const double c = 5e3, phi = 35.0, t = std::tan(phi * 3.14159265358979323846 / 180);
  const std::vector<double> s{1e4, 2.5e4, 4e4, 6e4};
  std::vector<double> tau;
  for (double x : s) tau.push_back(c + x * t);
  const ShearEnvelopeFit f = fit_shear_envelope(s, tau);
  EXPECT_NEAR(f.envelope.c_pa, c, 1e-6 * c);
  EXPECT_NEAR(f.envelope.phi_deg, phi, 1e-9);
  EXPECT_NEAR(f.envelope.shear_strength_pa(3e4), c + 3e4 * t, 1e-6);
  EXPECT_NEAR(f.envelope.np, std::pow(std::tan((45 + phi / 2) * 3.14159265358979323846 / 180), 2), 1e-12);
  EXPECT_NEAR(f.c_std_error_pa, 0, 1e-6);
  // With c = 0 through data that have none: phi exactly.
  std::vector<double> tau0;
  for (double x : s) tau0.push_back(x * t);
  const ShearEnvelopeFit f0 = fit_shear_envelope(s, tau0, true);
  EXPECT_NEAR(f0.envelope.phi_deg, phi, 1e-9);
  EXPECT_TRUE(f0.envelope.cohesion_fixed_zero);
  // Bad input named.
  EXPECT_NE(thrown([&] { fit_shear_envelope({1e4, 1e4}, {5e3, 6e3}); }).find("two distinct"), std::string::npos);
  EXPECT_NE(thrown([&] { fit_shear_envelope({1e4, -1}, {5e3, 6e3}); }).find("normal_stress_pa[1]"),
            std::string::npos);
  EXPECT_NE(thrown([&] { fit_shear_envelope({1e4}, {5e3}); }).find("at least 2"), std::string::npos);
}
