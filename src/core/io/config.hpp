#pragma once
// YAML world configuration: settings, materials, interactions, contact model, walls, particle
// insertion, output and run length. config/world.yaml documents every key with unit and default.
//
// Reading is strict, because a silently ignored typo in a calibration run costs hours: an unknown
// key is an error that suggests the nearest valid key, a value of the wrong type or out of range
// is an error, and every error is a std::invalid_argument reading
//   "<file>:<line>:<column>: <key path>: <reason>"      e.g. "materials[0].youngs_modulus".
// Absent keys take their defaults. Where a mapping is expected (a material, the contact block),
// a string names a YAML file to read instead, relative to the file that names it.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "contact/contact_model.hpp"
#include "io/vtk.hpp"
#include "material/material.hpp"
#include "world/insertion.hpp"
#include "world/size_distribution.hpp"
#include "world/world.hpp"

namespace regolith {

struct MaterialConfig {
  Material material;
  bool has_self_interaction = false;  // the material's own `interaction:` (pair with itself)
  Interaction self_interaction;
  std::string where;                  // "file:line" for errors found while building
};

struct PairConfig {
  std::string a, b;  // material names
  Interaction interaction;
  std::string where;
};

struct WallConfig {
  std::string type;  // plane | cylinder | cone | mesh
  std::string name, material;
  // plane
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitZ();
  double extent = 0;
  // cylinder, cone
  Vec3 axis_point = Vec3::Zero(), axis = Vec3::UnitZ();
  bool inside = true;
  double radius = 0, radial_velocity = 0;
  double z0 = -std::numeric_limits<double>::infinity(), z1 = std::numeric_limits<double>::infinity();
  double z_bottom = 0, r_bottom = 0, z_top = 0, r_top = 0;
  // mesh
  std::string file;  // resolved path
  double scale = 1, cell_size = 0;
  Vec3 translation = Vec3::Zero();
  // motion
  Vec3 velocity = Vec3::Zero(), angular_velocity = Vec3::Zero();
  bool has_origin = false;
  Vec3 origin = Vec3::Zero();
  bool enabled = true;
  std::string where;
};

struct ParticleBlockConfig {
  std::string material;
  Region region;
  SizeDistribution size;
  InsertionOptions insertion;  // count or volume_fraction, seed, method, gap, ...
  Vec3 velocity = Vec3::Zero();
  bool allow_shortfall = false;  // else placing fewer than asked is an error
  std::string where;
};

struct OutputConfig {
  std::string folder = "out";     // relative to the working directory
  std::uint64_t every_steps = 0;  // a frame every N steps, or
  double every_time = 0;          // every this many simulated seconds; both 0: no frames
  VtkFormat format = VtkFormat::Xml;
  bool walls = true;
  double wall_resolution = 0;     // m; 0 = twice the largest particle radius
};

struct RunConfig {
  double time = 0;               // s of simulated time, or
  std::uint64_t steps = 0;       // a step count; both 0: the program decides
  double progress_interval = 1;  // s of wall-clock time between progress lines
};

struct WorldConfig {
  std::string source;  // the file read
  WorldSettings settings;
  std::uint64_t seed = 1;
  std::vector<MaterialConfig> materials;
  Interaction default_interaction;
  std::vector<PairConfig> interactions;
  ContactModelSpec contact;
  std::vector<WallConfig> walls;
  std::vector<ParticleBlockConfig> particles;
  OutputConfig output;
  RunConfig run;
};

WorldConfig parse_world_config(const std::string& path);
// `name` stands for the file in messages; included files are looked up in base_dir.
WorldConfig parse_world_config_string(const std::string& yaml, const std::string& name = "<string>",
                                      const std::string& base_dir = ".");
// Fills an empty world: settings, materials, interactions, contact model, walls, then particles
// (each block avoiding those before it). Does not initialise.
void build_world(const WorldConfig& config, World& world);
// parse + build
WorldConfig load_world(const std::string& path, World& world);

// Nearest of `choices` to `word` by edit distance, or "" when none is plausibly meant.
std::string nearest_choice(const std::string& word, const std::vector<std::string>& choices);

}  // namespace regolith
