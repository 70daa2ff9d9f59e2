#pragma once
// Hook for particles that move as rigid groups (multi-sphere clumps). The world integrates free
// spheres itself and hands members (Particles::body >= 0) to this interface.
#include <cstdint>
#include <limits>
#include <vector>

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

  // The World reordered its particles (spatial sorting): new row k holds the particle that was
  // at row order[k].
  virtual void reordered(const std::vector<std::uint32_t>& order) { (void)order; }

  // Rows at a time, for the World's fused pass, which integrates bodies where its sweep reaches
  // their member rows. A body dynamics that offers it returns true from members_contiguous when
  // the members of every body occupy consecutive particle rows in member order (the World then
  // keeps them so when it sorts); first_half_rows / second_half_rows are then first_half /
  // second_half for the bodies whose first (second: last) member row lies in [lo, hi), with the
  // same arithmetic per body: the same bits either way.
  virtual bool members_contiguous(const Particles& p) { (void)p; return false; }
  virtual void first_half_rows(Particles& p, long lo, long hi, double dt) { (void)p, (void)lo, (void)hi, (void)dt; }
  virtual void second_half_rows(Particles& p, long lo, long hi, double dt, const Vec3& gravity) {
    (void)p, (void)lo, (void)hi, (void)dt, (void)gravity;
  }
  // An upper bound on how far any member of body b moves in the next first_half (from the
  // state after second_half), so that the World can predict its neighbour-list rebuilds.
  virtual double travel_bound(std::size_t b, double dt) const {
    (void)b, (void)dt;
    return std::numeric_limits<double>::infinity();
  }
};

}  // namespace regolith
