#include "geometry/cylinder_wall.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace regolith {

CylinderWall::CylinderWall(const Vec3& axis_point, const Vec3& axis, double radius, bool inside,
                           double z0, double z1)
    : point_(axis_point), axis_(axis), radius_(radius), inside_(inside), z0_(z0), z1_(z1) {
  if (!axis_point.allFinite() || !axis.allFinite() || !(axis.norm() > 0))
    throw std::invalid_argument("cylinder: axis point must be finite and axis a non-zero vector");
  axis_.normalize();
  ref_ = axis_.unitOrthogonal();
  set_radius(radius);
  if (std::isnan(z0) || std::isnan(z1) || !(z0 < z1))
    throw std::invalid_argument("cylinder: needs z0 < z1 (the extent along the axis)");
  origin = point_;
}

void CylinderWall::set_radius(double r) {
  if (!(r > 0 && std::isfinite(r)))
    throw std::invalid_argument("cylinder" + (name.empty() ? "" : " '" + name + "'") +
                                ": radius must be a positive number");
  radius_ = r;
}

void CylinderWall::set_radial_velocity(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("cylinder: radial velocity must be finite");
  radial_velocity_ = v;
}

// Unit vector from the axis towards d (d relative to point_); ref_ for a point on the axis, where
// every direction is equally near and a fixed choice keeps the contact from flickering.
Vec3 CylinderWall::radial_unit(const Vec3& d, double& rho) const {
  const Vec3 radial = d - d.dot(axis_) * axis_;
  rho = radial.norm();
  return rho > 1e-14 * radius_ ? Vec3(radial / rho) : ref_;
}

void CylinderWall::find_contacts(const Vec3& c, double r, double range,
                                 std::vector<WallContactPoint>& out) const {
  const Vec3 d = c - point_;
  const double t = d.dot(axis_);
  double rho;
  const Vec3 er = radial_unit(d, rho);
  if (t >= z0_ && t <= z1_) {
    // Signed distance to the lateral surface, positive on the particle side; like a plane, a
    // centre up to one radius behind the surface is still pushed back.
    const double dist = inside_ ? radius_ - rho : rho - radius_;
    if (dist - r >= range || dist < -r) return;
    out.push_back({point_ + t * axis_ + radius_ * er, inside_ ? Vec3(-er) : er, dist, kLateral});
    return;
  }
  // Beyond an end: the nearest surface point is on that rim circle, in the centre's meridian.
  const bool low = t < z0_;
  const Vec3 p = point_ + (low ? z0_ : z1_) * axis_ + radius_ * er;
  const Vec3 v = c - p;
  const double dist = v.norm();
  if (dist - r >= range) return;
  const Vec3 n = dist > 0 ? Vec3(v / dist) : Vec3(low ? -axis_ : axis_);
  out.push_back({p, n, dist, low ? kRimLow : kRimHigh});
}

Vec3 CylinderWall::velocity_at(const Vec3& p) const {
  Vec3 v = Wall::velocity_at(p);
  if (radial_velocity_ != 0) {
    double rho;
    const Vec3 er = radial_unit(p - point_, rho);
    if (rho > 0) v += radial_velocity_ * er;
  }
  return v;
}

void CylinderWall::advance(double dt) {
  Wall::advance(dt);
  const double r = radius_ + radial_velocity_ * dt;
  if (!(r > 0))
    throw std::runtime_error("cylinder" + (name.empty() ? "" : " '" + name + "'") +
                             ": radius shrank to " + std::to_string(r) +
                             " m (radial velocity " + std::to_string(radial_velocity_) + " m/s)");
  radius_ = r;
}

SurfaceMesh CylinderWall::surface(double resolution) const {
  SurfaceMesh m;
  const double res = resolution > 0 ? resolution : radius_ / 8;
  const double a = std::isfinite(z0_) ? z0_ : std::min(-50 * res, z1_ - 50 * res);
  const double b = std::isfinite(z1_) ? z1_ : std::max(50 * res, z0_ + 50 * res);
  const int seg = std::clamp(int(std::ceil(2 * kPi * radius_ / res)), 12, 720);
  const Vec3 u = ref_, v = axis_.cross(u);
  for (int k = 0; k < seg; ++k) {
    const double phi = 2 * kPi * k / seg;
    const Vec3 rim = radius_ * (std::cos(phi) * u + std::sin(phi) * v);
    m.vertices.push_back(point_ + a * axis_ + rim);
    m.vertices.push_back(point_ + b * axis_ + rim);
  }
  for (int k = 0; k < seg; ++k) {
    const int i0 = 2 * k, i1 = 2 * ((k + 1) % seg);
    // wound so that the right-hand normal points to the particle side
    if (inside_) {
      m.triangles.push_back({i0, i0 + 1, i1});
      m.triangles.push_back({i1, i0 + 1, i1 + 1});
    } else {
      m.triangles.push_back({i0, i1, i0 + 1});
      m.triangles.push_back({i1, i1 + 1, i0 + 1});
    }
  }
  return m;
}

void CylinderWall::apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) {
  point_ = pivot + rotation * (point_ - pivot) + translation;
  axis_ = (rotation * axis_).normalized();
  ref_ = (rotation * ref_);
  ref_ = (ref_ - ref_.dot(axis_) * axis_).normalized();
}

bool CylinderWall::bounding_sphere(Vec3& centre, double& radius) const {
  if (!std::isfinite(z0_) || !std::isfinite(z1_)) return false;
  centre = point_ + 0.5 * (z0_ + z1_) * axis_;
  radius = std::hypot(radius_, 0.5 * (z1_ - z0_));
  return true;
}

bool CylinderWall::revolution_profile(RevolutionProfile& out) const {
  out = {point_, axis_, z0_, radius_, z1_, radius_};
  return true;
}

bool CylinderWall::record_body_shape() {
  const Quat inv = orientation.conjugate();
  body_point_ = inv * (point_ - origin);
  body_axis_ = inv * axis_;
  body_ref_ = inv * ref_;
  return true;
}

void CylinderWall::place_body_shape() {
  point_ = origin + orientation * body_point_;
  axis_ = (orientation * body_axis_).normalized();
  ref_ = orientation * body_ref_;
  ref_ = (ref_ - ref_.dot(axis_) * axis_).normalized();
}

}  // namespace regolith
