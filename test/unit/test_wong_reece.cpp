// The Wong-Reece wheel model against integrals done by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/wong_reece.hpp"

using namespace regolith;

namespace {
WongReeceSoil linear_soil(double cohesion, double K) {
  WongReeceSoil s;
  s.k_c = 2000;     // N/m^2 with n = 1
  s.k_phi = 8e5;    // N/m^3
  s.n = 1;
  s.cohesion = cohesion;
  s.friction_angle = 0;
  s.shear_modulus = K;
  return s;
}
}  // namespace

TEST(WongReece, FrictionlessFrontRegionByHand) {
  // c1 = c2 = 0: theta_m = theta_2 = 0, the whole contact follows sigma = k r (cos t - cos t1)
  // (n = 1, k = k_c / b + k_phi). With no shear strength:
  //   W  = r^2 b k (t1 / 2 - sin(2 t1) / 4),  DP = -r^2 b k (1 - cos t1)^2 / 2,  T = 0.
  const WongReeceWheel w{0.05, 0.04};
  const WongReeceSoil soil = linear_soil(0, 0.01);
  WongReeceModel m;
  m.c1 = 0;
  m.c2 = 0;
  const double t1 = 0.4, k = 2000 / 0.04 + 8e5, r = 0.05, b = 0.04;
  const WongReeceResult res = wong_reece_at(soil, w, t1, 0.2, m);
  const double W = r * r * b * k * (t1 / 2 - std::sin(2 * t1) / 4);
  const double DP = -r * r * b * k * std::pow(1 - std::cos(t1), 2) / 2;
  EXPECT_NEAR(res.normal_load / W, 1.0, 1e-9);
  EXPECT_NEAR(res.drawbar_pull / DP, 1.0, 1e-9);
  EXPECT_NEAR(res.driving_torque, 0.0, 1e-12);
  EXPECT_NEAR(res.sinkage, r * (1 - std::cos(t1)), 1e-15);
  // The load -> entry angle inversion recovers t1.
  const WongReeceResult inv = wong_reece_for_load(soil, w, W, 0.2, m);
  EXPECT_NEAR(inv.entry_angle, t1, 1e-9);
}

TEST(WongReece, RearRegionByHand) {
  // c1 = 0.5, c2 = 0: theta_m = t1 / 2, and the rear law's argument t1 - (t / t_m)(t1 - t_m)
  // becomes t1 - t, so sigma_rear = k r (cos(t1 - t) - cos t1). Frictionless:
  //   W / (r^2 b k) = [t/2 + sin 2t / 4 - cos t1 sin t] from t1/2 to t1
  //                 + [t cos t1 / 2 - sin(t1 - 2t) / 4 - cos t1 sin t] from 0 to t1/2.
  const WongReeceWheel w{0.05, 0.04};
  WongReeceModel m;
  m.c1 = 0.5;
  m.c2 = 0;
  const double t1 = 0.5, k = 2000 / 0.04 + 8e5, r = 0.05, b = 0.04, c = std::cos(t1);
  auto front = [&](double t) { return t / 2 + std::sin(2 * t) / 4 - c * std::sin(t); };
  auto rear = [&](double t) { return t * c / 2 - std::sin(t1 - 2 * t) / 4 - c * std::sin(t); };
  const double W = r * r * b * k * (front(t1) - front(t1 / 2) + rear(t1 / 2) - rear(0));
  const WongReeceResult res = wong_reece_at(linear_soil(0, 0.01), w, t1, 0.3, m);
  EXPECT_NEAR(res.max_stress_angle, t1 / 2, 1e-15);
  EXPECT_NEAR(res.normal_load / W, 1.0, 1e-8);
}

TEST(WongReece, CohesiveShearByHand) {
  // c = 1 kPa, phi = 0 and K much shorter than the shear displacement: tau = c over the patch
  // (except a sliver at the entry, where j -> 0), so T = r^2 b c t1 and
  // DP = r b (c sin t1 - k r (1 - cos t1)^2 / 2), W = r b (k r (t1/2 - sin 2t1 / 4) + c (1 - cos t1)).
  const WongReeceWheel w{0.05, 0.04};
  WongReeceModel m;
  m.c1 = 0;
  m.c2 = 0;
  m.intervals = 20000;
  const double t1 = 0.4, k = 2000 / 0.04 + 8e5, r = 0.05, b = 0.04, C = 1000;
  const WongReeceResult res = wong_reece_at(linear_soil(C, 1e-7), w, t1, 0.5, m);
  EXPECT_NEAR(res.driving_torque / (r * r * b * C * t1), 1.0, 1e-3);
  EXPECT_NEAR(res.drawbar_pull / (r * b * (C * std::sin(t1) - k * r * std::pow(1 - std::cos(t1), 2) / 2)), 1.0, 1e-3);
  EXPECT_NEAR(res.normal_load / (r * b * (k * r * (t1 / 2 - std::sin(2 * t1) / 4) + C * (1 - std::cos(t1)))), 1.0, 1e-3);
}

TEST(WongReece, PullRisesWithSlipOnAFrictionalSoilAndErrors) {
  WongReeceSoil sand;
  sand.k_c = 1000;
  sand.k_phi = 1.5e6;
  sand.n = 1.1;
  sand.cohesion = 200;
  sand.friction_angle = 35 * 3.14159265358979 / 180;
  sand.shear_modulus = 0.01;
  const WongReeceWheel w{0.05, 0.04};
  // A 5 N load (entry angle about 0.65 rad): DP/W rises with slip and turns positive (at heavy
  // loads, theta_1 near 1 rad, the model's slip-sinkage makes it fall again at high slip).
  double last = -1e9;
  for (double s : {0.0, 0.1, 0.2, 0.3, 0.5, 0.7}) {
    const WongReeceResult r = wong_reece_for_load(sand, w, 5.0, s);
    EXPECT_NEAR(r.normal_load, 5.0, 1e-6);
    EXPECT_GT(r.pull_coefficient(), last) << s;
    last = r.pull_coefficient();
  }
  EXPECT_GT(last, 0.0);
  EXPECT_THROW(wong_reece_for_load(sand, w, 1e9, 0.2), std::invalid_argument);  // past the axle
  EXPECT_THROW(wong_reece_for_load(sand, w, -1, 0.2), std::invalid_argument);
  WongReeceSoil bad = sand;
  bad.shear_modulus = 0;
  EXPECT_THROW(wong_reece_at(bad, w, 0.3, 0.2), std::invalid_argument);
}
