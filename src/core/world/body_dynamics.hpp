#pragma once
// Hook for particles that move as rigid groups (multi-sphere clumps). The world integrates free
// spheres itself and hands members (Particles::body >= 0) to this interface.
#include "base/particles.hpp"

namespace regolith {

class BodyDynamics {
 public:
  virtual ~BodyDynamics() = default;
  // Velocity-Verlet first half: kick with the last loads, drift, then place the member spheres
  // (x, v, w) from the body state.
  virtual void first_half(Particles& p, double dt) = 0;
  // Gathers the members' contact forces and torques (gravity added here), second kick, and
  // sets the members' v and w.
  virtual void second_half(Particles& p, double dt, const Vec3& gravity) = 0;
  virtual double kinetic_energy() const = 0;
  virtual std::size_t bodies() const = 0;
};

}  // namespace regolith
