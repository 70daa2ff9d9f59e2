// The wheel wall's geometry against hand-computed closest points (rim, side discs, edge circles,
// grouser faces and edges), the union rule (no contact with a part hidden inside another), its
// pose, bounding sphere and surface; the pose setter of the other walls; the mesh's triangle
// adjacency that carries contact history.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/cone_wall.hpp"
#include "geometry/cylinder_wall.hpp"
#include "geometry/mesh_wall.hpp"
#include "geometry/wheel_wall.hpp"

using namespace regolith;

namespace {

#define EXPECT_VEC_NEAR(a, b, tol) EXPECT_LT(((a) - (b)).norm(), tol) << (a).transpose() << " vs " << (b).transpose()

std::vector<WallContactPoint> touch(const Wall& w, const Vec3& c, double r, double range = 0) {
  std::vector<WallContactPoint> out;
  w.find_contacts(c, r, range, out);
  return out;
}

WheelWallShape plain(double R = 0.1, double W = 0.05) {
  WheelWallShape s;
  s.radius = R;
  s.width = W;
  return s;
}

WheelWallShape grousered() {
  WheelWallShape s = plain();
  s.grousers = 4;  // at 0, 90, 180, 270 deg about +y from +x
  s.grouser_height = 0.01;
  s.grouser_thickness = 0.004;
  return s;
}

TEST(WheelWall, PlainCylinderClosestPoints) {
  const WheelWall w(plain());
  // below the rim, in the middle of the width
  auto c = touch(w, Vec3(0, 0.01, -0.102), 0.003);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, WheelWall::kRim);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0, 0.01, -0.1), 1e-14);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 0, -1), 1e-14);
  EXPECT_NEAR(c[0].distance, 0.002, 1e-14);
  // beside the side disc at +y
  c = touch(w, Vec3(0.03, 0.027, 0.04), 0.003);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, WheelWall::kSideHigh);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0.03, 0.025, 0.04), 1e-14);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(0, 1, 0), 1e-14);
  // beyond the low edge circle, at 45 deg in the (rho, y) plane
  const double e = 0.001;
  c = touch(w, Vec3(0.1 + e, -0.025 - e, 0), 0.002);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, WheelWall::kEdgeLow);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0.1, -0.025, 0), 1e-14);
  EXPECT_NEAR(c[0].distance, std::sqrt(2.0) * e, 1e-14);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(1, -1, 0).normalized(), 1e-12);
  // out of reach
  EXPECT_TRUE(touch(w, Vec3(0, 0, -0.104), 0.003).empty());
  EXPECT_EQ(touch(w, Vec3(0, 0, -0.104), 0.003, 0.0011).size(), 1u);  // within the range
  // a centre just inside the rim is pushed out through it (negative distance)
  c = touch(w, Vec3(0.099, 0, 0), 0.002);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].feature, WheelWall::kRim);
  EXPECT_NEAR(c[0].distance, -0.001, 1e-14);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(1, 0, 0), 1e-14);
}

TEST(WheelWall, GrouserFacesEdgesAndTheUnionRule) {
  const WheelWall w(grousered());
  // Grouser 0 points along +x: outer face at x = 0.11, |z| <= 0.002, |y| <= 0.025.
  auto c = touch(w, Vec3(0.112, 0.0, 0.001), 0.003);
  ASSERT_EQ(c.size(), 1u) << "the rim under the grouser is hidden";
  EXPECT_GE(c[0].feature, WheelWall::kGrouser0);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0.11, 0, 0.001), 1e-14);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(1, 0, 0), 1e-14);
  EXPECT_NEAR(c[0].distance, 0.002, 1e-14);
  // In the corner between the rim and grouser 0's side face (the face at z = -0.002 in the body
  // frame, the rim just beside it): two contacts, one per surface.
  const double r = 0.0015;
  const Vec3 q(0.1 + r * 0.9, 0, -0.002 - r * 0.9);
  c = touch(w, q, r);
  ASSERT_EQ(c.size(), 2u);
  bool rim = false, side = false;
  for (const auto& k : c) {
    if (k.feature == WheelWall::kRim) {
      rim = true;
      EXPECT_NEAR(k.distance, std::hypot(q.x(), q.z()) - 0.1, 1e-14);
    } else {
      side = true;
      EXPECT_VEC_NEAR(k.normal, Vec3(0, 0, -1), 1e-14);
      EXPECT_NEAR(k.distance, 0.9 * r, 1e-14);
    }
  }
  EXPECT_TRUE(rim && side);
  // Over the grouser's outer edge at 45 deg: one contact on the edge line.
  const double e = 0.001;
  c = touch(w, Vec3(0.11 + e, 0.01, -0.002 - e), 0.002);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0.11, 0.01, -0.002), 1e-14);
  EXPECT_VEC_NEAR(c[0].normal, Vec3(1, 0, -1).normalized(), 1e-12);
  // grouser 1 is at 90 deg about +y: +x rotated to -z
  c = touch(w, Vec3(0, 0, -0.113), 0.004);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, Vec3(0, 0, -0.11), 1e-14);
  EXPECT_EQ((c[0].feature - WheelWall::kGrouser0) / WheelWall::kGrouserStride, 1);
  // adjacency: within a part and between rim and grousers, not between two grousers
  EXPECT_TRUE(w.features_adjacent(WheelWall::kRim, WheelWall::kGrouser0 + 5));
  EXPECT_TRUE(w.features_adjacent(WheelWall::kGrouser0 + 5, WheelWall::kGrouser0 + 14));
  EXPECT_FALSE(w.features_adjacent(WheelWall::kGrouser0 + 5, WheelWall::kGrouser0 + WheelWall::kGrouserStride + 5));
  EXPECT_TRUE(w.history_follows());
}

TEST(WheelWall, PoseMovesTheShapeAndBoundsIt) {
  WheelWall w(grousered());
  const Quat q(Eigen::AngleAxisd(0.7, Vec3(0.2, 1, -0.3).normalized()));
  const Vec3 p(0.3, -0.1, 0.2);
  w.set_pose(p, q);
  // the body-frame query of the first test, through the pose
  const Vec3 body(0.112, 0.0, 0.001);
  auto c = touch(w, p + q * body, 0.003);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_VEC_NEAR(c[0].point, p + q * Vec3(0.11, 0, 0.001), 1e-14);
  EXPECT_VEC_NEAR(c[0].normal, q * Vec3(1, 0, 0), 1e-14);
  Vec3 centre;
  double radius;
  ASSERT_TRUE(w.bounding_sphere(centre, radius));
  EXPECT_VEC_NEAR(centre, p, 1e-15);
  const SurfaceMesh m = w.surface(0.005);
  ASSERT_GT(m.triangles.size(), 100u);
  double far = 0;
  for (const Vec3& v : m.vertices) far = std::max(far, (v - p).norm());
  EXPECT_LE(far, radius * (1 + 1e-12));
  EXPECT_NEAR(far, std::sqrt(0.11 * 0.11 + 0.002 * 0.002 + 0.025 * 0.025), 1e-12);
  // bad shapes name the field
  WheelWallShape bad = grousered();
  bad.grouser_thickness = 0.2;
  try {
    WheelWall x(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wheel.grouser_thickness"), std::string::npos) << e.what();
  }
  bad = plain(-1);
  EXPECT_THROW(WheelWall{bad}, std::invalid_argument);
}

// set_pose on every wall kind: a pose reached by many small steps gives the same bits as the same
// pose set at once, and the geometry is the body-frame shape moved rigidly.
TEST(WallPose, SetPoseIsAFunctionOfThePose) {
  auto check = [](auto make, const char* what, bool frame_attached_surface = true) {
    auto a = make(), b = make();
    a->set_pose(Vec3::Zero(), Quat::Identity(), Vec3(0.1, 0.2, -0.3), Vec3(0.5, -1, 2));
    for (int k = 0; k < 1000; ++k) a->advance(1e-4);
    b->set_pose(a->origin, a->orientation);
    const SurfaceMesh ma = a->surface(0.01), mb = b->surface(0.01);
    ASSERT_EQ(ma.vertices.size(), mb.vertices.size()) << what;
    for (std::size_t i = 0; i < ma.vertices.size(); ++i) ASSERT_EQ(ma.vertices[i], mb.vertices[i]) << what;
    // and the motion was that of the twist from the start: origin = v t, rotation exp(w t)
    EXPECT_VEC_NEAR(a->origin, Vec3(0.01, 0.02, -0.03), 1e-14);
    const Vec3 w(0.5, -1, 2);
    const Quat q(Eigen::AngleAxisd(w.norm() * 0.1, w.normalized()));
    EXPECT_LT(a->orientation.angularDistance(q), 1e-12) << what;
    // a point of the unmoved wall, relative to its frame, lands at origin + R (x - origin_0)
    auto c = make();
    const SurfaceMesh m0 = c->surface(0.01);
    if (frame_attached_surface) {  // (a plane's output disc is laid out from its normal alone)
      for (std::size_t i = 0; i < m0.vertices.size(); i += 7) {
        EXPECT_VEC_NEAR(ma.vertices[i], a->origin + a->orientation * (m0.vertices[i] - c->origin), 1e-12);
      }
    }
  };
  check([] { return std::make_unique<PlaneWall>(Vec3(0.01, 0, 0), Vec3(0, 0, 1), 0.05); }, "plane", false);
  {
    PlaneWall p(Vec3(0.01, 0, 0), Vec3(0, 0, 1));
    const Quat q(Eigen::AngleAxisd(0.5, Vec3(1, 1, 0).normalized()));
    p.set_pose(Vec3(1, 2, 3), q);
    EXPECT_VEC_NEAR(p.point(), Vec3(1, 2, 3), 1e-15);
    EXPECT_VEC_NEAR(p.normal(), q * Vec3::UnitZ(), 1e-15);
  }
  check([] { return std::make_unique<CylinderWall>(Vec3(0, 0.01, 0), Vec3(0, 0, 1), 0.03, true, -0.02, 0.04); }, "cylinder");
  check([] { return std::make_unique<ConeWall>(Vec3(0, 0, 0.01), Vec3(0, 0, 1), 0.0, 0.01, 0.03, 0.02); }, "cone");
  check([] {
    SurfaceMesh m;
    m.vertices = {{0, 0, 0}, {0.02, 0, 0}, {0, 0.02, 0.01}};
    m.triangles = {{0, 1, 2}};
    auto w = std::make_unique<MeshWall>(m);
    w->origin = Vec3::Zero();  // the mesh's own frame is the body frame
    return w;
  }, "mesh");
  check([] { return std::make_unique<WheelWall>(grousered()); }, "wheel");
  PlaneWall p(Vec3::Zero(), Vec3::UnitZ());
  EXPECT_THROW(p.set_pose(Vec3(NAN, 0, 0), Quat::Identity()), std::invalid_argument);
}

TEST(WallPose, ImpulseSumsForceTimesStep) {
  PlaneWall p(Vec3::Zero(), Vec3::UnitZ());
  p.force = Vec3(1, 2, 3);
  p.torque = Vec3(0, 0, 1);
  p.accumulate_impulse(0.5);
  p.force = Vec3(-1, 0, 1);
  p.accumulate_impulse(0.25);
  EXPECT_VEC_NEAR(p.impulse, Vec3(0.25, 1, 1.75), 1e-15);
  EXPECT_VEC_NEAR(p.angular_impulse, Vec3(0, 0, 0.75), 1e-15);
  EXPECT_EQ(p.impulse_steps, 2u);
  EXPECT_DOUBLE_EQ(p.impulse_time, 0.75);
  p.reset_impulse();
  EXPECT_EQ(p.impulse.norm(), 0.0);
  EXPECT_EQ(p.impulse_steps, 0u);
}

TEST(MeshWallHistory, TrianglesSharingAVertexAreAdjacentSoupsIncluded) {
  // a 2 x 2 grid of quads (8 triangles) given as a soup: every triangle has its own corners
  SurfaceMesh m;
  const double L = 0.01;
  auto quad = [&](int i, int j) {
    const Vec3 a(i * L, j * L, 0), b((i + 1) * L, j * L, 0), c((i + 1) * L, (j + 1) * L, 0), d(i * L, (j + 1) * L, 0);
    for (const Vec3& v : {a, b, c, a, c, d}) m.vertices.push_back(v);
    const int k = int(m.vertices.size()) - 6;
    m.triangles.push_back({k, k + 1, k + 2});
    m.triangles.push_back({k + 3, k + 4, k + 5});
  };
  quad(0, 0);  // triangles 0, 1
  quad(1, 0);  // 2, 3
  quad(0, 1);  // 4, 5
  quad(1, 1);  // 6, 7
  const MeshWall w(m);
  EXPECT_TRUE(w.history_follows());
  EXPECT_TRUE(w.features_adjacent(0, 1));  // across the quad's diagonal
  EXPECT_TRUE(w.features_adjacent(0, 3));  // share the edge x = L
  EXPECT_TRUE(w.features_adjacent(0, 6));  // share only the centre vertex (L, L)
  EXPECT_TRUE(w.features_adjacent(7, 7));
  EXPECT_FALSE(w.features_adjacent(4, 2)); // (0,L)-(L,2L) and (L,0)-(2L,L) touch nowhere
  EXPECT_FALSE(w.features_adjacent(0, 99));
}

}  // namespace
