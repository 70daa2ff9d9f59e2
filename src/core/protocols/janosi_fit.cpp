#include "protocols/janosi_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace regolith {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

struct Pts {
  std::vector<double> j, tau;
};

Pts points_of(const ShearCurve& c, std::size_t index, const JanosiFitOptions& opt, const char* fn) {
  const std::string where =
      std::string(fn) + ": curve " + std::to_string(index) + (c.label.empty() ? "" : " ('" + c.label + "')");
  if (c.displacement.size() != c.shear_stress.size())
    throw std::invalid_argument(where + ": displacement has " + std::to_string(c.displacement.size()) +
                                " points but shear_stress has " + std::to_string(c.shear_stress.size()));
  std::size_t end = c.displacement.size();
  for (std::size_t i = 0; i < end; ++i) {
    if (!std::isfinite(c.displacement[i]) || c.displacement[i] < 0)
      throw std::invalid_argument(where + ": displacement[" + std::to_string(i) + "] = " + num(c.displacement[i]) +
                                  " m is not a finite number >= 0");
    if (!std::isfinite(c.shear_stress[i]))
      throw std::invalid_argument(where + ": shear_stress[" + std::to_string(i) + "] is not finite");
  }
  if (opt.up_to_peak && end > 0) {
    const auto peak = std::max_element(c.shear_stress.begin(), c.shear_stress.end());
    end = std::size_t(peak - c.shear_stress.begin()) + 1;
  }
  Pts p;
  bool any_positive = false;
  std::size_t with_j = 0;
  for (std::size_t i = 0; i < end; ++i) {
    p.j.push_back(c.displacement[i]);
    p.tau.push_back(c.shear_stress[i]);
    any_positive = any_positive || c.shear_stress[i] > 0;
    if (c.displacement[i] > 0) ++with_j;
  }
  if (with_j < 3)
    throw std::invalid_argument(where + ": needs at least 3 points with displacement > 0" +
                                (opt.up_to_peak ? std::string(" up to the peak") : std::string()) + ", has " +
                                std::to_string(with_j));
  if (!any_positive) throw std::invalid_argument(where + ": no positive shear stress");
  return p;
}

void check_options(const JanosiFitOptions& o, const char* fn) {
  if (!(std::isfinite(o.k_min) && std::isfinite(o.k_max) && o.k_min > 0 && o.k_max > o.k_min))
    throw std::invalid_argument(std::string(fn) + ": K range must satisfy 0 < k_min < k_max (got " + num(o.k_min) +
                                ", " + num(o.k_max) + ")");
  if (!(std::isfinite(o.tau_max) && o.tau_max >= 0))
    throw std::invalid_argument(std::string(fn) + ": tau_max must be >= 0 (0: fitted), got " + num(o.tau_max));
}

// Sum of squares at K with each curve's tau_max at its linear optimum (or fixed); fills tau_max.
double sse_at(const std::vector<Pts>& curves, double k, double fixed_tau, std::vector<double>& tau_max) {
  tau_max.assign(curves.size(), fixed_tau);
  double sse = 0;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const Pts& p = curves[c];
    if (fixed_tau <= 0) {
      double sff = 0, sft = 0;
      for (std::size_t i = 0; i < p.j.size(); ++i) {
        const double f = -std::expm1(-p.j[i] / k);
        sff += f * f;
        sft += f * p.tau[i];
      }
      tau_max[c] = sff > 0 ? sft / sff : 0;
    }
    for (std::size_t i = 0; i < p.j.size(); ++i) {
      const double e = p.tau[i] - tau_max[c] * -std::expm1(-p.j[i] / k);
      sse += e * e;
    }
  }
  return sse;
}

JanosiFit fit(const std::vector<Pts>& curves, const JanosiFitOptions& opt) {
  std::vector<double> tm;
  const double lo = std::log(opt.k_min), hi = std::log(opt.k_max);
  const auto sse = [&](double lk) { return sse_at(curves, std::exp(lk), opt.tau_max, tm); };
  const int nodes = 600;
  const double h = (hi - lo) / nodes;
  double best = lo, best_v = std::numeric_limits<double>::infinity();
  for (int n = 0; n <= nodes; ++n) {
    const double v = sse(lo + n * h);
    if (v < best_v) best_v = v, best = lo + n * h;
  }
  double a = std::max(lo, best - h), b = std::min(hi, best + h);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = sse(x1), f2 = sse(x2);
  for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = sse(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = sse(x2);
    }
  }
  double lk = 0.5 * (a + b);
  if (sse(lk) > best_v) lk = best;

  JanosiFit r;
  r.k = std::exp(lk);
  const double ss = sse_at(curves, r.k, opt.tau_max, r.tau_max);
  r.tau_max_fixed = opt.tau_max > 0;
  double sst = 0;
  std::size_t n = 0;
  for (const Pts& p : curves) {
    double mean = 0;
    for (double t : p.tau) mean += t;
    mean /= double(p.tau.size());
    for (double t : p.tau) sst += (t - mean) * (t - mean);
    n += p.tau.size();
  }
  r.points = n;
  r.r_squared = sst > 0 ? 1 - ss / sst : 0;
  r.rms_pa = std::sqrt(ss / double(n));

  // Jacobian: d/dK = -tau_max j / K^2 exp(-j/K); d/dtau_max_c = 1 - exp(-j/K) on curve c.
  const std::size_t m = r.tau_max_fixed ? 1 : 1 + curves.size();
  const auto scale_tau = [&](std::size_t c) { return std::max(std::fabs(r.tau_max[c]), 1e-300); };
  Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(Eigen::Index(m), Eigen::Index(m));
  for (std::size_t c = 0; c < curves.size(); ++c)
    for (std::size_t i = 0; i < curves[c].j.size(); ++i) {
      const double j = curves[c].j[i], e = std::exp(-j / r.k);
      // in parameters relative to their values (K / K*, tau_max / tau_max*): J^T J of well-scaled
      // columns, so that the pivoting does not take it for singular
      Eigen::VectorXd gr = Eigen::VectorXd::Zero(Eigen::Index(m));
      gr(0) = -r.tau_max[c] * j / r.k * e;
      if (!r.tau_max_fixed) gr(Eigen::Index(1 + c)) = (1 - e) * scale_tau(c);
      jtj += gr * gr.transpose();
    }
  r.tau_max_std_error.assign(curves.size(), 0.0);
  if (n > m) {
    const double s2 = ss / double(n - m);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(jtj);
    if (lu.isInvertible()) {
      const Eigen::MatrixXd cov = s2 * lu.inverse();
      r.k_std_error = r.k * std::sqrt(std::max(0.0, cov(0, 0)));
      if (!r.tau_max_fixed)
        for (std::size_t c = 0; c < curves.size(); ++c)
          r.tau_max_std_error[c] =
              scale_tau(c) * std::sqrt(std::max(0.0, cov(Eigen::Index(1 + c), Eigen::Index(1 + c))));
    } else {
      r.warnings.push_back("the Jacobian is singular at the optimum: no standard errors");
    }
  }
  if (lk <= lo + 1e-9 || lk >= hi - 1e-9)
    r.warnings.push_back("K = " + num(r.k) + " m is at the edge of its search range [" + num(opt.k_min) + ", " +
                         num(opt.k_max) + "] m");
  return r;
}

}  // namespace

double JanosiFit::shear_stress(double j, std::size_t curve) const {
  return tau_max.at(curve) * -std::expm1(-j / k);
}

JanosiFit fit_janosi(const ShearCurve& curve, const JanosiFitOptions& opt) {
  check_options(opt, "fit_janosi");
  return fit({points_of(curve, 0, opt, "fit_janosi")}, opt);
}

JanosiFit fit_janosi_shared(const std::vector<ShearCurve>& curves, const JanosiFitOptions& opt) {
  check_options(opt, "fit_janosi_shared");
  if (curves.empty()) throw std::invalid_argument("fit_janosi_shared: no curves");
  if (opt.tau_max > 0)
    throw std::invalid_argument("fit_janosi_shared: tau_max is fitted per curve; give tau_max = 0");
  std::vector<Pts> pts;
  for (std::size_t i = 0; i < curves.size(); ++i) pts.push_back(points_of(curves[i], i, opt, "fit_janosi_shared"));
  return fit(pts, opt);
}

ShearEnvelopeFit fit_shear_envelope(const std::vector<double>& s, const std::vector<double>& t, bool cohesionless) {
  const std::string fn = "fit_shear_envelope";
  if (s.size() != t.size())
    throw std::invalid_argument(fn + ": shear_strength_pa has " + std::to_string(t.size()) +
                                " entries but normal_stress_pa has " + std::to_string(s.size()));
  const std::size_t need = cohesionless ? 1 : 2;
  if (s.size() < need)
    throw std::invalid_argument(fn + ": normal_stress_pa needs at least " + std::to_string(need) + " tests, got " +
                                std::to_string(s.size()));
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i]) || s[i] <= 0)
      throw std::invalid_argument(fn + ": normal_stress_pa[" + std::to_string(i) + "] must be finite and > 0 (got " +
                                  num(s[i]) + ")");
    if (!std::isfinite(t[i]) || t[i] <= 0)
      throw std::invalid_argument(fn + ": shear_strength_pa[" + std::to_string(i) + "] must be finite and > 0 (got " +
                                  num(t[i]) + ")");
  }
  const std::size_t n = s.size();
  double slope = 0, c = 0, se_slope = 0, se_c = 0, sse = 0;
  if (cohesionless) {
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) sxx += s[i] * s[i], sxy += s[i] * t[i];
    slope = sxy / sxx;
    for (std::size_t i = 0; i < n; ++i) sse += (t[i] - slope * s[i]) * (t[i] - slope * s[i]);
    if (n > 1) se_slope = std::sqrt(sse / double(n - 1) / sxx);
  } else {
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) mx += s[i], my += t[i];
    mx /= double(n), my /= double(n);
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) sxx += (s[i] - mx) * (s[i] - mx), sxy += (s[i] - mx) * (t[i] - my);
    if (!(sxx > 1e-20 * mx * mx))
      throw std::invalid_argument(fn + ": normal_stress_pa needs at least two distinct values to fit both c and phi "
                                       "(or fit with c = 0)");
    slope = sxy / sxx;
    c = my - slope * mx;
    for (std::size_t i = 0; i < n; ++i) sse += (t[i] - c - slope * s[i]) * (t[i] - c - slope * s[i]);
    if (n > 2) {
      const double s2 = sse / double(n - 2);
      se_slope = std::sqrt(s2 / sxx);
      se_c = std::sqrt(s2 * (1.0 / double(n) + mx * mx / sxx));
    }
  }
  if (!(slope > 0))
    throw std::runtime_error(fn + ": fitted slope tan(phi) = " + num(slope) +
                             " <= 0: the shear strength does not grow with the normal stress");
  ShearEnvelopeFit f;
  MohrCoulombFit& e = f.envelope;
  e.c_pa = c;
  e.phi_deg = std::atan(slope) * kRadToDeg;
  e.np = mohr_coulomb_np(e.phi_deg);
  e.intercept_pa = 2 * c * std::sqrt(e.np);
  e.cohesion_fixed_zero = cohesionless;
  double mean = 0;
  for (double v : t) mean += v;
  mean /= double(n);
  double sst = 0;
  for (double v : t) sst += (v - mean) * (v - mean);
  e.r_squared = sst > 0 ? 1 - sse / sst : (sse == 0 ? 1 : 0);
  e.rms_residual_pa = std::sqrt(sse / double(n));
  if (c < -1e-9 * std::max(1.0, mean))
    e.warnings.push_back("fitted cohesion c = " + num(c) +
                         " Pa is negative (not physical; the envelope is curved or the data scatter)");
  if (!cohesionless && n == 2) e.warnings.push_back("2 points for 2 parameters: no standard errors");
  f.c_std_error_pa = se_c;
  f.phi_std_error_deg = se_slope / (1 + slope * slope) * kRadToDeg;
  f.normal_stress_pa = s;
  f.shear_strength_pa = t;
  return f;
}

}  // namespace regolith
