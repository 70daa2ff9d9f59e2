#pragma once
// Filling a region with non-overlapping spheres drawn from a size distribution.
//
// Random sequential addition on a cell grid (largest spheres first, since small ones still find
// room late); for dense fills, or when random addition jams, a jittered FCC lattice whose spacing
// is set by the largest sphere, each sphere shaken inside its own site so that no overlap is
// possible. Output is sorted by cell, z-major, because the engine's force loop runs in particle
// order and its cache behaviour depends on neighbours being near in memory.
// Everything is seeded: one seed gives the same spheres on every platform.
//
// YAML (insertion.region / insertion options, lengths in m):
//   region: {shape: box, min: [x,y,z], max: [x,y,z]}
//           {shape: cylinder, base: [x,y,z], radius, height}            (vertical axis, +z)
//           {shape: frustum, base: [x,y,z], r_bottom, r_top, height}    (cone when r_bottom = 0)
//           {shape: funnel, base, r_bottom, r_top, cone_height, cylinder_height}
//               (a frustum with a cylinder of radius r_top on top, as a hopper)
//   count: N | volume_fraction: phi (solid volume / region volume, <= 0.74)
//   seed: 1, method: auto | random | lattice, gap: 0 (m), attempts: 1000,
//   lattice_spacing: 1.05 (x the largest diameter), bottom_up: false
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "base/particles.hpp"
#include "world/size_distribution.hpp"

namespace YAML {
class Node;
}

namespace regolith {

class World;
struct ClumpTemplate;

struct Region {
  enum class Shape { Box, Funnel };  // cylinder and frustum are funnels with one part empty
  Shape shape = Shape::Box;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // box corners
  Vec3 base = Vec3::Zero();                   // funnel: centre of the bottom face
  double r_bottom = 0, r_top = 0, cone_height = 0, cylinder_height = 0;

  static Region box(const Vec3& lo, const Vec3& hi);
  static Region cylinder(const Vec3& base, double radius, double height);
  static Region frustum(const Vec3& base, double r_bottom, double r_top, double height);
  static Region funnel(const Vec3& base, double r_bottom, double r_top, double cone_height,
                       double cylinder_height);
  static Region from_yaml(const YAML::Node& n, const std::string& where = "region");

  void validate(const std::string& where = "region") const;
  // Distance from c to the boundary, positive inside: a sphere (c, r) fits when it is >= r.
  double clearance(const Vec3& c) const;
  bool contains(const Vec3& c, double r) const { return clearance(c) >= r; }
  double volume() const;
  void bounds(Vec3& lo, Vec3& hi) const;
};

struct InsertionOptions {
  enum class Method { Auto, Random, Lattice };
  std::size_t count = 0;          // spheres to place; 0: fill to volume_fraction
  double volume_fraction = 0;     // solid volume / region volume, used when count == 0
  std::uint64_t seed = 1;
  Method method = Method::Auto;
  double gap = 0;                 // smallest surface gap between spheres and to the boundary (m)
  int attempts = 1000;            // random positions tried per sphere
  int give_up_after = 50;         // random addition stops after this many spheres failed in a row
  double auto_lattice_fraction = 0.30;  // Auto goes straight to the lattice above this fraction
  double lattice_spacing = 1.05;  // FCC neighbour distance / (largest diameter + gap), >= 1
  bool bottom_up = false;         // lattice: fill the lowest sites first (else random sites)
  const Particles* avoid = nullptr;  // existing spheres the new ones must not overlap

  static InsertionOptions from_yaml(const YAML::Node& n, const std::string& where = "insertion");
  void validate(const std::string& where = "insertion") const;
};

struct InsertionResult {
  std::vector<Vec3> x;            // spatially sorted (cell of one largest diameter, z-major)
  std::vector<double> radius;
  std::size_t requested = 0;      // spheres drawn for the request
  double volume_fraction = 0;     // placed solid volume / region volume
  std::string method;             // "random" or "lattice"
  std::string shortfall;          // why fewer than requested were placed; empty when complete
  std::size_t placed() const { return x.size(); }
  bool complete() const { return shortfall.empty(); }
};

// Throws std::invalid_argument naming the option at fault (e.g. a distribution whose largest
// sphere does not fit the region).
InsertionResult fill_region(const Region& region, const SizeDistribution& psd, const InsertionOptions& opt);

// Sorts spheres by cell (edge `cell`, z-major, then x, y, z): the order fill_region writes.
void sort_spatially(std::vector<Vec3>& x, std::vector<double>& radius, double cell);

// Adds the spheres to the world (one material, one initial velocity); returns the index of the
// first, the others follow in order.
std::size_t add_to_world(World& world, const InsertionResult& spheres, int material,
                         const Vec3& velocity = Vec3::Zero());

// A rotation drawn uniformly (Shoemake: three uniform numbers from rng to a unit quaternion).
Quat random_rotation(std::mt19937_64& rng);

// Clumps instead of spheres: the inserted spheres are taken as bounding spheres, and each gets
// the template scaled to that bounding radius (one ClumpSet template per distinct radius), in a
// uniformly random orientation (seeded). The world's ClumpSet is installed if needed. Returns
// the index of the first new clump. (Draw the distribution in bounding diameters: for a
// distribution of equivalent diameters scale it by 2 bounding_radius / equivalent_diameter.)
std::size_t add_clumps_to_world(World& world, const ClumpTemplate& shape, const InsertionResult& spheres,
                                int material, std::uint64_t seed, const Vec3& velocity = Vec3::Zero());

}  // namespace regolith
