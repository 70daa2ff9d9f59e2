// Angle-of-repose measurement on synthetic sphere piles of known angle.
#include "protocols/aor_measure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using regolith::AorMeasureOptions;
using regolith::AorMeasurement;
using regolith::measure_angle_of_repose;

constexpr double kPi = 3.14159265358979323846;
constexpr double kD = 1e-3;  // particle diameter (d50) of the synthetic piles, m

double deg2rad(double d) { return d * kPi / 180.0; }

struct Pile {
  std::vector<Eigen::Vector3d> centers;
  std::vector<double> radii;
};

struct PileSpec {
  double axis_x = 0.0, axis_y = 0.0, plate_z = 0.0;
  double rho_max = 0.0;          // horizontal extent to populate
  double surface_density = 1.3;  // surface particles per d^2 of plan area
  double interior_density = 0.15;  // interior particles per d^3 (only fills the pile; never on top)
  double noise = 0.0;            // uniform +-noise added to the surface tops, m
  double outlier_fraction = 0.0; // surface particles raised by 2..4 d (loose grains on the slope)
  unsigned seed = 1;
};

// Surface height above the plate as a function of (horizontal distance, azimuth).
using Surface = std::function<double(double rho, double phi)>;

// A packing-like pile: a layer of touching-the-surface spheres (tops 0..0.3 d below the surface,
// diameters 0.9..1.1 d) over a random interior fill.
Pile make_pile(const Surface& surface, const PileSpec& s) {
  std::mt19937 rng(s.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Pile p;
  const double area = kPi * s.rho_max * s.rho_max;
  const auto n_surface = static_cast<std::size_t>(s.surface_density * area / (kD * kD));
  for (std::size_t i = 0; i < n_surface; ++i) {
    const double rho = s.rho_max * std::sqrt(u01(rng)), phi = 2.0 * kPi * u01(rng);
    const double h = surface(rho, phi);
    if (h <= 0.0) continue;
    const double r = 0.5 * kD * (0.9 + 0.2 * u01(rng));
    double top = h - 0.3 * kD * u01(rng) + s.noise * (2.0 * u01(rng) - 1.0);
    if (s.outlier_fraction > 0.0 && u01(rng) < s.outlier_fraction) top += kD * (2.0 + 2.0 * u01(rng));
    double z = top - r;
    if (z < r) z = r;  // nothing sinks through the plate
    p.centers.emplace_back(s.axis_x + rho * std::cos(phi), s.axis_y + rho * std::sin(phi), s.plate_z + z);
    p.radii.push_back(r);
  }
  const double hmax = surface(0.0, 0.0);
  const auto n_interior = static_cast<std::size_t>(s.interior_density * area * hmax / (kD * kD * kD) / 3.0);
  for (std::size_t i = 0; i < n_interior; ++i) {
    const double rho = s.rho_max * std::sqrt(u01(rng)), phi = 2.0 * kPi * u01(rng);
    const double h = surface(rho, phi) - 1.5 * kD;
    if (h <= 0.5 * kD) continue;
    const double z = 0.5 * kD + (h - 0.5 * kD) * u01(rng);
    p.centers.emplace_back(s.axis_x + rho * std::cos(phi), s.axis_y + rho * std::sin(phi), s.plate_z + z);
    p.radii.push_back(0.5 * kD * (0.9 + 0.2 * u01(rng)));
  }
  return p;
}

Surface cone(double angle_deg, double height) {
  const double t = std::tan(deg2rad(angle_deg));
  return [=](double rho, double) { return height - rho * t; };
}

// Cone plus an avalanche bulge in its top 7 d and a spread foot (10 deg) below 6 d.
Surface cone_with_lip_and_foot(double angle_deg, double height) {
  const double t = std::tan(deg2rad(angle_deg));
  const double rho_top = 7.0 * kD / t;          // where the cone is 7 d below its apex
  const double rho_foot = (height - 6.0 * kD) / t;  // where the cone is 6 d above the plate
  const double t_foot = std::tan(deg2rad(10.0));
  return [=](double rho, double) {
    if (rho < rho_top) {
      const double a = 0.5 * rho_top, q = (rho - a) / a;
      return height - rho * t + 2.5 * kD * (1.0 - q * q);
    }
    if (rho > rho_foot) return 6.0 * kD - (rho - rho_foot) * t_foot;
    return height - rho * t;
  };
}

AorMeasureOptions options_for(const PileSpec& s) {
  AorMeasureOptions o;
  o.axis_x_m = s.axis_x;
  o.axis_y_m = s.axis_y;
  o.plate_z_m = s.plate_z;
  return o;
}

AorMeasurement measure_cone(double angle_deg, PileSpec spec, double height = 40 * kD) {
  spec.rho_max = height / std::tan(deg2rad(angle_deg)) + 2 * kD;
  const Pile p = make_pile(cone(angle_deg, height), spec);
  return measure_angle_of_repose(p.centers, p.radii, options_for(spec));
}

bool contains(const std::vector<std::string>& v, const std::string& needle) {
  for (const auto& s : v)
    if (s.find(needle) != std::string::npos) return true;
  return false;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& w : v) s += "[" + w + "] ";
  return s;
}

// ------------------------------------------------------------------------------------------------

TEST(WelschLineFit, RejectsGrossOutliers) {
  std::vector<double> x, y;
  for (int i = 0; i < 40; ++i) {
    x.push_back(i);
    y.push_back(2.0 - 0.7 * i + ((i * 37) % 11 - 5) * 1e-3);  // small deterministic scatter
  }
  y[5] += 10.0;
  y[17] -= 8.0;
  y[30] += 6.0;
  const auto f = regolith::welsch_line_fit(x, y);
  EXPECT_TRUE(f.converged);
  EXPECT_NEAR(f.slope, -0.7, 1e-3);
  EXPECT_NEAR(f.intercept, 2.0, 2e-2);
  EXPECT_LT(f.weights[5], 1e-6);
  EXPECT_LT(f.weights[17], 1e-6);
  EXPECT_GT(f.weights[10], 0.5);
}

TEST(WelschLineFit, ExactLineIsReproduced) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{1, 3, 5, 7, 9};
  const auto f = regolith::welsch_line_fit(x, y);
  EXPECT_NEAR(f.slope, 2.0, 1e-12);
  EXPECT_NEAR(f.intercept, 1.0, 1e-12);
}

class CleanCone : public ::testing::TestWithParam<double> {};

TEST_P(CleanCone, RecoversAngleWithinHalfDegree) {
  const double alpha = GetParam();
  PileSpec spec;
  spec.seed = 11 + static_cast<unsigned>(alpha);
  const AorMeasurement m = measure_cone(alpha, spec);
  std::printf("clean cone %.0f deg: mean %.3f std %.3f profile %.3f (%d sides, %zu particles)\n", alpha, m.mean_deg,
              m.std_deg, m.profile_angle_deg, m.n_sides_fitted, m.n_particles);
  EXPECT_NEAR(m.mean_deg, alpha, 0.5);
  EXPECT_NEAR(m.profile_angle_deg, alpha, 0.5);
  EXPECT_EQ(m.n_sides_total, 72);
  EXPECT_EQ(m.n_sides_fitted, 72);
  EXPECT_EQ(m.side_angles_deg.size(), 72u);
  EXPECT_FALSE(m.crop_reduced);
  EXPECT_TRUE(m.warnings.empty()) << join(m.warnings);
  EXPECT_NEAR(m.d50_m, kD, 0.05 * kD);
  EXPECT_NEAR(m.crop_top_m, 10 * m.d50_m, 1e-12);
  EXPECT_NEAR(m.crop_bottom_m, 10 * m.d50_m, 1e-12);
  EXPECT_LT(m.std_deg, 1.5);
  EXPECT_TRUE(m.representative_fit_pos_valid);
  EXPECT_TRUE(m.representative_fit_neg_valid);
}

INSTANTIATE_TEST_SUITE_P(Angles, CleanCone, ::testing::Values(25.0, 35.0, 45.0));

class NoisyCone : public ::testing::TestWithParam<double> {};

TEST_P(NoisyCone, HalfDiameterSurfaceNoiseWithinOneDegree) {
  const double alpha = GetParam();
  PileSpec spec;
  spec.noise = 0.5 * kD;
  spec.seed = 101 + static_cast<unsigned>(alpha);
  const AorMeasurement m = measure_cone(alpha, spec);
  std::printf("noisy cone %.0f deg: mean %.3f std %.3f\n", alpha, m.mean_deg, m.std_deg);
  EXPECT_NEAR(m.mean_deg, alpha, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Angles, NoisyCone, ::testing::Values(25.0, 35.0, 45.0));

class LipAndFoot : public ::testing::TestWithParam<double> {};

TEST_P(LipAndFoot, CropRemovesBulgeAndFoot) {
  const double alpha = GetParam(), height = 40 * kD;
  PileSpec spec;
  spec.noise = 0.2 * kD;
  spec.seed = 202 + static_cast<unsigned>(alpha);
  spec.rho_max = (height - 6 * kD) / std::tan(deg2rad(alpha)) + 6 * kD / std::tan(deg2rad(10.0)) + kD;
  const Pile p = make_pile(cone_with_lip_and_foot(alpha, height), spec);
  const AorMeasurement m = measure_angle_of_repose(p.centers, p.radii, options_for(spec));
  // Plain least squares (a huge Welsch constant) shows the features matter: cropped it is still right,
  // uncropped the bulge and the foot pull it off (measured: 0.4, 1.6, 3.1 deg at 25, 35, 45 deg).
  AorMeasureOptions ls = options_for(spec);
  ls.welsch_c = 1e9;
  const AorMeasurement ls_cropped = measure_angle_of_repose(p.centers, p.radii, ls);
  ls.crop_top_d50 = 0.0;
  ls.crop_bottom_d50 = 0.0;
  const AorMeasurement ls_raw = measure_angle_of_repose(p.centers, p.radii, ls);
  AorMeasureOptions robust_raw = options_for(spec);
  robust_raw.crop_top_d50 = 0.0;
  robust_raw.crop_bottom_d50 = 0.0;
  const AorMeasurement raw = measure_angle_of_repose(p.centers, p.radii, robust_raw);
  std::printf("lip+foot %.0f deg: cropped %.3f (std %.3f); least squares cropped %.3f, uncropped %.3f; "
              "Welsch uncropped %.3f\n",
              alpha, m.mean_deg, m.std_deg, ls_cropped.mean_deg, ls_raw.mean_deg, raw.mean_deg);
  EXPECT_NEAR(m.mean_deg, alpha, 1.0);
  EXPECT_FALSE(m.crop_reduced);
  EXPECT_NEAR(ls_cropped.mean_deg, alpha, 1.0);
  EXPECT_GT(std::abs(ls_raw.mean_deg - alpha), std::abs(m.mean_deg - alpha));
  EXPECT_GT(std::abs(ls_raw.mean_deg - alpha), std::abs(ls_cropped.mean_deg - alpha));
}

INSTANTIATE_TEST_SUITE_P(Angles, LipAndFoot, ::testing::Values(25.0, 35.0, 45.0));

TEST(AorMeasure, LooseGrainsOnTheSlopeAreRejectedByWelsch) {
  PileSpec spec;
  spec.outlier_fraction = 0.02;
  spec.seed = 303;
  const AorMeasurement m = measure_cone(35.0, spec);
  std::printf("outliers 35 deg: mean %.3f std %.3f\n", m.mean_deg, m.std_deg);
  EXPECT_NEAR(m.mean_deg, 35.0, 1.0);
}

TEST(AorMeasure, AsymmetricPileReportsLargerSpread) {
  const double height = 40 * kD;
  PileSpec spec;
  spec.seed = 404;
  spec.rho_max = height / std::tan(deg2rad(29.0)) + 2 * kD;
  // Steeper (41 deg) towards +x, shallower (29 deg) towards -x.
  const Pile asym = make_pile(
      [&](double rho, double phi) { return height - rho * std::tan(deg2rad(35.0 + 6.0 * std::cos(phi))); }, spec);
  const AorMeasurement a = measure_angle_of_repose(asym.centers, asym.radii, options_for(spec));
  const AorMeasurement s = measure_cone(35.0, spec);
  std::printf("asymmetric: mean %.3f std %.3f; symmetric: mean %.3f std %.3f\n", a.mean_deg, a.std_deg, s.mean_deg,
              s.std_deg);
  EXPECT_GT(a.std_deg, 3.0);
  EXPECT_GT(a.std_deg, 4.0 * s.std_deg);
  EXPECT_NEAR(a.mean_deg, 35.0, 1.0);
  // The steep side (azimuth ~0) and the shallow side (azimuth ~pi) are both in the per-side list.
  double steep = 0, shallow = 90;
  for (const auto& f : a.sides) {
    if (std::abs(std::cos(f.azimuth_rad) - 1.0) < 1e-9) steep = f.angle_deg;
    if (std::abs(std::cos(f.azimuth_rad) + 1.0) < 1e-9) shallow = f.angle_deg;
  }
  EXPECT_NEAR(steep, 41.0, 1.0);
  EXPECT_NEAR(shallow, 29.0, 1.0);
}

TEST(AorMeasure, OffsetAxisAndRaisedPlate) {
  PileSpec spec;
  spec.axis_x = 0.12;
  spec.axis_y = -0.07;
  spec.plate_z = 0.25;
  spec.seed = 505;
  const AorMeasurement m = measure_cone(35.0, spec);
  EXPECT_NEAR(m.mean_deg, 35.0, 0.5);
  EXPECT_NEAR(m.pile_height_m, 40 * kD, 1.0 * kD);
  EXPECT_NEAR(m.fit_z_min_m, 0.25 + 10 * m.d50_m, 1e-12);
  EXPECT_TRUE(m.warnings.empty()) << join(m.warnings);

  // A wrong axis is noticed (centroid far from it) rather than silently giving a wrong answer.
  AorMeasureOptions wrong = options_for(spec);
  wrong.axis_x_m += 15 * kD;
  spec.rho_max = 40 * kD / std::tan(deg2rad(35.0)) + 2 * kD;
  const Pile p = make_pile(cone(35.0, 40 * kD), spec);
  const AorMeasurement w = measure_angle_of_repose(p.centers, p.radii, wrong);
  EXPECT_TRUE(contains(w.warnings, "centroid")) << join(w.warnings);
}

TEST(AorMeasure, SmallPileReducesCropAndSaysSo) {
  PileSpec spec;
  spec.seed = 606;
  const AorMeasurement m = measure_cone(35.0, spec, 15 * kD);
  std::printf("small pile: mean %.3f, crop top %.2f d + bottom %.2f d, warnings: %s\n", m.mean_deg,
              m.crop_top_m / m.d50_m, m.crop_bottom_m / m.d50_m, join(m.warnings).c_str());
  EXPECT_TRUE(m.crop_reduced);
  EXPECT_TRUE(contains(m.warnings, "crop reduced")) << join(m.warnings);
  EXPECT_LT(m.crop_top_m, 10 * m.d50_m);
  EXPECT_NEAR(m.crop_top_m, m.crop_bottom_m, 1e-12);
  EXPECT_NEAR(m.fit_z_max_m - m.fit_z_min_m, m.pile_height_m / 3.0, 1e-9);
  EXPECT_NEAR(m.mean_deg, 35.0, 1.0);
}

TEST(AorMeasure, CsvOutputsAndPlotScript) {
  PileSpec spec;
  spec.seed = 707;
  spec.noise = 0.2 * kD;
  const AorMeasurement m = measure_cone(35.0, spec);
  const std::string dir = ::testing::TempDir();
  const std::string prof = dir + "/aor_profile.csv", sec = dir + "/aor_section.csv", png = dir + "/aor_section.png";
  m.write_profile_csv(prof);
  m.write_section_csv(sec);

  std::ifstream in(prof);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "radius_m,height_m");
  std::size_t rows = 0;
  double r_prev = -1.0;
  while (std::getline(in, line)) {
    double r = 0, h = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &r, &h), 2) << line;
    EXPECT_GT(r, r_prev);
    r_prev = r;
    ++rows;
  }
  EXPECT_EQ(rows, m.profile.size());
  EXPECT_GT(rows, 40u);

  std::ifstream sin(sec);
  std::size_t surface = 0, fit = 0;
  bool header = false;
  while (std::getline(sin, line)) {
    if (line.rfind("kind,", 0) == 0) header = line == "kind,signed_radius_m,height_m,in_fit_band,weight";
    if (line.rfind("surface,", 0) == 0) ++surface;
    if (line.rfind("fit,", 0) == 0) ++fit;
  }
  EXPECT_TRUE(header);
  EXPECT_EQ(fit, 4u);
  EXPECT_EQ(surface, m.representative_points_pos.size() + m.representative_points_neg.size());

  // python3-matplotlib is a dependency of the package (scripts/install_deps.sh): missing, it fails.
  ASSERT_EQ(std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1"), 0)
      << "python3 with matplotlib is needed for scripts/plot_aor_section.py (scripts/install_deps.sh installs it)";
  const std::string cmd = std::string("/usr/bin/python3 ") + REGOLITH_SOURCE_DIR + "/scripts/plot_aor_section.py " +
                          sec + " " + png;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream pin(png, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  pin.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

// ------------------------------------------------------------------------------------------------ errors

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (...) {
    return "wrong exception type";
  }
  return "no exception";
}

TEST(AorMeasure, BadInputThrowsNamingTheField) {
  const std::vector<Eigen::Vector3d> c{{0, 0, 0.001}, {0.001, 0, 0.001}, {0, 0.001, 0.001}};
  const std::vector<double> r{5e-4, 5e-4, 5e-4};
  const AorMeasureOptions o;
  EXPECT_NE(error_of([&] { measure_angle_of_repose({}, {}, o); }).find("centers is empty"), std::string::npos);
  EXPECT_NE(error_of([&] { measure_angle_of_repose(c, {5e-4}, o); }).find("radii has 1 entries but centers has 3"),
            std::string::npos);
  auto cn = c;
  cn[1].y() = std::nan("");
  EXPECT_NE(error_of([&] { measure_angle_of_repose(cn, r, o); }).find("centers[1]"), std::string::npos);
  auto rn = r;
  rn[2] = std::nan("");
  EXPECT_NE(error_of([&] { measure_angle_of_repose(c, rn, o); }).find("radii[2]"), std::string::npos);
  rn[2] = -1e-3;
  EXPECT_NE(error_of([&] { measure_angle_of_repose(c, rn, o); }).find("radii[2]"), std::string::npos);
  AorMeasureOptions bad = o;
  bad.num_sections = 0;
  EXPECT_NE(error_of([&] { measure_angle_of_repose(c, r, bad); }).find("opt.num_sections"), std::string::npos);
  bad = o;
  bad.plate_z_m = std::nan("");
  EXPECT_NE(error_of([&] { measure_angle_of_repose(c, r, bad); }).find("opt.plate_z_m"), std::string::npos);
  bad = o;
  bad.welsch_c = 0.0;
  EXPECT_NE(error_of([&] { measure_angle_of_repose(c, r, bad); }).find("opt.welsch_c"), std::string::npos);
  bad = o;
  bad.plate_z_m = 1.0;  // every particle below the plate
  EXPECT_NE(error_of([&] { measure_angle_of_repose(c, r, bad); }).find("opt.plate_z_m"), std::string::npos);
  // A flat monolayer cannot be fitted: a runtime_error, not a silent number.
  EXPECT_THROW(measure_angle_of_repose(c, r, o), std::runtime_error);
}

}  // namespace
