#pragma once
// Bekker's pressure-sinkage relation fitted to plate-sinkage (bevameter) curves of two or more
// plate sizes:
//     p = (k_c / b + k_phi) z^n
// p: plate pressure (Pa), z: sinkage below the undisturbed surface (m), b: the plate's
// characteristic size (m) - Bekker's convention, as in Wong's "Theory of Ground Vehicles": the
// smaller side of a rectangular (or square) plate, the RADIUS of a circular plate
// (bekker_plate_size() converts a plate width as FORMAT.md gives it). Units: k_c Pa m^(1-n)
// (N/m^(n+1)), k_phi Pa m^(-n) (N/m^(n+2)), n dimensionless.
//
// The fit is least squares in p over every point of every curve (unweighted). For a fixed n the
// model is linear in (k_c, k_phi), so the sum of squares is minimised over n alone (variable
// projection: a scan of n, then golden-section refinement) with k_c, k_phi from the linear
// normal equations at each n; the result is the joint least-squares optimum. Standard errors
// come from the Jacobian at the optimum: cov = s^2 (J^T J)^-1, s^2 = SS_res / (N - 3).
// Each curve is also fitted alone (p = k z^n, k = k_c / b + k_phi for its b) for diagnosis.
// ROS-free.
#include <string>
#include <vector>

namespace regolith {

struct PressureSinkageCurve {
  std::string label;             // names the curve in messages (e.g. "plate 0.05 m")
  double b = 0;                  // m, Bekker's plate size (radius of a circle, smaller side otherwise)
  std::vector<double> sinkage;   // m, > 0 (below the undisturbed surface)
  std::vector<double> pressure;  // Pa
};

// b of a plate: shape "circle" -> width / 2 (radius), "square" | "rectangle" -> width (the smaller
// side). Throws std::invalid_argument for another shape or a width that is not positive.
double bekker_plate_size(const std::string& shape, double width);

struct BekkerSinglePlate {       // one curve alone: p = k z^n
  std::string label;
  double b = 0;
  double k = 0;                  // Pa m^-n
  double n = 0;
  double r_squared = 0;
  double rms_pa = 0;
  std::size_t points = 0;
};

struct BekkerFit {
  double k_c = 0;                // Pa m^(1-n)
  double k_phi = 0;              // Pa m^-n
  double n = 0;
  double k_c_std_error = 0, k_phi_std_error = 0, n_std_error = 0;  // one sigma, from the Jacobian
  double r_squared = 0;          // 1 - SS_res / SS_tot (SS_tot about the mean of all pressures)
  double rms_pa = 0;             // sqrt(SS_res / N)
  std::size_t points = 0;
  std::vector<BekkerSinglePlate> plates;  // input order
  std::vector<std::string> warnings;      // negative k_c or k_phi, n outside 0..2, ...
  double pressure(double b, double z) const;  // the fitted relation
};

struct BekkerFitOptions {
  double n_min = 0.02, n_max = 4.0;  // search range of n
  // Only points with z_min <= z <= z_max are used (z_max <= 0: no upper bound). The default
  // z_min 0 keeps every positive sinkage.
  double z_min = 0, z_max = 0;
};

// Throws std::invalid_argument with a message naming the curve and point for: fewer than two
// curves, curves whose sizes b do not differ (one plate size cannot separate k_c from k_phi),
// a curve with fewer than 3 points (after the z range), a non-positive or non-finite sinkage,
// a non-finite pressure, a non-positive b, sinkage and pressure of different lengths.
BekkerFit fit_bekker(const std::vector<PressureSinkageCurve>& curves, const BekkerFitOptions& opt = {});

// p = k z^n for one curve (same search, k linear). Needs >= 3 points with z > 0.
BekkerSinglePlate fit_power_law(const PressureSinkageCurve& curve, const BekkerFitOptions& opt = {});

}  // namespace regolith
