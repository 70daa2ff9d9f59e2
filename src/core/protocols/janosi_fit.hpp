#pragma once
// Shear-strength fits of shear tests (direct shear box, shear ring, shear plate):
//
// Janosi-Hanamoto: the shear stress grows with the shear displacement j as
//     tau(j) = tau_max (1 - exp(-j / K))
// with K the shear deformation modulus (m). fit_janosi() fits tau_max and K by least squares in
// tau (or K alone with tau_max given); fit_janosi_shared() fits one K to curves at several normal
// stresses with a tau_max per curve (the Wong-Reece use: K is a soil constant, tau_max follows
// Mohr-Coulomb). For a fixed K the model is linear in the tau_max, so the sum of squares is
// minimised over log K alone (a scan, then golden-section refinement): the joint optimum.
// A curve with a peak and a softer residual is not of this form; options.up_to_peak fits the
// rising part only (up to the largest stress).
//
// Mohr-Coulomb of direct shear: the failure stresses (sigma_n, tau_f) on the shear plane lie on
//     tau_f = c + sigma_n tan(phi)
// fit_shear_envelope() fits that line by ordinary least squares (residuals in tau) and returns
// it as the MohrCoulombFit of protocols/mohr_coulomb.hpp (the type the triaxial fit returns, so
// that both compare field by field: c_pa, phi_deg, np = tan^2(45 + phi/2), intercept_pa =
// 2 c sqrt(Np); r_squared and rms_residual_pa are of tau here, and circles is empty) with the
// standard errors of c and phi beside it.
// Standard errors: cov = s^2 (J^T J)^-1 with s^2 = SS_res / (N - parameters). ROS-free; SI.
#include <string>
#include <vector>

#include "protocols/mohr_coulomb.hpp"

namespace regolith {

struct ShearCurve {
  std::string label;                 // names the curve in messages
  double normal_stress = 0;          // Pa (informative; the fits of one curve do not use it)
  std::vector<double> displacement;  // m, shear displacement j >= 0
  std::vector<double> shear_stress;  // Pa
};

struct JanosiFitOptions {
  double k_min = 1e-7, k_max = 1.0;  // m, search range of K
  bool up_to_peak = false;           // fit only the points up to the largest shear stress
  double tau_max = 0;                // Pa; > 0: held at this value and K alone fitted
};

struct JanosiFit {
  double k = 0;                      // m, shear deformation modulus
  double k_std_error = 0;
  std::vector<double> tau_max;       // Pa, one per curve (fit_janosi: one)
  std::vector<double> tau_max_std_error;
  bool tau_max_fixed = false;
  double r_squared = 0;              // 1 - SS_res / SS_tot (SS_tot about each curve's own mean)
  double rms_pa = 0;
  std::size_t points = 0;
  std::vector<std::string> warnings;
  double shear_stress(double j, std::size_t curve = 0) const;  // the fitted relation
};

// Throws std::invalid_argument naming the curve and point for: fewer than 3 points with j > 0
// (after up_to_peak), a negative or non-finite displacement, a non-finite stress, no positive
// stress, displacement and stress of different lengths, a bad option.
JanosiFit fit_janosi(const ShearCurve& curve, const JanosiFitOptions& opt = {});
// One K for all curves, a tau_max each (opt.tau_max must be 0). Needs >= 1 curve.
JanosiFit fit_janosi_shared(const std::vector<ShearCurve>& curves, const JanosiFitOptions& opt = {});

struct ShearEnvelopeFit {
  MohrCoulombFit envelope;           // see above
  double c_std_error_pa = 0;
  double phi_std_error_deg = 0;
  std::vector<double> normal_stress_pa, shear_strength_pa;  // the input points
};

// tau_f = c + sigma tan(phi) by least squares. Needs >= 2 points, at least two distinct normal
// stresses, all finite with sigma > 0 and tau > 0 (std::invalid_argument naming the field and
// index); std::runtime_error when the slope is <= 0. cohesionless: c = 0 (a line through the
// origin; one normal stress is then enough).
ShearEnvelopeFit fit_shear_envelope(const std::vector<double>& normal_stress_pa,
                                    const std::vector<double>& shear_strength_pa, bool cohesionless = false);

}  // namespace regolith
