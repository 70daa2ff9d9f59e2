// Energy: with damping and friction off, a gas of spheres in a closed box keeps its kinetic
// energy (measured when nothing touches), and an elastic bounce returns to its drop height.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "world/world.hpp"

using namespace regolith;

namespace {
World elastic_world(const std::string& normal) {
  World w;
  Material m;
  w.materials().add(m);
  Interaction x;
  x.restitution = 1.0;
  x.friction = 0.0;
  w.materials().set_default_interaction(x);
  ContactModelSpec spec;
  spec.normal = normal;
  spec.damping = "none";
  spec.tangential = "none";
  w.set_contact_model(spec);
  return w;
}

bool anything_touches(World& w, double L) {
  const auto& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    for (int a = 0; a < 3; ++a)
      if (p.x[i][a] < r || p.x[i][a] > L - r) return true;
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if ((p.x[i] - p.x[j]).norm() < r + p.radius[j]) return true;
  }
  return false;
}
}  // namespace

class GasEnergy : public ::testing::TestWithParam<std::string> {};

TEST_P(GasEnergy, KineticEnergyConservedBetweenCollisions) {
  World w = elastic_world(GetParam());
  w.settings().gravity = Vec3::Zero();
  const double L = 0.02, r = 0.75e-3;
  for (int a = 0; a < 3; ++a) {
    w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::Unit(a));
    w.emplace_wall<PlaneWall>(Vec3::Constant(L), -Vec3::Unit(a));
  }
  std::mt19937_64 rng(7);
  auto u = [&rng] { return (rng() >> 11) * (1.0 / 9007199254740992.0); };
  for (int ix = 0; ix < 5; ++ix)
    for (int iy = 0; iy < 5; ++iy)
      for (int iz = 0; iz < 5; ++iz)
        w.add_sphere(Vec3(2e-3 + ix * 4e-3, 2e-3 + iy * 4e-3, 2e-3 + iz * 4e-3), r, 0,
                     Vec3(u() - 0.5, u() - 0.5, u() - 0.5));
  // Half the default step: each impact then spans ~25 steps and the entry/exit error per impact
  // (a random walk over hundreds of impacts) stays well below the bound.
  w.settings().time_step_safety = 0.1;
  w.initialise();
  const double e0 = w.kinetic_energy();
  int collisions_seen = 0, samples = 0;
  double worst = 0;
  for (int k = 0; k < 40000; ++k) {
    w.step();
    if (w.touching_pairs() > 0) ++collisions_seen;
    if (k % 500 == 0 && !anything_touches(w, L)) {
      worst = std::max(worst, std::fabs(w.kinetic_energy() / e0 - 1));
      ++samples;
    }
  }
  EXPECT_GT(collisions_seen, 100);
  EXPECT_GT(samples, 10);
  EXPECT_LT(worst, 1e-3) << "relative kinetic-energy drift";
}

INSTANTIATE_TEST_SUITE_P(Normal, GasEnergy, ::testing::Values("hertz", "linear_dashpot"));

TEST(Bounce, ElasticSphereReturnsToItsDropHeight) {
  World w = elastic_world("hertz");
  w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
  const double r = 0.75e-3, h0 = 5e-3;
  w.add_sphere(Vec3(0, 0, h0), r, 0);
  w.initialise();
  const double m = w.particles().mass[0], g = 9.81;
  const double e0 = m * g * h0;
  double peak = 0, last_vz = 0;
  int bounces = 0;
  for (int k = 0; k < 400000 && bounces < 5; ++k) {
    w.step();
    const double vz = w.particles().v[0].z(), z = w.particles().x[0].z();
    peak = std::max(peak, z);
    if (last_vz > 0 && vz <= 0) {  // at an apex
      ++bounces;
      const double e = m * g * z + 0.5 * m * w.particles().v[0].squaredNorm();
      // At the default step (0.2 Rayleigh times, ~10 steps per impact) entering and leaving the
      // contact mid-step moves the energy by about 1e-3 per impact, either way (no trend).
      EXPECT_NEAR(e / e0, 1.0, 2e-3) << "apex " << bounces;
    }
    last_vz = vz;
  }
  EXPECT_EQ(bounces, 5);
}

TEST(Stability, TooLargeTimeStepIsRefusedWithTheBound) {
  World w = elastic_world("hertz");
  w.add_sphere(Vec3::Zero(), 1e-3, 0);
  w.settings().time_step = 1e-3;
  try {
    w.initialise();
    FAIL() << "accepted a time step far above the stability bound";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("time_step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("stability bound"), std::string::npos) << msg;
  }
}

TEST(Stability, BlowUpStopsWithTheReason) {
  World w = elastic_world("hertz");
  w.settings().gravity = Vec3::Zero();
  w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
  // A sphere launched at 200 m/s at a wall crosses more than half its radius per step.
  w.add_sphere(Vec3(0, 0, 0.01), 1e-3, 0, Vec3(0, 0, -400));
  w.initialise();
  try {
    w.run(100000);
    FAIL() << "ran on";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("radius in one step"), std::string::npos) << e.what();
  }
}
