#include "geometry/wall.hpp"

#include <cmath>
#include <stdexcept>

namespace regolith {

void Wall::advance(double dt) {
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

void PlaneWall::apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) {
  point_ = pivot + rotation * (point_ - pivot) + translation;
  normal_ = (rotation * normal_).normalized();
}

}  // namespace regolith
