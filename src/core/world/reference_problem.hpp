#pragma once
// The reference problem's contact law (shared/bench's LIGGGHTS input, bench/README.md): one grain
// material (2900 kg/m^3, 45 MPa, Poisson 0.3), Hertz-Mindlin with restitution 0.3 and friction 0.5,
// EPSD2 rolling friction 0.3, particle-particle and particle-floor alike, and the floor, a plane
// at z = 0 named "floor". regolith_bench runs the problem on it; the tests of the engine's fast
// paths use the same set-up.
#include "geometry/wall.hpp"
#include "world/world.hpp"

namespace regolith {

inline void use_reference_law_on_floor(World& w) {
  Material m;
  m.density = 2900;
  m.youngs_modulus = 45e6;
  m.poisson_ratio = 0.3;
  w.materials().add(m);
  Interaction x;
  x.restitution = 0.3;
  x.friction = 0.5;
  x.rolling_friction = 0.3;
  w.materials().set_default_interaction(x);
  ContactModelSpec spec;
  spec.normal = "hertz";
  spec.damping = "restitution";
  spec.tangential = "mindlin_history";
  spec.rolling = "epsd2";
  w.set_contact_model(spec);
  w.emplace_wall<PlaneWall>(Vec3(0, 0, 0), Vec3(0, 0, 1)).name = "floor";
}

}  // namespace regolith
