// The Wong-Reece wheel model (coupling/wong_reece.hpp).
#include "coupling/wong_reece.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace regolith {

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Wong-Reece: " + what);
}

}  // namespace

void WongReeceSoil::validate() const {
  require(std::isfinite(k_c), "k_c must be finite");
  require(std::isfinite(k_phi), "k_phi must be finite");
  require(std::isfinite(n) && n > 0, "n must be > 0");
  require(std::isfinite(cohesion) && cohesion >= 0, "cohesion must be >= 0 Pa");
  require(std::isfinite(friction_angle) && friction_angle >= 0 && friction_angle < kHalfPi,
          "friction_angle must lie in [0, pi/2) rad");
  require(std::isfinite(shear_modulus) && shear_modulus > 0, "shear_modulus (Janosi K) must be > 0 m");
}

WongReeceResult wong_reece_at(const WongReeceSoil& soil, const WongReeceWheel& wheel, double t1, double slip,
                              const WongReeceModel& m) {
  soil.validate();
  require(wheel.radius > 0 && wheel.width > 0, "wheel radius and width must be > 0 m");
  require(std::isfinite(slip) && slip > -1 && slip <= 1, "slip must lie in (-1, 1]");
  require(m.intervals >= 2 && m.intervals % 2 == 0, "intervals must be even and >= 2");
  const double t2 = m.rear_angle;
  require(std::isfinite(t1) && t1 > t2 && t1 <= kHalfPi, "the entry angle must lie in (rear_angle, pi/2]");
  const double r = wheel.radius, b = wheel.width;
  const double tm = std::min(t1, std::max(t2, (m.c1 + m.c2 * slip) * t1));
  const double k = (soil.k_c / b + soil.k_phi) * std::pow(r, soil.n);
  const double ct1 = std::cos(t1), st1 = std::sin(t1), tanphi = std::tan(soil.friction_angle);
  auto sigma = [&](double t) {
    double c;
    if (t >= tm) c = std::cos(t) - ct1;
    else c = std::cos(t1 - (t - t2) / (tm - t2) * (t1 - tm)) - ct1;
    return c > 0 ? k * std::pow(c, soil.n) : 0.0;
  };
  auto tau = [&](double t, double s) {
    const double j = r * ((t1 - t) - (1 - slip) * (st1 - std::sin(t)));
    return (soil.cohesion + s * tanphi) * (1 - std::exp(-j / soil.shear_modulus));
  };
  double wsum = 0, dsum = 0, tsum = 0;
  const int n = m.intervals;
  const double h = (t1 - t2) / n;
  for (int i = 0; i <= n; ++i) {
    const double t = t2 + i * h;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double s = sigma(t), ta = tau(t, s);
    wsum += w * (s * std::cos(t) + ta * std::sin(t));
    dsum += w * (ta * std::cos(t) - s * std::sin(t));
    tsum += w * ta;
  }
  WongReeceResult out;
  out.entry_angle = t1;
  out.max_stress_angle = tm;
  out.sinkage = r * (1 - ct1);
  out.normal_load = r * b * wsum * h / 3;
  out.drawbar_pull = r * b * dsum * h / 3;
  out.driving_torque = r * r * b * tsum * h / 3;
  return out;
}

WongReeceResult wong_reece_for_load(const WongReeceSoil& soil, const WongReeceWheel& wheel, double load,
                                    double slip, const WongReeceModel& m) {
  require(std::isfinite(load) && load > 0, "the normal load must be > 0 N");
  double lo = m.rear_angle + 1e-9, hi = kHalfPi;
  const WongReeceResult top = wong_reece_at(soil, wheel, hi, slip, m);
  if (top.normal_load < load)
    throw std::invalid_argument("Wong-Reece: a load of " + std::to_string(load) +
                                " N sinks the wheel past its axle (at most " + std::to_string(top.normal_load) +
                                " N at theta_1 = pi/2)");
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (wong_reece_at(soil, wheel, mid, slip, m).normal_load < load) lo = mid;
    else hi = mid;
  }
  return wong_reece_at(soil, wheel, 0.5 * (lo + hi), slip, m);
}

}  // namespace regolith
