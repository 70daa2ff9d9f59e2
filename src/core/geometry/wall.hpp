#pragma once
// Boundaries. A wall answers one geometric question: where does a sphere touch it. The force law
// is the world's contact model, the same as between particles (wall radius and mass infinite).
// Walls move with a prescribed linear and angular velocity and report the load they receive.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "base/types.hpp"

namespace regolith {

struct WallContactPoint {
  Vec3 point;       // closest point of the wall surface to the sphere centre
  Vec3 normal;      // unit vector from the wall surface towards the sphere centre
  double distance;  // from the surface to the centre (overlap = radius - distance)
  int feature;      // triangle / face index, for per-feature contact history
};

struct SurfaceMesh {  // for output (VTK, rviz)
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

class Wall {
 public:
  virtual ~Wall() = default;
  // Appends every contact of the sphere (c, r) whose surface gap is below `range`.
  virtual void find_contacts(const Vec3& c, double r, double range,
                             std::vector<WallContactPoint>& out) const = 0;
  // Surface for output; `resolution` is a length for tessellating curved walls.
  virtual SurfaceMesh surface(double resolution) const = 0;
  virtual std::string kind() const = 0;
  // Rigid motion by the prescribed velocities (about `origin`).
  virtual void advance(double dt);

  // Velocity of the wall surface at p. Virtual so that deforming walls (a cylinder whose radius
  // changes) give the dashpots and friction the true surface velocity.
  virtual Vec3 velocity_at(const Vec3& p) const {
    return velocity + angular_velocity.cross(p - origin);
  }

  std::string name;
  int material = 0;
  Vec3 origin = Vec3::Zero();            // reference point of the motion and of the torque
  Vec3 velocity = Vec3::Zero();          // m/s
  Vec3 angular_velocity = Vec3::Zero();  // rad/s about origin
  Quat orientation = Quat::Identity();   // accumulated rotation since creation
  Vec3 force = Vec3::Zero();             // received from particles in the last step
  Vec3 torque = Vec3::Zero();            // about origin
  bool enabled = true;                   // a disabled wall is skipped (e.g. a removed cylinder)

 protected:
  // Subclasses that store geometry in world coordinates move it here.
  virtual void apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) = 0;
};

// Infinite plane through `point` with unit `normal` pointing into the particle side. Optionally
// bounded to a disc of radius `extent` around point (0 = unbounded) for output and finite plates.
class PlaneWall : public Wall {
 public:
  PlaneWall(const Vec3& point, const Vec3& normal, double extent = 0.0);
  void find_contacts(const Vec3& c, double r, double range,
                     std::vector<WallContactPoint>& out) const override;
  SurfaceMesh surface(double resolution) const override;
  std::string kind() const override { return "plane"; }
  const Vec3& point() const { return point_; }
  const Vec3& normal() const { return normal_; }

 protected:
  void apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) override;

 private:
  Vec3 point_, normal_;
  double extent_;
};

}  // namespace regolith
