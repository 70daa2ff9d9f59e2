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

namespace regolith {

class World;

// Heights of the grain surface on a regular x-y grid over the bin (cell centres at
// origin + (i + 0.5, j + 0.5) * resolution); NaN where a cell holds no grain.
struct HeightMap {
  double resolution = 0;       // m per cell
  double x0 = 0, y0 = 0;       // lower corner of cell (0, 0), m
  int nx = 0, ny = 0;
  std::vector<float> z;        // nx * ny, row-major in x (index = j * nx + i), m
  float at(int i, int j) const { return z[static_cast<std::size_t>(j) * nx + i]; }
  // Height under the point (x, y), bilinear between cell centres; NaN outside the map.
  double height(double x, double y) const;
};

struct BedStats {
  std::size_t particles = 0;
  double porosity = 0;            // 1 - grain volume / bin volume below the mean surface
  double bulk_density = 0;        // kg/m^3, same volume
  double surface_mean = 0;        // m, mean of the height map
  double surface_std = 0;         // m
  double preparation_seconds = 0; // wall-clock time of the preparation
  double simulated_seconds = 0;   // simulated time the preparation took
};

struct BedProgress {
  std::string phase;     // "pluviation", "settling", "compaction", "levelling", "done"
  double fraction = 0;   // of this phase, 0..1
  std::string message;
};
using BedProgressFn = std::function<void(const BedProgress&)>;

// The user-facing description (YAML, config/beds/*.yaml); every key checked and named in errors.
struct BedDescription;

class Bed {
 public:
  // Reads and validates a bed description file; throws std::invalid_argument naming the file
  // and key.
  static BedDescription read_description(const std::string& path);
  // Builds and prepares a bed.
  static std::unique_ptr<Bed> prepare(const BedDescription& d, const BedProgressFn& progress = {});
  // Restores a saved bed (checkpoint + description + provenance); throws naming what does not
  // match (material hash, checkpoint).
  static std::unique_ptr<Bed> load(const std::string& path);
  ~Bed();

  void save(const std::string& path) const;
  void reset();  // back to the bed as it was prepared (or loaded), exactly

  World& world();
  const World& world() const;
  const BedDescription& description() const;
  BedStats stats() const;
  HeightMap height_map(double resolution) const;       // of the grains now
  const HeightMap& initial_height_map() const;         // as prepared: the undisturbed surface
  double length() const;
  double width() const;
  double depth() const;

 private:
  Bed();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace regolith
