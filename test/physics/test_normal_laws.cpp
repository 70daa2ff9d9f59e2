// Normal contact laws against analytic results: restitution recovered over a range of targets,
// Hertz contact duration, hysteretic restitution, energy conservation without damping.
#include <gtest/gtest.h>

#include <cmath>

#include "world/world.hpp"

using namespace regolith;

namespace {
struct Collision {
  double restitution;  // measured: separation / approach speed
  double duration;     // s, time with overlap > 0
};

// Two equal spheres meet head on at relative speed 2 v0 without gravity or friction.
Collision collide(const std::string& normal, const std::string& damping, double e, double v0,
                  double dt_fraction = 0.02) {
  World w;
  w.settings().gravity = Vec3::Zero();
  Material m;
  m.youngs_modulus = 45e6;
  m.poisson_ratio = 0.3;
  m.density = 2900;
  w.materials().add(m);
  Interaction x;
  x.restitution = e;
  x.friction = 0;
  w.materials().set_default_interaction(x);
  ContactModelSpec spec;
  spec.normal = normal;
  spec.damping = damping;
  spec.tangential = "none";
  w.set_contact_model(spec);
  const double r = 0.75e-3;
  w.add_sphere(Vec3(-r - 1e-6, 0, 0), r, 0, Vec3(v0, 0, 0));
  w.add_sphere(Vec3(r + 1e-6, 0, 0), r, 0, Vec3(-v0, 0, 0));
  w.initialise();
  // resolve the contact finely: the test is of the law, not of the default step
  w.settings().time_step = dt_fraction * w.critical_time_step();
  w.initialise();
  double in_contact = 0;
  bool touched = false;
  for (int k = 0; k < 2000000; ++k) {
    w.step();
    const double gap = (w.particles().x[1] - w.particles().x[0]).norm() - 2 * r;
    if (gap < 0) { touched = true; in_contact += w.dt(); }
    else if (touched) break;
  }
  const double vrel = w.particles().v[1].x() - w.particles().v[0].x();
  return {vrel / (2 * v0), in_contact};
}
}  // namespace

TEST(NormalLaws, LinearDashpotRecoversRestitution) {
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const Collision c = collide("linear_dashpot", "restitution", e, 0.5, 0.002);
    EXPECT_NEAR(c.restitution, e, 0.01 * e) << "target " << e;
  }
}

TEST(NormalLaws, HertzDashpotRecoversRestitutionAtAnySpeed) {
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    for (double v : {0.05, 1.0}) {
      const Collision c = collide("hertz", "restitution", e, v, 0.004);
      EXPECT_NEAR(c.restitution, e, 0.01 * e) << "target " << e << " speed " << v;
    }
  }
}

TEST(NormalLaws, HystereticRestitutionFollowsWaltonBraun) {
  // Unloading at K_u = K/e^2 from s_m meets the floor lambda K s at s* = s_m (1-e^2)/(1-lambda e^2);
  // the energy returned is the area under the unloading line plus the floor triangle, so
  // e_eff^2 = e^2 (1 - (s*/s_m)^2 (1 - lambda/e^2)...) computed below from the areas.
  const double lambda = 0.001;
  for (double e : {0.2, 0.5, 0.8}) {
    const double K = 1, Ku = K / (e * e), sm = 1;
    const double ss = sm * (Ku - K) / (Ku - lambda * K);
    const double Fm = K * sm, Fs = lambda * K * ss;
    const double returned = 0.5 * (Fm + Fs) * (sm - ss) + 0.5 * Fs * ss;
    const double expected = std::sqrt(returned / (0.5 * K * sm * sm));
    const Collision c = collide("hysteretic_linear", "restitution", e, 0.5, 0.002);
    EXPECT_NEAR(c.restitution, expected, 0.005 * expected) << "target " << e;
    EXPECT_NEAR(c.restitution, e, 0.02 * e) << "target " << e;
  }
}

TEST(NormalLaws, HertzContactDurationMatchesTheory) {
  // Elastic Hertz impact: t = 2.8683 (m*^2 / (R* E*^2 v))^(1/5), v the relative approach speed.
  const double v0 = 0.5, r = 0.75e-3, rho = 2900, E = 45e6, nu = 0.3;
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  const double mstar = m / 2, Rstar = r / 2, Estar = E / (2 * (1 - nu * nu));
  const double expected = 2.8683 * std::pow(mstar * mstar / (Rstar * Estar * Estar * 2 * v0), 0.2);
  const Collision c = collide("hertz", "none", 1.0, v0, 0.01);
  EXPECT_NEAR(c.duration, expected, 0.02 * expected);
  EXPECT_NEAR(c.restitution, 1.0, 1e-3);  // energy conserved without damping
}

TEST(NormalLaws, LinearContactDurationIsHalfPeriod) {
  const double r = 0.75e-3, rho = 2900, E = 45e6;
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r, mstar = m / 2;
  const double k = E * 2 * r / 2;  // two E d springs in series
  const double expected = kPi * std::sqrt(mstar / k);
  const Collision c = collide("linear_dashpot", "none", 1.0, 0.5, 0.01);
  EXPECT_NEAR(c.duration, expected, 0.02 * expected);
  EXPECT_NEAR(c.restitution, 1.0, 1e-3);
}

TEST(NormalLaws, ImpossibleCombinationIsRefused) {
  ContactModelSpec spec;
  spec.normal = "linear_dashpot";
  spec.tangential = "mindlin_deresiewicz";
  try {
    ContactModel m(spec);
    FAIL() << "accepted Mindlin-Deresiewicz with a linear normal law";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact.tangential"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hertz"), std::string::npos) << e.what();
  }
  spec.tangential = "no_such_model";
  EXPECT_THROW(ContactModel{spec}, std::invalid_argument);
}
