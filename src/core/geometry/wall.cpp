#include "geometry/wall.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace regolith {

Quat rotated_by(const Quat& q, const Vec3& w, double t) {
  const double angle = w.norm() * t;
  if (!(angle != 0)) return q;
  return (Quat(Eigen::AngleAxisd(angle, w.normalized())) * q).normalized();
}

Quat unit_quaternion(const Quat& q) {
  return std::fabs(q.squaredNorm() - 1) <= 1e-15 ? q : q.normalized();
}

void Wall::set_pose(const Vec3& position, const Quat& rotation, const Vec3& v, const Vec3& w) {
  const std::string who = "wall" + (name.empty() ? "" : " '" + name + "'");
  if (!position.allFinite() || !rotation.coeffs().allFinite() || !(rotation.norm() > 0))
    throw std::invalid_argument(who + ": pose must be a finite position and a non-zero quaternion");
  if (!v.allFinite() || !w.allFinite())
    throw std::invalid_argument(who + ": velocity and angular velocity must be finite");
  if (!posed_) {
    body_shape_ = record_body_shape();  // the shape relative to (origin, orientation) as it is now
    posed_ = true;
  }
  move_posed(position, unit_quaternion(rotation));
  velocity = v;
  angular_velocity = w;
  base_position_ = origin;
  base_orientation_ = orientation;
  base_velocity_ = v;
  base_angular_ = w;
  elapsed_ = 0;
}

void Wall::move_posed(const Vec3& position, const Quat& rotation) {
  if (body_shape_) {
    origin = position;
    orientation = rotation;
    place_body_shape();
    return;
  }
  const Quat dq = (rotation * orientation.conjugate()).normalized();
  apply_motion(position - origin, dq, origin);
  origin = position;
  orientation = rotation;
}

void Wall::reset_impulse() {
  impulse.setZero();
  angular_impulse.setZero();
  impulse_time = 0;
  impulse_steps = 0;
}

void Wall::advance(double dt) {
  if (posed_) {
    // The pose from the last set_pose() by velocity x elapsed time: no step-by-step drift. A
    // velocity changed by hand since then starts a new base at the current pose.
    if (velocity != base_velocity_ || angular_velocity != base_angular_) {
      base_position_ = origin;
      base_orientation_ = orientation;
      base_velocity_ = velocity;
      base_angular_ = angular_velocity;
      elapsed_ = 0;
    }
    elapsed_ += dt;
    move_posed(base_position_ + velocity * elapsed_, rotated_by(base_orientation_, angular_velocity, elapsed_));
    return;
  }
  const Vec3 translation = velocity * dt;
  Quat rotation = Quat::Identity();
  const double angle = angular_velocity.norm() * dt;
  if (angle > 0) rotation = Quat(Eigen::AngleAxisd(angle, angular_velocity.normalized()));
  if (angle > 0 || translation.squaredNorm() > 0) apply_motion(translation, rotation, origin);
  origin += translation;
  orientation = (rotation * orientation).normalized();
}

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal, double extent)
    : point_(point), normal_(normal), extent_(extent) {
  if (!(normal.norm() > 0) || !point.allFinite())
    throw std::invalid_argument("plane: normal must be a non-zero finite vector");
  normal_.normalize();
  if (!(extent >= 0)) throw std::invalid_argument("plane.extent: must be >= 0");
  origin = point;
}

void PlaneWall::find_contacts(const Vec3& c, double r, double range,
                              std::vector<WallContactPoint>& out) const {
  const double d = (c - point_).dot(normal_);
  if (d - r >= range || d < -r) return;  // beyond reach, or fully behind the plane
  const Vec3 foot = c - d * normal_;
  if (extent_ > 0 && (foot - point_).squaredNorm() > extent_ * extent_) return;
  out.push_back({foot, normal_, d, 0});
}

SurfaceMesh PlaneWall::surface(double resolution) const {
  SurfaceMesh m;
  const double R = extent_ > 0 ? extent_ : 50 * resolution;
  Vec3 u = normal_.unitOrthogonal(), v = normal_.cross(u);
  const int seg = 48;
  m.vertices.push_back(point_);
  for (int k = 0; k < seg; ++k) {
    const double a = 2 * kPi * k / seg;
    m.vertices.push_back(point_ + R * (std::cos(a) * u + std::sin(a) * v));
  }
  for (int k = 0; k < seg; ++k) m.triangles.push_back({0, 1 + k, 1 + (k + 1) % seg});
  return m;
}

bool PlaneWall::bounding_sphere(Vec3& centre, double& radius) const {
  if (!(extent_ > 0)) return false;
  centre = point_;
  radius = extent_;
  return true;
}

bool PlaneWall::record_body_shape() {
  const Quat inv = orientation.conjugate();
  body_point_ = inv * (point_ - origin);
  body_normal_ = inv * normal_;
  return true;
}

void PlaneWall::place_body_shape() {
  point_ = origin + orientation * body_point_;
  normal_ = (orientation * body_normal_).normalized();
}

void PlaneWall::apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) {
  point_ = pivot + rotation * (point_ - pivot) + translation;
  normal_ = (rotation * normal_).normalized();
}

}  // namespace regolith
