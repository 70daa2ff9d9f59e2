#pragma once
// A small soil bin for the terramechanics protocol tests, poured directly: grains of the
// calibrated FJS-1 material (config/materials/fjs1_calibrated.yaml, its contact model and
// interactions) placed at random without overlap in a box above the floor, settled under
// gravity (a loose random packing, as a rained-in bed), levelled at the target depth and settled again. Much cheaper than a pluviated
// terrain Bed (seconds instead of minutes on a shared 2-core machine), the same physics. reset()
// restores the settled grains (positions, velocities, wall history) and re-initialises the world
// (pair friction springs restart from zero: the grains are at rest, so this changes little).
#include <cmath>
#include <string>
#include <vector>

#include "geometry/wall.hpp"
#include "protocols/plate_sinkage.hpp"
#include "terrain/calibrated_material.hpp"
#include "world/insertion.hpp"
#include "world/size_distribution.hpp"
#include "world/world.hpp"

namespace regolith::test {

struct PouredBin {
  World world;
  double length, width, depth, d_min, d_max;
  Particles settled;
  std::vector<std::vector<World::WallContactState>> settled_history;
  std::size_t own_walls = 0;
  double porosity = 0;

  // Throws on a failed preparation. gravity: m/s^2 (magnitude, along -z).
  PouredBin(double length_m, double width_m, double depth_m, double dmin, double dmax, double gravity,
            std::uint64_t seed = 1, double settle_time = 0.1)
      : length(length_m), width(width_m), depth(depth_m), d_min(dmin), d_max(dmax) {
    const CalibratedMaterial cm = read_calibrated_material(std::string(REGOLITH_SOURCE_DIR) +
                                                           "/config/materials/fjs1_calibrated.yaml");
    WorldSettings ws;
    ws.gravity = Vec3(0, 0, -gravity);
    ws.threads = 1;
    world = World(ws);
    world.materials().add(cm.material);
    world.materials().add(cm.wall_material);
    world.materials().set_default_interaction(cm.particle_particle);
    world.materials().set_interaction(0, 0, cm.particle_particle);
    world.materials().set_interaction(0, 1, cm.particle_wall);
    world.materials().set_interaction(1, 1, cm.particle_wall);
    world.set_contact_model(cm.contact);
    auto wall = [&](const Vec3& p, const Vec3& n) { world.emplace_wall<PlaneWall>(p, n).material = 1; };
    wall(Vec3(0, 0, 0), Vec3::UnitZ());
    wall(Vec3(0, 0, 0), Vec3::UnitX());
    wall(Vec3(length, 0, 0), -Vec3::UnitX());
    wall(Vec3(0, -width / 2, 0), Vec3::UnitY());
    wall(Vec3(0, width / 2, 0), -Vec3::UnitY());
    own_walls = world.walls().size();
    // A loose random gas (random sequential addition at a solid fraction of 0.3 over twice the
    // depth) that settles into a loose packing, as a rained-in bed does; a denser (lattice) fill
    // would collapse into a dense one.
    const double fill_top = depth * 2.1;
    const SizeDistribution sd = SizeDistribution::uniform(d_min, d_max);
    InsertionOptions io;
    io.volume_fraction = 0.3;
    io.method = InsertionOptions::Method::Random;
    io.seed = seed;
    const InsertionResult ins = fill_region(Region::box(Vec3(0, -width / 2, 0), Vec3(length, width / 2, fill_top)), sd, io);
    add_to_world(world, ins, 0);
    world.initialise();
    const auto settle = [&](double t) {
      const double t_end = world.time() + t;
      while (world.time() < t_end) world.step();
    };
    settle(settle_time);
    world.remove_particles_if_not([&](std::size_t i) { return world.particles().x[i].z() <= depth; });
    world.initialise();
    settle(0.4 * settle_time);
    double vs = 0;
    for (double r : world.particles().radius) vs += 4.0 / 3.0 * kPi * r * r * r;
    double top = 0;
    const double surf = surface_height_over(world.particles(), 0, length, -width / 2, width / 2, 0, 0.5 * d50(), &top);
    porosity = 1 - vs / (length * width * surf);
    settled = world.particles();
    settled_history = world.wall_history();
  }

  double d50() const { return 0.5 * (d_min + d_max); }

  void reset() {
    remove_walls_from(world, own_walls);
    world.particles() = settled;
    world.wall_history() = settled_history;
    world.initialise();
  }

  SoilBin bin() {
    SoilBin b;
    b.world = &world;
    b.x_min = 0;
    b.x_max = length;
    b.y_min = -width / 2;
    b.y_max = width / 2;
    b.grain_material = 0;
    b.wall_material = 1;
    b.d50 = d50();
    b.d_max = d_max;
    b.reset = [this] { reset(); };
    b.description = "poured test bin";
    return b;
  }
};

}  // namespace regolith::test
