#include "protocols/bekker_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace regolith {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string curve_name(const PressureSinkageCurve& c, std::size_t i) {
  return "curve " + std::to_string(i) + (c.label.empty() ? "" : " ('" + c.label + "')");
}

struct Point {
  double inv_b, z, lnz, p;
};

// Points of one curve inside the z range, validated.
std::vector<Point> points_of(const PressureSinkageCurve& c, std::size_t index, const BekkerFitOptions& opt,
                             const char* fn) {
  const std::string where = std::string(fn) + ": " + curve_name(c, index);
  if (c.sinkage.size() != c.pressure.size())
    throw std::invalid_argument(where + ": sinkage has " + std::to_string(c.sinkage.size()) +
                                " points but pressure has " + std::to_string(c.pressure.size()));
  if (!(std::isfinite(c.b) && c.b > 0)) throw std::invalid_argument(where + ": plate size b must be > 0 (got " + num(c.b) + ")");
  std::vector<Point> out;
  for (std::size_t i = 0; i < c.sinkage.size(); ++i) {
    const double z = c.sinkage[i], p = c.pressure[i];
    if (!std::isfinite(z) || z <= 0)
      throw std::invalid_argument(where + ": sinkage[" + std::to_string(i) + "] = " + num(z) +
                                  " m is not a positive finite number (z is measured downward from the "
                                  "undisturbed surface; drop points at or above it)");
    if (!std::isfinite(p)) throw std::invalid_argument(where + ": pressure[" + std::to_string(i) + "] is not finite");
    if (z < opt.z_min || (opt.z_max > 0 && z > opt.z_max)) continue;
    out.push_back({1.0 / c.b, z, std::log(z), p});
  }
  if (out.size() < 3)
    throw std::invalid_argument(where + ": needs at least 3 points with sinkage > 0" +
                                (opt.z_min > 0 || opt.z_max > 0 ? " inside the fit range" : std::string()) + ", has " +
                                std::to_string(out.size()));
  return out;
}

// For fixed n: least squares of p = A x^n with design columns given by `two` (k_c, k_phi) or one
// column (k). Returns SS_res and the coefficients.
struct LinearSolution {
  double sse = std::numeric_limits<double>::infinity();
  double a = 0, c = 0;  // (k_c, k_phi), or (0, k) for one column
};

LinearSolution solve_two(const std::vector<Point>& pts, double n) {
  double s11 = 0, s12 = 0, s22 = 0, y1 = 0, y2 = 0;
  for (const Point& q : pts) {
    const double zn = std::exp(n * q.lnz);
    const double u = zn * q.inv_b, v = zn;
    s11 += u * u;
    s12 += u * v;
    s22 += v * v;
    y1 += u * q.p;
    y2 += v * q.p;
  }
  LinearSolution s;
  const double det = s11 * s22 - s12 * s12;
  if (!(std::fabs(det) > 1e-14 * s11 * s22)) return s;
  s.a = (s22 * y1 - s12 * y2) / det;
  s.c = (s11 * y2 - s12 * y1) / det;
  double sse = 0;
  for (const Point& q : pts) {
    const double e = q.p - (s.a * q.inv_b + s.c) * std::exp(n * q.lnz);
    sse += e * e;
  }
  s.sse = sse;
  return s;
}

LinearSolution solve_one(const std::vector<Point>& pts, double n) {
  double s22 = 0, y2 = 0;
  for (const Point& q : pts) {
    const double zn = std::exp(n * q.lnz);
    s22 += zn * zn;
    y2 += zn * q.p;
  }
  LinearSolution s;
  if (!(s22 > 0)) return s;
  s.c = y2 / s22;
  double sse = 0;
  for (const Point& q : pts) {
    const double e = q.p - s.c * std::exp(n * q.lnz);
    sse += e * e;
  }
  s.sse = sse;
  return s;
}

// Minimises sse(n) over [lo, hi]: a scan, then golden-section search around the best node.
template <class F>
double minimise_n(F sse, double lo, double hi) {
  const int nodes = 400;
  double best = lo, best_v = std::numeric_limits<double>::infinity();
  const double h = (hi - lo) / nodes;
  for (int k = 0; k <= nodes; ++k) {
    const double n = lo + k * h, v = sse(n);
    if (v < best_v) best_v = v, best = n;
  }
  double a = std::max(lo, best - h), b = std::min(hi, best + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = sse(x1), f2 = sse(x2);
  for (int it = 0; it < 200 && (b - a) > 1e-13 * std::max(1.0, std::fabs(best)); ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - g * (b - a), f1 = sse(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + g * (b - a), f2 = sse(x2);
    }
  }
  const double m = 0.5 * (a + b);
  return sse(m) <= best_v ? m : best;
}

double total_ss(const std::vector<Point>& pts) {
  double mean = 0;
  for (const Point& q : pts) mean += q.p;
  mean /= double(pts.size());
  double ss = 0;
  for (const Point& q : pts) ss += (q.p - mean) * (q.p - mean);
  return ss;
}

void check_options(const BekkerFitOptions& o, const char* fn) {
  if (!(std::isfinite(o.n_min) && std::isfinite(o.n_max) && o.n_min > 0 && o.n_max > o.n_min))
    throw std::invalid_argument(std::string(fn) + ": n range must satisfy 0 < n_min < n_max (got " + num(o.n_min) +
                                ", " + num(o.n_max) + ")");
}

}  // namespace

double bekker_plate_size(const std::string& shape, double width) {
  if (!(std::isfinite(width) && width > 0))
    throw std::invalid_argument("plate width must be a positive finite number (got " + num(width) + " m)");
  if (shape == "circle") return 0.5 * width;
  if (shape == "square" || shape == "rectangle") return width;
  throw std::invalid_argument("plate shape '" + shape + "' is not one of circle, square, rectangle");
}

double BekkerFit::pressure(double b, double z) const { return (k_c / b + k_phi) * std::pow(z, n); }

BekkerSinglePlate fit_power_law(const PressureSinkageCurve& curve, const BekkerFitOptions& opt) {
  check_options(opt, "fit_power_law");
  const std::vector<Point> pts = points_of(curve, 0, opt, "fit_power_law");
  const double n = minimise_n([&](double x) { return solve_one(pts, x).sse; }, opt.n_min, opt.n_max);
  const LinearSolution s = solve_one(pts, n);
  BekkerSinglePlate r;
  r.label = curve.label;
  r.b = curve.b;
  r.k = s.c;
  r.n = n;
  r.points = pts.size();
  const double sst = total_ss(pts);
  r.r_squared = sst > 0 ? 1 - s.sse / sst : 0;
  r.rms_pa = std::sqrt(s.sse / double(pts.size()));
  return r;
}

BekkerFit fit_bekker(const std::vector<PressureSinkageCurve>& curves, const BekkerFitOptions& opt) {
  check_options(opt, "fit_bekker");
  if (curves.size() < 2)
    throw std::invalid_argument("fit_bekker: needs curves of at least two plate sizes to separate k_c from k_phi, got " +
                                std::to_string(curves.size()) + " curve(s)");
  std::vector<Point> pts;
  double bmin = std::numeric_limits<double>::infinity(), bmax = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const std::vector<Point> p = points_of(curves[i], i, opt, "fit_bekker");
    pts.insert(pts.end(), p.begin(), p.end());
    bmin = std::min(bmin, curves[i].b);
    bmax = std::max(bmax, curves[i].b);
  }
  if (!(bmax > bmin * (1 + 1e-6)))
    throw std::invalid_argument("fit_bekker: all curves have the same plate size b = " + num(bmin) +
                                " m: one plate size cannot separate k_c from k_phi (use two sizes)");

  const double n = minimise_n([&](double x) { return solve_two(pts, x).sse; }, opt.n_min, opt.n_max);
  const LinearSolution s = solve_two(pts, n);
  BekkerFit f;
  f.k_c = s.a;
  f.k_phi = s.c;
  f.n = n;
  f.points = pts.size();
  const double sst = total_ss(pts);
  f.r_squared = sst > 0 ? 1 - s.sse / sst : 0;
  f.rms_pa = std::sqrt(s.sse / double(pts.size()));

  // Jacobian of the model at the optimum: d/dk_c = z^n / b, d/dk_phi = z^n, d/dn = k z^n ln z.
  // k_c is scaled by the plate sizes' order (k_c / b is of the order of k_phi)
  const double bmean = 0.5 * (bmin + bmax);
  const double kscale = std::max({std::fabs(f.k_c), std::fabs(f.k_phi) * bmean, 1e-300});
  const Eigen::Vector3d sc(kscale, std::max(std::fabs(f.k_phi), kscale / bmean), std::max(std::fabs(n), 1e-3));
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
  for (const Point& q : pts) {
    const double zn = std::exp(n * q.lnz);
    // columns in parameters relative to their scale (well-conditioned for the pivoting)
    const Eigen::Vector3d g(zn * q.inv_b * sc(0), zn * sc(1), (f.k_c * q.inv_b + f.k_phi) * zn * q.lnz * sc(2));
    jtj += g * g.transpose();
  }
  if (pts.size() > 3) {
    const double s2 = s.sse / double(pts.size() - 3);
    Eigen::FullPivLU<Eigen::Matrix3d> lu(jtj);
    if (lu.isInvertible()) {
      const Eigen::Matrix3d cov = sc.asDiagonal() * (s2 * lu.inverse()) * sc.asDiagonal();
      f.k_c_std_error = std::sqrt(std::max(0.0, cov(0, 0)));
      f.k_phi_std_error = std::sqrt(std::max(0.0, cov(1, 1)));
      f.n_std_error = std::sqrt(std::max(0.0, cov(2, 2)));
    } else {
      f.warnings.push_back("the Jacobian is singular at the optimum: no standard errors");
    }
  } else {
    f.warnings.push_back("3 points for 3 parameters: no standard errors");
  }
  for (std::size_t i = 0; i < curves.size(); ++i) f.plates.push_back(fit_power_law(curves[i], opt));

  if (f.k_c < 0) f.warnings.push_back("k_c = " + num(f.k_c) + " < 0: the smaller plate gives the higher pressure");
  if (f.k_phi < 0) f.warnings.push_back("k_phi = " + num(f.k_phi) + " < 0 (not physical)");
  if (n <= opt.n_min * 1.0001 || n >= opt.n_max * 0.9999)
    f.warnings.push_back("n = " + num(n) + " is at the edge of its search range [" + num(opt.n_min) + ", " +
                         num(opt.n_max) + "]");
  return f;
}

}  // namespace regolith
