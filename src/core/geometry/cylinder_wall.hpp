#pragma once
// Circular cylinder about an axis: the lateral surface only (floors and lids are PlaneWalls).
// Particles live inside (a column, a triaxial cell, a rotating drum) or outside (a pin, a hub).
// It may be bounded to [z0, z1] along the axis, measured from axis_point; beyond an end the rim
// circle is the nearest part of the surface and acts as an edge. The radius can change at a
// prescribed rate, which is how a stress-controlled (servo) cell moves its membrane.
// The lateral surface is one-sided, like PlaneWall: a centre up to one radius behind it is still
// pushed back to the particle side, so a fast grain cannot leak through. (A grain that went over
// the rim and touches the outside of an inside cylinder is pushed in as well.)
#include <limits>

#include "geometry/wall.hpp"

namespace regolith {

class CylinderWall : public Wall {
 public:
  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();
  // Contact features: the lateral surface and the two rim circles (separate contact histories).
  enum Feature { kLateral = 0, kRimLow = 1, kRimHigh = 2 };

  // Throws std::invalid_argument for a zero axis, radius <= 0 or z0 >= z1.
  CylinderWall(const Vec3& axis_point, const Vec3& axis, double radius, bool inside = true,
               double z0 = -kUnbounded, double z1 = kUnbounded);

  void find_contacts(const Vec3& c, double r, double range,
                     std::vector<WallContactPoint>& out) const override;
  // Triangulated band; an unbounded cylinder is drawn 50 resolutions either side of axis_point.
  SurfaceMesh surface(double resolution) const override;
  std::string kind() const override { return "cylinder"; }
  void advance(double dt) override;                 // rigid motion, then radius += rate * dt
  Vec3 velocity_at(const Vec3& p) const override;  // rigid velocity + radial rate * radial unit
  bool bounding_sphere(Vec3& centre, double& radius) const override;  // bounded at both ends only
  bool revolution_profile(RevolutionProfile& out) const override;  // the lateral surface, rims included

  double radius() const { return radius_; }
  void set_radius(double r);  // > 0
  double radial_velocity() const { return radial_velocity_; }  // m/s, > 0 expands
  void set_radial_velocity(double v);
  const Vec3& axis_point() const { return point_; }
  const Vec3& axis() const { return axis_; }
  bool inside() const { return inside_; }
  double z0() const { return z0_; }
  double z1() const { return z1_; }

 protected:
  void apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) override;
  bool record_body_shape() override;
  void place_body_shape() override;

 private:
  Vec3 radial_unit(const Vec3& d, double& rho) const;

  Vec3 point_, axis_, ref_;  // ref_: a fixed perpendicular, used for centres on the axis
  Vec3 body_point_ = Vec3::Zero(), body_axis_ = Vec3::UnitZ(), body_ref_ = Vec3::UnitX();
  double radius_, radial_velocity_ = 0;
  bool inside_;
  double z0_, z1_;
};

}  // namespace regolith
