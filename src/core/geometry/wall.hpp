#pragma once
// Boundaries. A wall answers one geometric question: where does a sphere touch it. The force law
// is the world's contact model, the same as between particles (wall radius and mass infinite).
// Walls move with a prescribed linear and angular velocity and report the load they receive.
//
// Driven from outside (a rigid-body solver's body, coupling/driven_bodies): set_pose() places the
// wall's body frame absolutely. The wall's shape is recorded relative to (origin, orientation) at
// the first set_pose() and from then on the world-space geometry is a function of the pose alone:
// advance() moves the pose by the velocities (from the last set_pose(), not step by step) and
// re-places the shape, so the same pose gives the same bits whatever the path that led to it (a
// checkpoint restores it exactly). A wall never posed moves incrementally as it always did.
#include <array>
#include <cstdint>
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

  // Places the body frame at `position` (the new origin) and `rotation` (the new orientation, body
  // -> world), moving with `velocity` (of the origin) and `angular_velocity` (world frame) from
  // now on. The shape keeps its placement relative to the frame as it was at the first call.
  // Throws std::invalid_argument for a non-finite value or a zero quaternion.
  void set_pose(const Vec3& position, const Quat& rotation, const Vec3& velocity = Vec3::Zero(),
                const Vec3& angular_velocity = Vec3::Zero());
  bool posed() const { return posed_; }  // set_pose() has been called

  // Loads integrated over steps (World::step adds force dt and torque dt after every step), for
  // callers that step several times between reads; reset_impulse() starts a new integral.
  void reset_impulse();
  void accumulate_impulse(double dt) {
    impulse += force * dt;
    angular_impulse += torque * dt;
    impulse_time += dt;
    ++impulse_steps;
  }

  // A sphere enclosing the wall in world coordinates, for the world's cheap screen of far
  // particles; false when the wall is unbounded (a plane, an infinite cylinder).
  virtual bool bounding_sphere(Vec3& centre, double& radius) const {
    (void)centre;
    (void)radius;
    return false;
  }
  // The wall as a surface of revolution, for the world's screen of far particles: the segment
  // from (z0, r0) to (z1, r1) of the meridian half-plane (z along the unit `axis` from `point`, r
  // the distance from the axis) swept about the axis. A bounding sphere holds a funnel's or a
  // cell's whole charge; this gives the exact distance. The contract: find_contacts reports nothing
  // for a sphere whose centre lies at least r + range from that surface. z0 = -inf and z1 = +inf
  // are allowed when r0 == r1 (an unbounded cylinder).
  struct RevolutionProfile {
    Vec3 point = Vec3::Zero(), axis = Vec3::UnitZ();
    double z0 = 0, r0 = 0, z1 = 0, r1 = 0;
  };
  virtual bool revolution_profile(RevolutionProfile& out) const {
    (void)out;
    return false;
  }
  // Contact history across features: when a grain's contact moves from feature `from` to a
  // feature `to` the same step (sliding across a mesh edge from one triangle to the next, from a
  // wheel's rim onto a grouser), the world carries the friction and rolling springs over if the
  // wall says the two are neighbours. Walls whose features are separate surfaces say false.
  virtual bool history_follows() const { return false; }
  virtual bool features_adjacent(int from, int to) const {
    (void)from;
    (void)to;
    return false;
  }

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
  std::size_t contacts = 0;              // grains touching it (overlap > 0) in the last step
  Vec3 impulse = Vec3::Zero();           // N s, sum of force dt since reset_impulse()
  Vec3 angular_impulse = Vec3::Zero();   // N m s, sum of torque dt (about origin at each step)
  double impulse_time = 0;               // s, the time those sums cover
  std::uint64_t impulse_steps = 0;       // steps they cover

 protected:
  // Subclasses that store geometry in world coordinates move it here.
  virtual void apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) = 0;
  // Body-frame support for set_pose(): record the shape relative to (origin, orientation), and
  // place it in the world from the current (origin, orientation). A subclass without it returns
  // false from record_body_shape() and is moved by apply_motion() instead (exact to round-off).
  virtual bool record_body_shape() { return false; }
  virtual void place_body_shape() {}

 private:
  void move_posed(const Vec3& position, const Quat& rotation);
  bool posed_ = false, body_shape_ = false;
  // the pose of the last set_pose() (or re-base), the motion since then is velocity x elapsed
  Vec3 base_position_ = Vec3::Zero(), base_velocity_ = Vec3::Zero(), base_angular_ = Vec3::Zero();
  Quat base_orientation_ = Quat::Identity();
  double elapsed_ = 0;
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
  bool bounding_sphere(Vec3& centre, double& radius) const override;  // a bounded plate only
  const Vec3& point() const { return point_; }
  const Vec3& normal() const { return normal_; }
  double extent() const { return extent_; }

 protected:
  void apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) override;
  bool record_body_shape() override;
  void place_body_shape() override;

 private:
  Vec3 point_, normal_;
  double extent_;
  Vec3 body_point_ = Vec3::Zero(), body_normal_ = Vec3::UnitZ();  // in the body frame
};

// q rotated by the angle |w| t about w (q itself when w t is zero).
Quat rotated_by(const Quat& q, const Vec3& w, double t);
// q normalised, or q itself when it is already of unit length to rounding: setting a pose read
// back from a wall must not change its last bits.
Quat unit_quaternion(const Quat& q);

}  // namespace regolith
