// Single-wheel metrics on synthetic trajectories, surfaces and contact sets, against values
// computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/wheel_metrics.hpp"
#include "geometry/wall.hpp"
#include "terrain/bed.hpp"
#include "world/world.hpp"

using namespace regolith;

TEST(WheelMetrics, SlipFromASyntheticTrajectory) {
  // A wheel of r = 5 cm turning at 2 rad/s (omega r = 0.1 m/s) while its centre moves 0.08 m/s:
  // slip = 1 - 0.08 / 0.1 = 0.2. Read it back from positions and angles sampled every 10 ms.
  const double r = 0.05, omega = 2.0, v = 0.08, dt = 0.01;
  std::vector<double> x, angle;
  for (int k = 0; k <= 100; ++k) {
    x.push_back(0.02 + v * k * dt);
    angle.push_back(omega * k * dt);
  }
  for (int k = 1; k <= 100; ++k) {
    const double vk = (x[k] - x[k - 1]) / dt, wk = (angle[k] - angle[k - 1]) / dt;
    EXPECT_NEAR(wheel_slip(vk, wk, r), 0.2, 1e-9);
  }
  // Skid (a braked wheel pushed faster than it turns): v = 0.125 m/s gives slip -0.25.
  EXPECT_NEAR(wheel_slip(0.125, omega, r), -0.25, 1e-12);
  EXPECT_NEAR(wheel_slip(0.0, omega, r), 1.0, 1e-12);  // spinning in place
  EXPECT_TRUE(std::isnan(wheel_slip(0.05, 0.0, r)));  // a locked wheel has no slip
  // The carriage speed that sets a slip: (1 - 0.3) x 0.1 m/s.
  EXPECT_NEAR(carriage_speed_for_slip(0.3, omega, r), 0.07, 1e-12);
  EXPECT_NEAR(wheel_slip(carriage_speed_for_slip(0.7, omega, r), omega, r), 0.7, 1e-12);
}

TEST(WheelMetrics, SinkageBelowTheUndisturbedSurface) {
  // A sloping surface z = 0.03 + 0.1 x on 1 cm cells: bilinear interpolation is exact for it.
  HeightMap m;
  m.resolution = 0.01;
  m.x0 = 0;
  m.y0 = -0.02;
  m.nx = 10;
  m.ny = 4;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) m.z.push_back(float(0.03 + 0.1 * (m.x0 + (i + 0.5) * m.resolution)));
  const Vec3 centre(0.05, 0.0, 0.07);
  const double surface = surface_under_wheel(m, centre, Vec3::UnitY(), 0.02);
  EXPECT_NEAR(surface, 0.035, 1e-7);  // float cells
  // Rim bottom at 0.07 - 0.05 = 0.02, 15 mm below the surface.
  EXPECT_NEAR(wheel_sinkage(centre.z(), 0.05, surface), 0.015, 1e-7);
  // A wheel above the surface has negative sinkage.
  EXPECT_NEAR(wheel_sinkage(0.09, 0.05, 0.035), -0.005, 1e-12);
  // Off the map: NaN, not a number that looks like a surface.
  EXPECT_TRUE(std::isnan(surface_under_wheel(m, Vec3(0.5, 0, 0.07), Vec3::UnitY(), 0.02)));
}

TEST(WheelMetrics, ForcesSplitIntoDrawbarPullLoadAndTorque) {
  // Ground wrench on a wheel rolling along +x (z up, spin axis +y): forward 3 N, up 20 N, 0.5 N
  // sideways, torque -1.5 N m about +y (the ground resists the spin).
  const WheelForces w = wheel_forces(Vec3(3, 0.5, 20), Vec3(0.2, -1.5, 0.1), Vec3::UnitX(), Vec3::UnitZ());
  EXPECT_NEAR(w.drawbar_pull, 3.0, 1e-12);
  EXPECT_NEAR(w.normal_load, 20.0, 1e-12);
  EXPECT_NEAR(w.lateral_force, 0.5, 1e-12);
  EXPECT_NEAR(w.driving_torque, 1.5, 1e-12);
  // Travelling along -x flips the spin axis, so the same ground torque now drives it.
  const WheelForces b = wheel_forces(Vec3(3, 0.5, 20), Vec3(0.2, -1.5, 0.1), -Vec3::UnitX(), Vec3::UnitZ());
  EXPECT_NEAR(b.drawbar_pull, -3.0, 1e-12);
  EXPECT_NEAR(b.driving_torque, -1.5, 1e-12);
}

TEST(WheelMetrics, ContactPatchOfASyntheticContactSet) {
  // Contacts on the rim (r = 5 cm) at angles from the downward vertical of -0.1, 0, 0.2 and
  // 0.5 rad, across the tread at y = -15, 0, +15 mm; grain 3 touches twice.
  const double r = 0.05;
  const Vec3 c(0.1, 0.0, 0.06);
  const double th[] = {-0.1, 0.0, 0.2, 0.5, 0.2};
  const double y[] = {0.0, -0.015, 0.015, 0.0, 0.0};
  const std::size_t g[] = {7, 3, 9, 11, 3};
  std::vector<Vec3> pts;
  std::vector<std::size_t> grains;
  for (int k = 0; k < 5; ++k) {
    pts.push_back(c + Vec3(r * std::sin(th[k]), y[k], -r * std::cos(th[k])));
    grains.push_back(g[k]);
  }
  const ContactPatch p = contact_patch(pts, grains, c, Vec3::UnitX(), Vec3::UnitZ());
  EXPECT_EQ(p.grains, 4u);
  EXPECT_NEAR(p.entry_angle, 0.5, 1e-12);
  EXPECT_NEAR(p.exit_angle, 0.1, 1e-12);
  EXPECT_NEAR(p.length, r * (std::sin(0.5) + std::sin(0.1)), 1e-12);
  EXPECT_NEAR(p.width, 0.03, 1e-12);
  EXPECT_EQ(contact_patch({}, {}, c, Vec3::UnitX(), Vec3::UnitZ()).grains, 0u);
  EXPECT_THROW(contact_patch(pts, {1}, c, Vec3::UnitX(), Vec3::UnitZ()), std::invalid_argument);
}

TEST(WheelMetrics, WallContactsFindTheOverlappingGrains) {
  // Three 1 mm grains over the plane z = 0: overlapping (centre 0.8 mm up), just touching
  // (centre 1 mm up: no overlap) and clear (2 mm up).
  World w;
  w.materials().add(Material{});
  w.add_sphere(Vec3(0, 0, 0.0008), 0.001, 0);
  w.add_sphere(Vec3(0.01, 0, 0.001), 0.001, 0);
  w.add_sphere(Vec3(0.02, 0, 0.002), 0.001, 0);
  PlaneWall plane(Vec3::Zero(), Vec3::UnitZ());
  std::vector<Vec3> pts;
  std::vector<std::size_t> grain;
  wall_contacts(w, plane, pts, grain);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(grain[0], 0u);
  EXPECT_NEAR(pts[0].z(), 0.0, 1e-15);
}

TEST(WheelMetrics, WindowStatistics) {
  const std::vector<double> v{9, 1, 2, 3, 4, 9};
  const WindowStats s = window_stats(v, 1, 5);
  EXPECT_EQ(s.n, 4u);
  EXPECT_NEAR(s.mean, 2.5, 1e-12);
  EXPECT_NEAR(s.std, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_EQ(window_stats(v, 4, 2).n, 0u);
}
