// Restitution <-> dashpot maps. The linear map is Schwager & Poeschel's closed form (seed 001
// eqs. 7-9), which already accounts for the contact ending when the force, not the overlap,
// reaches zero. The Hertz map has no closed form: the dimensionless law
//   x'' = -max(0, x^3/2 + c x^1/4 x'),  x(0) = 0, x'(0) = 1
// gives a restitution that depends on c = C_H / sqrt(m* K_H) alone (the s^1/4 exponent is the
// only one that makes it independent of impact speed, and the only dimensionally consistent one
// with eq. 12), so c(e) is solved once by bisection on an RK4 integration.
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "contact/contact_model.hpp"
#include "base/types.hpp"

namespace regolith {

double linear_restitution_from_damping_ratio(double eta) {
  if (eta <= 0) return 1.0;
  if (eta < 1.0 / std::sqrt(2.0)) {
    const double w = std::sqrt(1 - eta * eta);
    return std::exp(-eta / w * (kPi - std::atan(2 * eta * w / (1 - 2 * eta * eta))));
  }
  if (eta < 1.0) {
    const double w = std::sqrt(1 - eta * eta);
    return std::exp(-eta / w * std::atan(2 * eta * w / (2 * eta * eta - 1)));
  }
  if (eta == 1.0) return std::exp(-2.0);  // limit of both branches
  const double w = std::sqrt(eta * eta - 1);
  return std::exp(-eta / w * std::log((eta + w) / (eta - w)));
}

double linear_damping_ratio_from_restitution(double e) {
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("restitution must lie in (0, 1]");
  if (e == 1.0) return 0.0;
  double lo = 0, hi = 1;
  while (linear_restitution_from_damping_ratio(hi) > e) hi *= 2;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (linear_restitution_from_damping_ratio(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {
double hertz_restitution(double c) {
  auto acc = [c](double x, double v) {
    if (x <= 0) return 0.0;
    const double f = x * std::sqrt(x) + c * std::sqrt(std::sqrt(x)) * v;
    return f > 0 ? -f : 0.0;
  };
  double x = 0, v = 1;
  const double h = 2e-4;
  for (int n = 0; n < 2000000; ++n) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0 && n > 0) return -vn;  // left the contact: the velocity is constant once F = 0
    if (vn >= 0 && c > 1e3) return 0;  // overdamped: never leaves (not reached for e > 0)
    x = xn;
    v = vn;
  }
  return 0;
}
}  // namespace

double hertz_damping_from_restitution(double e) {
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("restitution must lie in (0, 1]");
  if (e == 1.0) return 0.0;
  static std::mutex mu;
  static std::map<double, double> cache;
  {
    std::lock_guard<std::mutex> lock(mu);
    auto it = cache.find(e);
    if (it != cache.end()) return it->second;
  }
  double lo = 0, hi = 1;
  while (hertz_restitution(hi) > e) hi *= 2;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid) > e ? lo : hi) = mid;
  }
  const double c = 0.5 * (lo + hi);
  std::lock_guard<std::mutex> lock(mu);
  cache[e] = c;
  return c;
}

}  // namespace regolith
