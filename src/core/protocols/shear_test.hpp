#pragma once
// The direct shear test on a soil bin, as a protocol object: a square shear box cut out of the
// prepared bed, sheared under three or more normal stresses; shear stress vs displacement,
// Mohr-Coulomb c and phi (protocols/janosi_fit.hpp: fit_shear_envelope) and Janosi's K.
//
// The box (side box.side, centred in the bin) stands on the bin floor: the grains that are not
// wholly inside its footprint are removed, so the sample is the bed's own packing. A lower box
// (four vertical walls from the floor to the shear plane, box.shear_depth below the initial mean
// surface) stays fixed; an upper ring (four walls from the shear plane to above the surface)
// moves along +x at shear.speed. Both carry a horizontal flange at the shear plane around the
// outside (box.flange wide), as the frames of a laboratory box do, so that the grains the ring
// uncovers on either side are held at the shear plane. A frictional top plate (an unbounded
// plane moving with the ring along x) carries the normal load: a proportional-integral servo
// moves it vertically so that its stress, low-pass filtered, is the target. All walls are
// triangle meshes of the bin's wall material.
//
// Phases per normal stress (the bed is reset before each, SoilBin::reset; without a reset the
// run refuses more than one stress): consolidate (servo on, ring still) for at least
// normal.consolidation_time until the filtered stress is within normal.tolerance, then shear to
// shear.max_displacement. Recorded per shear.output_interval of displacement (means over it):
//   shear stress tau = -(F_x on the ring + F_x on the top plate) / A,
//   normal stress sigma = (top plate load + weight of the grains above the shear plane) / A,
//   normal displacement = top plate height - its height when shearing began (up = dilation),
// with A = side (side - displacement) (the overlap of the two halves) when
// shear.area_correction, else side^2. Peak = the largest tau; residual = the mean tau over the
// last shear.residual_window of the displacement.
// Quasi-static check: I = (v / h_band) d50 sqrt(rho_s / sigma) with a shear band h_band of
// 10 d50; warned beyond shear.max_inertial_number.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "protocols/janosi_fit.hpp"
#include "protocols/plate_sinkage.hpp"

namespace YAML {
class Node;
}

namespace regolith {

struct Recording;

struct ShearTestConfig {
  // --- box
  double side = 0;               // m, inside of the square box; 0 = 0.8 x the smaller bin side
  double shear_depth = 0;        // m, shear plane below the initial mean surface; 0 = half the depth
  double flange = 0;             // m, width of the flanges; 0 = max displacement + 2 d_max
  double ring_height = 3;        // d_max, upper ring's top above the highest grain
  // --- normal load
  std::vector<double> normal_stresses{5e3, 10e3, 20e3};  // Pa, one test each
  double servo_gain = 0.01;      // m/s of plate speed per unit relative stress error
  double servo_integral_time = 0.01;  // s, integral time of the servo (removes the lag of dilation)
  double servo_max_speed = 0.05;      // m/s
  double servo_filter_time = 2e-4;    // s, time constant of the stress filter
  double tolerance = 0.03;       // relative: consolidation ends within it
  double consolidation_time = 0.03;      // s, at least
  double max_consolidation_time = 0.5;   // s, then shear anyway (warning)
  // --- shear
  double speed = 0.01;           // m/s of the upper ring
  double max_displacement = 0;   // m; 0 = 0.1 x side (as a laboratory box, about 10 %)
  double output_interval = 1e-4; // m of displacement per curve point
  double residual_window = 0.2;  // fraction of max_displacement at the end
  bool area_correction = true;
  double max_inertial_number = 1e-2;
  // --- fits
  bool janosi_up_to_peak = true; // K from the rising part of each curve
  // --- run
  double progress_interval = 0.02;  // s of simulated time
  std::string output_dir;

  static ShearTestConfig from_yaml(const YAML::Node& n, const std::string& file = "");
  static ShearTestConfig load(const std::string& path);
  void validate() const;  // std::invalid_argument naming the field
};

struct ShearPoint {
  double displacement = 0;         // m
  double shear_stress = 0;         // Pa
  double normal_stress = 0;        // Pa
  double normal_displacement = 0;  // m, up = dilation
  double time = 0;                 // s since shearing began
};

struct ShearRun {
  double target_normal_stress = 0;   // Pa
  double normal_stress = 0;          // Pa, mean over the curve
  double peak_shear_stress = 0, displacement_at_peak = 0, residual_shear_stress = 0;
  double servo_error_max = 0;        // |relative| of the filtered stress while shearing
  double inertial_number = 0;        // at the mean normal stress
  double consolidation_time = 0;     // s
  double side = 0, shear_plane = 0, sample_height = 0;  // m
  std::size_t grains = 0, grains_upper = 0;
  std::vector<ShearPoint> curve;
  JanosiFit janosi;                  // this curve alone
  bool janosi_ok = false;
  ShearCurve fit_curve() const;
};

struct ShearTestResult {
  bool ok = false;
  std::string error;
  std::vector<ShearRun> runs;
  ShearEnvelopeFit peak, residual, peak_cohesionless;  // peak: the Mohr-Coulomb of the peaks
  bool envelope_ok = false;
  JanosiFit janosi_shared;           // one K for all normal stresses
  bool janosi_ok = false;
  double d50 = 0, grain_density = 0, gravity = 0;
  double simulated_time = 0, wall_time = 0;
  std::vector<std::string> warnings;
  std::map<std::string, double> metrics;  // c_pa, phi_deg, K_m, ...
};

struct ShearTestProgress {
  std::size_t run = 0, runs = 0;
  std::string phase;  // consolidate | shear
  double displacement = 0, shear_stress = 0, normal_stress = 0;
  double fraction = 0;
};
using ShearTestProgressFn = std::function<void(const ShearTestProgress&)>;

// Never throws for a failed run: ok = false and error say why.
ShearTestResult run_shear_test(SoilBin bin, const ShearTestConfig& config, const ShearTestProgressFn& progress = {});

// Files: DIR/shear_<i>.csv (shear_displacement_m,shear_stress_pa,normal_stress_pa,
// normal_displacement_m,time_s) and DIR/shear.yaml.
void write_shear_test_files(const ShearTestResult& r, const ShearTestConfig& c, const std::string& dir);

// A direct_shear recording's shear-stress curve (FORMAT.md): rows with an empty stress cell and
// negative displacements dropped. Throws std::invalid_argument when it has no series.
ShearCurve shear_curve_of(const Recording& r);

}  // namespace regolith
