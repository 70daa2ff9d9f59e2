// Angle-of-repose measurement from a settled particle pile (seed 001, section 2.2).
//
// The pile is cut by `num_sections` vertical planes through its axis. Each plane gives two
// half-profiles ("sides"): the surface of the pile on either side of the axis. The surface of a side
// is, per radial bin, the highest particle top (z + r) among the particles whose centres lie within
// `section_half_thickness` of the plane. The upper and lower parts of every profile are cropped
// (default 10 d50 each, as in seed 001 after Chen et al. 2019) to exclude the impact zone at the top
// and the plate friction at the foot. A straight line height = a + b * radius is fitted to what is
// left by iteratively reweighted least squares with the Welsch M-estimator; the side's angle is
// atan(|b|). The reported angle is the mean over all fitted sides.
//
// The crop band is a height band, but selecting surface points by their own (noisy) height truncates
// the noise at the band edges and flattens the line. So the height band only seeds each fit; it is
// then mapped through the fitted line to a radial window, and the line is refitted on every surface
// point in that window (at most 3 refinements).
//
// ROS-free; SI units throughout; vertical axis +z (gravity along -z).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace regolith {

struct AorMeasureOptions {
  double axis_x_m = 0.0;   ///< pile axis (vertical line) position in the horizontal plane
  double axis_y_m = 0.0;
  double plate_z_m = 0.0;  ///< height of the plate the pile rests on
  /// Median particle diameter; 0 = estimate it as twice the median of the radii.
  double d50_m = 0.0;
  int num_sections = 36;                    ///< vertical planes through the axis (2 sides each)
  double section_half_thickness_d50 = 1.5;  ///< slab half-thickness around each plane, in d50
  double bin_width_d50 = 1.0;               ///< radial bin width, in d50
  double crop_top_d50 = 10.0;               ///< crop below the pile apex, in d50
  double crop_bottom_d50 = 10.0;            ///< crop above the plate, in d50
  /// When the crops leave less than this fraction of the pile height to fit, both crops are scaled
  /// down until they do (and a warning says so).
  double min_fit_fraction = 1.0 / 3.0;
  /// Welsch tuning constant; it multiplies the robust residual scale 1.4826 * MAD.
  double welsch_c = 2.9846;
  int max_iterations = 50;          ///< IRLS iteration limit per side
  double tolerance = 1e-10;         ///< IRLS stop: slope and intercept change < tol * (1 + |value|)
  int min_points_per_side = 5;      ///< sides with fewer surface bins in the fit band are skipped
};

/// The line fitted to one half-profile: height_m = intercept_m + slope * radius_m (radius >= 0).
struct AorSideFit {
  int section = 0;           ///< index of the cutting plane, 0 .. num_sections-1
  int side = +1;             ///< +1: along the plane direction (cos az, sin az); -1: opposite
  double azimuth_rad = 0.0;  ///< direction of this half-profile from the axis
  double slope = 0.0;
  double intercept_m = 0.0;
  double angle_deg = 0.0;    ///< atan(|slope|)
  double r_min_m = 0.0;      ///< radial extent of the points in the fit band
  double r_max_m = 0.0;
  int n_points = 0;          ///< surface bins used in the fit (inside the crop window)
  int n_inliers = 0;         ///< of those, points with final Welsch weight > 0.5
  int iterations = 0;
  bool converged = false;
};

/// One surface point of a half-profile (a radial bin).
struct AorSurfacePoint {
  double radius_m = 0.0;   ///< bin centre, distance from the axis (>= 0)
  double height_m = 0.0;   ///< highest particle top in the bin
  bool in_fit_band = false;  ///< used in the side's final fit (inside the crop window)
  double weight = 0.0;       ///< final Welsch weight (0 when not used or side not fitted)
};

struct AorMeasurement {
  double mean_deg = 0.0;  ///< mean over fitted sides
  double std_deg = 0.0;   ///< sample standard deviation over fitted sides (0 for one side)
  std::vector<double> side_angles_deg;  ///< per fitted side, same order as `sides`
  std::vector<AorSideFit> sides;        ///< fitted sides only

  /// Mean surface height per radial bin over all half-profiles that have a point in the bin
  /// (radius_m, height_m): the "averaged pile" of seed 001 fig. 3B.
  std::vector<std::pair<double, double>> profile;
  /// Angle of a Welsch line fitted to `profile` in the same band (a cross-check of mean_deg).
  double profile_angle_deg = 0.0;

  /// Representative section (the one whose two sides' mean angle is closest to mean_deg), for plots.
  int representative_section = -1;
  double representative_azimuth_rad = 0.0;
  std::vector<AorSurfacePoint> representative_points_pos;  ///< side +1
  std::vector<AorSurfacePoint> representative_points_neg;  ///< side -1
  bool representative_fit_pos_valid = false;
  bool representative_fit_neg_valid = false;
  AorSideFit representative_fit_pos;
  AorSideFit representative_fit_neg;

  double d50_m = 0.0;            ///< used (given or estimated)
  double apex_z_m = 0.0;         ///< highest surface point of all profiles
  double pile_height_m = 0.0;    ///< apex_z_m - plate_z_m
  double crop_top_m = 0.0;       ///< crops actually applied
  double crop_bottom_m = 0.0;
  double fit_z_min_m = 0.0;      ///< fit band: plate_z + crop_bottom .. apex_z - crop_top
  double fit_z_max_m = 0.0;
  bool crop_reduced = false;     ///< true when the pile was too small for the requested crop

  std::size_t n_particles = 0;       ///< particles given
  std::size_t n_particles_above_plate = 0;
  int n_sections = 0;
  int n_sides_total = 0;             ///< 2 * n_sections
  int n_sides_fitted = 0;
  int n_sides_skipped = 0;
  std::vector<std::string> warnings;

  /// CSV with header `radius_m,height_m` (the recording-set series format of angle_of_repose).
  void write_profile_csv(const std::string& path) const;
  /// CSV of the representative section for scripts/plot_aor_section.py: `#`-lines with key=value
  /// metadata (fits, angles), then `kind,signed_radius_m,height_m,in_fit_band,weight` rows with kind
  /// `surface` (a surface bin; signed radius negative on side -1) or `fit` (two end points per side).
  void write_section_csv(const std::string& path) const;
};

/// Measure the angle of repose of a pile of spheres (centres in m, radii in m).
/// Throws std::invalid_argument naming the field for empty input, size mismatch, non-finite or
/// non-positive values and bad options; std::runtime_error when no side could be fitted.
AorMeasurement measure_angle_of_repose(const std::vector<Eigen::Vector3d>& centers,
                                       const std::vector<double>& radii,
                                       const AorMeasureOptions& opt = AorMeasureOptions());

/// Robust straight-line fit y = intercept + slope * x with the Welsch M-estimator: IRLS from the
/// ordinary least-squares line, weights exp(-(r / (c s))^2), residual scale s = 1.4826 * MAD of the
/// residuals (floored at `scale_floor`), re-estimated in the first 5 iterations and then held fixed.
/// Exposed for tests and for other protocols.
struct WelschLineFit {
  double slope = 0.0;
  double intercept = 0.0;
  std::vector<double> weights;
  int iterations = 0;
  bool converged = false;
  double scale = 0.0;  ///< final robust residual scale
};
WelschLineFit welsch_line_fit(const std::vector<double>& x, const std::vector<double>& y,
                              double welsch_c = 2.9846, int max_iterations = 50,
                              double tolerance = 1e-10, double scale_floor = 0.0);

}  // namespace regolith
