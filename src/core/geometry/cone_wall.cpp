#include "geometry/cone_wall.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace regolith {

ConeWall::ConeWall(const Vec3& axis_point, const Vec3& axis, double z_bottom, double r_bottom,
                   double z_top, double r_top, bool inside)
    : point_(axis_point), axis_(axis), zb_(z_bottom), rb_(r_bottom), zt_(z_top), rt_(r_top),
      inside_(inside) {
  if (!axis_point.allFinite() || !axis.allFinite() || !(axis.norm() > 0))
    throw std::invalid_argument("cone: axis point must be finite and axis a non-zero vector");
  if (!(std::isfinite(zb_) && std::isfinite(zt_) && zb_ < zt_))
    throw std::invalid_argument("cone: needs finite z_bottom < z_top");
  if (!(rb_ >= 0 && rt_ >= 0 && std::isfinite(rb_) && std::isfinite(rt_) && rb_ + rt_ > 0))
    throw std::invalid_argument("cone: radii must be >= 0 and not both 0");
  axis_.normalize();
  ref_ = axis_.unitOrthogonal();
  len_ = std::hypot(zt_ - zb_, rt_ - rb_);
  gz_ = (zt_ - zb_) / len_;
  gr_ = (rt_ - rb_) / len_;
  nz_ = gr_;
  nr_ = -gz_;
  origin = point_;
}

ConeWall ConeWall::from_apex(const Vec3& apex, const Vec3& axis, double half_angle, double z_bottom,
                             double z_top, bool inside) {
  if (!(half_angle > 0 && half_angle < kPi / 2))
    throw std::invalid_argument("cone: half angle must lie in (0, pi/2) rad");
  if (!(z_bottom >= 0)) throw std::invalid_argument("cone: z_bottom must be >= 0 from the apex");
  const double k = std::tan(half_angle);
  return ConeWall(apex, axis, z_bottom, k * z_bottom, z_top, k * z_top, inside);
}

double ConeWall::radius_at(double z) const { return rb_ + (z - zb_) * (rt_ - rb_) / (zt_ - zb_); }

// Closest point of the generatrix in one meridian half-plane spanned by the axis and er, where the
// centre has coordinates (t, s): s = +rho in its own meridian, -rho in the opposite one.
void ConeWall::meridian(const Vec3& c, double t, double s, const Vec3& er, double r, double range,
                        int feature0, std::vector<WallContactPoint>& out) const {
  const double qz = t - zb_, qr = s - rb_;
  const double along = (qz * gz_ + qr * gr_) / len_;  // fraction of the generatrix
  if (along > 0 && along < 1) {
    double dist = qz * nz_ + qr * nr_;  // signed, > 0 inside the cone
    Vec3 n = nz_ * axis_ + nr_ * er;
    if (!inside_) { dist = -dist; n = -n; }
    if (dist - r >= range || dist < -r) return;  // out of reach, or more than r behind
    const Vec3 p = point_ + (zb_ + along * (zt_ - zb_)) * axis_ + (rb_ + along * (rt_ - rb_)) * er;
    out.push_back({p, n, dist, feature0 + kSurface});
    return;
  }
  const bool bottom = along <= 0;
  // An apex is one point for both meridians; the centre's own meridian has already reported it.
  if (feature0 == kOpposite && (bottom ? rb_ : rt_) == 0) return;
  const Vec3 p = point_ + (bottom ? zb_ : zt_) * axis_ + (bottom ? rb_ : rt_) * er;
  const Vec3 v = c - p;
  const double dist = v.norm();
  if (dist - r >= range) return;
  // A centre exactly on the rim circle: leave along the generatrix, away from the surface.
  const Vec3 n = dist > 0 ? Vec3(v / dist)
                          : Vec3(bottom ? -(gz_ * axis_ + gr_ * er) : Vec3(gz_ * axis_ + gr_ * er));
  out.push_back({p, n, dist, feature0 + (bottom ? kRimBottom : kRimTop)});
}

void ConeWall::find_contacts(const Vec3& c, double r, double range,
                             std::vector<WallContactPoint>& out) const {
  const Vec3 d = c - point_;
  const double t = d.dot(axis_);
  const Vec3 radial = d - t * axis_;
  double rho = radial.norm();
  Vec3 er = ref_;
  // On the axis every meridian is equally near; a fixed one keeps the pair of contacts steady.
  if (rho > 1e-14 * std::max(rb_, rt_)) er = radial / rho;
  else rho = 0;
  meridian(c, t, rho, er, r, range, 0, out);
  // The opposite meridian can only be reached across the axis, i.e. from inside.
  if (inside_) meridian(c, t, -rho, -er, r, range, kOpposite, out);
}

SurfaceMesh ConeWall::surface(double resolution) const {
  SurfaceMesh m;
  const double rmax = std::max(rb_, rt_);
  const double res = resolution > 0 ? resolution : rmax / 8;
  const int seg = std::clamp(int(std::ceil(2 * kPi * rmax / res)), 12, 720);
  const Vec3 u = ref_, v = axis_.cross(u);
  // An end of radius 0 is one apex vertex instead of a ring of coincident ones.
  auto ring = [&](double z, double rad) {
    const int first = int(m.vertices.size());
    if (rad == 0) {
      m.vertices.push_back(point_ + z * axis_);
      return first;
    }
    for (int k = 0; k < seg; ++k) {
      const double phi = 2 * kPi * k / seg;
      m.vertices.push_back(point_ + z * axis_ + rad * (std::cos(phi) * u + std::sin(phi) * v));
    }
    return first;
  };
  const int b0 = ring(zb_, rb_), t0 = ring(zt_, rt_);
  for (int k = 0; k < seg; ++k) {
    const int k1 = (k + 1) % seg;
    const int bk = rb_ == 0 ? b0 : b0 + k, bk1 = rb_ == 0 ? b0 : b0 + k1;
    const int tk = rt_ == 0 ? t0 : t0 + k, tk1 = rt_ == 0 ? t0 : t0 + k1;
    // right-hand normal towards the particle side (inwards for inside)
    auto tri = [&](int a, int b, int c) {
      if (a == b || b == c || a == c) return;
      if (inside_) m.triangles.push_back({a, b, c});
      else m.triangles.push_back({a, c, b});
    };
    tri(bk, tk, bk1);
    tri(bk1, tk, tk1);
  }
  return m;
}

void ConeWall::apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) {
  point_ = pivot + rotation * (point_ - pivot) + translation;
  axis_ = (rotation * axis_).normalized();
  ref_ = rotation * ref_;
  ref_ = (ref_ - ref_.dot(axis_) * axis_).normalized();
}

bool ConeWall::revolution_profile(RevolutionProfile& out) const {
  out = {point_, axis_, zb_, rb_, zt_, rt_};
  return true;
}

bool ConeWall::bounding_sphere(Vec3& centre, double& radius) const {
  centre = point_ + 0.5 * (zb_ + zt_) * axis_;
  radius = std::hypot(std::max(rb_, rt_), 0.5 * (zt_ - zb_));
  return true;
}

bool ConeWall::record_body_shape() {
  const Quat inv = orientation.conjugate();
  body_point_ = inv * (point_ - origin);
  body_axis_ = inv * axis_;
  body_ref_ = inv * ref_;
  return true;
}

void ConeWall::place_body_shape() {
  point_ = origin + orientation * body_point_;
  axis_ = (orientation * body_axis_).normalized();
  ref_ = orientation * body_ref_;
  ref_ = (ref_ - ref_.dot(axis_) * axis_).normalized();
}

}  // namespace regolith
