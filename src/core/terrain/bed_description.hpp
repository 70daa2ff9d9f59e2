#pragma once
// The description of a soil bin (config/beds/*.yaml documents every key with its unit and
// default): the calibrated material it is made of, the bin's size, the grains, gravity, and how
// it is prepared (pluviation, settling, optional plate compaction, levelling).
//
// Reading is strict: an unknown key or a bad value is a std::invalid_argument
// "<file>:<line>: <key path>: <reason>" (io/yaml_section plus the line of the key).
#include <cstdint>
#include <string>

#include "base/types.hpp"

namespace regolith {

class SizeDistribution;

struct PluviationSettings {
  double drop_height = 0.05;           // m: grains reach the surface at sqrt(2 g drop_height)
  double deposition_rate = 100;        // kg/(m^2 s): solid mass rained per unit bin area and time
  double layer_thickness = 0;          // m: each inserted layer; 0 = 2 largest grain diameters
  double layer_volume_fraction = 0.25; // solid fraction of an inserted layer, (0, 0.35]
  double overfill = 1.15;              // rain until the deposit would reach overfill x depth
};

struct SettlingSettings {
  double kinetic_energy_per_grain = 1e-10;  // J: settled below this mean (spin about z left out)
  double min_time = 0.05;                   // s: settle at least this long
  double max_time = 2.0;                    // s: stop (with a warning in the stats) after this
};

struct CompactionSettings {
  bool enabled = false;
  double target_bulk_density = 0;  // kg/m^3 of the grains under the plate; 0 = press to the pressure
  double target_pressure = 0;      // Pa on the plate; used when target_bulk_density is 0
  double speed = 0.02;             // m/s, of the plate down and up
  double max_time = 2.0;           // s: stop pressing (with a warning) after this
};

struct LevellingSettings {
  bool enabled = true;  // remove the grains whose centre lies above bin.depth, then settle
};

// The window that keeps a long drive's particle count bounded (terrain/bed_window.hpp).
// The bin is the window; `enabled` tells a driver (a wheel run, the terrain node) to make one.
struct RecyclingSettings {
  bool enabled = false;
  double window_length = 0;  // m: the window is the bin, so 0 or bin.length (stated, checked)
  double slab = 0;           // m moved per shift; 0 = a tenth of the bin, at least 3 largest grains
  double behind = 0;         // m of bed kept behind the followed point; 0 = a quarter window
};

struct BedDescription {
  std::string source;          // the file read ("" when built in code)
  std::string material_file;   // path of the calibrated material file (resolved against source)
  bool force = false;          // prepare even outside scale_tolerance

  double length = 0.2, width = 0.1, depth = 0.025;  // m; floor z = 0, x in [0, length], |y| <= width/2

  // The grains' size distribution as YAML text (world/size_distribution); "" = the material
  // file's, else monodisperse of its d50.
  std::string size_distribution_yaml;
  double scale_tolerance = 2.0;  // largest ratio d50(bed) / d50(calibration), either way
  // The grains' shape: "" = the material file's particles.shape (spheres when it gives none),
  // "sphere", or the path of a clump template or shape-class mix (world/clumps.hpp; resolved
  // against the description's folder). Clumps take one equivalent diameter, the distribution's
  // d50, as the angle-of-repose protocol scales them.
  std::string shape;

  std::string gravity_text = "earth";  // as written: earth | moon | mars | [gx, gy, gz]
  Vec3 gravity{0, 0, -9.81};           // m/s^2, must point down (gz < 0)
  std::uint64_t seed = 1;
  int threads = 2;
  double time_step_safety = 0.2;       // fraction of the critical time step of the smallest grain

  PluviationSettings pluviation;
  SettlingSettings settling;
  CompactionSettings compaction;
  LevellingSettings levelling;
  RecyclingSettings recycling;
  double height_map_resolution = 0;    // m, cell of the stats' height map; 0 = d50

  // Throws std::invalid_argument naming the field (no file line: the values came from code).
  // Checks the values only; what needs the material (scale, depth against the grains) is checked
  // by Bed::prepare.
  void validate() const;
  // The description as YAML that parse_bed_description reads back to the same values
  // (material_file written as given).
  std::string to_yaml() const;
  SizeDistribution size_distribution(const std::string& fallback_yaml, double fallback_d50) const;
};

// name: the file in messages; base_dir: where a relative material path is resolved.
BedDescription parse_bed_description(const std::string& yaml, const std::string& name, const std::string& base_dir);
BedDescription read_bed_description(const std::string& path);

}  // namespace regolith
