#include "geometry/wheel_wall.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace regolith {

void WheelWallShape::validate() const {
  auto bad = [](const std::string& field, const std::string& why) {
    throw std::invalid_argument("wheel." + field + ": " + why);
  };
  if (!(radius > 0 && std::isfinite(radius))) bad("radius", "must be a positive number (m)");
  if (!(width > 0 && std::isfinite(width))) bad("width", "must be a positive number (m)");
  if (grousers < 0) bad("grousers", "must be >= 0");
  if (!std::isfinite(grouser_phase)) bad("grouser_phase", "must be finite (rad)");
  if (grousers == 0) return;
  if (!(grouser_height > 0 && std::isfinite(grouser_height)))
    bad("grouser_height", "must be a positive number (m) when there are grousers");
  if (!(grouser_thickness > 0 && grouser_thickness < radius))
    bad("grouser_thickness", "must lie in (0, radius) when there are grousers");
  if (!(grouser_thickness * grousers < 2 * kPi * radius))
    bad("grousers", "that many grousers of this thickness do not fit around the rim");
}

WheelWall::WheelWall(const WheelWallShape& shape) : shape_(shape) {
  shape_.validate();
  const double R = shape_.radius, hw = 0.5 * shape_.width;
  bound_ = std::hypot(R, hw);
  for (int g = 0; g < shape_.grousers; ++g) {
    const double a = shape_.grouser_phase + 2 * kPi * g / shape_.grousers;
    // radial unit of the bar, and the direction along the rim (about +y, right-handed)
    const Vec3 er(std::cos(a), 0, -std::sin(a)), et(-std::sin(a), 0, -std::cos(a));
    const double t = shape_.grouser_thickness;
    // The bar's foot reaches t below the rim, so that its corners lie inside the cylinder and no
    // gap opens between the flat foot and the curved rim.
    const double r_in = R - t, r_out = R + shape_.grouser_height;
    Box b;
    b.u = er;
    b.v = Vec3::UnitY();
    b.w = et;
    b.hu = 0.5 * (r_out - r_in);
    b.hv = hw;
    b.hw = 0.5 * t;
    b.centre = 0.5 * (r_in + r_out) * er;
    boxes_.push_back(b);
    bound_ = std::max(bound_, std::sqrt(r_out * r_out + b.hw * b.hw + hw * hw));
  }
  origin = Vec3::Zero();
}

WallContactPoint WheelWall::cylinder_point(const Vec3& q) const {
  const double R = shape_.radius, hw = 0.5 * shape_.width;
  const double rho = std::hypot(q.x(), q.z());
  const Vec3 er = rho > 1e-14 * R ? Vec3(q.x() / rho, 0, q.z() / rho) : Vec3(1, 0, 0);
  const double ay = std::fabs(q.y());
  const double sy = q.y() >= 0 ? 1.0 : -1.0;
  const bool out_r = rho > R, out_y = ay > hw;
  if (out_r && out_y) {  // beyond an edge circle
    const Vec3 p = R * er + Vec3(0, sy * hw, 0);
    const Vec3 v = q - p;
    const double d = v.norm();
    const Vec3 n = d > 0 ? Vec3(v / d) : Vec3((er + Vec3(0, sy, 0)).normalized());
    return {p, n, d, sy > 0 ? kEdgeHigh : kEdgeLow};
  }
  if (out_r) return {Vec3(R * er.x(), q.y(), R * er.z()), er, rho - R, kRim};
  if (out_y) return {Vec3(q.x(), sy * hw, q.z()), Vec3(0, sy, 0), ay - hw, sy > 0 ? kSideHigh : kSideLow};
  // inside: out through the nearer surface
  if (R - rho <= hw - ay) return {Vec3(R * er.x(), q.y(), R * er.z()), er, rho - R, kRim};
  return {Vec3(q.x(), sy * hw, q.z()), Vec3(0, sy, 0), ay - hw, sy > 0 ? kSideHigh : kSideLow};
}

// Region code of the box: per axis 0 within the slab, 1 below, 2 above; code = c_u + 3 c_v + 9 c_w
// (1..26: the 6 faces, 12 edges and 8 corners).
WallContactPoint WheelWall::box_point(const Box& b, int index, const Vec3& q) const {
  const Vec3 d = q - b.centre;
  const double x[3] = {d.dot(b.u), d.dot(b.v), d.dot(b.w)};
  const double h[3] = {b.hu, b.hv, b.hw};
  const Vec3 axis[3] = {b.u, b.v, b.w};
  const int base = kGrouser0 + kGrouserStride * index;
  int code = 0, weight = 1;
  double y[3];
  for (int k = 0; k < 3; ++k, weight *= 3) {
    y[k] = std::clamp(x[k], -h[k], h[k]);
    if (x[k] < -h[k]) code += weight;
    else if (x[k] > h[k]) code += 2 * weight;
  }
  if (code != 0) {
    const Vec3 p = b.centre + y[0] * b.u + y[1] * b.v + y[2] * b.w;
    const Vec3 v = q - p;
    const double dist = v.norm();
    return {p, dist > 0 ? Vec3(v / dist) : b.u, dist, base + code};
  }
  // inside: out through the nearest face
  int k_best = 0;
  double depth = h[0] - std::fabs(x[0]);
  for (int k = 1; k < 3; ++k) {
    const double dk = h[k] - std::fabs(x[k]);
    if (dk < depth) depth = dk, k_best = k;
  }
  const double s = x[k_best] >= 0 ? 1.0 : -1.0;
  y[k_best] = s * h[k_best];
  const int w3[3] = {1, 3, 9};
  const Vec3 p = b.centre + y[0] * b.u + y[1] * b.v + y[2] * b.w;
  return {p, s * axis[k_best], -depth, base + (s > 0 ? 2 : 1) * w3[k_best]};
}

bool WheelWall::inside_cylinder(const Vec3& p, double eps) const {
  return std::hypot(p.x(), p.z()) < shape_.radius - eps && std::fabs(p.y()) < 0.5 * shape_.width - eps;
}

bool WheelWall::inside_box(const Box& b, const Vec3& p, double eps) const {
  const Vec3 d = p - b.centre;
  return std::fabs(d.dot(b.u)) < b.hu - eps && std::fabs(d.dot(b.v)) < b.hv - eps &&
         std::fabs(d.dot(b.w)) < b.hw - eps;
}

void WheelWall::closest_parts(const Vec3& q, std::vector<WallContactPoint>& out) const {
  const double eps = 1e-9 * shape_.radius;
  const WallContactPoint cyl = cylinder_point(q);
  bool hidden = false;
  for (const Box& b : boxes_) hidden = hidden || inside_box(b, cyl.point, eps);
  if (!hidden) out.push_back(cyl);
  for (std::size_t g = 0; g < boxes_.size(); ++g) {
    const WallContactPoint c = box_point(boxes_[g], int(g), q);
    bool buried = inside_cylinder(c.point, eps);
    for (std::size_t o = 0; o < boxes_.size() && !buried; ++o)
      buried = o != g && inside_box(boxes_[o], c.point, eps);
    if (!buried) out.push_back(c);
  }
}

void WheelWall::find_contacts(const Vec3& c, double r, double range,
                              std::vector<WallContactPoint>& out) const {
  const Vec3 q = rotation_.conjugate() * (c - position_);
  const double reach = r + std::max(range, 0.0);
  if (q.squaredNorm() > (bound_ + reach) * (bound_ + reach)) return;
  thread_local std::vector<WallContactPoint> parts;
  parts.clear();
  // only parts the sphere can reach: the cylinder's box, each grouser's bounding sphere
  const double R = shape_.radius, hw = 0.5 * shape_.width;
  const bool near_cylinder = std::hypot(q.x(), q.z()) < R + reach && std::fabs(q.y()) < hw + reach;
  bool near_box = false;
  for (const Box& b : boxes_) {
    const double rb = std::sqrt(b.hu * b.hu + b.hv * b.hv + b.hw * b.hw) + reach;
    near_box = near_box || (q - b.centre).squaredNorm() < rb * rb;
  }
  if (!near_cylinder && !near_box) return;
  closest_parts(q, parts);
  for (const WallContactPoint& p : parts) {
    if (p.distance - r >= range || p.distance < -r) continue;
    out.push_back({rotation_ * p.point + position_, rotation_ * p.normal, p.distance, p.feature});
  }
}

bool WheelWall::features_adjacent(int from, int to) const {
  const int a = part_of(from), b = part_of(to);
  return a == b || a < 0 || b < 0;  // within a part, or between the rim and a grouser
}

bool WheelWall::bounding_sphere(Vec3& centre, double& radius) const {
  centre = position_;
  radius = bound_;
  return true;
}

SurfaceMesh WheelWall::surface(double resolution) const {
  SurfaceMesh m;
  const double R = shape_.radius, hw = 0.5 * shape_.width;
  const double res = resolution > 0 ? resolution : R / 8;
  const int seg = std::clamp(int(std::ceil(2 * kPi * R / res)), 12, 720);
  auto put = [&](const Vec3& body) {
    m.vertices.push_back(rotation_ * body + position_);
    return int(m.vertices.size()) - 1;
  };
  const int c_lo = put(Vec3(0, -hw, 0)), c_hi = put(Vec3(0, hw, 0));
  const int first = int(m.vertices.size());
  for (int k = 0; k < seg; ++k) {
    const double a = 2 * kPi * k / seg;
    put(Vec3(R * std::cos(a), -hw, -R * std::sin(a)));
    put(Vec3(R * std::cos(a), hw, -R * std::sin(a)));
  }
  for (int k = 0; k < seg; ++k) {
    const int i0 = first + 2 * k, i1 = first + 2 * ((k + 1) % seg);
    // wound so that the right-hand normals point out of the wheel
    m.triangles.push_back({i0, i0 + 1, i1});
    m.triangles.push_back({i1, i0 + 1, i1 + 1});
    m.triangles.push_back({c_lo, i0, i1});
    m.triangles.push_back({c_hi, i1 + 1, i0 + 1});
  }
  for (const Box& b : boxes_) {
    const int v0 = int(m.vertices.size());
    for (int k = 0; k < 8; ++k)
      put(b.centre + ((k & 1) ? b.hu : -b.hu) * b.u + ((k & 2) ? b.hv : -b.hv) * b.v +
          ((k & 4) ? b.hw : -b.hw) * b.w);
    static const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                    {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    for (const auto& f : faces) {
      m.triangles.push_back({v0 + f[0], v0 + f[1], v0 + f[2]});
      m.triangles.push_back({v0 + f[0], v0 + f[2], v0 + f[3]});
    }
  }
  return m;
}

void WheelWall::apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) {
  position_ = pivot + rotation * (position_ - pivot) + translation;
  rotation_ = (rotation * rotation_).normalized();
}

bool WheelWall::record_body_shape() {
  const Quat inv = orientation.conjugate();
  body_rotation_ = (inv * rotation_).normalized();
  body_position_ = inv * (position_ - origin);
  return true;
}

void WheelWall::place_body_shape() {
  rotation_ = (orientation * body_rotation_).normalized();
  position_ = origin + orientation * body_position_;
}

}  // namespace regolith
