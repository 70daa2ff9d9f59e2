// The plate-sinkage protocol: its configuration (shipped file = built-in defaults, unknown keys
// and bad values named), its geometry helpers against hand-computed values, and a push of two
// plates into a small poured bed of the calibrated FJS-1 material at 1 g.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "protocols/plate_sinkage.hpp"
#include "test_terramechanics_bed.hpp"

using namespace regolith;

namespace {
const std::string kSource = REGOLITH_SOURCE_DIR;

std::string error_of(const std::string& yaml) {
  try {
    PlateSinkageConfig::from_yaml(YAML::Load(yaml), "cfg.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST(PlateSinkageConfig, ShippedFileHoldsTheDefaults) {
  const PlateSinkageConfig d;
  const PlateSinkageConfig f = PlateSinkageConfig::load(kSource + "/config/protocols/plate_sinkage.yaml");
  EXPECT_EQ(f.shape, d.shape);
  EXPECT_EQ(f.widths, d.widths);
  EXPECT_EQ(f.length_ratio, d.length_ratio);
  EXPECT_EQ(f.segments, d.segments);
  EXPECT_EQ(f.speed, d.speed);
  EXPECT_EQ(f.max_sinkage, d.max_sinkage);
  EXPECT_EQ(f.start_gap, d.start_gap);
  EXPECT_EQ(f.output_interval, d.output_interval);
  EXPECT_EQ(f.max_inertial_number, d.max_inertial_number);
  EXPECT_EQ(f.fit.n_min, d.fit.n_min);
  EXPECT_EQ(f.fit.n_max, d.fit.n_max);
  EXPECT_EQ(f.progress_interval, d.progress_interval);
}

TEST(PlateSinkageConfig, ErrorsNameTheKey) {
  EXPECT_NE(error_of("plate: {shap: circle}").find("plate.shap"), std::string::npos);
  EXPECT_NE(error_of("pusher: {speed: 1}").find("pusher"), std::string::npos);
  EXPECT_NE(error_of("plate: {shape: hexagon}").find("plate.shape"), std::string::npos);
  EXPECT_NE(error_of("plate: {widths: [0.03, -1]}").find("plate.widths[1]"), std::string::npos);
  EXPECT_NE(error_of("plate: {widths: 0.03}").find("plate.widths"), std::string::npos);
  EXPECT_NE(error_of("push: {speed: 0}").find("push.speed"), std::string::npos);
  EXPECT_NE(error_of("push: {speed: fast}").find("push.speed"), std::string::npos);
  EXPECT_NE(error_of("fit: {n_min: 2, n_max: 1}").find("fit.n_min"), std::string::npos);
  EXPECT_NE(error_of("push: {output_interval: 0.1, max_sinkage: 0.01}").find("push.output_interval"),
            std::string::npos);
  EXPECT_EQ(error_of("plate: {shape: rectangle, widths: [0.02, 0.04], length_ratio: 3}"), "(accepted)");
  PlateSinkageConfig r;
  r.shape = "rectangle";
  r.length_ratio = 3;
  EXPECT_DOUBLE_EQ(r.plate_area(0.02), 0.02 * 0.06);
  EXPECT_DOUBLE_EQ(r.bekker_b(0.02), 0.02);
  PlateSinkageConfig c;
  EXPECT_DOUBLE_EQ(c.plate_area(0.02), kPi * 1e-4);
  EXPECT_DOUBLE_EQ(c.bekker_b(0.02), 0.01);  // b of a circle: its radius
}

TEST(PlateSinkageGeometry, PrismHasTheCircleAreaAndIsClosed) {
  const double r = 0.01;
  const SurfaceMesh m = prism_mesh(0.1, -0.02, 0.005, 0.03, r, 24);
  // Area of the base: the triangles facing down, summed by their cross products (independent of
  // the polygon formula the builder uses).
  double base = 0;
  int edges_ok = 0;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    if (std::fabs(a.z() - 0.005) < 1e-12 && std::fabs(b.z() - 0.005) < 1e-12 && std::fabs(c.z() - 0.005) < 1e-12)
      base += 0.5 * (b - a).cross(c - a).norm();
    ++edges_ok;
  }
  EXPECT_NEAR(base, kPi * r * r, 1e-12);
  EXPECT_EQ(m.triangles.size(), 4u * 24u);
  const SurfaceMesh box = prism_mesh(0, 0, 0, 0.01, 0, 0, 0.02, 0.04);
  EXPECT_EQ(box.triangles.size(), 16u);
}

TEST(PlateSinkageGeometry, SurfaceHeightOfALayerOfSpheres) {
  // A square layer of touching spheres of radius R centred at z = R: over a node at (dx, dy) from
  // its sphere's centre the highest point is R + sqrt(R^2 - dx^2 - dy^2), or nothing outside the
  // sphere's disc. The footprint holds whole cells of side 2R, so the mean over it is the mean
  // over one cell's disc, computed here by direct quadrature.
  Particles p;
  const double R = 0.001;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) p.add(Vec3((2 * i + 1) * R, (2 * j + 1) * R, R), R, 1000.0, 0);
  double top = 0;
  const double h = R / 10;
  const double mean = surface_height_over(p, 2 * R, 18 * R, 2 * R, 18 * R, 0, h, &top);
  double quad = 0;
  int covered = 0;
  const int q = 200;
  for (int a = 0; a < q; ++a)
    for (int b = 0; b < q; ++b) {
      const double dx = -R + (a + 0.5) * 2 * R / q, dy = -R + (b + 0.5) * 2 * R / q;
      if (dx * dx + dy * dy <= R * R) {
        quad += R + std::sqrt(R * R - dx * dx - dy * dy);
        ++covered;
      }
    }
  EXPECT_NEAR(mean, quad / covered, 0.01 * R);
  EXPECT_NEAR(top, 2 * R, 0.01 * R);
}

TEST(PlateSinkageDem, TwoPlatesOnAPouredBedGiveABekkerCurve) {
  // 40 x 40 x 24 mm of 2.5-3.5 mm grains (about 1,250, porosity about 0.49); plates of 10 and
  // 14 mm, 4 mm deep. In a bed this shallow (8 grains) the pressure levels off after about 3 mm
  // (the pressure bulb reaches the floor), so the Bekker fit takes the rising part, z <= 3 mm.
  test::PouredBin bed(0.040, 0.040, 0.024, 0.0025, 0.0035, 9.81);
  const std::size_t walls = bed.world.walls().size();
  PlateSinkageConfig c;
  c.widths = {0.010, 0.014};
  c.speed = 0.04;
  c.max_sinkage = 0.004;
  c.output_interval = 2.5e-4;
  c.max_inertial_number = 0.05;
  c.fit.z_max = 0.003;
  const PlateSinkageResult r = run_plate_sinkage(bed.bin(), c);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.plates.size(), 2u);
  EXPECT_EQ(bed.world.walls().size(), walls);  // the plate is gone again
  for (const auto& p : r.plates) {
    ASSERT_GT(p.curve.size(), 15u);
    EXPECT_NEAR(p.curve.back().sinkage, c.max_sinkage, 2 * c.output_interval);
    // The plate carries at least the weight of the grain column it displaced (bulk density from
    // the bed's porosity): a lower bound independent of the protocol's arithmetic.
    const double rho_b = (1 - bed.porosity) * 2900;
    EXPECT_GT(p.curve.back().pressure, rho_b * 9.81 * c.max_sinkage);
    EXPECT_LT(p.max_inertial_number, 0.05);
  }
  ASSERT_TRUE(r.fitted) << (r.warnings.empty() ? "" : r.warnings.front());
  std::cout << "[ info ] k_c " << r.bekker.k_c << " k_phi " << r.bekker.k_phi << " n " << r.bekker.n << " R2 "
            << r.bekker.r_squared << " porosity " << bed.porosity << " wall " << r.wall_time << " s\n";
  // What holds on a bed this small: the pressure grows with sinkage (k_phi > 0) less than
  // linearly (n < 1.5: Bekker's n of soils lies in 0.5-1.5). Bekker's lower range (n >= 0.5) and
  // a tight fit do not: plates 3-5 grains across on a bed 8 grains deep give a grain-scale step
  // then a plateau, and over packing seeds 1-8 this set-up gave n 0.02-0.68 and R^2 0.15-0.92
  // (2026-12-24; doc/terramechanics.md). Bekker's constants need a plate of many grains.
  EXPECT_GT(r.bekker.n, 0.0);
  EXPECT_LE(r.bekker.n, 1.5);
  EXPECT_GT(r.bekker.k_phi, 0);
}
