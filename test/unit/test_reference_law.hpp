#pragma once
// The reference problem's contact law (bench/README.md, shared/bench: Hertz-Mindlin with
// restitution 0.3, friction 0.5, EPSD2 rolling friction 0.3) and its floor, set on a world of
// one default material: the set-up the tests of the engine's fast paths share.
#include "geometry/wall.hpp"
#include "world/world.hpp"

namespace regolith::test {

inline void use_reference_law_on_floor(World& w) {
  Material m;
  w.materials().add(m);
  Interaction x;
  x.restitution = 0.3;
  x.friction = 0.5;
  x.rolling_friction = 0.3;
  w.materials().set_default_interaction(x);
  ContactModelSpec spec;
  spec.rolling = "epsd2";
  w.set_contact_model(spec);
  w.emplace_wall<PlaneWall>(Vec3(0, 0, 0), Vec3(0, 0, 1));
}

}  // namespace regolith::test
