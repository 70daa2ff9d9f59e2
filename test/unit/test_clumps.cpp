// Multi-sphere clumps: mass properties (exact and integrated), rigid-body integration (torque-free
// conservation, symmetric-top precession), a drop onto a plane, checkpoints, renumbering, and the
// four FJS-1 shape classes of seed 000.
#include "world/clumps.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "world/clump_shapes.hpp"
#include "world/world.hpp"

using namespace regolith;
using State = ClumpSet::State;

namespace {

double vol(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// Two equal spheres (radius r, centres +-s/2 along u), exactly: the union is a solid of
// revolution whose squared section radius is a quadratic in z on each half, so 3-point
// Gauss-Legendre on [0, s/2 + r] integrates every moment exactly.
void lens_union(double r, double s, const Vec3& u, double& V, Mat3& J) {
  const double L = 0.5 * s + r, x[3] = {-std::sqrt(0.6), 0, std::sqrt(0.6)}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  double v = 0, ia = 0, ip = 0;
  for (int k = 0; k < 3; ++k) {
    const double z = 0.5 * L * (x[k] + 1), wk = 0.5 * L * w[k];
    const double r2 = r * r - (z - 0.5 * s) * (z - 0.5 * s);
    v += wk * kPi * r2;
    ia += wk * kPi * r2 * r2 / 2;
    ip += wk * (kPi * r2 * r2 / 4 + kPi * r2 * z * z);
  }
  V = 2 * v;
  J = 2 * ip * (Mat3::Identity() - u * u.transpose()) + 2 * ia * u * u.transpose();
}

// Brute-force voxel count of a union (independent of the library's line integration).
UnionMassProperties voxels(const std::vector<Vec3>& c, const std::vector<double>& r, int n) {
  Vec3 lo = c[0], hi = c[0];
  for (std::size_t i = 0; i < c.size(); ++i) {
    lo = lo.cwiseMin(c[i] - Vec3::Constant(r[i]));
    hi = hi.cwiseMax(c[i] + Vec3::Constant(r[i]));
  }
  const Vec3 h = (hi - lo) / n;
  double m0 = 0;
  Vec3 m1 = Vec3::Zero();
  Mat3 m2 = Mat3::Zero();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 p = lo + Vec3((i + 0.5) * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z());
        bool in = false;
        for (std::size_t s = 0; s < c.size() && !in; ++s) in = (p - c[s]).squaredNorm() < r[s] * r[s];
        if (!in) continue;
        m0 += 1;
        m1 += p;
        m2 += p * p.transpose();
      }
  const double dv = h.prod();
  UnionMassProperties u;
  u.volume = m0 * dv;
  u.centroid = m1 / m0;
  const Mat3 S = m2 * dv - u.volume * u.centroid * u.centroid.transpose();
  u.inertia = S.trace() * Mat3::Identity() - S;
  return u;
}

World clump_world(const Vec3& g, double restitution = 0.5, double friction = 0.5) {
  World w;
  w.settings().gravity = g;
  Material m;
  w.materials().add(m);
  Interaction x;
  x.restitution = restitution;
  x.friction = friction;
  w.materials().set_default_interaction(x);
  return w;
}

}  // namespace

// ------------------------------------------------------------------------------- mass properties
TEST(UnionMass, TouchingDumbbellIsExact) {
  // Two unit spheres touching at the origin: I_axis = 2 (2/5 m r^2), I_perp = 2 (2/5 m r^2 + m 1^2).
  const auto u = union_mass_properties({Vec3(-1, 0, 0), Vec3(1, 0, 0)}, {1.0, 1.0});
  const double m = vol(1);
  EXPECT_TRUE(u.exact);
  EXPECT_NEAR(u.volume, 2 * m, 1e-14);
  EXPECT_NEAR(u.centroid.norm(), 0, 1e-15);
  EXPECT_NEAR(u.inertia(0, 0), 2 * 0.4 * m, 1e-14);
  EXPECT_NEAR(u.inertia(1, 1), 2 * (0.4 * m + m), 1e-14);
  EXPECT_NEAR(u.inertia(2, 2), 2 * (0.4 * m + m), 1e-14);
  EXPECT_NEAR(u.inertia(0, 1), 0, 1e-14);
}

TEST(UnionMass, ThreeSphereLineByParallelAxesAndPrincipalFrame) {
  // Radii 1, 0.5, 1 at x = 0, 1.5, 3 (touching), laid along a tilted direction and shifted.
  const Vec3 e = Vec3(1, 2, 2) / 3.0, o(5, -2, 1);
  const std::vector<double> r = {1.0, 0.5, 1.0}, x = {0, 1.5, 3};
  std::vector<Vec3> c;
  for (double t : x) c.push_back(o + t * e);
  double M = 0, mx = 0;
  for (int i = 0; i < 3; ++i) {
    M += vol(r[i]);
    mx += vol(r[i]) * x[i];
  }
  const double xc = mx / M;  // 1.5 by symmetry
  double Iax = 0, Ip = 0;
  for (int i = 0; i < 3; ++i) {
    Iax += 0.4 * vol(r[i]) * r[i] * r[i];
    Ip += 0.4 * vol(r[i]) * r[i] * r[i] + vol(r[i]) * (x[i] - xc) * (x[i] - xc);
  }
  const auto t = ClumpTemplate::from_spheres("line", c, r);
  EXPECT_TRUE(t.exact);
  EXPECT_NEAR(t.volume, M, 1e-13);
  EXPECT_NEAR((t.file_centroid - (o + xc * e)).norm(), 0, 1e-13);
  EXPECT_NEAR(t.moments[0], Iax, 1e-12 * Ip);
  EXPECT_NEAR(t.moments[1], Ip, 1e-12 * Ip);
  EXPECT_NEAR(t.moments[2], Ip, 1e-12 * Ip);
  // Body frame: centres on the first axis, and the stored pose maps them back to the input.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::hypot(t.offsets[i].y(), t.offsets[i].z()), 0, 1e-12);
    EXPECT_NEAR((t.body_position(Vec3::Zero(), Quat::Identity()) + t.file_rotation * t.offsets[i] - c[i]).norm(), 0, 1e-12);
  }
  EXPECT_NEAR(t.bounding_radius, 2.5, 1e-12);
}

TEST(UnionMass, OverlappingDumbbellMatchesTheExactLens) {
  // Centre distance = radius: half of each sphere overlaps the other. Pair lenses are exact, so
  // only round-off remains; compared with slices of the solid of revolution.
  const double r = 1e-3, s = 1e-3;
  for (const Vec3& u : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(1, 2, 3).normalized()}) {
    double V;
    Mat3 J;
    lens_union(r, s, u, V, J);
    const Vec3 o(0.2e-3, -0.1e-3, 0.3e-3);
    const auto m = union_mass_properties({o - 0.5 * s * u, o + 0.5 * s * u}, {r, r}, 256);
    EXPECT_TRUE(m.exact);
    EXPECT_NEAR(m.volume / V, 1, 1e-13) << u.transpose();
    EXPECT_NEAR((m.centroid - o).norm() / r, 0, 1e-13);
    EXPECT_LT((m.inertia - J).norm() / J.norm(), 1e-13) << u.transpose();
  }
  // Unequal radii, one sphere inside the other: the union is the big sphere.
  const auto in = union_mass_properties({Vec3(0, 0, 0), Vec3(0.2, 0.1, 0)}, {1.0, 0.5});
  EXPECT_NEAR(in.volume, vol(1), 1e-14);
  EXPECT_NEAR(in.inertia(2, 2), 0.4 * vol(1), 1e-14);
}

TEST(UnionMass, ChainOfOverlapsIsExactAndTriplesAreIntegrated) {
  // Unequal pair lens vs a fine voxel count; then a triple overlap, integrated, vs the same.
  const std::vector<Vec3> c2 = {Vec3(0, 0, 0), Vec3(0.9, 0.3, -0.2)};
  const std::vector<double> r2 = {0.7, 0.5};
  const auto a = union_mass_properties(c2, r2);
  const auto va = voxels(c2, r2, 240);
  EXPECT_TRUE(a.exact);
  EXPECT_NEAR(a.volume / va.volume, 1, 3e-4);
  EXPECT_LT((a.inertia - va.inertia).norm() / va.inertia.norm(), 1e-3);
  const std::vector<Vec3> c3 = {Vec3(0, 0, 0), Vec3(0.6, 0, 0), Vec3(0.3, 0.5, 0.1)};
  const std::vector<double> r3 = {0.5, 0.5, 0.5};
  const auto b = union_mass_properties(c3, r3, 256), b2 = union_mass_properties(c3, r3, 1024);
  EXPECT_FALSE(b.exact);
  EXPECT_NEAR(b.volume / b2.volume, 1, 2e-6);
  EXPECT_LT((b.inertia - b2.inertia).norm() / b2.inertia.norm(), 2e-6);
  EXPECT_LT(b.error_estimate, 1e-5);
  EXPECT_GT(b.error_estimate, 0.3 * std::fabs(b.volume / b2.volume - 1));
}

TEST(UnionMass, OverlappingClumpMatchesAFineVoxelCount) {
  const std::vector<Vec3> c = {Vec3(0, 0, 0), Vec3(0.8, 0.1, 0), Vec3(0.3, 0.7, 0.2), Vec3(-0.4, 0.3, 0.6),
                               Vec3(0.2, 0.2, 0.1)};
  const std::vector<double> r = {0.6, 0.5, 0.45, 0.5, 0.3};  // the last is swallowed whole
  const auto m = union_mass_properties(c, r, 256);
  const auto v = voxels(c, r, 240);
  EXPECT_NEAR(m.volume / v.volume, 1, 1e-3);
  EXPECT_LT((m.centroid - v.centroid).norm(), 2e-3);
  EXPECT_LT((m.inertia - v.inertia).norm() / v.inertia.norm(), 2e-3);
  EXPECT_LT(m.error_estimate, 1e-3);
}

// ------------------------------------------------------------------------------- templates
TEST(ClumpTemplate, YamlRoundTripScaleAndErrors) {
  const auto t = ClumpTemplate::from_yaml(
      YAML::Load("{name: trio, units: mm, spheres: [[0, 0, 0, 0.5], [0.6, 0, 0, 0.4], [0.2, 0.5, 0.1, 0.45]]}"));
  EXPECT_EQ(t.name, "trio");
  EXPECT_FALSE(t.exact);
  const auto back = ClumpTemplate::from_yaml(YAML::Load(t.to_yaml()));
  // Re-integrated in the body frame: equal to the integration accuracy.
  EXPECT_NEAR(back.volume / t.volume, 1, 2e-5);
  EXPECT_LT((back.moments - t.moments).norm() / t.moments.norm(), 5e-5);
  EXPECT_LT(back.file_centroid.norm(), 1e-5 * 1e-3);
  const auto s = t.scaled(2);
  EXPECT_NEAR(s.volume, 8 * t.volume, 1e-20);
  EXPECT_NEAR(s.moments[2], 32 * t.moments[2], 1e-30);
  EXPECT_NEAR(s.equivalent_diameter(), 2 * t.equivalent_diameter(), 1e-15);
  try {
    ClumpTemplate::from_yaml(YAML::Load("{spheres: [[0, 0, 0, -1]]}"), "clumps.rock");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clumps.rock.spheres[0]"), std::string::npos) << e.what();
  }
}

TEST(ClumpMix, SeedShapeClassesAndErrors) {
  // config/clumps/fjs1_mix.yaml: seed 000's four classes (config/clumps/fjs1_*.yaml, generated by
  // world/clump_shapes) in equal numbers
  const ClumpMix mix = ClumpMix::load("config/clumps/fjs1_mix.yaml");
  ASSERT_EQ(mix.templates.size(), 4u);
  const char* names[] = {"fjs1_sphere_like", "fjs1_elongated", "fjs1_flat", "fjs1_general"};
  const std::size_t spheres[] = {4, 3, 9, 4};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(mix.templates[k].name, names[k]);
    EXPECT_EQ(mix.templates[k].offsets.size(), spheres[k]) << names[k];
    EXPECT_DOUBLE_EQ(mix.fractions[k], 0.25);
  }
  EXPECT_EQ(mix.pick(0.0), 0u);
  EXPECT_EQ(mix.pick(0.2499), 0u);
  EXPECT_EQ(mix.pick(0.25), 1u);
  EXPECT_EQ(mix.pick(0.7), 2u);
  EXPECT_EQ(mix.pick(0.9999), 3u);
  // a template file is a mix of one
  const ClumpMix one = ClumpMix::load("config/clumps/fjs1_flat.yaml");
  ASSERT_EQ(one.templates.size(), 1u);
  EXPECT_EQ(one.pick(0.99), 0u);
  const std::string dir = ::testing::TempDir();
  const auto error_of = [&](const std::string& text) {
    std::ofstream(dir + "/mix_case.yaml") << text;
    try {
      ClumpMix::load(dir + "/mix_case.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::ofstream(dir + "/mix_member.yaml") << "name: ball\nspheres: [[0, 0, 0, 0.001]]\n";
  EXPECT_NE(error_of("classes: [{template: mix_member.yaml, fraction: 0.6}]").find("sum to"), std::string::npos);
  EXPECT_NE(error_of("classes: [{template: nowhere.yaml, fraction: 1}]").find("classes[0].template"),
            std::string::npos);
  EXPECT_NE(error_of("classes: [{template: mix_member.yaml, fraction: -1}]").find("classes[0].fraction"),
            std::string::npos);
  EXPECT_NE(error_of("classes: [{template: mix_member.yaml, share: 1}]").find("classes[0]"), std::string::npos);
  EXPECT_NE(error_of("classes: [{template: mix_member.yaml, fraction: 1}]\nshares: 2\n").find("unknown key 'shares'"),
            std::string::npos);
  EXPECT_NE(error_of("classes: []").find("classes"), std::string::npos);
  EXPECT_EQ(error_of("classes: [{template: mix_member.yaml, fraction: 1}]"), "no error");
  std::remove((dir + "/mix_case.yaml").c_str());
  std::remove((dir + "/mix_member.yaml").c_str());
}

// ------------------------------------------------------------------------------- dynamics
TEST(ClumpDynamics, AddingSetsMembersAndBodyMass) {
  World w = clump_world(Vec3::Zero());
  w.add_sphere(Vec3(1, 1, 1), 1e-3, 0);  // a free sphere first, to be removed later
  ClumpSet& cs = ClumpSet::of(w);
  EXPECT_EQ(&ClumpSet::of(w), &cs);
  const int t = cs.add_template(ClumpTemplate::from_spheres("d", {Vec3(-1e-3, 0, 0), Vec3(1e-3, 0, 0)}, {1e-3, 1e-3}));
  const Quat q(Eigen::AngleAxisd(0.7, Vec3(0, 0, 1)));
  const int b = cs.add(w, t, 0, Vec3(0.01, 0, 0), q, Vec3(0.1, 0, 0), Vec3(0, 0, 2));
  const Particles& p = w.particles();
  ASSERT_EQ(p.size(), 3u);
  const double M = 2 * 2900 * vol(1e-3);
  EXPECT_NEAR(cs.mass(b), M, 1e-15);
  for (std::size_t i : cs.members(b)) {
    EXPECT_EQ(p.body[i], b);
    EXPECT_DOUBLE_EQ(p.mass[i], cs.mass(b));
    EXPECT_NEAR((p.x[i] - Vec3(0.01, 0, 0)).norm(), 1e-3, 1e-15);
    EXPECT_NEAR((p.v[i] - (Vec3(0.1, 0, 0) + Vec3(0, 0, 2).cross(p.x[i] - Vec3(0.01, 0, 0)))).norm(), 0, 1e-15);
  }
  EXPECT_NEAR((cs.angular_velocity(b) - Vec3(0, 0, 2)).norm(), 0, 1e-12);
  // Removing the free sphere renumbers the members; the set follows them by id.
  EXPECT_EQ(w.remove_particles_if_not([](std::size_t) { return false; }), 1u);
  w.settings().time_step = 1e-6;
  w.initialise();
  w.run(10);
  EXPECT_EQ(cs.members(b)[0], 0u);
  EXPECT_NEAR((w.particles().x[0] - w.particles().x[1]).norm(), 2e-3, 1e-15);
  EXPECT_NEAR(cs.state(b).x.x(), 0.01 + 0.1 * 10e-6, 1e-15);
}

TEST(ClumpDynamics, TorqueFreeAsymmetricBodyConservesEnergyAndAngularMomentum) {
  World w = clump_world(Vec3::Zero());
  ClumpSet& cs = ClumpSet::of(w);
  // Three unequal, non-overlapping spheres off a line: three distinct principal moments.
  const int t = cs.add_template(ClumpTemplate::from_spheres(
      "asym", {Vec3(0, 0, 0), Vec3(2.2e-3, 0, 0), Vec3(0.5e-3, 1.9e-3, 0.4e-3)}, {1e-3, 1.1e-3, 0.9e-3}));
  const Vec3 I = cs.clump_template(t).moments;
  ASSERT_GT(I[1] / I[0], 1.05);
  ASSERT_GT(I[2] / I[1], 1.05);
  // Spin close to the intermediate axis: the unstable one, so the body tumbles (flips).
  const Quat q0(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()));
  const Mat3 R0 = q0.toRotationMatrix();
  const Vec3 omega = R0 * Vec3(2.5, 50.0, 2.5);
  const int b = cs.add(w, t, 0, Vec3::Zero(), q0, Vec3(0.01, 0, 0), omega);
  w.settings().time_step = 1e-5;
  w.initialise();
  // Angular momentum from the member spheres as the particle store holds them: the spheres do
  // not overlap, so the body is exactly their sum (independent of the set's own L).
  const auto members = cs.members(b);
  auto member_L = [&]() -> Vec3 {
    const Particles& p = w.particles();
    const State s = cs.state(b);
    Vec3 L = Vec3::Zero();
    for (std::size_t i : members) {
      const double m = 2900 * vol(p.radius[i]);
      L += m * (p.x[i] - s.x).cross(p.v[i] - s.v) + 0.4 * m * p.radius[i] * p.radius[i] * p.w[i];
    }
    return L;
  };
  const double E0 = w.kinetic_energy();
  const Vec3 L0 = member_L();
  EXPECT_LT((L0 - cs.state(b).L).norm() / L0.norm(), 1e-13);
  double dE = 0, dL = 0;
  int flips = 0;
  double prev = 1;
  for (int k = 0; k < 100000; ++k) {
    w.step();
    if (k % 50 == 0) {
      dE = std::max(dE, std::fabs(w.kinetic_energy() / E0 - 1));
      dL = std::max(dL, (member_L() - L0).norm() / L0.norm());
      const double wy = (cs.rotation(b).transpose() * cs.angular_velocity(b)).y();
      if (wy * prev < 0) ++flips;
      prev = wy;
    }
  }
  EXPECT_LT(dE, 1e-6);
  EXPECT_LT(dL, 1e-6);
  EXPECT_GE(flips, 2) << "the test should exercise tumbling, not steady spin";
  EXPECT_EQ(w.touching_pairs(), 0u);
}

TEST(ClumpDynamics, SymmetricTopPrecessesAtTheAnalyticRate) {
  World w = clump_world(Vec3::Zero());
  ClumpSet& cs = ClumpSet::of(w);
  const double r = 1e-3;
  const int t = cs.add_template(
      ClumpTemplate::from_spheres("rod", {Vec3(-2 * r, 0, 0), Vec3(0, 0, 0), Vec3(2 * r, 0, 0)}, {r, r, r}));
  const Vec3 I = cs.clump_template(t).moments;
  ASSERT_NEAR(I[1], I[2], 1e-12 * I[2]);
  const Quat q0(Eigen::AngleAxisd(0.4, Vec3(0, 1, 1).normalized()));
  // Body axis 0 is the symmetry axis (smallest moment).
  const Vec3 e0 = q0 * Vec3::UnitX(), omega = 30.0 * e0 + 5.0 * (q0 * Vec3::UnitY());
  const int b = cs.add(w, t, 0, Vec3::Zero(), q0, Vec3::Zero(), omega);
  const double dt = 1e-5;
  w.settings().time_step = dt;
  w.initialise();
  const Vec3 L = cs.state(b).L;
  const double Iperp = cs.principal_moments(b)[1];
  const double rate = L.norm() / Iperp;  // the symmetry axis circles L at |L| / I_perp
  const Vec3 n = L.normalized(), u = n.unitOrthogonal(), v = n.cross(u);
  auto axis = [&]() -> Vec3 { return cs.rotation(b) * Vec3::UnitX(); };  // not an Eigen expression
  const double cone0 = std::acos(axis().dot(n));
  double phase = std::atan2(axis().dot(v), axis().dot(u)), total = 0, cone_dev = 0;
  const int steps = 100000;
  for (int k = 0; k < steps; ++k) {
    w.step();
    const Vec3 a = axis();
    const double ph = std::atan2(a.dot(v), a.dot(u));
    double d = ph - phase;
    d -= 2 * kPi * std::round(d / (2 * kPi));
    total += d;
    phase = ph;
    cone_dev = std::max(cone_dev, std::fabs(std::acos(std::min(1.0, a.dot(n))) - cone0));
  }
  EXPECT_GT(total, 5.0);  // about one turn
  EXPECT_NEAR(total / (steps * dt) / rate, 1, 1e-6);
  EXPECT_LT(cone_dev, 1e-7);  // the nutation angle of a free symmetric top is constant
}

TEST(ClumpDynamics, DroppedClumpComesToRestOnItsMembers) {
  World w = clump_world(Vec3(0, 0, -9.81));
  w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
  ClumpSet& cs = ClumpSet::of(w);
  // The sphere-like FJS-1 model: four strongly overlapping spheres.
  ShapeOptions so;
  so.packing_density = 0.5;
  const ShapeModel sm = make_shape_model(1e-3, 1e-3, 1e-3, so);
  ASSERT_EQ(sm.centres.size(), 4u);
  const int t = cs.add_template(sm.tmpl);
  const int b = cs.add(w, t, 0, Vec3(0, 0, 3e-3), Quat(Eigen::AngleAxisd(0.5, Vec3(1, 2, 0).normalized())),
                       Vec3(0.02, 0, 0), Vec3(0, 30, 0));
  w.initialise();
  const auto members = cs.members(b);
  const double r = sm.diameter / 2;
  const Particles& p = w.particles();
  std::vector<double> dist0;
  for (std::size_t i : members)
    for (std::size_t j : members) dist0.push_back((p.x[i] - p.x[j]).norm());
  std::size_t member_pairs = 0;
  const double E_ref = cs.mass(b) * 9.81 * sm.diameter;
  const auto steps = std::uint64_t(0.4 / w.dt());
  for (std::uint64_t k = 0; k < steps; ++k) {
    w.step();
    member_pairs = std::max(member_pairs, w.touching_pairs());
  }
  EXPECT_EQ(member_pairs, 0u) << "members of one clump must not interact";
  EXPECT_LT(w.kinetic_energy() / E_ref, 1e-8);
  int on_plane = 0;
  double max_overlap = 0;
  for (std::size_t i : members) {
    const double ov = r - p.x[i].z();
    max_overlap = std::max(max_overlap, ov);
    if (ov > 0) ++on_plane;
  }
  EXPECT_GE(on_plane, 3) << "a tetrahedral clump rests on three of its spheres";
  EXPECT_GT(max_overlap, 0);
  EXPECT_LT(max_overlap, 0.02 * r);
  // Rigid: member distances unchanged.
  std::size_t k = 0;
  for (std::size_t i : members)
    for (std::size_t j : members) EXPECT_NEAR((p.x[i] - p.x[j]).norm(), dist0[k++], 1e-15);
}

TEST(ClumpDynamics, StateRestoreReplaysExactly) {
  World w = clump_world(Vec3(0, 0, -1.62));
  ClumpSet& cs = ClumpSet::of(w);
  const int t = cs.add_template(ClumpTemplate::from_spheres(
      "trio", {Vec3(0, 0, 0), Vec3(1.5e-3, 0, 0), Vec3(0.4e-3, 1.2e-3, 0)}, {1e-3, 0.9e-3, 0.8e-3}));
  cs.add(w, t, 0, Vec3::Zero(), Quat::Identity(), Vec3(0.1, 0, 0), Vec3(3, -7, 11));
  cs.add(w, t, 0, Vec3(0.05, 0, 0), Quat(0.5, 0.5, 0.5, 0.5), Vec3::Zero(), Vec3(0, 20, 1));
  w.settings().time_step = 1e-5;
  w.initialise();
  w.run(500);
  const auto saved = cs.states();
  w.run(500);
  const auto a = cs.states();
  const std::vector<Vec3> xa = w.particles().x;
  cs.restore(saved, w.particles());
  w.run(500);
  const auto bst = cs.states();
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, bst[i].x);
    EXPECT_EQ(a[i].v, bst[i].v);
    EXPECT_EQ(a[i].q.coeffs(), bst[i].q.coeffs());
    EXPECT_EQ(a[i].L, bst[i].L);
  }
  EXPECT_EQ(xa, w.particles().x);
}

// Removing bodies (a levelled bed, a trimmed pile): the kept bodies are renumbered and move on
// to the bit as they would have: three clumps and a free sphere in free flight, far apart, in
// two identical worlds; one loses its first and last clump, and its middle clump follows its
// twin's exactly. In a settled heap the bodies above a height go with all their members and
// the rest stay rigid.
TEST(ClumpDynamics, RemovingBodiesKeepsTheOthersToTheBit) {
  auto build = [](World& w) {
    ClumpSet& cs = ClumpSet::of(w);
    const int t = cs.add_template(ClumpTemplate::from_spheres(
        "trio", {Vec3(0, 0, 0), Vec3(1.5e-3, 0, 0), Vec3(0.4e-3, 1.2e-3, 0)}, {1e-3, 0.9e-3, 0.8e-3}));
    cs.add(w, t, 0, Vec3(0, 0, 0), Quat::Identity(), Vec3(0.1, 0, 0), Vec3(3, -7, 11));
    w.add_sphere(Vec3(0, 0.05, 0), 1e-3, 0, Vec3(0, 0, 0.2));
    cs.add(w, t, 0, Vec3(0.05, 0, 0), Quat(0.5, 0.5, 0.5, 0.5), Vec3::Zero(), Vec3(0, 20, 1));
    cs.add(w, t, 0, Vec3(0.1, 0, 0), Quat::Identity(), Vec3(0, 0.3, 0), Vec3(1, 2, 3));
    w.settings().time_step = 1e-5;
    w.initialise();
  };
  World a = clump_world(Vec3(0, 0, -1.62)), b = clump_world(Vec3(0, 0, -1.62));
  build(a);
  build(b);
  a.run(100);
  b.run(100);
  ClumpSet& ca = ClumpSet::of(a);
  const ClumpSet& cb = ClumpSet::of(b);
  EXPECT_EQ(ca.remove_if(a, [](std::size_t) { return false; }), 0u);
  EXPECT_EQ(ca.remove_if(a, [](std::size_t k) { return k != 1; }), 2u);
  ASSERT_EQ(ca.bodies(), 1u);
  ASSERT_EQ(a.particles().size(), 4u);  // the free sphere and the kept clump's three members
  int members = 0;
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_TRUE(a.particles().body[i] == -1 || a.particles().body[i] == 0);
    members += a.particles().body[i] == 0;
  }
  EXPECT_EQ(members, 3);
  a.run(300);
  b.run(300);
  EXPECT_EQ(ca.state(0).x, cb.state(1).x);
  EXPECT_EQ(ca.state(0).v, cb.state(1).v);
  EXPECT_EQ(ca.state(0).q.coeffs(), cb.state(1).q.coeffs());
  EXPECT_EQ(ca.state(0).L, cb.state(1).L);
  for (std::size_t i : ca.members(0)) EXPECT_EQ(a.particles().body[i], 0);

  // A settled heap of clumps in a box: the bodies whose centre lies above a height leave whole.
  World h = clump_world(Vec3(0, 0, -9.81));
  h.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
  h.emplace_wall<PlaneWall>(Vec3(-6e-3, 0, 0), Vec3::UnitX());
  h.emplace_wall<PlaneWall>(Vec3(6e-3, 0, 0), -Vec3::UnitX());
  h.emplace_wall<PlaneWall>(Vec3(0, -6e-3, 0), Vec3::UnitY());
  h.emplace_wall<PlaneWall>(Vec3(0, 6e-3, 0), -Vec3::UnitY());
  ClumpSet& hs = ClumpSet::of(h);
  const int duo = hs.add_template(ClumpTemplate::from_spheres("duo", {Vec3(-0.6e-3, 0, 0), Vec3(0.6e-3, 0, 0)}, {1e-3, 1e-3}));
  int k = 0;
  for (int layer = 0; layer < 6; ++layer)
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i, ++k)
        hs.add(h, duo, 0, Vec3(i * 3.6e-3, j * 3.6e-3, 1.2e-3 + layer * 2.4e-3),
               Quat(Eigen::AngleAxisd(0.9 * k, Vec3(0.2, 0.4, 1).normalized())));
  h.initialise();
  h.run(std::uint64_t(0.1 / h.dt()));
  const double cut = 6e-3;
  std::size_t above = 0;
  for (std::size_t c = 0; c < hs.bodies(); ++c) above += hs.state(c).x.z() > cut;
  ASSERT_GT(above, 3u);
  ASSERT_LT(above, hs.bodies() - 3);
  const std::size_t before = hs.bodies();
  EXPECT_EQ(hs.remove_if(h, [&](std::size_t c) { return hs.state(c).x.z() > cut; }), above);
  ASSERT_EQ(hs.bodies(), before - above);
  EXPECT_EQ(h.particles().size(), 2 * hs.bodies());
  h.run(2000);
  for (std::size_t c = 0; c < hs.bodies(); ++c) {
    const auto m = hs.members(c);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(h.particles().body[m[0]], int(c));
    EXPECT_NEAR((h.particles().x[m[0]] - h.particles().x[m[1]]).norm(), 1.2e-3, 1e-15);
    EXPECT_LE(hs.state(c).x.z(), cut + 1e-3);
  }
}

TEST(ClumpDynamics, FreeRotationIsExactForASphericalTop) {
  Quat q = Quat::Identity();
  Vec3 pi(0.3, -0.2, 0.5);
  const double I = 2.0, dt = 0.37;
  free_rotation(q, pi, Vec3::Constant(I), dt);
  const Vec3 L(0.3, -0.2, 0.5);
  const Quat exact(Eigen::AngleAxisd(L.norm() / I * dt, L.normalized()));
  EXPECT_LT((q.toRotationMatrix() - exact.toRotationMatrix()).norm(), 1e-14);
  EXPECT_LT((q * pi - L).norm(), 1e-15);
}

// free_rotation's sines and cosines are short polynomials chosen by the angle; against the same
// splitting written with the library's sin and cos (Eigen's AngleAxis) over turns from 1e-9 rad
// to 1.5 rad per piece (both polynomials and the library's functions), an asymmetric body.
TEST(ClumpDynamics, FreeRotationAgreesWithLibraryRotationsAtEveryAngle) {
  const Vec3 I(1.0, 1.7, 2.9);
  const Quat q0 = Quat(Eigen::AngleAxisd(0.9, Vec3(0.2, -0.7, 0.4).normalized()));
  const Vec3 pi0(0.31, -0.52, 0.77);
  for (double dt = 1e-9; dt < 4.0; dt *= 1.3) {  // (steps fine enough to sample each range near its top)
    Quat q = q0;
    Vec3 pi = pi0;
    free_rotation(q, pi, I, dt);
    // the reference: each piece an exact rotation about its axis, in the same order
    Quat r = q0;
    Vec3 p = pi0;
    auto turn = [&](int k, double tau) {
      const double th = p[k] * (1 / I[k] - 1 / I[1]) * tau;
      const Vec3 e = Vec3::Unit(k);
      r = r * Quat(Eigen::AngleAxisd(th, e));
      p = Eigen::AngleAxisd(-th, e) * p;
    };
    turn(2, 0.5 * dt);
    turn(0, dt);
    turn(2, 0.5 * dt);
    r = r * Quat(Eigen::AngleAxisd(p.norm() / I[1] * dt, p.normalized()));
    if (r.w() * q.w() < 0) r.coeffs() = -r.coeffs();
    EXPECT_LT((q.coeffs() - r.coeffs()).norm(), 2e-15) << "dt " << dt;
    EXPECT_LT((pi - p).norm(), 2e-15 * p.norm()) << "dt " << dt;
    EXPECT_NEAR(q.norm(), 1.0, 4e-16) << "dt " << dt;
  }
}

// ------------------------------------------------------------------------------- shape classes
namespace {
void expect_inscribed(const ShapeModel& m, const char* what) {
  const double r = 0.5 * m.diameter, eps = 1e-12 * m.box.z();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& c : m.centres) {
    lo = lo.cwiseMin(c - Vec3::Constant(r));
    hi = hi.cwiseMax(c + Vec3::Constant(r));
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(lo[a], 0, eps) << what << ": face " << a << "-";  // touching, not crossing
    EXPECT_NEAR(hi[a], m.box[a], eps) << what << ": face " << a << "+";
  }
  for (double x : m.tmpl.radii) EXPECT_DOUBLE_EQ(x, r) << what;
  EXPECT_LE(m.diameter, m.box.x() * (1 + 1e-12)) << what;
}
}  // namespace

TEST(ClumpShapes, ClassificationRule) {
  EXPECT_EQ(classify_box(1, 1.1, 1.2), ShapeClass::SphereLike);
  EXPECT_EQ(classify_box(1, 1.1, 2), ShapeClass::Elongated);
  EXPECT_EQ(classify_box(0.5, 1, 1.1), ShapeClass::Flat);
  EXPECT_EQ(classify_box(0.5, 0.75, 1), ShapeClass::General);
  EXPECT_EQ(classify_box(1, 1.3, 1.3, 1.35), ShapeClass::SphereLike);
  EXPECT_THROW(classify_box(1, 0.5, 2), std::invalid_argument);
}

TEST(ClumpShapes, FourClassesAreInscribedAndMatchTheDensity) {
  struct Case {
    Vec3 box;
    ShapeClass cls;
    std::size_t n;  // regression value: the sphere count found earlier (the checks are the class,
                    // the inscription and the density below)
  };
  const Case cases[] = {{Vec3(1, 1, 1), ShapeClass::SphereLike, 4},
                        {Vec3(1.0, 1.1, 1.15), ShapeClass::SphereLike, 4},
                        {Vec3(0.5, 0.5, 1), ShapeClass::Elongated, 0},
                        {Vec3(0.5, 1, 1), ShapeClass::Flat, 0},
                        {Vec3(0.5, 0.75, 1), ShapeClass::General, 0}};
  for (const Case& c : cases) {
    ShapeOptions o;
    o.packing_density = 0.5;
    const ShapeModel m = make_shape_model(c.box.x() * 1e-3, c.box.y() * 1e-3, c.box.z() * 1e-3, o);
    const std::string what = shape_class_name(m.shape_class);
    EXPECT_EQ(m.shape_class, c.cls) << what;
    expect_inscribed(m, what.c_str());
    EXPECT_NEAR(m.packing_density, 0.5, o.tolerance) << what;
    if (c.n) EXPECT_EQ(m.centres.size(), c.n) << what;
    EXPECT_GE(m.centres.size(), 2u);
  }
  // One sphere only for an exact cube at the sphere's own density pi/6.
  ShapeOptions o;
  o.packing_density = kPi / 6;
  EXPECT_EQ(make_shape_model(1, 1, 1, o).centres.size(), 1u);
  // Unreachable targets say so.
  o.packing_density = 0.95;
  o.max_spheres = 16;
  try {
    make_shape_model(0.5, 0.75, 1, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("packing_density"), std::string::npos);
  }
}

TEST(ClumpShapes, ConfigTemplatesAreTheGeneratedModels) {
  // config/clumps/fjs1_*.yaml hold these models (1 mm longest side, packing density 0.5).
  struct F {
    const char* file;
    Vec3 box;
  };
  const F files[] = {{"fjs1_sphere_like", Vec3(1, 1, 1)},
                     {"fjs1_elongated", Vec3(0.5, 0.5, 1)},
                     {"fjs1_flat", Vec3(0.5, 1, 1)},
                     {"fjs1_general", Vec3(0.5, 0.75, 1)}};
  for (const F& f : files) {
    const std::string path = std::string(REGOLITH_SOURCE_DIR) + "/config/clumps/" + f.file + ".yaml";
    const ClumpTemplate t = ClumpTemplate::load(path);
    const ShapeModel m = make_shape_model(f.box.x() * 1e-3, f.box.y() * 1e-3, f.box.z() * 1e-3);
    ASSERT_EQ(t.radii.size(), m.tmpl.radii.size()) << path;
    // Equal to the integration accuracy (the file is re-integrated in the body frame).
    EXPECT_NEAR(t.volume / m.tmpl.volume, 1, 2e-5) << path;
    EXPECT_LT((t.moments - m.tmpl.moments).norm() / m.tmpl.moments.norm(), 5e-5) << path;
  }
}
