// Region filling: no overlaps, everything inside, one result per seed, the requested amount or a
// reason, spatially sorted output, existing spheres avoided, and the spheres handed to a World.
#include "world/insertion.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "world/clumps.hpp"
#include "world/world.hpp"

using namespace regolith;

namespace {

// Brute force over all pairs: the smallest surface gap (negative = overlap).
double min_gap(const InsertionResult& r) {
  double g = 1e300;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    for (std::size_t j = i + 1; j < r.x.size(); ++j)
      g = std::min(g, (r.x[i] - r.x[j]).norm() - r.radius[i] - r.radius[j]);
  return g;
}
double min_clearance(const Region& reg, const InsertionResult& r) {
  double c = 1e300;
  for (std::size_t i = 0; i < r.x.size(); ++i) c = std::min(c, reg.clearance(r.x[i]) - r.radius[i]);
  return c;
}
// The output order: cells of one largest diameter, z-major.
bool sorted_by_cell(const InsertionResult& r) {
  double rmax = 0;
  Vec3 lo = r.x[0];
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    rmax = std::max(rmax, r.radius[i]);
    lo = lo.cwiseMin(r.x[i]);
  }
  auto key = [&](const Vec3& p) {
    const Vec3 q = (p - lo) / (2 * rmax);
    return std::array<long, 3>{long(q.z()), long(q.y()), long(q.x())};
  };
  for (std::size_t i = 1; i < r.x.size(); ++i)
    if (key(r.x[i]) < key(r.x[i - 1])) return false;
  return true;
}

}  // namespace

TEST(Region, ClearanceOfBoxCylinderAndFunnel) {
  const Region b = Region::box(Vec3(0, 0, 0), Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(b.clearance(Vec3(0.5, 1, 1.5)), 0.5);
  EXPECT_LT(b.clearance(Vec3(1.5, 1, 1)), 0);
  EXPECT_DOUBLE_EQ(b.volume(), 6.0);
  const Region c = Region::cylinder(Vec3(1, 1, 0), 0.5, 2);
  EXPECT_NEAR(c.clearance(Vec3(1.2, 1, 1)), 0.3, 1e-15);
  EXPECT_NEAR(c.clearance(Vec3(1, 1, 0.1)), 0.1, 1e-15);
  EXPECT_NEAR(c.volume(), kPi * 0.25 * 2, 1e-15);
  // Cone, apex down at the origin, 45 degrees: a point on the axis at height h is h / sqrt(2) from the side.
  const Region k = Region::frustum(Vec3::Zero(), 0.0, 1.0, 1.0);
  EXPECT_NEAR(k.clearance(Vec3(0, 0, 0.5)), 0.5 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(k.volume(), kPi / 3, 1e-15);
  const Region f = Region::funnel(Vec3::Zero(), 0.2, 1.0, 1.0, 2.0);
  EXPECT_NEAR(f.volume(), kPi * (0.04 + 0.2 + 1) / 3 + kPi * 2, 1e-14);
  EXPECT_NEAR(f.clearance(Vec3(0.7, 0, 2.0)), 0.3, 1e-15);
  try {
    Region::from_yaml(YAML::Load("{shape: cylinder, base: [0, 0, 0], radius: -1, height: 1}"), "fill.region");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fill.region.r_bottom"), std::string::npos) << e.what();
  }
}

TEST(Insertion, RandomBoxHasNoOverlapsStaysInsideAndIsSeeded) {
  const Region box = Region::box(Vec3(0, 0, 0), Vec3(0.02, 0.02, 0.03));
  const auto psd = SizeDistribution::uniform(0.8e-3, 1.2e-3);
  InsertionOptions o;
  o.count = 800;  // about 6 % solid
  o.seed = 7;
  o.method = InsertionOptions::Method::Random;
  const InsertionResult a = fill_region(box, psd, o);
  ASSERT_TRUE(a.complete()) << a.shortfall;
  EXPECT_EQ(a.placed(), 800u);
  EXPECT_EQ(a.method, "random");
  EXPECT_GE(min_gap(a), 0.0);
  EXPECT_GE(min_clearance(box, a), 0.0);
  EXPECT_TRUE(sorted_by_cell(a));
  const InsertionResult b = fill_region(box, psd, o);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.radius, b.radius);
  o.seed = 8;
  EXPECT_NE(fill_region(box, psd, o).x, a.x);
}

TEST(Insertion, CylinderToAVolumeFractionWithGap) {
  const Region cyl = Region::cylinder(Vec3(0.1, 0, 0), 0.01, 0.03);
  const auto psd = SizeDistribution::lognormal(1e-3, 0.25, 0.5e-3, 2e-3);
  InsertionOptions o;
  o.volume_fraction = 0.2;
  o.gap = 0.05e-3;
  o.seed = 3;
  const InsertionResult r = fill_region(cyl, psd, o);
  ASSERT_TRUE(r.complete()) << r.shortfall;
  EXPECT_EQ(r.method, "random");  // below the 0.30 threshold
  // Within one largest sphere of the target.
  EXPECT_LE(r.volume_fraction, 0.2);
  EXPECT_GT(r.volume_fraction, 0.2 - 4.0 / 3 * kPi * 1e-9 / cyl.volume());
  EXPECT_GE(min_gap(r), o.gap * (1 - 1e-9));
  EXPECT_GE(min_clearance(cyl, r), o.gap * (1 - 1e-9));
}

TEST(Insertion, DenseFunnelUsesTheLattice) {
  const Region fun = Region::funnel(Vec3::Zero(), 0.004, 0.012, 0.01, 0.015);
  const auto psd = SizeDistribution::normal(1e-3, 0.05e-3, 0.9e-3, 1.1e-3);
  InsertionOptions o;
  o.volume_fraction = 0.4;  // ~6800 spheres; the lattice holds ~7100
  o.seed = 11;
  const InsertionResult r = fill_region(fun, psd, o);
  ASSERT_TRUE(r.complete()) << r.shortfall;
  EXPECT_EQ(r.method, "lattice");
  EXPECT_GT(r.placed(), 4000u);
  EXPECT_GE(min_gap(r), 0.0);
  EXPECT_GE(min_clearance(fun, r), 0.0);
  EXPECT_TRUE(sorted_by_cell(r));
  EXPECT_EQ(fill_region(fun, psd, o).x, r.x);
}

TEST(Insertion, JammedRandomFallsBackAndOverfullSaysWhy) {
  const Region box = Region::box(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01));
  const auto psd = SizeDistribution::monodisperse(1e-3);
  InsertionOptions o;
  o.count = 560;  // 29 % solid: Auto still starts random, which jams, so the lattice takes over
  o.seed = 2;
  o.attempts = 200;
  const InsertionResult r = fill_region(box, psd, o);
  EXPECT_EQ(r.method, "lattice");
  EXPECT_TRUE(r.complete()) << r.shortfall;
  EXPECT_EQ(r.placed(), 560u);
  EXPECT_GE(min_gap(r), 0.0);
  EXPECT_GE(min_clearance(box, r), 0.0);
  // Far more than the box holds: placed what fits and explained.
  o.count = 3000;
  o.method = InsertionOptions::Method::Lattice;
  const InsertionResult full = fill_region(box, psd, o);
  EXPECT_FALSE(full.complete());
  EXPECT_LT(full.placed(), 3000u);
  EXPECT_GT(full.placed(), 400u);
  EXPECT_EQ(full.requested, 3000u);
  EXPECT_NE(full.shortfall.find("sites"), std::string::npos) << full.shortfall;
  EXPECT_GE(min_gap(full), 0.0);
  EXPECT_GE(min_clearance(box, full), 0.0);
  o.method = InsertionOptions::Method::Random;
  const InsertionResult rnd = fill_region(box, psd, o);
  EXPECT_FALSE(rnd.complete());
  EXPECT_NE(rnd.shortfall.find("jammed"), std::string::npos) << rnd.shortfall;
  EXPECT_GE(min_gap(rnd), 0.0);
  // A sphere larger than the region is refused up front.
  o.count = 1;
  EXPECT_THROW(fill_region(box, SizeDistribution::monodisperse(0.02), o), std::invalid_argument);
}

TEST(Insertion, AvoidsExistingSpheresAndFillsAWorld) {
  World w;
  w.materials().add(Material{});
  const Region box = Region::box(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01));
  w.add_sphere(Vec3(0.005, 0.005, 0.005), 2e-3, 0);
  InsertionOptions o;
  o.count = 100;
  o.avoid = &w.particles();
  const InsertionResult r = fill_region(box, SizeDistribution::monodisperse(1e-3), o);
  ASSERT_TRUE(r.complete()) << r.shortfall;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    EXPECT_GE((r.x[i] - Vec3(0.005, 0.005, 0.005)).norm(), 2.5e-3 * (1 - 1e-12));
  const std::size_t first = add_to_world(w, r, 0, Vec3(0, 0, -0.1));
  EXPECT_EQ(first, 1u);
  ASSERT_EQ(w.particles().size(), 101u);
  EXPECT_EQ(w.particles().x[1], r.x[0]);
  EXPECT_EQ(w.particles().v[50], Vec3(0, 0, -0.1));
  EXPECT_DOUBLE_EQ(w.particles().radius[100], 0.5e-3);
  EXPECT_NE(InsertionOptions::from_yaml(YAML::Load("{count: 10, method: lattice, seed: 4}")).method,
            InsertionOptions::Method::Auto);
  EXPECT_THROW(InsertionOptions::from_yaml(YAML::Load("{count: 10, metod: lattice}")), std::invalid_argument);
}

TEST(Insertion, ClumpsInBoundingSpheresDoNotOverlapEachOther) {
  World w;
  w.materials().add(Material{});
  const ClumpTemplate rod = ClumpTemplate::from_spheres(
      "rod", {Vec3(-0.5e-3, 0, 0), Vec3(0, 0, 0), Vec3(0.5e-3, 0, 0)}, {0.4e-3, 0.4e-3, 0.4e-3});
  const Region box = Region::box(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.02));
  InsertionOptions o;
  o.count = 150;
  const InsertionResult r = fill_region(box, SizeDistribution::uniform(1.6e-3, 2.2e-3), o);
  ASSERT_TRUE(r.complete()) << r.shortfall;
  EXPECT_EQ(add_clumps_to_world(w, rod, r, 0, 5), 0u);
  ClumpSet& cs = ClumpSet::of(w);
  ASSERT_EQ(cs.bodies(), 150u);
  const Particles& p = w.particles();
  ASSERT_EQ(p.size(), 450u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(box.clearance(p.x[i]) - p.radius[i], -1e-15);
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (p.body[i] != p.body[j]) EXPECT_GE((p.x[i] - p.x[j]).norm(), p.radius[i] + p.radius[j]);
  }
  // Each clump fills its bounding sphere: the outer members touch it.
  for (std::size_t b = 0; b < cs.bodies(); ++b)
    EXPECT_NEAR(cs.clump_template(cs.template_of(b)).bounding_radius, r.radius[b], 1e-15);
}
