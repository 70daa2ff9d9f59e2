#pragma once
// The calibrated material file a bed is built from: the format that the angle-of-repose
// calibration writes (calibration/aor_calibration.hpp, write_material_yaml; `regolith_aor
// --calibrate`, the /calibrate service) and that config/materials/fjs1_calibrated.yaml ships:
//   material, wall_material: {name, density, youngs_modulus, poisson_ratio}
//   particles: {d50, size_distribution, shape}
//   contact: {normal, damping, tangential, rolling, adhesion, bond}
//   particle_particle, particle_wall: the interaction maps of io/yaml_section
//   calibration: {...}  (free-form record of the campaign; gravity_m_s2 is read when given)
// Read here, below the calibration layer, with io/yaml_section's readers, strictly: an unknown
// key or a bad value is a std::invalid_argument "<file>:<line>: <key path>: <reason>".
#include <cstdint>
#include <string>

#include "contact/contact_model.hpp"
#include "material/material.hpp"

namespace YAML {
class Node;
}

namespace regolith {

struct CalibratedMaterial {
  std::string path;                 // the file read
  Material material;                // the grains
  Material wall_material;           // the bin's walls (the grains' material named "wall" when absent)
  bool has_wall_material = false;
  double d50 = 0;                   // m, the particle scale the calibration ran at; 0 = not given
  std::string size_distribution_yaml;  // the calibration's size distribution ("" = not given)
  std::string shape;                // "" = not given; a clump file's path from this file's folder
  ContactModelSpec contact;
  Interaction particle_particle, particle_wall;
  double calibration_gravity = 0;   // m/s^2 of the calibration runs; 0 = not given
  std::string calibration_yaml;     // the calibration block as YAML text ("" = none)
  std::uint64_t hash = 0;           // FNV-1a 64 of the file's bytes
};

// Throws std::runtime_error naming the file when it is missing or unreadable, and
// std::invalid_argument "<file>:<line>: <key>: <reason>" for a malformed one.
CalibratedMaterial read_calibrated_material(const std::string& path);

// FNV-1a 64 of a byte string / of a file's bytes (std::runtime_error naming the file when unreadable).
std::uint64_t fnv1a64(const std::string& bytes);
std::uint64_t file_hash(const std::string& path);
std::string hash_text(std::uint64_t h);  // 16 lower-case hex digits

// A YamlSection error "<file>: <key path>: <reason>" with the line of that key (or of its nearest
// present parent) spliced in: "<file>:<line>: <key path>: <reason>". Other messages pass unchanged.
std::string with_yaml_line(const YAML::Node& root, const std::string& file, const std::string& message);

}  // namespace regolith
