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

  // Body by body, for the World's fused pass, which integrates a body where its sweep reaches
  // the body's member rows. A body dynamics that offers it returns true from members_contiguous
  // when the members of every body occupy consecutive particle rows in member order (the World
  // then keeps them so when it sorts); first_half_body / second_half_body are then the per-body
  // pieces of first_half / second_half (the same arithmetic: the same bits either way); row: the
  // row of the body's first member (the others follow it).
  virtual bool members_contiguous(const Particles& p) { (void)p; return false; }
  virtual void first_half_body(Particles& p, std::size_t b, std::size_t row, double dt) {
    (void)p, (void)b, (void)row, (void)dt;
  }
  virtual void second_half_body(Particles& p, std::size_t b, std::size_t row, double dt, const Vec3& gravity) {
    (void)p, (void)b, (void)row, (void)dt, (void)gravity;
  }
  // A hint that body b comes next: its state can be fetched into the cache ahead of use (the
  // fused pass meets the bodies in the order of their rows, not of their indices).
  virtual void prefetch_body(std::size_t b) const { (void)b; }
  // An upper bound on how far any member of body b moves in the next first_half (from the
  // state after second_half), so that the World can predict its neighbour-list rebuilds.
  virtual double travel_bound(std::size_t b, double dt) const {
    (void)b, (void)dt;
    return std::numeric_limits<double>::infinity();
  }
};

}  // namespace regolith
