#include "protocols/aor_measure.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "io/yaml_section.hpp"

namespace regolith {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) {
    const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
    m = 0.5 * (m + lower);
  }
  return m;
}

[[noreturn]] void bad_option(const std::string& field, const std::string& why) {
  throw std::invalid_argument("measure_angle_of_repose: opt." + field + " " + why);
}

void check_options(const AorMeasureOptions& o) {
  if (!std::isfinite(o.axis_x_m)) bad_option("axis_x_m", "is not finite");
  if (!std::isfinite(o.axis_y_m)) bad_option("axis_y_m", "is not finite");
  if (!std::isfinite(o.plate_z_m)) bad_option("plate_z_m", "is not finite");
  if (!std::isfinite(o.d50_m) || o.d50_m < 0.0) bad_option("d50_m", "must be finite and >= 0 (0 = estimate)");
  if (o.num_sections < 1) bad_option("num_sections", "must be >= 1");
  if (!std::isfinite(o.section_half_thickness_d50) || o.section_half_thickness_d50 <= 0.0)
    bad_option("section_half_thickness_d50", "must be finite and > 0");
  if (!std::isfinite(o.bin_width_d50) || o.bin_width_d50 <= 0.0)
    bad_option("bin_width_d50", "must be finite and > 0");
  if (!std::isfinite(o.crop_top_d50) || o.crop_top_d50 < 0.0)
    bad_option("crop_top_d50", "must be finite and >= 0");
  if (!std::isfinite(o.crop_bottom_d50) || o.crop_bottom_d50 < 0.0)
    bad_option("crop_bottom_d50", "must be finite and >= 0");
  if (!(o.min_fit_fraction > 0.0 && o.min_fit_fraction <= 1.0))
    bad_option("min_fit_fraction", "must be in (0, 1]");
  if (!std::isfinite(o.welsch_c) || o.welsch_c <= 0.0) bad_option("welsch_c", "must be finite and > 0");
  if (o.max_iterations < 1) bad_option("max_iterations", "must be >= 1");
  if (!std::isfinite(o.tolerance) || o.tolerance < 0.0) bad_option("tolerance", "must be finite and >= 0");
  if (o.min_points_per_side < 2) bad_option("min_points_per_side", "must be >= 2");
}

// One weighted least-squares line; returns false when the weighted x spread is degenerate.
bool weighted_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w,
                   double& slope, double& intercept) {
  double sw = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sw += w[i];
    sx += w[i] * x[i];
    sy += w[i] * y[i];
  }
  if (!(sw > 0.0)) return false;
  const double mx = sx / sw, my = sy / sw;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - mx;
    sxx += w[i] * dx * dx;
    sxy += w[i] * dx * (y[i] - my);
  }
  // Degenerate when (weighted) all x coincide.
  double xr = 0.0;
  for (double xi : x) xr = std::max(xr, std::abs(xi - mx));
  if (!(sxx > 1e-24 * sw * (xr * xr + 1e-300))) return false;
  slope = sxy / sxx;
  intercept = my - slope * mx;
  return true;
}

struct SideData {
  std::vector<double> height;  // per bin; -inf = empty
};

struct ProfileFit {
  bool ok = false;
  WelschLineFit line;
  std::vector<char> used;  // per input point: part of the final fit
  std::vector<double> x;   // the points of the final fit
};

// Fit one profile (points r ascending, h) in the band zmin <= height <= zmax. Selecting points by their
// own height truncates the noise at the band edges (noisy-high points drop out at the top, noisy-low
// ones at the bottom) and flattens the line. So the height band only seeds the fit: it is then turned
// into a radial window through the fitted line, r(zmax) .. r(zmin), and the line refitted on every
// point in that window, whatever its height (Welsch downweights the ones that stick out).
ProfileFit fit_profile(const std::vector<double>& r, const std::vector<double>& h, double zmin, double zmax,
                       const AorMeasureOptions& opt) {
  ProfileFit pf;
  const auto select = [&](const std::vector<char>& used, std::vector<double>& x, std::vector<double>& y) {
    x.clear();
    y.clear();
    for (std::size_t i = 0; i < r.size(); ++i)
      if (used[i]) {
        x.push_back(r[i]);
        y.push_back(h[i]);
      }
    bool spread = false;
    for (double xi : x) spread = spread || xi != x.front();
    return static_cast<int>(x.size()) >= opt.min_points_per_side && spread;
  };
  std::vector<char> used(r.size(), 0);
  for (std::size_t i = 0; i < r.size(); ++i) used[i] = h[i] >= zmin && h[i] <= zmax;
  std::vector<double> x, y;
  if (!select(used, x, y)) return pf;
  pf.line = welsch_line_fit(x, y, opt.welsch_c, opt.max_iterations, opt.tolerance, 0.0);
  pf.used = used;
  pf.x = x;
  pf.ok = true;
  for (int pass = 0; pass < 3 && pf.line.slope < 0.0; ++pass) {
    const double ra = (zmax - pf.line.intercept) / pf.line.slope, rb = (zmin - pf.line.intercept) / pf.line.slope;
    std::vector<char> win(r.size(), 0);
    for (std::size_t i = 0; i < r.size(); ++i) win[i] = r[i] >= ra && r[i] <= rb;
    if (win == pf.used) break;
    if (!select(win, x, y)) break;
    pf.line = welsch_line_fit(x, y, opt.welsch_c, opt.max_iterations, opt.tolerance, 0.0);
    pf.used = win;
    pf.x = x;
  }
  return pf;
}

}  // namespace

WelschLineFit welsch_line_fit(const std::vector<double>& x, const std::vector<double>& y, double welsch_c,
                              int max_iterations, double tolerance, double scale_floor) {
  if (x.size() != y.size())
    throw std::invalid_argument("welsch_line_fit: y has " + std::to_string(y.size()) + " entries but x has " +
                                std::to_string(x.size()));
  if (x.size() < 2) throw std::invalid_argument("welsch_line_fit: x needs at least 2 points");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) throw std::invalid_argument("welsch_line_fit: x[" + std::to_string(i) + "] is not finite");
    if (!std::isfinite(y[i])) throw std::invalid_argument("welsch_line_fit: y[" + std::to_string(i) + "] is not finite");
  }
  if (!(welsch_c > 0.0)) throw std::invalid_argument("welsch_line_fit: welsch_c must be > 0");

  WelschLineFit f;
  f.weights.assign(x.size(), 1.0);
  if (!weighted_line(x, y, f.weights, f.slope, f.intercept))
    throw std::invalid_argument("welsch_line_fit: x values are all equal");

  double ymax = 0.0;
  for (double yi : y) ymax = std::max(ymax, std::abs(yi));
  const double tiny = 1e-12 * std::max(1.0, ymax);

  // The robust scale is re-estimated during the first kScaleUpdates iterations only (the OLS start is
  // biased by outliers, so its residual scale is too); afterwards it is held fixed, which makes IRLS
  // a monotone descent of the Welsch objective and avoids the limit cycles a median-based scale
  // re-estimated forever can cause.
  constexpr int kScaleUpdates = 5;
  std::vector<double> r(x.size()), absdev(x.size());
  for (int it = 1; it <= std::max(1, max_iterations); ++it) {
    for (std::size_t i = 0; i < x.size(); ++i) r[i] = y[i] - (f.intercept + f.slope * x[i]);
    if (it <= kScaleUpdates) {
      const double med = median_of(r);
      for (std::size_t i = 0; i < x.size(); ++i) absdev[i] = std::abs(r[i] - med);
      f.scale = std::max({1.4826 * median_of(absdev), scale_floor, tiny});
    }
    const double cs = welsch_c * f.scale;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double u = r[i] / cs;
      f.weights[i] = std::exp(-u * u);
    }
    double b = f.slope, a = f.intercept;
    if (!weighted_line(x, y, f.weights, b, a)) break;  // keep the last good line
    const bool small = std::abs(b - f.slope) <= tolerance * (1.0 + std::abs(b)) &&
                       std::abs(a - f.intercept) <= tolerance * (1.0 + std::abs(a));
    f.slope = b;
    f.intercept = a;
    f.iterations = it;
    if (small && it >= std::min(kScaleUpdates, max_iterations)) {
      f.converged = true;
      break;
    }
  }
  // Final weights consistent with the final line.
  for (std::size_t i = 0; i < x.size(); ++i) r[i] = y[i] - (f.intercept + f.slope * x[i]);
  const double cs = welsch_c * f.scale;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double u = r[i] / cs;
    f.weights[i] = std::exp(-u * u);
  }
  return f;
}

AorMeasurement measure_angle_of_repose(const std::vector<Eigen::Vector3d>& centers, const std::vector<double>& radii,
                                       const AorMeasureOptions& opt) {
  // ---------------------------------------------------------------- validation
  if (centers.empty()) throw std::invalid_argument("measure_angle_of_repose: centers is empty");
  if (radii.size() != centers.size())
    throw std::invalid_argument("measure_angle_of_repose: radii has " + std::to_string(radii.size()) +
                                " entries but centers has " + std::to_string(centers.size()));
  for (std::size_t i = 0; i < centers.size(); ++i) {
    if (!centers[i].allFinite())
      throw std::invalid_argument("measure_angle_of_repose: centers[" + std::to_string(i) + "] is not finite");
    if (!std::isfinite(radii[i]) || radii[i] <= 0.0)
      throw std::invalid_argument("measure_angle_of_repose: radii[" + std::to_string(i) +
                                  "] must be finite and > 0 (got " + number_text(radii[i], 4) + ")");
  }
  check_options(opt);

  AorMeasurement m;
  m.n_particles = centers.size();
  m.n_sections = opt.num_sections;
  m.n_sides_total = 2 * opt.num_sections;
  m.d50_m = opt.d50_m > 0.0 ? opt.d50_m : 2.0 * median_of(radii);
  const double d50 = m.d50_m;
  const double half = opt.section_half_thickness_d50 * d50;
  const double bw = opt.bin_width_d50 * d50;

  // ---------------------------------------------------------------- surface per half-profile
  const int ns = opt.num_sections;
  std::vector<double> cs(static_cast<std::size_t>(ns)), sn(static_cast<std::size_t>(ns));
  for (int k = 0; k < ns; ++k) {
    const double az = kPi * k / ns;
    cs[static_cast<std::size_t>(k)] = std::cos(az);
    sn[static_cast<std::size_t>(k)] = std::sin(az);
  }
  double rho_max = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < centers.size(); ++i) {
    if (centers[i].z() + radii[i] <= opt.plate_z_m) continue;
    const double dx = centers[i].x() - opt.axis_x_m, dy = centers[i].y() - opt.axis_y_m;
    rho_max = std::max(rho_max, std::hypot(dx, dy));
    cx += dx;
    cy += dy;
    ++m.n_particles_above_plate;
  }
  if (m.n_particles_above_plate == 0)
    throw std::invalid_argument("measure_angle_of_repose: no particle top lies above opt.plate_z_m = " +
                                number_text(opt.plate_z_m, 4));
  const double off = std::hypot(cx, cy) / static_cast<double>(m.n_particles_above_plate);
  if (off > 5.0 * d50)
    m.warnings.push_back("the particles' horizontal centroid is " + number_text(off / d50, 3) +
                         " d50 from the given axis (axis_x_m, axis_y_m): check the axis");

  const std::size_t nbins = static_cast<std::size_t>(std::floor(rho_max / bw)) + 1;
  const double ninf = -std::numeric_limits<double>::infinity();
  std::vector<SideData> sides(static_cast<std::size_t>(2 * ns));
  for (auto& s : sides) s.height.assign(nbins, ninf);
  for (std::size_t i = 0; i < centers.size(); ++i) {
    const double top = centers[i].z() + radii[i];
    if (top <= opt.plate_z_m) continue;
    const double dx = centers[i].x() - opt.axis_x_m, dy = centers[i].y() - opt.axis_y_m;
    for (int k = 0; k < ns; ++k) {
      const double c = cs[static_cast<std::size_t>(k)], s = sn[static_cast<std::size_t>(k)];
      const double t = -dx * s + dy * c;
      if (std::abs(t) > half) continue;
      const double along = dx * c + dy * s;
      const int side = along >= 0.0 ? 0 : 1;
      std::size_t b = static_cast<std::size_t>(std::abs(along) / bw);
      if (b >= nbins) b = nbins - 1;
      double& h = sides[static_cast<std::size_t>(2 * k + side)].height[b];
      h = std::max(h, top);
    }
  }

  // ---------------------------------------------------------------- crop band
  double apex = ninf;
  for (const auto& s : sides)
    for (double h : s.height) apex = std::max(apex, h);
  if (!std::isfinite(apex)) {
    // Every particle above the plate lies outside every slab: impossible for a connected pile, but
    // possible for a sparse input; fall back to the global top.
    for (std::size_t i = 0; i < centers.size(); ++i) apex = std::max(apex, centers[i].z() + radii[i]);
  }
  m.apex_z_m = apex;
  m.pile_height_m = apex - opt.plate_z_m;
  double ct = opt.crop_top_d50 * d50, cb = opt.crop_bottom_d50 * d50;
  const double allowed = (1.0 - opt.min_fit_fraction) * m.pile_height_m;
  if (ct + cb > allowed) {
    const double f = (ct + cb) > 0.0 ? allowed / (ct + cb) : 0.0;
    m.warnings.push_back("pile height " + number_text(m.pile_height_m, 4) + " m = " + number_text(m.pile_height_m / d50, 3) +
                         " d50 is too small for the requested crop (top " + number_text(opt.crop_top_d50, 3) +
                         " d50 + bottom " + number_text(opt.crop_bottom_d50, 3) + " d50); crop reduced to top " +
                         number_text(ct * f / d50, 3) + " d50 + bottom " + number_text(cb * f / d50, 3) + " d50");
    ct *= f;
    cb *= f;
    m.crop_reduced = true;
  }
  m.crop_top_m = ct;
  m.crop_bottom_m = cb;
  m.fit_z_min_m = opt.plate_z_m + cb;
  m.fit_z_max_m = apex - ct;

  // ---------------------------------------------------------------- per-side robust fits
  std::vector<int> fit_index(sides.size(), -1);
  std::vector<std::vector<char>> side_used(sides.size());        // per bin
  std::vector<std::vector<double>> side_weights(sides.size());   // per bin
  int rising = 0, not_converged = 0;
  for (int k = 0; k < ns; ++k) {
    for (int side = 0; side < 2; ++side) {
      const std::size_t si = static_cast<std::size_t>(2 * k + side);
      std::vector<double> r, h;
      std::vector<std::size_t> bin;
      for (std::size_t b = 0; b < nbins; ++b) {
        if (!std::isfinite(sides[si].height[b])) continue;
        r.push_back((static_cast<double>(b) + 0.5) * bw);
        h.push_back(sides[si].height[b]);
        bin.push_back(b);
      }
      const ProfileFit pf = fit_profile(r, h, m.fit_z_min_m, m.fit_z_max_m, opt);
      if (!pf.ok) {
        ++m.n_sides_skipped;
        continue;
      }
      const WelschLineFit& lf = pf.line;
      AorSideFit f;
      f.section = k;
      f.side = side == 0 ? +1 : -1;
      f.azimuth_rad = kPi * k / ns + (side == 0 ? 0.0 : kPi);
      f.slope = lf.slope;
      f.intercept_m = lf.intercept;
      f.angle_deg = std::atan(std::abs(lf.slope)) * kRadToDeg;
      f.r_min_m = *std::min_element(pf.x.begin(), pf.x.end());
      f.r_max_m = *std::max_element(pf.x.begin(), pf.x.end());
      f.n_points = static_cast<int>(pf.x.size());
      for (double w : lf.weights) f.n_inliers += w > 0.5 ? 1 : 0;
      f.iterations = lf.iterations;
      f.converged = lf.converged;
      if (lf.slope > 0.0) ++rising;
      if (!lf.converged) ++not_converged;
      fit_index[si] = static_cast<int>(m.sides.size());
      side_used[si].assign(nbins, 0);
      side_weights[si].assign(nbins, 0.0);
      for (std::size_t i = 0, j = 0; i < r.size(); ++i) {
        if (!pf.used[i]) continue;
        side_used[si][bin[i]] = 1;
        side_weights[si][bin[i]] = lf.weights[j++];
      }
      m.sides.push_back(f);
      m.side_angles_deg.push_back(f.angle_deg);
    }
  }
  m.n_sides_fitted = static_cast<int>(m.sides.size());
  if (m.n_sides_skipped > 0)
    m.warnings.push_back(std::to_string(m.n_sides_skipped) + " of " + std::to_string(m.n_sides_total) +
                         " sides skipped: fewer than " + std::to_string(opt.min_points_per_side) +
                         " surface bins in the fit band");
  if (rising > 0)
    m.warnings.push_back(std::to_string(rising) +
                         " fitted sides have a surface that rises away from the axis: check the axis");
  if (not_converged > 0)
    m.warnings.push_back(std::to_string(not_converged) + " side fits reached opt.max_iterations = " +
                         std::to_string(opt.max_iterations) + " without converging");
  if (m.sides.empty()) {
    std::string msg = "measure_angle_of_repose: no side could be fitted (pile height " + number_text(m.pile_height_m, 4) +
                      " m, fit band " + number_text(m.fit_z_min_m, 4) + " .. " + number_text(m.fit_z_max_m, 4) + " m)";
    throw std::runtime_error(msg);
  }

  double sum = 0.0;
  for (double a : m.side_angles_deg) sum += a;
  m.mean_deg = sum / static_cast<double>(m.side_angles_deg.size());
  double ss = 0.0;
  for (double a : m.side_angles_deg) ss += (a - m.mean_deg) * (a - m.mean_deg);
  m.std_deg = m.side_angles_deg.size() > 1 ? std::sqrt(ss / static_cast<double>(m.side_angles_deg.size() - 1)) : 0.0;

  // ---------------------------------------------------------------- averaged profile
  const std::size_t min_count = std::max<std::size_t>(1, sides.size() / 4);
  std::vector<double> px, py;
  for (std::size_t b = 0; b < nbins; ++b) {
    double s = 0.0;
    std::size_t n = 0;
    for (const auto& sd : sides) {
      if (std::isfinite(sd.height[b])) {
        s += sd.height[b];
        ++n;
      }
    }
    if (n < min_count) continue;
    const double r = (static_cast<double>(b) + 0.5) * bw, h = s / static_cast<double>(n);
    m.profile.emplace_back(r, h);
    px.push_back(r);
    py.push_back(h);
  }
  m.profile_angle_deg = std::numeric_limits<double>::quiet_NaN();
  const ProfileFit apf = fit_profile(px, py, m.fit_z_min_m, m.fit_z_max_m, opt);
  if (apf.ok) {
    m.profile_angle_deg = std::atan(std::abs(apf.line.slope)) * kRadToDeg;
  } else {
    m.warnings.push_back("averaged profile has too few points in the fit band; profile_angle_deg is NaN");
  }

  // ---------------------------------------------------------------- representative section
  double best = std::numeric_limits<double>::infinity();
  int best_count = 0;
  for (int k = 0; k < ns; ++k) {
    const int ip = fit_index[static_cast<std::size_t>(2 * k)], in = fit_index[static_cast<std::size_t>(2 * k + 1)];
    const int count = (ip >= 0 ? 1 : 0) + (in >= 0 ? 1 : 0);
    if (count == 0) continue;
    double a = 0.0;
    if (ip >= 0) a += m.sides[static_cast<std::size_t>(ip)].angle_deg;
    if (in >= 0) a += m.sides[static_cast<std::size_t>(in)].angle_deg;
    const double dev = std::abs(a / count - m.mean_deg);
    if (count > best_count || (count == best_count && dev < best)) {
      best_count = count;
      best = dev;
      m.representative_section = k;
    }
  }
  if (m.representative_section >= 0) {
    const int k = m.representative_section;
    m.representative_azimuth_rad = kPi * k / ns;
    for (int side = 0; side < 2; ++side) {
      const std::size_t si = static_cast<std::size_t>(2 * k + side);
      auto& pts = side == 0 ? m.representative_points_pos : m.representative_points_neg;
      const int fi = fit_index[si];
      for (std::size_t b = 0; b < nbins; ++b) {
        const double h = sides[si].height[b];
        if (!std::isfinite(h)) continue;
        AorSurfacePoint p;
        p.radius_m = (static_cast<double>(b) + 0.5) * bw;
        p.height_m = h;
        if (fi >= 0) {
          p.in_fit_band = side_used[si][b] != 0;
          p.weight = side_weights[si][b];
        }
        pts.push_back(p);
      }
      if (fi >= 0) {
        if (side == 0) {
          m.representative_fit_pos = m.sides[static_cast<std::size_t>(fi)];
          m.representative_fit_pos_valid = true;
        } else {
          m.representative_fit_neg = m.sides[static_cast<std::size_t>(fi)];
          m.representative_fit_neg_valid = true;
        }
      }
    }
  }
  return m;
}

void AorMeasurement::write_profile_csv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("write_profile_csv: cannot open '" + path + "' for writing");
  out << "radius_m,height_m\n" << std::setprecision(10);
  for (const auto& p : profile) out << p.first << ',' << p.second << '\n';
  if (!out) throw std::runtime_error("write_profile_csv: write to '" + path + "' failed");
}

void AorMeasurement::write_section_csv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("write_section_csv: cannot open '" + path + "' for writing");
  out << std::setprecision(10);
  out << "# regolith angle-of-repose section\n";
  out << "# section=" << representative_section << " azimuth_deg=" << representative_azimuth_rad * kRadToDeg
      << " mean_deg=" << mean_deg << " std_deg=" << std_deg << " n_sides=" << n_sides_fitted
      << " d50_m=" << d50_m << " fit_z_min_m=" << fit_z_min_m << " fit_z_max_m=" << fit_z_max_m
      << " crop_reduced=" << (crop_reduced ? 1 : 0) << '\n';
  const auto meta = [&](const char* name, bool valid, const AorSideFit& f) {
    out << "# " << name << " valid=" << (valid ? 1 : 0);
    if (valid)
      out << " slope=" << f.slope << " intercept_m=" << f.intercept_m << " angle_deg=" << f.angle_deg
          << " r_min_m=" << f.r_min_m << " r_max_m=" << f.r_max_m;
    out << '\n';
  };
  meta("fit_pos", representative_fit_pos_valid, representative_fit_pos);
  meta("fit_neg", representative_fit_neg_valid, representative_fit_neg);
  out << "kind,signed_radius_m,height_m,in_fit_band,weight\n";
  for (const auto& p : representative_points_pos)
    out << "surface," << p.radius_m << ',' << p.height_m << ',' << (p.in_fit_band ? 1 : 0) << ',' << p.weight << '\n';
  for (const auto& p : representative_points_neg)
    out << "surface," << -p.radius_m << ',' << p.height_m << ',' << (p.in_fit_band ? 1 : 0) << ',' << p.weight
        << '\n';
  const auto line = [&](bool valid, const AorSideFit& f, double sign) {
    if (!valid) return;
    for (double r : {f.r_min_m, f.r_max_m})
      out << "fit," << sign * r << ',' << f.intercept_m + f.slope * r << ",1,1\n";
  };
  line(representative_fit_pos_valid, representative_fit_pos, +1.0);
  line(representative_fit_neg_valid, representative_fit_neg, -1.0);
  if (!out) throw std::runtime_error("write_section_csv: write to '" + path + "' failed");
}

}  // namespace regolith
