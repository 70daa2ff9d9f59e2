// Mohr–Coulomb strength envelope from triaxial peaks (seed 002).
//
// At failure sigma1 = sigma3 + q (q: peak deviatoric stress; compression positive) and, for the
// Mohr–Coulomb criterion tau = c + sigma tan(phi),
//     sigma1 = Np * sigma3 + 2 c sqrt(Np),   Np = tan^2(45 deg + phi / 2) = (1 + sin phi) / (1 - sin phi).
// fit_mohr_coulomb() fits that straight line in the (sigma3, sigma1) plane by ordinary least squares
// (residuals in sigma1) and converts slope and intercept back to phi and c.
// fit_mohr_coulomb_cohesionless() fixes c = 0 (line through the origin).
// ROS-free; stresses in Pa.
#pragma once

#include <string>
#include <vector>

namespace regolith {

/// One Mohr circle at failure.
struct MohrCircle {
  double sigma3_pa = 0.0;
  double sigma1_pa = 0.0;
  double center_pa = 0.0;  ///< (sigma1 + sigma3) / 2
  double radius_pa = 0.0;  ///< (sigma1 - sigma3) / 2 = q / 2
};

struct MohrCoulombFit {
  double c_pa = 0.0;        ///< cohesion (may come out negative from a free least-squares fit)
  double phi_deg = 0.0;     ///< internal friction angle
  double np = 1.0;          ///< passive coefficient Np = tan^2(45 + phi/2): slope of sigma1 vs sigma3
  double intercept_pa = 0.0;  ///< 2 c sqrt(Np): sigma1 at sigma3 = 0
  /// Coefficient of determination of sigma1 on sigma3, 1 - SS_res / SS_tot (SS_tot about the mean of
  /// sigma1, also for the c = 0 fit, where it can therefore be below that of the free fit).
  double r_squared = 0.0;
  double rms_residual_pa = 0.0;  ///< root-mean-square sigma1 residual
  bool cohesion_fixed_zero = false;
  std::vector<MohrCircle> circles;  ///< one per test, input order
  std::vector<std::string> warnings;  ///< e.g. negative cohesion, phi outside 0..90 deg

  /// Shear strength on the envelope at normal stress sigma: c + sigma tan(phi).
  double shear_strength_pa(double sigma_pa) const;
  /// Peak deviatoric stress the envelope predicts at confining stress sigma3: (Np - 1) sigma3 + 2 c sqrt(Np).
  double peak_deviatoric_pa(double sigma3_pa) const;
};

/// Least-squares fit of sigma1 = Np sigma3 + 2 c sqrt(Np). Needs >= 2 points with at least two
/// distinct confining stresses, all stresses finite and > 0 (std::invalid_argument naming the field
/// and index otherwise); std::runtime_error when the fitted slope Np is <= 0 (no friction angle).
MohrCoulombFit fit_mohr_coulomb(const std::vector<double>& confining_stress_pa,
                                const std::vector<double>& peak_deviatoric_pa);

/// Same with c = 0: Np = sum(sigma1 sigma3) / sum(sigma3^2). Validated like the free fit (>= 2 points,
/// positive stresses) so that both accept the same data, but the confining stresses may coincide.
MohrCoulombFit fit_mohr_coulomb_cohesionless(const std::vector<double>& confining_stress_pa,
                                             const std::vector<double>& peak_deviatoric_pa);

/// Np = tan^2(45 deg + phi/2) and its inverse.
double mohr_coulomb_np(double phi_deg);
double mohr_coulomb_phi_deg(double np);

}  // namespace regolith
