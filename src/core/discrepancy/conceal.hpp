#pragma once
// Concealed-data generator: recording sets made with the suite's own engine, a mechanism of the
// candidate library switched on at a chosen strength (or two at once, or none: the null set), several confining
// stresses (triaxial) or several gravities and grain sizes (angle of repose), measurement noise
// added. The label (mechanism, strength, seeds, noise) goes to a key
// file apart from the set; the set itself says only what a laboratory would (FORMAT.md).
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/aor_calibration.hpp"
#include "calibration/triaxial_calibration.hpp"
#include "protocols/triaxial.hpp"

namespace regolith::discrepancy {

struct ConcealOptions {
  TriaxialConfig base;                   // the hidden truth without the mechanism (friction, sample, ...)
  std::string mechanism = "none";        // none | a candidate library name | a pair "a+b" (the analysis's name for one)
  double strength = 0;                   // the (first) candidate's parameter p
  double second_strength = 0;            // a pair: the second candidate's parameter
  std::vector<double> confining_stresses = {5000, 10000, 20000, 40000};  // Pa
  double relative_noise = 0.03;          // one-sigma measurement noise of the stress scalars (fraction)
  double strain_noise = 0.001;           // one-sigma noise of strains (axial strain at peak, series)
  std::uint64_t noise_seed = 7;
  std::string folder;                    // the set: manifest.yaml + one series CSV per recording
  std::string key_file;                  // the label; "" = folder + ".key.yaml"
  std::string material = "concealed test material";
  int max_processes = 0;
  calibration::TriaxialBatchRunner runner;  // empty: threads of this process
};

struct ConcealResult {
  std::string manifest, key_file;
  std::vector<TriaxialResult> runs;
};

// Throws std::invalid_argument naming the option (unknown mechanism, a pair naming one candidate
// twice, fewer than 4 stresses, a candidate unavailable over this base) and std::runtime_error when a run fails or a file cannot
// be written.
ConcealResult generate_concealed_triaxial(const ConcealOptions& options);

// The angle-of-repose set: one pile per gravity x grain size, every pile of base.particles grains
// poured by base's method; the angle with measurement noise (one sigma angle_noise_deg, written as
// angle_of_repose_deg_std) and the conditions a laboratory would write (gravity, d50, method and
// the apparatus' dimensions).
struct AorConcealOptions {
  AorConfig base;                        // the hidden truth without the mechanism (friction, apparatus at base.d50, ...)
  std::string mechanism = "none";        // none | a candidate library name | a pair "a+b"
  double strength = 0;                   // the (first) candidate's parameter p
  double second_strength = 0;            // a pair: the second candidate's parameter
  std::vector<double> gravities = {9.81, 3.71, 1.62};  // m/s^2 (Earth, Mars, Moon)
  std::vector<double> grain_sizes;       // d50 (m); empty = base.d50 and 1.5 x base.d50
  // The apparatus (funnel or cylinder, plate) scaled with the grain size (lift speed with its
  // square root), so that every pile has the same size in grain diameters and the grain size
  // acts through the physics (cohesion's Bond number, contact stiffness) alone.
  bool scale_apparatus = true;
  double angle_noise_deg = 1.0;          // one-sigma measurement noise of the angle
  std::uint64_t noise_seed = 7;
  std::string folder;                    // the set: manifest.yaml
  std::string key_file;                  // the label; "" = folder + ".key.yaml"
  std::string material = "concealed test material";
  int max_processes = 0;
  calibration::AorBatchRunner runner;    // empty: threads of this process
};

struct AorConcealResult {
  std::string manifest, key_file;
  std::vector<AorResult> runs;           // gravity-major: gravities[0] x grain_sizes, then gravities[1] ...
};

// Throws std::invalid_argument naming the option (unknown mechanism or one the AoR protocol cannot
// switch on, fewer than 3 distinct gravities or 2 distinct grain sizes, negative noise) and
// std::runtime_error when a run fails or a file cannot be written.
AorConcealResult generate_concealed_aor(const AorConcealOptions& options);

}  // namespace regolith::discrepancy
