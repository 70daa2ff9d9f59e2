// Single-wheel test-bed metrics (coupling/wheel_metrics.hpp).
#include "coupling/wheel_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/wall.hpp"
#include "terrain/bed.hpp"
#include "world/world.hpp"

namespace regolith {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double wheel_slip(double forward_speed, double angular_velocity, double radius) {
  const double wr = angular_velocity * radius;
  if (wr == 0 || !std::isfinite(wr)) return kNaN;
  return 1.0 - forward_speed / wr;
}

double carriage_speed_for_slip(double slip, double angular_velocity, double radius) {
  return (1.0 - slip) * angular_velocity * radius;
}

double wheel_sinkage(double centre_z, double radius, double surface_z) {
  return surface_z - (centre_z - radius);
}

double surface_under_wheel(const HeightMap& initial, const Vec3& centre, const Vec3& axis,
                           double width, int samples) {
  if (samples < 1) throw std::invalid_argument("surface_under_wheel: samples must be >= 1");
  Vec3 a(axis.x(), axis.y(), 0);
  if (a.norm() > 0) a.normalize();
  double sum = 0;
  int n = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = samples == 1 ? 0.0 : (double(k) / (samples - 1) - 0.5) * width;
    const Vec3 p = centre + t * a;
    const double h = initial.height(p.x(), p.y());
    if (std::isnan(h)) continue;
    sum += h;
    ++n;
  }
  return n > 0 ? sum / n : kNaN;
}

WheelForces wheel_forces(const Vec3& force, const Vec3& torque, const Vec3& forward, const Vec3& up) {
  const Vec3 f = forward.normalized(), u = up.normalized();
  const Vec3 spin = u.cross(f).normalized();
  WheelForces w;
  w.drawbar_pull = force.dot(f);
  w.normal_load = force.dot(u);
  w.lateral_force = force.dot(spin);
  w.driving_torque = -torque.dot(spin);
  return w;
}

ContactPatch contact_patch(const std::vector<Vec3>& points, const std::vector<std::size_t>& grain,
                           const Vec3& centre, const Vec3& forward, const Vec3& up) {
  if (points.size() != grain.size())
    throw std::invalid_argument("contact_patch: points and grain differ in size");
  ContactPatch c;
  if (points.empty()) return c;
  const Vec3 f = forward.normalized(), u = up.normalized();
  const Vec3 spin = u.cross(f).normalized();
  double fmin = 1e300, fmax = -1e300, smin = 1e300, smax = -1e300, amin = 1e300, amax = -1e300;
  for (const Vec3& p : points) {
    const Vec3 d = p - centre;
    const double df = d.dot(f), ds = d.dot(spin), du = d.dot(u);
    fmin = std::min(fmin, df);
    fmax = std::max(fmax, df);
    smin = std::min(smin, ds);
    smax = std::max(smax, ds);
    const double a = std::atan2(df, -du);
    amin = std::min(amin, a);
    amax = std::max(amax, a);
  }
  std::vector<std::size_t> g = grain;
  std::sort(g.begin(), g.end());
  c.grains = static_cast<std::size_t>(std::unique(g.begin(), g.end()) - g.begin());
  c.length = fmax - fmin;
  c.width = smax - smin;
  c.entry_angle = amax;
  c.exit_angle = -amin;
  return c;
}

void wall_contacts(const World& world, const Wall& wall, std::vector<Vec3>& points,
                   std::vector<std::size_t>& grain) {
  points.clear();
  grain.clear();
  const Particles& p = world.particles();
  std::vector<WallContactPoint> hits;
  for (std::size_t i = 0; i < p.size(); ++i) {
    hits.clear();
    wall.find_contacts(p.x[i], p.radius[i], 0.0, hits);
    for (const auto& h : hits) {
      if (h.distance >= p.radius[i]) continue;
      points.push_back(h.point);
      grain.push_back(i);
    }
  }
}

WindowStats window_stats(const std::vector<double>& values, std::size_t begin, std::size_t end) {
  end = std::min(end, values.size());
  WindowStats s;
  if (begin >= end) return s;
  s.n = end - begin;
  double sum = 0;
  for (std::size_t i = begin; i < end; ++i) sum += values[i];
  s.mean = sum / s.n;
  double sq = 0;
  for (std::size_t i = begin; i < end; ++i) sq += (values[i] - s.mean) * (values[i] - s.mean);
  s.std = s.n > 1 ? std::sqrt(sq / (s.n - 1)) : 0.0;
  return s;
}

}  // namespace regolith
