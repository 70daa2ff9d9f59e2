#pragma once
// Concealed-data generator: recording sets made with the suite's own engine, a mechanism of the
// candidate library switched on at a chosen strength (or none: the null set), several confining
// stresses, measurement noise added. The label (mechanism, strength, seeds, noise) goes to a key
// file apart from the set; the set itself says only what a laboratory would (FORMAT.md).
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/triaxial_calibration.hpp"
#include "protocols/triaxial.hpp"

namespace regolith::discrepancy {

struct ConcealOptions {
  TriaxialConfig base;                   // the hidden truth without the mechanism (friction, sample, ...)
  std::string mechanism = "none";        // none | a candidate library name
  double strength = 0;                   // the candidate's parameter p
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

// Throws std::invalid_argument naming the option (unknown mechanism, fewer than 4 stresses, a
// candidate unavailable over this base) and std::runtime_error when a run fails or a file cannot
// be written.
ConcealResult generate_concealed_triaxial(const ConcealOptions& options);

}  // namespace regolith::discrepancy
