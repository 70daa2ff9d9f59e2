#pragma once
// Internals of Bed shared by its translation units (bed.cpp: set-up and preparation; bed_io.cpp:
// save, load, reset). Not for use outside src/core/terrain.
#include <memory>
#include <string>

#include "terrain/bed.hpp"
#include "world/clumps.hpp"
#include "world/world.hpp"

namespace regolith {

struct Bed::Impl {
  BedDescription desc;
  CalibratedMaterial material;
  std::string material_kind = "absolute", material_ref;  // as a bed file records it
  std::unique_ptr<World> world;
  int grain_mat = 0, wall_mat = 1;
  std::size_t bed_walls = 0;
  // d50: the grains' (equivalent) diameter; dmin: of the smallest sphere (the time step's);
  // dmax: of the largest grain, for clumps the diameter of the sphere that holds any of them
  double d50 = 0, dmin = 0, dmax = 0;
  // Clump grains (BedDescription::shape): the shape classes scaled to the equivalent diameter
  // d50, with their fractions by number; empty for spheres.
  std::string shape = "sphere";     // the shape file (resolved), or "sphere"
  ClumpMix clump_mix;
  bool clumps() const { return !clump_mix.templates.empty(); }
  BedStats prepared;            // the preparation's stats (times, inserted, warnings)
  HeightMap initial_map;
  std::string reset_checkpoint;  // bytes of the checkpoint reset() returns to
};

namespace bed_detail {

// Materials, contact model, settings and the bin's walls (floor, four sides, the compaction plate
// when compaction is on) of a bed; no particles. The time step is fixed by the smallest grain the
// size distribution can draw, so inserting layers never changes it.
void build_world(Bed::Impl& b);
// Validates b.desc, reads its material into b.material, fills d50 / dmin / dmax and refuses what
// does not fit (scale outside the tolerance unless forced, a bin smaller than 4 grains): each a
// std::invalid_argument "<description file>: <key>: <reason>".
void check_against_material(Bed::Impl& b);
// The stats of the grains now (geometry only), with the preparation's times and warnings.
BedStats measure(const Bed::Impl& b);
// Height map over the bin at this resolution (<= 0: the description's, else d50).
HeightMap bin_height_map(const Bed::Impl& b, double resolution);
// The world's checkpoint as bytes (through a temporary file) and back.
std::string checkpoint_bytes(const World& w);
void restore_from_bytes(World& w, const std::string& bytes);
// Package-relative reference of a file inside the regolith package ("package", relative path),
// else ("absolute", absolute path).
void reference_of(const std::string& path, std::string& kind, std::string& ref);

}  // namespace bed_detail
}  // namespace regolith
