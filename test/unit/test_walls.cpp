// Boundary geometries: closest points of cylinders, cones and meshes against hand-computed values,
// the mesh's one-contact-per-minimum rule at shared edges and vertices, its grid against brute
// force, mesh motion, mesh files; then walls in a World: a sphere resting on a two-triangle plate
// and in a funnel, particles kept in a cylinder, walls that push.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <set>

#include <unistd.h>

#include "geometry/cone_wall.hpp"
#include "geometry/cylinder_wall.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/mesh_wall.hpp"
#include "world/wall_screen.hpp"
#include "world/world.hpp"

using namespace regolith;

namespace {

constexpr double kTol = 1e-12;

std::vector<WallContactPoint> touch(const Wall& w, const Vec3& c, double r, double range = 0) {
  std::vector<WallContactPoint> out;
  w.find_contacts(c, r, range, out);
  return out;
}

#define EXPECT_VEC_NEAR(a, b, tol) EXPECT_LT(((a) - (b)).norm(), tol) << (a).transpose() << " vs " << (b).transpose()

std::string mesh_file(const std::string& name) {
  return std::string(REGOLITH_SOURCE_DIR) + "/test/data/meshes/" + name;
}

// Square [0,L]^2 in the plane z = z0 as two triangles sharing the diagonal (0,0)-(L,L).
SurfaceMesh plate(double L, double z0 = 0) {
  SurfaceMesh m;
  m.vertices = {{0, 0, z0}, {L, 0, z0}, {L, L, z0}, {0, L, z0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// n x n quads on [0,L]^2, each split into two triangles, height z(x, y).
template <class F>
SurfaceMesh grid_mesh(int n, double L, F z) {
  SurfaceMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = L * i / n, y = L * j / n;
      m.vertices.push_back({x, y, z(x, y)});
    }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

SurfaceMesh unit_cube() {
  SurfaceMesh m;
  for (int k = 0; k < 8; ++k) m.vertices.push_back(Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
  // two triangles per face, wound outwards
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

double area(const SurfaceMesh& m) {
  double a = 0;
  for (const auto& t : m.triangles)
    a += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
  return a;
}

struct WorldSpec {
  double restitution = 0.5, friction = 0.5;
  Vec3 gravity{0, 0, -9.81};
  std::string tangential = "mindlin_history";
  int threads = 1;
};

void configure(World& w, const WorldSpec& s) {
  w.settings().gravity = s.gravity;
  w.settings().threads = s.threads;
  Material m;
  m.youngs_modulus = 45e6;
  m.poisson_ratio = 0.3;
  m.density = 2900;
  w.materials().add(m);
  Interaction x;
  x.restitution = s.restitution;
  x.friction = s.friction;
  w.materials().set_default_interaction(x);
  ContactModelSpec spec;
  spec.tangential = s.tangential;
  w.set_contact_model(spec);
}

// Steps until the kinetic energy stays below `ke` for 200 steps, at most max_steps.
void settle(World& w, double ke, int max_steps) {
  int quiet = 0;
  for (int k = 0; k < max_steps && quiet < 200; ++k) {
    w.step();
    quiet = w.kinetic_energy() < ke ? quiet + 1 : 0;
  }
}

// Static Hertz overlap of a sphere pressed on a wall by force F (wall radius infinite: R* = r).
double hertz_overlap(double F, double e_star, double r) {
  return std::pow(F / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
}

}  // namespace

// ================================================================ cylinder geometry

TEST(CylinderWall, InsideLateralContact) {
  CylinderWall cyl(Vec3(1, 2, 0), Vec3(0, 0, 3), 10.0);  // axis is normalised
  auto c = touch(cyl, Vec3(8, 2, 5), 4);                 // 7 from the axis, 3 from the wall
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 3, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(-1, 0, 0), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(11, 2, 5), kTol);
  EXPECT_EQ(c[0].feature, CylinderWall::kLateral);
  EXPECT_TRUE(touch(cyl, Vec3(8, 2, 5), 2).empty());       // gap 1
  EXPECT_EQ(touch(cyl, Vec3(8, 2, 5), 2, 1.5).size(), 1u); // within the interaction range
  // a centre pushed 2 beyond the wall is still pushed back in; one more than r beyond is not
  c = touch(cyl, Vec3(13, 2, -50), 4);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, -2, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(-1, 0, 0), kTol);
  EXPECT_TRUE(touch(cyl, Vec3(16, 2, 0), 4).empty());
  EXPECT_EQ(cyl.kind(), "cylinder");
}

TEST(CylinderWall, TiltedAxisAndCentreOnAxis) {
  CylinderWall cyl(Vec3::Zero(), Vec3(1, 1, 0), 1.0);
  auto c = touch(cyl, Vec3(3, 3, 0.5), 0.6);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.5, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, -1), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(3, 3, 1), kTol);
  // on the axis: distance R in a fixed direction perpendicular to the axis
  c = touch(cyl, Vec3(2, 2, 0), 1.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 1, kTol);
  EXPECT_NEAR(c[0].normal.dot(Vec3(1, 1, 0).normalized()), 0, kTol);
}

TEST(CylinderWall, OutsidePin) {
  CylinderWall pin(Vec3::Zero(), Vec3::UnitZ(), 2.0, false);
  auto c = touch(pin, Vec3(0, 5, 1), 3.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 3, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 1, 0), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0, 2, 1), kTol);
  c = touch(pin, Vec3(1, 0, 0), 3.5);  // centre inside the pin: pushed out
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, -1, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(1, 0, 0), kTol);
}

TEST(CylinderWall, FiniteExtentRims) {
  CylinderWall cyl(Vec3::Zero(), Vec3::UnitZ(), 10.0, true, 0.0, 10.0);
  auto c = touch(cyl, Vec3(8, 0, 12), 3);  // above the top, inside the radius
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, CylinderWall::kRimHigh);
  EXPECT_VEC_NEAR(c[0].point, Vec3(10, 0, 10), kTol);
  EXPECT_NEAR(c[0].distance, 2 * std::sqrt(2.0), kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(-1, 0, 1).normalized(), kTol);
  c = touch(cyl, Vec3(0, 13, -4), 5.5);  // below the bottom, outside the radius
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, CylinderWall::kRimLow);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0, 10, 0), kTol);
  EXPECT_NEAR(c[0].distance, 5, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0.6, -0.8), kTol);
  EXPECT_TRUE(touch(cyl, Vec3(0, 0, 20), 5).empty());  // above the middle: nothing to touch
  EXPECT_THROW(CylinderWall(Vec3::Zero(), Vec3::UnitZ(), 1.0, true, 2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(CylinderWall(Vec3::Zero(), Vec3::Zero(), 1.0), std::invalid_argument);
  EXPECT_THROW(CylinderWall(Vec3::Zero(), Vec3::UnitZ(), 0.0), std::invalid_argument);
}

TEST(CylinderWall, RadiusRateAndRigidMotion) {
  CylinderWall cyl(Vec3(1, 0, 0), Vec3::UnitZ(), 10.0);
  cyl.set_radial_velocity(0.1);
  cyl.advance(0.5);
  EXPECT_NEAR(cyl.radius(), 10.05, kTol);
  // the surface moves radially: what the dashpots must see
  EXPECT_VEC_NEAR(cyl.velocity_at(Vec3(1, 10, 3)), Vec3(0, 0.1, 0), kTol);
  cyl.set_radial_velocity(0);
  cyl.set_radius(10);
  EXPECT_THROW(cyl.set_radius(-1), std::invalid_argument);
  // translation, then a quarter turn about the z axis through the world origin
  cyl.velocity = Vec3(1, 0, 0);
  cyl.advance(2.0);
  EXPECT_VEC_NEAR(cyl.axis_point(), Vec3(3, 0, 0), kTol);
  cyl.velocity.setZero();
  cyl.origin = Vec3::Zero();
  cyl.angular_velocity = Vec3(0, 0, kPi / 2);
  cyl.advance(1.0);
  EXPECT_VEC_NEAR(cyl.axis_point(), Vec3(0, 3, 0), 1e-12);
  EXPECT_VEC_NEAR(cyl.axis(), Vec3(0, 0, 1), 1e-12);
  auto c = touch(cyl, Vec3(0, 10, 0), 4);  // 7 from the moved axis
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 3, 1e-12);
  CylinderWall shrinking(Vec3::Zero(), Vec3::UnitZ(), 1.0);
  shrinking.set_radial_velocity(-1);
  EXPECT_THROW(shrinking.advance(2.0), std::runtime_error);
}

TEST(CylinderWall, SurfaceLiesOnTheCylinder) {
  CylinderWall cyl(Vec3(0, 0, 1), Vec3::UnitZ(), 0.05, true, 0.0, 0.2);
  const SurfaceMesh m = cyl.surface(0.005);
  ASSERT_GE(m.vertices.size(), 2u * 60);  // 2 pi 0.05 / 0.005 segments
  for (const Vec3& v : m.vertices) {
    EXPECT_NEAR(std::hypot(v.x(), v.y()), 0.05, 1e-12);
    EXPECT_TRUE(std::fabs(v.z() - 1) < 1e-12 || std::fabs(v.z() - 1.2) < 1e-12);
  }
  for (const auto& t : m.triangles) {  // wound towards the particles: inwards
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
    const Vec3 mid = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3;
    EXPECT_LT(n.dot(Vec3(mid.x(), mid.y(), 0)), 0);
  }
  EXPECT_NEAR(area(m), 2 * kPi * 0.05 * 0.2, 0.01 * 2 * kPi * 0.05 * 0.2);
}

// ================================================================ cone geometry
// The 3-4-5 cone: apex at the origin, radius 3 at height 4. Generatrix (dz, drho) = (0.8, 0.6),
// inward normal (0.6, -0.8) in the meridian plane.

TEST(ConeWall, ClosestPointOnTheGeneratrix) {
  ConeWall cone(Vec3::Zero(), Vec3::UnitZ(), 0, 0, 4, 3);
  // centre at height 2, 1 from the axis: foot at fraction 0.44, (z, rho) = (1.76, 1.32), d = 0.4
  auto c = touch(cone, Vec3(1, 0, 2), 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, ConeWall::kSurface);
  EXPECT_NEAR(c[0].distance, 0.4, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(-0.8, 0, 0.6), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(1.32, 0, 1.76), kTol);
  // same, rotated about the axis
  c = touch(cone, Vec3(0, -1, 2), 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0.8, 0.6), kTol);
  // a sphere wide enough to reach across the axis also touches the opposite meridian:
  // (t, s) = (2, -1), fraction 0.2, foot (z, rho) = (0.8, 0.6) on the -x side, d = 2
  c = touch(cone, Vec3(1, 0, 2), 2.5);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1].feature, ConeWall::kOpposite + ConeWall::kSurface);
  EXPECT_NEAR(c[1].distance, 2.0, kTol);
  EXPECT_VEC_NEAR(c[1].normal, Vec3(0.8, 0, 0.6), kTol);
  EXPECT_VEC_NEAR(c[1].point, Vec3(-0.6, 0, 0.8), kTol);
  EXPECT_EQ(cone.kind(), "cone");
  EXPECT_NEAR(cone.radius_at(2), 1.5, kTol);
  // the same cone from its apex and half-angle atan(3/4)
  const ConeWall same = ConeWall::from_apex(Vec3::Zero(), Vec3::UnitZ(), std::atan(0.75), 0, 4);
  EXPECT_NEAR(same.r_top(), 3, kTol);
  EXPECT_EQ(same.r_bottom(), 0);
  c = touch(same, Vec3(1, 0, 2), 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.4, kTol);
  EXPECT_THROW(ConeWall::from_apex(Vec3::Zero(), Vec3::UnitZ(), 2.0, 0, 1), std::invalid_argument);
}

TEST(ConeWall, SphereOnTheAxisTouchesARingAsTwoOppositeContacts) {
  ConeWall cone(Vec3::Zero(), Vec3::UnitZ(), 0, 0, 4, 3);
  auto c = touch(cone, Vec3(0, 0, 4), 2.5);  // d = 4 * 0.6 = 2.4 on every meridian
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].distance, 2.4, kTol);
  EXPECT_NEAR(c[1].distance, 2.4, kTol);
  EXPECT_VEC_NEAR(c[0].normal + c[1].normal, Vec3(0, 0, 1.2), kTol);  // sideways parts cancel
  // an apex below the centre is one point: reported once
  c = touch(cone, Vec3(0, 0, -1), 1.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, ConeWall::kRimBottom);
  EXPECT_NEAR(c[0].distance, 1, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, -1), kTol);
}

TEST(ConeWall, RimEdges) {
  ConeWall cone(Vec3::Zero(), Vec3::UnitZ(), 0, 0, 4, 3);
  // above the top rim: fraction 1.16 > 1, nearest point is the rim circle (rho, z) = (3, 4)
  auto c = touch(cone, Vec3(3, 0, 5), 1.2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, ConeWall::kRimTop);
  EXPECT_NEAR(c[0].distance, 1, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, 1), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(3, 0, 4), kTol);
  // a frustum with its outlet rim of radius 0.75 at z = 1: a centre under the rim
  ConeWall funnel(Vec3(0, 0, 10), Vec3::UnitZ(), 1, 0.75, 4, 3);
  c = touch(funnel, Vec3(0, 0.75, 10), 1.2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, ConeWall::kRimBottom);
  EXPECT_NEAR(c[0].distance, 1, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, -1), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0, 0.75, 11), kTol);
  // a sphere in the outlet wider than it: both rim points, 0.5 from the centre at (0, 0, 11.4)
  // ... at (rho, z) = (0.75, 11) : distance sqrt(0.75^2 + 0.4^2) = 0.85
  c = touch(funnel, Vec3(0, 0, 11.4), 0.9);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].feature, ConeWall::kRimBottom);
  EXPECT_EQ(c[1].feature, ConeWall::kOpposite + ConeWall::kRimBottom);
  EXPECT_NEAR(c[0].distance, 0.85, kTol);
  EXPECT_NEAR(c[1].distance, 0.85, kTol);
  EXPECT_NEAR((c[0].point - c[1].point).norm(), 1.5, kTol);
  EXPECT_THROW(ConeWall(Vec3::Zero(), Vec3::UnitZ(), 1, 1, 0, 2), std::invalid_argument);
  EXPECT_THROW(ConeWall(Vec3::Zero(), Vec3::UnitZ(), 0, 0, 1, 0), std::invalid_argument);
}

TEST(ConeWall, OutsideCone) {
  // particles outside (a penetrometer tip pointing down would have the apex at the bottom)
  ConeWall tip(Vec3::Zero(), Vec3::UnitZ(), 0, 0, 4, 3, false);
  // (t, rho) = (1, 2): fraction 0.4, inside-signed distance -1, so 1 outside
  auto c = touch(tip, Vec3(2, 0, 1), 1.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 1, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0.8, 0, -0.6), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(1.2, 0, 1.6), kTol);
  EXPECT_EQ(touch(tip, Vec3(2, 0, 1), 10).size(), 1u);  // convex from outside: one contact
}

TEST(ConeWall, SurfaceAndMotion) {
  ConeWall cone(Vec3::Zero(), Vec3::UnitZ(), 1, 0.75, 4, 3);
  const SurfaceMesh m = cone.surface(0.1);
  for (const Vec3& v : m.vertices) EXPECT_NEAR(std::hypot(v.x(), v.y()), cone.radius_at(v.z()), 1e-12);
  const double slant = std::hypot(3.0, 2.25), exact = kPi * (0.75 + 3) * slant;
  EXPECT_NEAR(area(m), exact, 0.01 * exact);
  ConeWall apex(Vec3::Zero(), Vec3::UnitZ(), 0, 0, 4, 3);
  const SurfaceMesh a = apex.surface(0.1);
  EXPECT_EQ(a.vertices.size(), a.triangles.size() + 1);  // apex + one ring, one triangle per segment
  // tip the funnel over: a quarter turn about x through the origin puts the axis along -y
  cone.angular_velocity = Vec3(kPi / 2, 0, 0);
  cone.advance(1.0);
  EXPECT_VEC_NEAR(cone.axis(), Vec3(0, -1, 0), 1e-12);
  auto c = touch(cone, Vec3(0, -3, 0), 2.0);  // centre on the axis at z = 3: ring radius 2.25
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].normal.dot(Vec3(0, -1, 0)), c[1].normal.dot(Vec3(0, -1, 0)), 1e-12);
}

// ================================================================ mesh geometry

// The world's screen of a surface of revolution (world/wall_screen.hpp) may skip a sphere only if
// the wall's own search finds nothing for it, and should skip every sphere clearly out of reach.
// Spheres scattered around cylinders (bounded, unbounded, inside, outside) and cones (a funnel, a
// tip, an apex), tilted and off the origin: each contact find_contacts reports must pass the
// screen; each sphere whose distance from the surface, taken independently as the least over
// 20,001 points of the generatrix (or over the axis for a cylinder), exceeds r + range by more
// than the sampling's error must fail it. A bounding sphere, which holds a funnel's whole
// charge, would pass most of these.
TEST(WallScreen, RevolutionScreenIsExactForCylindersAndCones) {
  const Vec3 axis = Vec3(0.2, -0.3, 1.0).normalized(), p0(0.01, -0.02, 0.03);
  std::vector<std::unique_ptr<Wall>> walls;
  walls.push_back(std::make_unique<CylinderWall>(p0, axis, 0.015, true, -0.01, 0.02));
  walls.push_back(std::make_unique<CylinderWall>(p0, axis, 0.004, false, 0.0, 0.03));
  walls.push_back(std::make_unique<CylinderWall>(p0, axis, 0.01, true));
  walls.push_back(std::make_unique<ConeWall>(p0, axis, 0.0, 0.005, 0.03, 0.02, true));
  walls.push_back(std::make_unique<ConeWall>(p0, axis, 0.0, 0.0, 0.02, 0.008, false));
  walls.push_back(std::make_unique<ConeWall>(p0, -axis, -0.01, 0.012, 0.01, 0.003, true));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), ur(0.3e-3, 1.5e-3);
  const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const Wall& w = *walls[k];
    const WallScreen s = screen_of(w);
    ASSERT_TRUE(s.revolution) << "wall " << k;
    Wall::RevolutionProfile rp;
    ASSERT_TRUE(w.revolution_profile(rp));
    const bool bounded = std::isfinite(rp.z0) && std::isfinite(rp.z1);
    const double zlo = bounded ? rp.z0 : -0.03, zhi = bounded ? rp.z1 : 0.03;
    const double rmax = std::max(rp.r0, rp.r1);
    int touched = 0, skipped = 0;
    for (int q = 0; q < 4000; ++q) {
      // (t, rho, phi) around the wall, dense near the surface
      const double t = zlo + (zhi - zlo) * (0.5 + 0.6 * u(rng));
      const double rho = std::abs(rmax * (0.5 + 0.6 * u(rng)));
      const double phi = 3.14159 * u(rng);
      const Vec3 x = rp.point + t * rp.axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
      const double r = ur(rng), range = q % 2 ? 0.0 : 2e-4;
      // the distance, independently: the least over points of the generatrix
      double d2 = std::numeric_limits<double>::infinity();
      if (!bounded) {
        d2 = (rho - rp.r0) * (rho - rp.r0);
      } else {
        for (int m = 0; m <= 20000; ++m) {
          const double f = m / 20000.0, z = rp.z0 + f * (rp.z1 - rp.z0), rr = rp.r0 + f * (rp.r1 - rp.r0);
          d2 = std::min(d2, (t - z) * (t - z) + (rho - rr) * (rho - rr));
        }
      }
      const double step = bounded ? std::hypot(rp.z1 - rp.z0, rp.r1 - rp.r0) / 20000 : 0;
      const bool passes = s.reaches(x, r, range);
      if (!touch(w, x, r, range).empty()) {
        ++touched;
        ASSERT_TRUE(passes) << "wall " << k << " sphere " << q << ": the wall finds a contact the screen skips";
      }
      if (std::sqrt(d2) > r + range + step + 1e-12) {
        ++skipped;
        ASSERT_FALSE(passes) << "wall " << k << " sphere " << q << ": out of reach by "
                             << std::sqrt(d2) - r - range << " m but not screened out";
      }
    }
    EXPECT_GT(touched, 100) << "wall " << k;
    EXPECT_GT(skipped, 1000) << "wall " << k;
  }
}

TEST(MeshWall, SingleTriangleFaceEdgeVertex) {
  SurfaceMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  MeshWall w(m);
  EXPECT_EQ(w.kind(), "mesh");
  auto c = touch(w, Vec3(0.25, 0.25, 0.5), 0.6);  // face
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.5, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, 1), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0.25, 0.25, 0), kTol);
  EXPECT_EQ(c[0].feature, 0);
  c = touch(w, Vec3(0.25, 0.25, -0.5), 0.6);  // two-sided
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, -1), kTol);
  c = touch(w, Vec3(0.5, -0.3, 0.4), 0.6);  // edge a-b
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0.5, 0, 0), kTol);
  EXPECT_NEAR(c[0].distance, 0.5, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, -0.6, 0.8), kTol);
  c = touch(w, Vec3(-0.3, -0.4, 0), 0.6);  // vertex a, in the plane
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0, 0, 0), kTol);
  EXPECT_NEAR(c[0].distance, 0.5, kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(-0.6, -0.8, 0), kTol);
  c = touch(w, Vec3(0.8, 0.8, 0.1), 0.5);  // edge b-c (the hypotenuse)
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0.5, 0.5, 0), kTol);
  EXPECT_NEAR(c[0].distance, std::sqrt(0.19), kTol);
  c = touch(w, Vec3(1.6, -0.8, 0), 1.1);  // vertex b, beyond the end of both its edges
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(1, 0, 0), kTol);
  EXPECT_NEAR(c[0].distance, 1.0, kTol);
  EXPECT_TRUE(touch(w, Vec3(0.25, 0.25, 0.5), 0.4).empty());
  EXPECT_EQ(touch(w, Vec3(0.25, 0.25, 0.5), 0.4, 0.2).size(), 1u);
}

TEST(MeshWall, PlateDiagonalGivesOneContact) {
  MeshWall w(plate(1.0));
  // on the shared diagonal, and a hair either side of it, at rounding-level and larger offsets
  for (double s : {0.1, 0.37, 0.5, 0.93})
    for (double off : {0.0, 1e-17, -1e-17, 1e-15, -1e-15, 1e-12, -1e-12, 1e-9, -1e-9, 1e-6, -1e-6, 1e-3}) {
      const Vec3 c(s + off, s - off, 0.05);
      auto k = touch(w, c, 0.06);
      ASSERT_EQ(k.size(), 1u) << "at " << s << " offset " << off;
      EXPECT_NEAR(k[0].distance, 0.05, 1e-12);
      EXPECT_VEC_NEAR(k[0].normal, Vec3(0, 0, 1), 1e-9);
      // rounding-level offsets keep one owner (the lower index), so history is not reset
      if (std::fabs(off) <= 1e-12) EXPECT_EQ(k[0].feature, 0);
      if (std::fabs(off) >= 1e-6) EXPECT_EQ(k[0].feature, off > 0 ? 0 : 1);
    }
  // the plate's corners and outer edges: one contact with the true distance
  for (const Vec3& c : {Vec3(0, 0, 0.05), Vec3(1, 1, 0.05), Vec3(-0.03, -0.04, 0), Vec3(1.03, 1.04, 0),
                        Vec3(0.5, -0.03, 0.04)}) {
    auto k = touch(w, c, 0.06);
    ASSERT_EQ(k.size(), 1u) << c.transpose();
    EXPECT_NEAR(k[0].distance, 0.05, 1e-12);
  }
}

TEST(MeshWall, FanVertexGivesOneContact) {
  // hexagon of six triangles around a centre vertex, at an irrational-ish tilt
  SurfaceMesh m;
  m.vertices.push_back(Vec3::Zero());
  for (int k = 0; k < 6; ++k) m.vertices.push_back(Vec3(std::cos(k * kPi / 3), std::sin(k * kPi / 3), 0));
  for (int k = 0; k < 6; ++k) m.triangles.push_back({0, 1 + k, 1 + (k + 1) % 6});
  const Quat tilt(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  for (auto& v : m.vertices) v = tilt * v + Vec3(0.1, 0.2, 0.3);
  MeshWall w(m);
  const Vec3 up = tilt * Vec3::UnitZ(), centre = m.vertices[0];
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::vector<Vec3> pts{centre + 0.1 * up, centre - 0.1 * up};
  for (int k = 0; k < 6; ++k) pts.push_back(centre + 0.5 * (m.vertices[1 + k] - centre) + 0.1 * up);
  for (int k = 0; k < 200; ++k) pts.push_back(centre + tilt * Vec3(u(rng), u(rng), 0) + 0.1 * up);
  for (const Vec3& c : pts) {
    auto k = touch(w, c, 0.15);
    ASSERT_EQ(k.size(), 1u) << (c - centre).transpose();
    EXPECT_NEAR(k[0].distance, 0.1, 1e-12);
    EXPECT_NEAR(std::fabs(k[0].normal.dot(up)), 1, 1e-9);
  }
}

TEST(MeshWall, FinePlaneGivesOneContactAnywhere) {
  MeshWall w(grid_mesh(20, 1.0, [](double, double) { return 0.0; }));
  // a lattice that hits vertices, edge midpoints and diagonals exactly
  for (int j = 0; j <= 40; ++j)
    for (int i = 0; i <= 40; ++i) {
      const Vec3 c(0.025 * i, 0.025 * j, 0.02);
      auto k = touch(w, c, 0.03);
      ASSERT_EQ(k.size(), 1u) << c.transpose();
      EXPECT_NEAR(k[0].distance, 0.02, 1e-12);
    }
}

TEST(MeshWall, ConvexRidgeAndConcaveValley) {
  // a roof: two slopes meeting at the ridge x = 0, z = 1
  SurfaceMesh roof;
  roof.vertices = {{-1, -1, 0}, {0, -1, 1}, {1, -1, 0}, {-1, 1, 0}, {0, 1, 1}, {1, 1, 0}};
  roof.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  MeshWall w(roof);
  auto c = touch(w, Vec3(0, 0, 1.5), 0.6);  // over the ridge: the ridge point, once
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0, 0, 1), kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, 1), kTol);
  c = touch(w, Vec3(-0.2, 0.3, 1.5), 0.6);  // beyond both faces' extent: still the ridge
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0, 0.3, 1), kTol);
  EXPECT_NEAR(c[0].distance, std::sqrt(0.29), kTol);
  // over the left slope near the ridge: its face, not also the ridge edge of the right slope
  c = touch(w, Vec3(-0.5, 0, 1), 0.6);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, std::sqrt(0.125), kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(-1, 0, 1).normalized(), kTol);
  EXPECT_VEC_NEAR(c[0].point, Vec3(-0.25, 0, 0.75), kTol);
  // a valley (the roof upside down): a sphere in it rests on both faces
  SurfaceMesh valley = roof;
  for (auto& v : valley.vertices) v.z() = 1 - v.z();
  MeshWall vw(valley);
  c = touch(vw, Vec3(0, 0.2, 0.5), 0.4);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].distance, 0.5 / std::sqrt(2.0), kTol);
  EXPECT_NEAR(c[1].distance, 0.5 / std::sqrt(2.0), kTol);
  EXPECT_VEC_NEAR(c[0].normal + c[1].normal, Vec3(0, 0, std::sqrt(2.0)), kTol);
}

TEST(MeshWall, ClosedCubeFromOutsideAndInside) {
  MeshWall w(unit_cube());
  auto c = touch(w, Vec3(1.3, 1.4, 1.5), 0.8);  // corner
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(1, 1, 1), kTol);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0.3, 0.4, 0.5).normalized(), kTol);
  c = touch(w, Vec3(1.3, 0.5, 1.4), 0.6);  // edge
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(1, 0.5, 1), kTol);
  EXPECT_NEAR(c[0].distance, 0.5, kTol);
  c = touch(w, Vec3(0.5, 0.5, 1.2), 0.3);  // top face, on its diagonal
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, 1), kTol);
  c = touch(w, Vec3(0.1, 0.2, 0.15), 0.25);  // inside, in a corner: three faces
  ASSERT_EQ(c.size(), 3u);
  std::map<int, double> by_axis;
  for (const auto& k : c) {
    int axis;
    k.normal.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(k.normal[axis], 1, kTol);
    by_axis[axis] = k.distance;
  }
  EXPECT_NEAR(by_axis[0], 0.1, kTol);
  EXPECT_NEAR(by_axis[1], 0.2, kTol);
  EXPECT_NEAR(by_axis[2], 0.15, kTol);
}

TEST(MeshWall, DegenerateAndInvalidInput) {
  SurfaceMesh m = plate(1.0);
  m.vertices.push_back({1, 2, 0});
  m.triangles.push_back({1, 2, 4});  // collinear: zero area, never touched
  MeshWall w(m);
  EXPECT_EQ(touch(w, Vec3(1, 1.5, 0.01), 0.1).size(), 0u);
  EXPECT_EQ(touch(w, Vec3(0.5, 0.2, 0.01), 0.1).size(), 1u);
  SurfaceMesh bad = plate(1.0);
  bad.triangles.push_back({0, 1, 9});
  EXPECT_THROW(MeshWall{bad}, std::invalid_argument);
  EXPECT_THROW(MeshWall{SurfaceMesh{}}, std::invalid_argument);
  bad = plate(1.0);
  bad.vertices[0].x() = std::nan("");
  EXPECT_THROW(MeshWall{bad}, std::invalid_argument);
}

TEST(MeshWall, GridAgreesWithBruteForce) {
  const SurfaceMesh terrain = grid_mesh(30, 1.0, [](double x, double y) { return 0.1 * std::sin(7 * x) * std::cos(5 * y); });
  MeshWall fine(terrain), brute(terrain);
  brute.set_cell_size(100);  // one cell: every triangle is a candidate
  const auto d = fine.grid_dims();
  EXPECT_GT(d[0] * d[1], 100);
  EXPECT_EQ(brute.grid_dims()[0] * brute.grid_dims()[1] * brute.grid_dims()[2], 1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 1.1), h(-0.15, 0.15), rr(0.005, 0.08);
  int touched = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec3 c(u(rng), u(rng), h(rng));
    const double r = rr(rng);
    auto a = touch(fine, c, r), b = touch(brute, c, r);
    ASSERT_EQ(a.size(), b.size()) << c.transpose() << " r " << r;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].feature, b[i].feature);
      EXPECT_NEAR(a[i].distance, b[i].distance, 1e-14);
    }
    touched += !a.empty();
  }
  EXPECT_GT(touched, 500);
}

TEST(MeshWall, MovesAsARigidBody) {
  const SurfaceMesh terrain = grid_mesh(10, 1.0, [](double x, double y) { return 0.05 * x * y; });
  MeshWall moving(terrain);
  moving.origin = Vec3(0.5, 0.5, 0);
  moving.velocity = Vec3(0.3, -0.2, 0.1);
  moving.angular_velocity = Vec3(0.2, -0.4, 1.1);
  for (int k = 0; k < 100; ++k) moving.advance(0.01);
  // the same mesh built at the moved vertices must give the same contacts
  const SurfaceMesh now = moving.surface(0);
  MeshWall fixed(now);
  EXPECT_VEC_NEAR(moving.origin, Vec3(0.5, 0.5, 0) + Vec3(0.3, -0.2, 0.1), 1e-12);
  const Quat R(Eigen::AngleAxisd(1.0 * Vec3(0.2, -0.4, 1.1).norm(), Vec3(0.2, -0.4, 1.1).normalized()));
  for (std::size_t i = 0; i < terrain.vertices.size(); ++i)
    EXPECT_VEC_NEAR(now.vertices[i], moving.origin + R * (terrain.vertices[i] - Vec3(0.5, 0.5, 0)), 1e-12);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1), off(-0.15, 0.15);
  std::uniform_int_distribution<std::size_t> pick(0, now.triangles.size() - 1);
  int touched = 0;
  for (int k = 0; k < 3000; ++k) {  // near a random point of a random triangle
    const auto& t = now.triangles[pick(rng)];
    double s1 = u(rng), s2 = u(rng);
    if (s1 + s2 > 1) { s1 = 1 - s1; s2 = 1 - s2; }
    const Vec3 c = now.vertices[t[0]] + s1 * (now.vertices[t[1]] - now.vertices[t[0]]) +
                   s2 * (now.vertices[t[2]] - now.vertices[t[0]]) + Vec3(off(rng), off(rng), off(rng));
    auto a = touch(moving, c, 0.1), b = touch(fixed, c, 0.1);
    ASSERT_EQ(a.size(), b.size()) << c.transpose();
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i].distance, b[i].distance, 1e-12);
      EXPECT_VEC_NEAR(a[i].normal, b[i].normal, 1e-9);
      EXPECT_VEC_NEAR(a[i].point, b[i].point, 1e-12);
    }
    touched += !a.empty();
  }
  EXPECT_GT(touched, 1500);
  // a quarter turn about z through the origin moves vertex (1, 0, 0) to (0, 1, 0)
  MeshWall p(plate(1.0));
  p.origin = Vec3::Zero();
  p.angular_velocity = Vec3(0, 0, kPi / 2);
  p.advance(1.0);
  EXPECT_VEC_NEAR(p.vertex(1), Vec3(0, 1, 0), 1e-12);
  EXPECT_EQ(touch(p, Vec3(-0.5, 0.5, 0.05), 0.06).size(), 1u);
  EXPECT_TRUE(touch(p, Vec3(0.5, 0.5, 0.05), 0.06).empty());
}

// ================================================================ mesh files

TEST(MeshIO, StlAsciiAndBinaryAgree) {
  const SurfaceMesh a = load_stl(mesh_file("tetra_ascii.stl"));
  const SurfaceMesh b = load_mesh(mesh_file("tetra_binary.stl"));  // its header starts "solid"
  ASSERT_EQ(a.vertices.size(), 4u);  // corners shared by the facets are merged
  ASSERT_EQ(a.triangles.size(), 4u);
  ASSERT_EQ(b.vertices.size(), 4u);
  ASSERT_EQ(b.triangles.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_VEC_NEAR(a.vertices[i], b.vertices[i], 1e-7);
    EXPECT_EQ(a.triangles[i], b.triangles[i]);
  }
  EXPECT_NEAR(area(a), 1.5 + std::sqrt(3.0) / 2, 1e-12);
  // closed: every edge belongs to two triangles
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : a.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  for (const auto& e : edges) EXPECT_EQ(e.second, 2);
  const SurfaceMesh mm = load_stl(mesh_file("tetra_ascii.stl"), 1e-3);  // millimetres
  EXPECT_NEAR(area(mm), 1e-6 * area(a), 1e-18);
}

TEST(MeshIO, ObjPolygonsAndNegativeIndices) {
  const SurfaceMesh m = load_obj(mesh_file("plate.obj"));
  ASSERT_EQ(m.vertices.size(), 7u);
  ASSERT_EQ(m.triangles.size(), 3u);  // the quad as two, then the triangle
  EXPECT_NEAR(area(m), 1.5, 1e-12);
  EXPECT_EQ(m.triangles[2], (std::array<int, 3>{4, 5, 6}));
  for (const auto& t : m.triangles)  // winding kept: all face +z like the file's
    EXPECT_GT((m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).z(), 0);
  const SurfaceMesh u = load_mesh(mesh_file("u_shape.obj"));
  ASSERT_EQ(u.triangles.size(), 6u);
  EXPECT_NEAR(area(u), 5.0, 1e-12);  // a self-overlapping fan would have more area
  for (const auto& t : u.triangles)
    EXPECT_GT((u.vertices[t[1]] - u.vertices[t[0]]).cross(u.vertices[t[2]] - u.vertices[t[0]]).z(), 0);
}

TEST(MeshIO, RoundTrips) {
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_walls_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const SurfaceMesh orig = grid_mesh(4, 0.1, [](double x, double y) { return 0.3 * x - 0.7 * y + 1.0 / 3.0; });
  const std::string sa = (dir / "a.stl").string(), sb = (dir / "b.STL").string(), so = (dir / "c.obj").string();
  save_stl(sa, orig, false);
  save_stl(sb, orig, true);
  save_obj(so, orig);
  const SurfaceMesh a = load_mesh(sa), b = load_mesh(sb), o = load_mesh(so);
  for (const SurfaceMesh* m : {&a, &b, &o}) {
    ASSERT_EQ(m->vertices.size(), orig.vertices.size());
    ASSERT_EQ(m->triangles.size(), orig.triangles.size());
  }
  // STL lists vertices in first-use order: compare triangle by triangle
  for (std::size_t t = 0; t < orig.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3& x = orig.vertices[orig.triangles[t][k]];
      EXPECT_EQ(a.vertices[a.triangles[t][k]], x);  // 17 digits: exact
      EXPECT_EQ(o.vertices[o.triangles[t][k]], x);
      EXPECT_VEC_NEAR(b.vertices[b.triangles[t][k]], x, 1e-7);  // floats
    }
  EXPECT_EQ(o.vertices, orig.vertices);
  EXPECT_EQ(o.triangles, orig.triangles);
  std::filesystem::remove_all(dir);
}

TEST(MeshIO, BadFilesNameFileAndLine) {
  auto message = [](const std::string& name) -> std::string {
    try {
      load_mesh(mesh_file(name));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string kw = message("bad_keyword.stl");
  EXPECT_NE(kw.find("bad_keyword.stl:5:"), std::string::npos) << kw;
  EXPECT_NE(kw.find("vertx"), std::string::npos) << kw;
  const std::string num = message("bad_number.stl");
  EXPECT_NE(num.find("bad_number.stl:13:"), std::string::npos) << num;
  EXPECT_NE(num.find("1.0.0"), std::string::npos) << num;
  const std::string tr = message("truncated_binary.stl");
  EXPECT_NE(tr.find("truncated_binary.stl"), std::string::npos) << tr;
  EXPECT_NE(tr.find("truncated"), std::string::npos) << tr;
  const std::string idx = message("bad_index.obj");
  EXPECT_NE(idx.find("bad_index.obj:6:"), std::string::npos) << idx;
  EXPECT_NE(idx.find("vertex 7"), std::string::npos) << idx;
  const std::string vx = message("bad_vertex.obj");
  EXPECT_NE(vx.find("bad_vertex.obj:3:"), std::string::npos) << vx;
  const std::string missing = message("no_such_file.stl");
  EXPECT_NE(missing.find("no_such_file.stl"), std::string::npos) << missing;
  EXPECT_THROW(load_mesh("x.ply"), std::runtime_error);
  EXPECT_THROW(load_stl(mesh_file("tetra_ascii.stl"), 0.0), std::invalid_argument);
}

TEST(MeshIO, LoadedMeshIsAWall) {
  MeshWall w(load_mesh(mesh_file("tetra_binary.stl")));
  auto c = touch(w, Vec3(0.2, 0.2, -0.1), 0.15);  // under the bottom face
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].distance, 0.1, 1e-7);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, -1), 1e-7);
}

// ================================================================ walls in a world

TEST(WallsInWorld, SphereRestsOnTwoTrianglePlateAtHertzOverlap) {
  for (double off : {0.0, 1e-4}) {  // on the shared diagonal, and just off it
    World w;
    WorldSpec s;
    s.restitution = 0.3;
    configure(w, s);
    const double L = 0.05, r = 0.005;
    MeshWall& plate_wall = w.emplace_wall<MeshWall>(plate(L));
    w.add_sphere(Vec3(0.02 + off, 0.02, r + 2e-4), r, 0);
    w.initialise();
    settle(w, 1e-14, 40000);
    const double m = w.particles().mass[0], weight = m * 9.81;
    const double expected = hertz_overlap(weight, w.contact_model().pair(0, 0).e_star, r);
    const double overlap = r - w.particles().x[0].z();
    EXPECT_NEAR(overlap, expected, 0.01 * expected) << "offset " << off;
    EXPECT_NEAR(plate_wall.force.z(), -weight, 0.01 * weight);
    EXPECT_LT(plate_wall.force.head<2>().norm(), 1e-3 * weight);
    EXPECT_EQ(w.particles().contacts[0], 1);  // not one per triangle at the diagonal
    EXPECT_EQ(w.wall_history()[0].size(), 1u);
    EXPECT_NEAR(w.particles().x[0].x(), 0.02 + off, 1e-9);  // no sideways kick from the edge
  }
}

TEST(WallsInWorld, SphereComesToRestInAFunnel) {
  // outlet narrower than the sphere: it rests on the cone surface (outlet radius 3 mm) or on
  // the outlet rim (4.8 mm; the tangent circle of the surface, r cos(alpha) = 4.47 mm, is inside)
  const double r = 0.005, zt = 0.03, rt = 0.018;
  for (double rb : {0.003, 0.0048}) {
    for (double mu : {0.0, 0.5}) {
      World w;
      WorldSpec s;
      s.restitution = 0.3;
      s.friction = mu;
      configure(w, s);
      ConeWall& cone = w.emplace_wall<ConeWall>(Vec3::Zero(), Vec3::UnitZ(), 0.0, rb, zt, rt);
      w.add_sphere(Vec3(0.001, 0.0005, 0.025), r, 0);  // off the axis
      w.initialise();
      settle(w, 1e-13, 200000);
      const double weight = w.particles().mass[0] * 9.81;
      const Vec3 x = w.particles().x[0];
      SCOPED_TRACE("outlet " + std::to_string(rb) + " friction " + std::to_string(mu));
      EXPECT_LT(w.kinetic_energy(), 1e-13);
      EXPECT_NEAR(cone.force.z(), -weight, 0.01 * weight);
      EXPECT_LT(cone.force.head<2>().norm(), 0.01 * weight);
      ASSERT_EQ(w.wall_history()[0].size(), 2u);  // the ring as two opposite contacts
      std::set<int> features{w.wall_history()[0][0].feature, w.wall_history()[0][1].feature};
      const bool on_rim = rb > 0.004;
      EXPECT_EQ(features, (std::set<int>{on_rim ? ConeWall::kRimBottom : ConeWall::kSurface,
                                         ConeWall::kOpposite + (on_rim ? ConeWall::kRimBottom : ConeWall::kSurface)}));
      if (mu == 0) {
        // frictionless: on the axis, each contact carrying half the weight along its normal
        EXPECT_LT(std::hypot(x.x(), x.y()), 1e-6);
        double z_expected;
        if (on_rim) {  // centre at distance r - delta from the rim circle (rb, 0)
          double z = 0.0049;
          for (int it = 0; it < 60; ++it) {  // vertical balance: 2 F(delta) z / d = weight
            const double d = std::hypot(rb, z), fz = z / d;
            const double delta = hertz_overlap(weight / (2 * fz), w.contact_model().pair(0, 0).e_star, r);
            z = std::sqrt(std::pow(r - delta, 2) - rb * rb);
          }
          z_expected = z;
        } else {
          const double len = std::hypot(zt, rt - rb), nz = (rt - rb) / len, nr = -zt / len;
          const double delta = hertz_overlap(weight / (2 * nz), w.contact_model().pair(0, 0).e_star, r);
          z_expected = ((r - delta) + rb * nr) / nz;  // (z nz + (0 - rb) nr) = r - delta
        }
        EXPECT_NEAR(x.z(), z_expected, 5e-8);
      }
    }
  }
}

TEST(WallsInWorld, ParticlesInsideCylinderStayInside) {
  World w;
  WorldSpec s;
  s.restitution = 0.8;
  configure(w, s);
  const double R = 0.008, r = 0.001;
  CylinderWall& cyl = w.emplace_wall<CylinderWall>(Vec3::Zero(), Vec3::UnitZ(), R);
  w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> v(-0.5, 0.5);
  int n = 0;
  for (int k = 0; k < 6; ++k)
    for (double x = -0.006; x <= 0.0061; x += 0.0025)
      for (double y = -0.006; y <= 0.0061; y += 0.0025)
        if (std::hypot(x, y) < R - 1.2 * r) {
          w.add_sphere(Vec3(x, y, 0.0015 + 0.0025 * k), r, 0, Vec3(v(rng), v(rng), v(rng)));
          ++n;
        }
  ASSERT_GT(n, 60);
  w.initialise();
  double worst = 0;
  bool pushed = false;
  for (int k = 0; k < 12000; ++k) {
    w.step();
    for (std::size_t i = 0; i < w.particles().size(); ++i) {
      const Vec3& x = w.particles().x[i];
      worst = std::max(worst, std::hypot(x.x(), x.y()) + r - R);
    }
    pushed = pushed || cyl.force.head<2>().norm() > 0;
  }
  EXPECT_LT(worst, 0.05 * r);  // never deeper into the wall than a small overlap
  EXPECT_TRUE(pushed);
}

TEST(WallsInWorld, SphereBouncesOffAPin) {
  World w;
  WorldSpec s;
  s.gravity = Vec3::Zero();
  s.friction = 0;
  configure(w, s);
  w.emplace_wall<CylinderWall>(Vec3::Zero(), Vec3::UnitZ(), 0.002, false);
  const double r = 0.001;
  w.add_sphere(Vec3(0.005, 0, 0), r, 0, Vec3(-0.2, 0, 0));
  w.initialise();
  w.settings().time_step = 0.02 * w.critical_time_step();
  w.initialise();
  double closest = 1;
  for (int k = 0; k < 200000 && w.particles().x[0].x() < 0.006; ++k) {
    w.step();
    closest = std::min(closest, w.particles().x[0].norm());
  }
  EXPECT_GT(closest, 0.002 + 0.9 * r);
  EXPECT_NEAR(w.particles().v[0].x(), 0.2 * 0.5, 0.02 * 0.1);  // restitution 0.5
}

TEST(WallsInWorld, MovingMeshPushesASphere) {
  // a vertical plate (x = 0) of two triangles moving at V along +x meets a sphere at rest; it
  // leaves at (1 + e) V, the restitution seen in the wall's frame
  World w;
  WorldSpec s;
  s.gravity = Vec3::Zero();
  configure(w, s);
  SurfaceMesh m;
  m.vertices = {{0, -0.02, -0.02}, {0, 0.02, -0.02}, {0, 0.02, 0.02}, {0, -0.02, 0.02}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  MeshWall& pusher = w.emplace_wall<MeshWall>(m);
  const double V = 0.1, r = 0.005, e = 0.5;
  pusher.velocity = Vec3(V, 0, 0);
  w.add_sphere(Vec3(r + 0.001, 0.001, -0.002), r, 0);
  w.initialise();
  w.settings().time_step = 0.02 * w.critical_time_step();
  w.initialise();
  double max_push = 0;
  const int steps = int(0.02 / w.dt());
  for (int k = 0; k < steps; ++k) {
    w.step();
    max_push = std::max(max_push, -pusher.force.x());
  }
  EXPECT_GT(max_push, 0);
  EXPECT_NEAR(w.particles().v[0].x(), (1 + e) * V, 0.02 * (1 + e) * V);
  EXPECT_LT(w.particles().v[0].tail<2>().norm(), 1e-9);
  EXPECT_NEAR(pusher.vertex(0).x(), V * w.time(), 1e-12);
}

TEST(WallsInWorld, ShrinkingCylinderPushesASphere) {
  // the radial rate reaches the contact law through velocity_at: restitution in the wall's frame
  World w;
  WorldSpec s;
  s.gravity = Vec3::Zero();
  configure(w, s);
  const double R = 0.02, r = 0.005, V = 0.1, e = 0.5;
  CylinderWall& cyl = w.emplace_wall<CylinderWall>(Vec3::Zero(), Vec3::UnitZ(), R);
  cyl.set_radial_velocity(-V);
  w.add_sphere(Vec3(R - r - 0.0005, 0, 0), r, 0);
  w.initialise();
  w.settings().time_step = 0.02 * w.critical_time_step();
  w.initialise();
  const int steps = int(0.02 / w.dt());
  for (int k = 0; k < steps; ++k) w.step();
  EXPECT_NEAR(w.particles().v[0].x(), -(1 + e) * V, 0.02 * (1 + e) * V);
  EXPECT_NEAR(cyl.radius(), R - V * w.time(), 1e-12);
}

TEST(WallsInWorld, MeshContactsAreThreadSafe) {
  // spheres raining on a bumpy terrain mesh: two threads give the run of one (up to the order
  // of the force sums)
  auto run = [](int threads) {
    World w;
    WorldSpec s;
    s.threads = threads;
    configure(w, s);
    auto height = [](double x, double y) { return 0.004 * std::sin(200 * x * y); };
    w.emplace_wall<MeshWall>(grid_mesh(12, 0.06, height));
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        const double x = 0.006 + 0.009 * i, y = 0.006 + 0.009 * j;
        w.add_sphere(Vec3(x, y, height(x, y) + 0.0042 + 0.0001 * i), 0.004, 0);
      }
    w.initialise();
    Vec3 impulse = Vec3::Zero();
    for (int k = 0; k < 400; ++k) {
      w.step();
      impulse += w.dt() * w.walls()[0]->force;
    }
    return std::make_pair(w.particles().x, impulse);
  };
  const auto one = run(1), two = run(2);
  for (std::size_t i = 0; i < one.first.size(); ++i) EXPECT_VEC_NEAR(one.first[i], two.first[i], 1e-12);
  EXPECT_LT(one.second.z(), 0);  // the terrain was pushed down
  EXPECT_VEC_NEAR(one.second, two.second, 1e-9 * one.second.norm());
}
