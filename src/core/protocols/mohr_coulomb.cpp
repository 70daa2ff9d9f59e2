#include "protocols/mohr_coulomb.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void validate(const char* fn, const std::vector<double>& s3, const std::vector<double>& q) {
  const std::string f = fn;
  if (s3.size() != q.size())
    throw std::invalid_argument(f + ": peak_deviatoric_pa has " + std::to_string(q.size()) +
                                " entries but confining_stress_pa has " + std::to_string(s3.size()));
  if (s3.size() < 2)
    throw std::invalid_argument(f + ": confining_stress_pa needs at least 2 tests, got " +
                                std::to_string(s3.size()));
  for (std::size_t i = 0; i < s3.size(); ++i) {
    if (!std::isfinite(s3[i]) || s3[i] <= 0.0)
      throw std::invalid_argument(f + ": confining_stress_pa[" + std::to_string(i) + "] must be finite and > 0 (got " +
                                  num(s3[i]) + ")");
    if (!std::isfinite(q[i]) || q[i] <= 0.0)
      throw std::invalid_argument(f + ": peak_deviatoric_pa[" + std::to_string(i) + "] must be finite and > 0 (got " +
                                  num(q[i]) + ")");
  }
}

void finish(MohrCoulombFit& fit, const std::vector<double>& s3, const std::vector<double>& q) {
  fit.phi_deg = mohr_coulomb_phi_deg(fit.np);
  fit.c_pa = fit.intercept_pa / (2.0 * std::sqrt(fit.np));
  const std::size_t n = s3.size();
  double mean1 = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean1 += s3[i] + q[i];
  mean1 /= static_cast<double>(n);
  double ss_res = 0.0, ss_tot = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double s1 = s3[i] + q[i];
    const double e = s1 - (fit.np * s3[i] + fit.intercept_pa);
    ss_res += e * e;
    ss_tot += (s1 - mean1) * (s1 - mean1);
    MohrCircle c;
    c.sigma3_pa = s3[i];
    c.sigma1_pa = s1;
    c.center_pa = 0.5 * (s1 + s3[i]);
    c.radius_pa = 0.5 * q[i];
    fit.circles.push_back(c);
  }
  fit.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : (ss_res == 0.0 ? 1.0 : 0.0);
  fit.rms_residual_pa = std::sqrt(ss_res / static_cast<double>(n));
  if (fit.np < 1.0)
    fit.warnings.push_back("fitted Np = " + num(fit.np) + " < 1: negative friction angle " + num(fit.phi_deg) +
                           " deg (sigma1 grows slower than sigma3)");
  if (fit.c_pa < -1e-9 * std::max(1.0, mean1))  // below round-off of an exactly cohesionless fit
    fit.warnings.push_back("fitted cohesion c = " + num(fit.c_pa) +
                           " Pa is negative (not physical; the envelope is curved or the data scatter)");
}

}  // namespace

double mohr_coulomb_np(double phi_deg) {
  const double t = std::tan((45.0 + 0.5 * phi_deg) * kDegToRad);
  return t * t;
}

double mohr_coulomb_phi_deg(double np) {
  if (!(np > 0.0)) throw std::invalid_argument("mohr_coulomb_phi_deg: np must be > 0 (got " + num(np) + ")");
  return 2.0 * std::atan(std::sqrt(np)) / kDegToRad - 90.0;
}

double MohrCoulombFit::shear_strength_pa(double sigma_pa) const {
  return c_pa + sigma_pa * std::tan(phi_deg * kDegToRad);
}

double MohrCoulombFit::peak_deviatoric_pa(double sigma3_pa) const {
  return (np - 1.0) * sigma3_pa + 2.0 * c_pa * std::sqrt(np);
}

MohrCoulombFit fit_mohr_coulomb(const std::vector<double>& s3, const std::vector<double>& q) {
  validate("fit_mohr_coulomb", s3, q);
  const std::size_t n = s3.size();
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += s3[i];
    my += s3[i] + q[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = s3[i] - mx;
    sxx += dx * dx;
    sxy += dx * (s3[i] + q[i] - my);
  }
  if (!(sxx > 1e-20 * mx * mx))
    throw std::invalid_argument(
        "fit_mohr_coulomb: confining_stress_pa needs at least two distinct values to fit both c and phi "
        "(use fit_mohr_coulomb_cohesionless for a single confining stress)");
  MohrCoulombFit fit;
  fit.np = sxy / sxx;
  fit.intercept_pa = my - fit.np * mx;
  if (!(fit.np > 0.0))
    throw std::runtime_error("fit_mohr_coulomb: fitted slope Np = " + num(fit.np) +
                             " <= 0: sigma1 does not grow with sigma3, no friction angle can be fitted");
  finish(fit, s3, q);
  return fit;
}

MohrCoulombFit fit_mohr_coulomb_cohesionless(const std::vector<double>& s3, const std::vector<double>& q) {
  validate("fit_mohr_coulomb_cohesionless", s3, q);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < s3.size(); ++i) {
    sxy += s3[i] * (s3[i] + q[i]);
    sxx += s3[i] * s3[i];
  }
  MohrCoulombFit fit;
  fit.cohesion_fixed_zero = true;
  fit.np = sxy / sxx;  // > 1 since q > 0
  fit.intercept_pa = 0.0;
  finish(fit, s3, q);
  return fit;
}

}  // namespace regolith
