#pragma once
// A soil bin of DEM grains: the ground a wheel or a plate is driven into. Built from a calibrated
// material file and a bed description, prepared as a soil bin is (pluviation, settling, optional
// plate compaction, levelling), saved and loaded exactly.
//
// Frame "bed" (REP 105 style, z up): the bin's floor is z = 0, its length runs along +x from
// x = 0 to length, its width along y from -width/2 to +width/2. Surface heights are z values.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/types.hpp"
#include "terrain/bed_description.hpp"
#include "terrain/calibrated_material.hpp"

namespace regolith {

class World;
struct Particles;

// Heights of the grain surface on a regular x-y grid over the bin (cell centres at
// origin + (i + 0.5, j + 0.5) * resolution); NaN where a cell holds no grain.
struct HeightMap {
  double resolution = 0;       // m per cell
  double x0 = 0, y0 = 0;       // lower corner of cell (0, 0), m
  int nx = 0, ny = 0;
  std::vector<float> z;        // nx * ny, row-major in x (index = j * nx + i), m
  float at(int i, int j) const { return z[static_cast<std::size_t>(j) * nx + i]; }
  // Height under the point (x, y), bilinear between cell centres; NaN outside the map.
  // Cells with no grain over their centre are left out of the weights; NaN when all four are.
  double height(double x, double y) const;
};

// The grain surface seen from above, as a profilometer sees it: each cell holds the highest point
// of any sphere over its centre, z + sqrt(r^2 - dx^2 - dy^2); NaN where no sphere covers the
// centre (an empty column: the floor shows there).
HeightMap surface_height_map(const Particles& p, double x0, double y0, int nx, int ny, double resolution);

struct BedStats {
  std::size_t particles = 0;      // spheres (a clump's members each count)
  double porosity = 0;            // 1 - grain volume / bin volume below the mean surface
  double bulk_density = 0;        // kg/m^3, same volume
  double surface_mean = 0;        // m, mean of the height map
  double surface_std = 0;         // m
  double preparation_seconds = 0; // wall-clock time of the preparation
  double simulated_seconds = 0;   // simulated time the preparation took
  // Added measurements:
  double grain_volume = 0;        // m^3 of solid below the mean surface (spheres cut exactly at it)
  double core_porosity = 0;       // porosity of the core: 2 d50 clear of walls, floor and mean surface
                                  // (cut exactly in z; grains counted in x, y by their centre)
  double surface_min = 0, surface_max = 0;  // m, extremes of the height map
  double time_step = 0;           // s
  std::size_t inserted = 0;       // grains rained in; inserted - grains were levelled off
  std::size_t grains = 0;         // grains: clumps (each of several spheres) and free spheres
  std::vector<std::string> warnings;  // e.g. settling or compaction stopped at its max_time
};

struct BedProgress {
  std::string phase;     // "pluviation", "settling", "compaction", "levelling", "done"
  double fraction = 0;   // of this phase, 0..1
  std::string message;
};
using BedProgressFn = std::function<void(const BedProgress&)>;

// The user-facing description (YAML, config/beds/*.yaml; terrain/bed_description.hpp); every key
// checked and named in errors.

class Bed {
 public:
  // Reads and validates a bed description file; throws std::invalid_argument naming the file
  // and key.
  static BedDescription read_description(const std::string& path);
  // Builds and prepares a bed.
  static std::unique_ptr<Bed> prepare(const BedDescription& d, const BedProgressFn& progress = {});
  // Restores a saved bed (checkpoint + description + provenance); throws naming what does not
  // match (material hash, checkpoint).
  // The bed file (YAML: description, provenance, stats) names its checkpoint, written beside it
  // (path with .yaml replaced by .ckpt). Throws std::invalid_argument naming the file and what
  // does not match; std::runtime_error for unreadable files.
  static std::unique_ptr<Bed> load(const std::string& path);
  ~Bed();

  // Writes the bed file and its checkpoint. Refused (std::logic_error naming them) while walls
  // other than the bed's own are in the world: a load could not rebuild them.
  void save(const std::string& path) const;
  // Back to the bed as it was prepared (or loaded), exactly. Walls added after the bed's own
  // (driven bodies) stay in the world, where their owners left them, with no contact history.
  void reset();

  World& world();
  const World& world() const;
  const BedDescription& description() const;
  BedStats stats() const;
  HeightMap height_map(double resolution) const;       // of the grains now
  const HeightMap& initial_height_map() const;         // as prepared: the undisturbed surface
  double length() const;
  double width() const;
  double depth() const;

  const CalibratedMaterial& material() const;
  int grain_material() const;  // index in world().materials()
  int wall_material() const;   // the bin walls' material (use it for bodies of the same metal)
  std::size_t bed_walls() const;  // world().walls()[0 .. bed_walls()) are the bin's (and plate's)
  double d50() const;           // m, of the bed's size distribution
  double max_diameter() const;  // m
  // Where the material file is recorded: "package" (path relative to the package root) or "absolute".
  const std::string& material_reference_kind() const;
  const std::string& material_reference() const;

  struct Impl;  // terrain/bed_impl.hpp, for the bed's own translation units

 private:
  Bed();
  std::unique_ptr<Impl> impl_;
};

}  // namespace regolith
