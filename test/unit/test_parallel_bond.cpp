// Parallel bond (seed 002 eqs. 1-6): the kernel driven kinematically (positions and velocities
// imposed, forces read back) against its closed forms, then inside a World (dynamics, spatial
// re-sorting of indices).
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "contact/contact_model.hpp"
#include "world/parallel_bond.hpp"
#include "world/world.hpp"

using namespace regolith;

namespace {

constexpr double kR = 1e-3;  // sphere radius (m)

// Two spheres of radius kR on the z axis, centres 2 kR + gap apart (A at the origin, B above).
World pair_world(double gap = 0) {
  World w;
  w.settings().gravity = Vec3::Zero();
  Material m;
  m.density = 2600;
  m.youngs_modulus = 1e7;
  w.materials().add(m);
  w.add_sphere(Vec3::Zero(), kR, 0);
  w.add_sphere(Vec3(0, 0, 2 * kR + gap), kR, 0);
  return w;
}

// One kinematic step: impose velocities, move B (and A), clear forces, evaluate the bonds.
void drive(World& w, ParallelBondModel& m, const Vec3& vb, const Vec3& wb, const Vec3& wa, double dt,
           const Vec3& va = Vec3::Zero()) {
  Particles& p = w.particles();
  p.v[0] = va;
  p.v[1] = vb;
  p.w[0] = wa;
  p.w[1] = wb;
  p.x[0] += va * dt;
  p.x[1] += vb * dt;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.f[i].setZero();
    p.t[i].setZero();
  }
  m.add_forces(w, dt);
}

ParallelBondParams stiff_params() {
  ParallelBondParams b;
  b.normal_stiffness = 1e10;  // Pa/m
  b.shear_stiffness = 5e9;
  b.radius_multiplier = 1.0;
  b.normal_strength = 1.005e5;
  b.shear_strength = 1.005e5;
  b.moment_factor = 1.0;
  return b;
}

}  // namespace

TEST(ParallelBond, GeometryFromRadiusMultiplier) {
  World w = pair_world();
  ParallelBondParams bp = stiff_params();
  bp.radius_multiplier = 0.5;
  ParallelBondModel m(bp);
  ASSERT_EQ(m.bond_pairs_within(w), 1u);
  const ParallelBond& b = m.bonds()[0];
  EXPECT_DOUBLE_EQ(b.radius, 0.5 * kR);
  EXPECT_NEAR(b.area, kPi * 0.25 * kR * kR, 1e-20);
  EXPECT_NEAR(b.inertia, kPi * std::pow(0.5 * kR, 4) / 4, 1e-26);
  EXPECT_NEAR(b.polar, 2 * b.inertia, 1e-26);
  EXPECT_NEAR(b.point.z(), kR, 1e-15);
  EXPECT_EQ(m.intact(), 1u);
  EXPECT_EQ(m.bond_pairs_within(w), 0u) << "a pair is bonded once";
}

TEST(ParallelBond, CreationGapSelectsPairs) {
  World w = pair_world(0.05 * kR);
  ParallelBondModel touching(stiff_params());
  EXPECT_EQ(touching.bond_pairs_within(w, 0.0), 0u);
  ParallelBondModel near(stiff_params());
  EXPECT_EQ(near.bond_pairs_within(w, 0.06 * kR), 1u);
  EXPECT_NEAR(near.bonds()[0].point.z(), kR + 0.025 * kR, 1e-15) << "contact point mid-gap";
}

// Pure tension: F_n = k_n A u, B pulled towards A; breaks at the first step with F_n / A >= sigma_c.
TEST(ParallelBond, TensionStiffnessAndExactBreak) {
  World w = pair_world();
  const ParallelBondParams bp = stiff_params();
  ParallelBondModel m(bp);
  m.bond_pairs_within(w);
  const double A = m.bonds()[0].area;
  const double dt = 1e-4, v = 1e-3, du = v * dt;  // 1e-7 m per step
  // sigma after k steps = k_n k du = 1e5 k / 100: reaches 1.005e5 at k = 101 (100.5 rounded up)
  int broke_at = -1;
  std::vector<std::pair<double, double>> fu;  // (opening, force on B along -z)
  for (int k = 1; k <= 200 && broke_at < 0; ++k) {
    drive(w, m, Vec3(0, 0, v), Vec3::Zero(), Vec3::Zero(), dt);
    if (!m.bonds()[0].intact()) {
      broke_at = k;
      EXPECT_EQ(w.particles().f[1].norm(), 0.0) << "a bond breaking carries no force in that step";
      break;
    }
    const double sigma = m.bonds()[0].sigma;
    EXPECT_LT(sigma, bp.normal_strength);
    fu.emplace_back(k * du, -w.particles().f[1].z());
    EXPECT_NEAR(w.particles().f[0].z(), -w.particles().f[1].z(), 1e-12) << "action = reaction";
  }
  EXPECT_EQ(broke_at, 101);
  EXPECT_EQ(m.broken_in_tension(), 1u);
  EXPECT_EQ(m.intact(), 0u);
  // measured slope of the force-displacement curve vs k_n A
  double sxx = 0, sxy = 0, sx = 0, sy = 0;
  for (auto [x, y] : fu) {
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double N = double(fu.size());
  const double slope = (N * sxy - sx * sy) / (N * sxx - sx * sx);
  EXPECT_NEAR(slope, bp.normal_stiffness * A, 1e-9 * bp.normal_stiffness * A);
  // afterwards nothing
  drive(w, m, Vec3(0, 0, v), Vec3::Zero(), Vec3::Zero(), dt);
  EXPECT_EQ(w.particles().f[1].norm(), 0.0);
}

// Bending first (counter-rotation: no shear), then tension: sigma = F/A + |M| R / I reaches
// sigma_c earlier, exactly at the step the closed form gives.
TEST(ParallelBond, BendingMomentAddsToTheNormalStress) {
  World w = pair_world();
  ParallelBondParams bp = stiff_params();
  bp.normal_strength = 1e9;  // not during the bending phase
  ParallelBondModel m(bp);
  m.bond_pairs_within(w);
  const ParallelBond& b = m.bonds()[0];
  const double dt = 1e-4, om = 1e-3;  // rad/s each, 2e-7 rad relative per step
  for (int k = 0; k < 50; ++k) drive(w, m, Vec3::Zero(), Vec3(om, 0, 0), Vec3(-om, 0, 0), dt);
  const double theta = 50 * 2 * om * dt;
  const double M = bp.normal_stiffness * b.inertia * theta;
  EXPECT_NEAR(b.mb.norm(), M, 1e-9 * M);
  EXPECT_NEAR(b.fs.norm(), 0.0, 1e-15) << "counter-rotation of equal spheres shears nothing";
  EXPECT_NEAR(b.sigma, M * b.radius / b.inertia, 1e-6);
  // the moment on B opposes B's rotation relative to A, on A it opposes A's
  EXPECT_LT(w.particles().t[1].x(), 0);
  EXPECT_GT(w.particles().t[0].x(), 0);
  EXPECT_NEAR(w.particles().t[1].x(), -M, 1e-9 * M);
  // now tension with the moment held: breaks when k_n u + M R / I >= sigma_c
  const double sig_m = M * b.radius / b.inertia;
  // choose sigma_c so that the tension share needs 60.5 steps of 1e5/100 Pa each
  const double sig_c = sig_m + 60.5 * 1e3;
  ParallelBondParams bp2 = bp;
  bp2.normal_strength = sig_c;
  // same state, new strength: rebuild the model and re-drive the bending
  World w2 = pair_world();
  ParallelBondModel m2(bp2);
  m2.bond_pairs_within(w2);
  for (int k = 0; k < 50; ++k) drive(w2, m2, Vec3::Zero(), Vec3(om, 0, 0), Vec3(-om, 0, 0), dt);
  ASSERT_TRUE(m2.bonds()[0].intact());
  int broke_at = -1;
  for (int k = 1; k <= 200; ++k) {
    drive(w2, m2, Vec3(0, 0, 1e-3), Vec3::Zero(), Vec3::Zero(), dt);
    if (!m2.bonds()[0].intact()) { broke_at = k; break; }
  }
  EXPECT_EQ(broke_at, 61);
  EXPECT_EQ(m2.broken_in_tension(), 1u);
}

// Twisting: M_t = k_s J theta, opposing the relative rotation; tau = |M_t| R / J.
TEST(ParallelBond, TwistingMomentOpposesRelativeRotation) {
  World w = pair_world();
  ParallelBondParams bp = stiff_params();
  bp.shear_strength = 1e12;
  ParallelBondModel m(bp);
  m.bond_pairs_within(w);
  const double dt = 1e-4, om = 2e-3;
  for (int k = 0; k < 40; ++k) drive(w, m, Vec3::Zero(), Vec3(0, 0, om), Vec3::Zero(), dt);
  const ParallelBond& b = m.bonds()[0];
  const double Mt = bp.shear_stiffness * b.polar * 40 * om * dt;
  EXPECT_NEAR(w.particles().t[1].z(), -Mt, 1e-9 * Mt);
  EXPECT_NEAR(w.particles().t[0].z(), Mt, 1e-9 * Mt);
  EXPECT_NEAR(b.tau, Mt * b.radius / b.polar, 1e-9 * b.tau);
  // an elastic spring: turning back releases it
  for (int k = 0; k < 40; ++k) drive(w, m, Vec3::Zero(), Vec3(0, 0, -om), Vec3::Zero(), dt);
  EXPECT_NEAR(w.particles().t[1].z(), 0.0, 1e-9 * Mt);
}

// Shear: F_s = k_s A u along the motion (restoring on B); breaks when tau = |F_s| / A reaches c.
TEST(ParallelBond, ShearStiffnessAndExactBreak) {
  World w = pair_world();
  ParallelBondParams bp = stiff_params();
  bp.shear_stiffness = 5e10;  // stiff, so the pair turns little before it breaks (1e-3 rad)
  ParallelBondModel m(bp);
  m.bond_pairs_within(w);
  const double A = m.bonds()[0].area;
  const double dt = 1e-4, v = 2e-4, du = v * dt;  // k_s du = 5e10 * 2e-8 = 1e3 Pa per step
  int broke_at = -1;
  for (int k = 1; k <= 300; ++k) {
    drive(w, m, Vec3(0, v, 0), Vec3::Zero(), Vec3::Zero(), dt);
    if (!m.bonds()[0].intact()) { broke_at = k; break; }
    const double fs = bp.shear_stiffness * A * k * du;
    EXPECT_NEAR(m.bonds()[0].fs.norm(), fs, 1e-5 * fs);
    const Vec3 fb = w.particles().f[1];
    EXPECT_NEAR(fb.y(), -fs, 1e-5 * fs) << "restoring on B";
    // the shear force acts at the contact point: torques r x F on both
    EXPECT_NEAR(w.particles().t[0].x(), kR * fb.y(), 1e-5 * std::fabs(kR * fb.y()));
    EXPECT_NEAR(w.particles().t[1].x(), kR * fb.y(), 1e-5 * std::fabs(kR * fb.y()));
  }
  EXPECT_EQ(broke_at, 101) << "tau = 1e3 Pa x steps reaches 1.005e5 Pa at step 101";
  EXPECT_EQ(m.broken_in_shear(), 1u);
  EXPECT_EQ(m.broken_in_tension(), 0u);
}

// Shear strength with a friction angle: tau_c = c - (F_n / A) tan(phi) grows under compression.
TEST(ParallelBond, CompressionRaisesShearStrengthWithFrictionAngle) {
  World w = pair_world();
  ParallelBondParams bp = stiff_params();
  bp.shear_stiffness = 5e10;
  bp.friction_angle_deg = 30;
  ParallelBondModel m(bp);
  m.bond_pairs_within(w);
  const double dt = 1e-4;
  for (int k = 0; k < 25; ++k) drive(w, m, Vec3(0, 0, -1e-3), Vec3::Zero(), Vec3::Zero(), dt);  // 2.5e4 Pa
  const ParallelBond& b = m.bonds()[0];
  EXPECT_NEAR(b.fn / b.area, -2.5e4, 1e-6);
  EXPECT_NEAR(b.tau_limit, 1.005e5 + 2.5e4 * std::tan(kPi / 6), 1e-6);
  int broke_at = -1;
  for (int k = 1; k <= 300; ++k) {
    drive(w, m, Vec3(0, 2e-4, 0), Vec3::Zero(), Vec3::Zero(), dt);
    if (!m.bonds()[0].intact()) { broke_at = k; break; }
  }
  // 1e3 Pa per step against 1.005e5 + 14434 Pa: step 115 (114.93 rounded up); without the
  // friction angle it would be step 101
  EXPECT_EQ(broke_at, 115);
  EXPECT_EQ(m.broken_in_shear(), 1u);
}

TEST(ParallelBond, ParamsYamlAndValidation) {
  ParallelBondParams p;
  p.read_yaml(YAML::Load("{normal_stiffness: 2e9, radius_multiplier: 0.8, normal_strength: .inf}"));
  EXPECT_EQ(p.normal_stiffness, 2e9);
  EXPECT_EQ(p.radius_multiplier, 0.8);
  EXPECT_TRUE(std::isinf(p.normal_strength));
  ParallelBondParams q;
  q.read_yaml(YAML::Load(p.to_yaml()));
  EXPECT_EQ(q.normal_stiffness, p.normal_stiffness);
  EXPECT_TRUE(std::isinf(q.normal_strength));
  EXPECT_THROW(q.read_yaml(YAML::Load("{stiffness: 1}")), std::invalid_argument);
  try {
    q.read_yaml(YAML::Load("{moment_factor: 2}"), "triaxial.bond");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triaxial.bond.moment_factor"), std::string::npos) << e.what();
  }
  // the bond slot of the registry knows the model
  ContactModelSpec spec;
  spec.bond = "parallel_bond";
  EXPECT_EQ(ContactModel(spec).bond, BondModel::ParallelBond);
}

// Inside a World: two bonded spheres, set apart by a small gap (no contact), pulled apart and let
// go: the normal spring oscillates with the period 2 pi sqrt(m* / (k_n A)), m* = m / 2.
TEST(ParallelBond, WorldIntegratesTheBondHook) {
  World w = pair_world(0.2 * kR);
  ParallelBondParams bp;
  bp.normal_stiffness = 2e10;
  bp.shear_stiffness = 1e10;
  bp.normal_strength = bp.shear_strength = std::numeric_limits<double>::infinity();
  auto bonds = std::make_shared<ParallelBondModel>(bp);
  ASSERT_EQ(bonds->bond_pairs_within(w, 0.25 * kR), 1u);
  w.add_force_hook(bonds);
  w.particles().v[1] = Vec3(0, 0, 1e-3);  // B moves away, A still
  const double m = w.particles().mass[0], mstar = 0.5 * m;
  const double k = bp.normal_stiffness * bonds->bonds()[0].area;
  const double period = 2 * kPi * std::sqrt(mstar / k);
  w.settings().time_step = std::min(period / 200, 0.2 * bonds->critical_time_step(w.particles()));
  w.initialise();
  double last_sign = 0, first_cross = -1, last_cross = -1;
  int crossings = 0;
  const int steps = int(3.2 * period / w.dt());
  double amp = 0;
  for (int s = 0; s < steps; ++s) {
    w.step();
    const double vrel = w.particles().v[1].z() - w.particles().v[0].z();
    amp = std::max(amp, std::fabs(w.particles().x[1].z() - w.particles().x[0].z() - 2.2 * kR));
    const double sg = vrel > 0 ? 1 : -1;
    if (last_sign != 0 && sg != last_sign) {
      ++crossings;
      if (first_cross < 0) first_cross = w.time();
      last_cross = w.time();
    }
    last_sign = sg;
  }
  ASSERT_GE(crossings, 5);
  const double measured = 2 * (last_cross - first_cross) / (crossings - 1);
  EXPECT_NEAR(measured, period, 0.01 * period);
  // momentum is conserved (the bond acts in pairs), amplitude = v0 / omega
  const Vec3 pm = w.particles().mass[0] * w.particles().v[0] + w.particles().mass[1] * w.particles().v[1];
  EXPECT_NEAR(pm.z(), m * 1e-3, 1e-9 * m * 1e-3);
  EXPECT_NEAR(amp, 1e-3 / std::sqrt(k / mstar), 0.02 * 1e-3 / std::sqrt(k / mstar));
  EXPECT_EQ(bonds->intact(), 1u);
}

// A bonded cluster in a World that re-sorts its particles: the bonds follow ids, so a run with
// spatial sorting matches one without, particle by particle (by id).
TEST(ParallelBond, SurvivesSpatialResorting) {
  auto run = [](bool sort, std::uint64_t& reorders, std::uint64_t& rebuilds) {
    World w;
    w.settings().gravity = Vec3::Zero();
    w.settings().spatial_sort = sort;
    w.settings().spatial_sort_min = 2;
    w.settings().skin = 0.2 * kR;
    Material mat;
    mat.density = 2600;
    mat.youngs_modulus = 1e7;
    w.materials().add(mat);
    Interaction x;
    x.friction = 0.3;
    x.restitution = 0.5;
    w.materials().set_default_interaction(x);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    // a 4 x 4 x 4 cubic lattice (spacing 2 r: touching), inserted in a scrambled order
    std::vector<Vec3> xs;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) xs.emplace_back(2 * kR * i, 2 * kR * j, 2 * kR * k);
    std::shuffle(xs.begin(), xs.end(), rng);
    for (const auto& p : xs) w.add_sphere(p, kR, 0, Vec3(0.05 + 0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)));
    ParallelBondParams bp;
    bp.normal_stiffness = 1e10;
    bp.shear_stiffness = 5e9;
    bp.normal_strength = 2e5;
    bp.shear_strength = 2e5;
    auto bonds = std::make_shared<ParallelBondModel>(bp);
    bonds->bond_pairs_within(w, 1e-9);
    EXPECT_EQ(bonds->size(), 144u) << "3 x 4 x 4 x 3 lattice links";
    w.add_force_hook(bonds);
    w.settings().time_step = 0.2 * bonds->critical_time_step(w.particles());
    w.initialise();
    for (int s = 0; s < 3000; ++s) w.step();
    reorders = w.reorders();
    rebuilds = bonds->index_rebuilds();
    std::map<std::uint64_t, Vec3> by_id;
    for (std::size_t i = 0; i < w.particles().size(); ++i) by_id[w.particles().id[i]] = w.particles().x[i];
    return std::make_pair(by_id, bonds->intact());
  };
  std::uint64_t r1 = 0, r2 = 0, b1 = 0, b2 = 0;
  const auto sorted = run(true, r1, b1);
  const auto plain = run(false, r2, b2);
  EXPECT_GT(r1, 0u) << "the run must have re-sorted its particles";
  EXPECT_EQ(r2, 0u);
  EXPECT_GT(b1, 1u) << "the id map was rebuilt after a reorder";
  EXPECT_EQ(sorted.second, plain.second);
  double worst = 0;
  for (const auto& [id, x] : sorted.first) worst = std::max(worst, (x - plain.first.at(id)).norm());
  EXPECT_LT(worst, 1e-6 * kR) << "bonded dynamics independent of the storage order";
}
