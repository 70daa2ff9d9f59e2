#pragma once
// Extra forces evaluated by the World every step, beside the contact model: parallel bonds
// (world/parallel_bond.hpp), membranes, pressure boundaries, external loads.
//
// World::step() is velocity Verlet: first half kick and drift, pair and wall forces, then the
// hooks (in the order they were added), then the second half kick. When a hook runs, positions
// are x(t+dt) and Particles::v / ::w hold the half-step velocities v(t+dt/2), so v dt is exactly
// the displacement of the step (what incremental force laws such as PFC's parallel bond need).
// A hook adds to Particles::f and ::t (which already hold gravity, pair and wall forces) and must
// not move particles. Indices may change between steps (spatial sorting: World::reorders(); removal
// of particles): a hook that keeps per-particle state keys it by Particles::id.
//
// World::initialise() calls every hook once with dt = 0 after the first forces: re-apply the
// current state without advancing it.
#include <string>

namespace regolith {

class World;

class ForceHook {
 public:
  virtual ~ForceHook() = default;
  virtual void add_forces(World& world, double dt) = 0;
  virtual std::string name() const { return "force_hook"; }
};

}  // namespace regolith
