// Mohr–Coulomb envelope fit from triaxial peaks.
#include "protocols/mohr_coulomb.hpp"

#include "io/recordings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace {

using regolith::fit_mohr_coulomb;
using regolith::fit_mohr_coulomb_cohesionless;
using regolith::MohrCoulombFit;

constexpr double kPi = 3.14159265358979323846;

std::vector<double> peaks_from(double c_pa, double phi_deg, const std::vector<double>& s3) {
  const double np = regolith::mohr_coulomb_np(phi_deg);
  std::vector<double> q;
  for (double s : s3) q.push_back(s * np + 2.0 * c_pa * std::sqrt(np) - s);
  return q;
}

TEST(MohrCoulomb, NpRoundTrip) {
  EXPECT_NEAR(regolith::mohr_coulomb_np(30.0), 3.0, 1e-12);  // tan^2(60 deg) = 3
  EXPECT_NEAR(regolith::mohr_coulomb_np(0.0), 1.0, 1e-12);
  for (double phi : {5.0, 25.0, 40.0, 51.55, 70.0}) {
    EXPECT_NEAR(regolith::mohr_coulomb_phi_deg(regolith::mohr_coulomb_np(phi)), phi, 1e-10);
    const double s = std::sin(phi * kPi / 180.0);
    EXPECT_NEAR(regolith::mohr_coulomb_np(phi), (1 + s) / (1 - s), 1e-9);
  }
}

TEST(MohrCoulomb, ExactRecoveryFromSyntheticPeaks) {
  const std::vector<double> s3{6250, 12500, 25000, 50000};
  for (double c : {0.0, 3100.0, 12000.0}) {
    for (double phi : {20.0, 35.0, 51.55}) {
      const MohrCoulombFit f = fit_mohr_coulomb(s3, peaks_from(c, phi, s3));
      EXPECT_NEAR(f.c_pa, c, 1e-6) << "c " << c << " phi " << phi;
      EXPECT_NEAR(f.phi_deg, phi, 1e-9);
      EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
      EXPECT_NEAR(f.rms_residual_pa, 0.0, 1e-6);
      EXPECT_FALSE(f.cohesion_fixed_zero);
      EXPECT_TRUE(f.warnings.empty());
      ASSERT_EQ(f.circles.size(), s3.size());
      // Every circle touches the envelope: distance from its centre to the line = its radius.
      const double t = std::tan(phi * kPi / 180.0);
      for (const auto& circ : f.circles) {
        const double dist = (c + circ.center_pa * t) / std::sqrt(1 + t * t);
        EXPECT_NEAR(dist, circ.radius_pa, 1e-6 * circ.radius_pa);
        EXPECT_NEAR(circ.sigma1_pa - circ.sigma3_pa, 2 * circ.radius_pa, 1e-9);
        EXPECT_NEAR(f.peak_deviatoric_pa(circ.sigma3_pa), 2 * circ.radius_pa, 1e-6);
      }
      EXPECT_NEAR(f.shear_strength_pa(10000.0), c + 10000.0 * t, 1e-6);
    }
  }
  // Cohesionless data through the c = 0 variant.
  const MohrCoulombFit z = fit_mohr_coulomb_cohesionless(s3, peaks_from(0.0, 38.0, s3));
  EXPECT_NEAR(z.phi_deg, 38.0, 1e-10);
  EXPECT_EQ(z.c_pa, 0.0);
  EXPECT_TRUE(z.cohesion_fixed_zero);
  EXPECT_NEAR(z.r_squared, 1.0, 1e-12);
}

TEST(MohrCoulomb, QhePeaksOfSeed002) {
  // Experimental peaks of Table 2 (data/recordings/qhe-triaxial/manifest.yaml).
  const std::vector<double> s3{6250, 12500, 25000}, q{40100, 101600, 188200};
  const MohrCoulombFit f = fit_mohr_coulomb(s3, q);
  const MohrCoulombFit z = fit_mohr_coulomb_cohesionless(s3, q);
  std::printf("QH-E least squares: phi %.3f deg, c %.1f Pa, Np %.4f, R^2 %.5f, rms %.0f Pa\n", f.phi_deg, f.c_pa, f.np,
              f.r_squared, f.rms_residual_pa);
  std::printf("QH-E c = 0:         phi %.3f deg, Np %.4f, R^2 %.5f, rms %.0f Pa\n", z.phi_deg, z.np, z.r_squared,
              z.rms_residual_pa);
  // Measured: phi = 52.66 deg, c = -0.54 kPa (slightly negative, i.e. near zero), R^2 = 0.9933.
  EXPECT_GT(f.phi_deg, 52.0);
  EXPECT_LT(f.phi_deg, 53.0);
  EXPECT_NEAR(f.phi_deg, 52.66, 0.01);
  EXPECT_NEAR(f.c_pa, -540.0, 10.0);
  EXPECT_LT(std::abs(f.c_pa), 1000.0);
  EXPECT_GT(f.r_squared, 0.99);
  EXPECT_FALSE(f.warnings.empty());  // the negative cohesion is reported
  // The c = 0 fit: phi = 52.32 deg, R^2 = 0.9928.
  EXPECT_NEAR(z.phi_deg, 52.32, 0.01);
  EXPECT_LE(z.r_squared, f.r_squared);
  // Seed 002 states c = 3.1 kPa, phi = 51.55 deg from a graphical common tangent; a least-squares fit
  // of the three peaks does not reproduce that cohesion (see the report).
  EXPECT_GT(std::abs(f.c_pa - 3100.0), 3000.0);
  ASSERT_EQ(f.circles.size(), 3u);
  EXPECT_NEAR(f.circles[0].center_pa, 26300.0, 1e-9);
  EXPECT_NEAR(f.circles[0].radius_pa, 20050.0, 1e-9);
}

TEST(MohrCoulomb, QheFromTheShippedRecordingSet) {
  // Relative to the package root, the tests' working directory; a missing set fails.
  const std::string set = "data/recordings/qhe-triaxial";
  ASSERT_TRUE(std::filesystem::exists(set + "/manifest.yaml")) << "missing " << set << "/manifest.yaml";
  const regolith::RecordingSet rs = regolith::load_recording_set(set);
  std::vector<double> s3, q;
  for (const regolith::Recording* r : rs.of_test(regolith::RecordingTest::Triaxial)) {
    s3.push_back(r->condition("confining_stress_pa"));
    q.push_back(r->measured_value("peak_deviatoric_stress_pa"));
  }
  ASSERT_EQ(s3.size(), 3u);
  const MohrCoulombFit f = fit_mohr_coulomb(s3, q);
  EXPECT_NEAR(f.phi_deg, 52.66, 0.01);
  EXPECT_NEAR(f.c_pa, -540.0, 10.0);
}

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (...) {
    return "wrong exception type";
  }
  return "no exception";
}

TEST(MohrCoulomb, BadInputThrowsNamingTheField) {
  const std::string too_few = error_of([] { fit_mohr_coulomb({1000}, {5000}); });
  EXPECT_NE(too_few.find("at least 2"), std::string::npos) << too_few;
  EXPECT_NE(error_of([] { fit_mohr_coulomb({1000, 2000}, {5000}); }).find("peak_deviatoric_pa has 1"),
            std::string::npos);
  EXPECT_NE(error_of([] { fit_mohr_coulomb({1000, -2000}, {5000, 6000}); }).find("confining_stress_pa[1]"),
            std::string::npos);
  EXPECT_NE(error_of([] { fit_mohr_coulomb({1000, 0.0}, {5000, 6000}); }).find("confining_stress_pa[1]"),
            std::string::npos);
  EXPECT_NE(error_of([] { fit_mohr_coulomb({1000, 2000}, {std::nan(""), 6000}); }).find("peak_deviatoric_pa[0]"),
            std::string::npos);
  EXPECT_NE(error_of([] { fit_mohr_coulomb({1000, 2000}, {5000, -1}); }).find("peak_deviatoric_pa[1]"),
            std::string::npos);
  EXPECT_NE(error_of([] { fit_mohr_coulomb({1000, 1000}, {5000, 6000}); }).find("distinct"), std::string::npos);
  EXPECT_NE(error_of([] { fit_mohr_coulomb_cohesionless({1000}, {5000}); }).find("at least 2"), std::string::npos);
  // Equal confining stresses are fine when c is fixed.
  EXPECT_NO_THROW(fit_mohr_coulomb_cohesionless({1000, 1000}, {5000, 6000}));
  // sigma1 falling with sigma3: no friction angle.
  EXPECT_THROW(fit_mohr_coulomb({1000, 2000, 3000}, {90000, 40000, 1000}), std::runtime_error);
}

}  // namespace
