#pragma once
// Conical frustum about an axis (a funnel, a hopper outlet, a penetrometer tip): radius r_bottom at
// z_bottom and r_top at z_top along the axis from axis_point, lateral surface only. A radius of 0
// makes that end an apex. The contact is the closest point of the surface, found in the meridian
// half-plane of the sphere centre: distance to the generatrix segment, clamped to its ends, whose
// ends are the two rim circles (edges, with their own contact features). One-sided like
// CylinderWall: particles inside (a funnel) or outside (a tip), rims from every side.
//
// Inside a funnel a sphere near the axis can touch the surface all around a ring (a grain sitting
// in an outlet narrower than itself). One closest point would push it off the axis and back each
// step. The opposite meridian is therefore tested too: the ring is represented by two
// diametrically opposite contacts, which balance sideways and restore the sphere to the axis.
#include "geometry/wall.hpp"

namespace regolith {

class ConeWall : public Wall {
 public:
  // Features 0..2 in the centre's meridian, 3..5 in the opposite one (inside only).
  enum Feature { kSurface = 0, kRimBottom = 1, kRimTop = 2, kOpposite = 3 };

  // Throws std::invalid_argument unless z_bottom < z_top, both radii >= 0 and not both 0.
  ConeWall(const Vec3& axis_point, const Vec3& axis, double z_bottom, double r_bottom,
           double z_top, double r_top, bool inside = true);
  // The cone of half-angle `half_angle` (rad, in (0, pi/2)) with its apex at `apex`, cut to
  // [z_bottom, z_top] along the axis from the apex (z_bottom = 0 keeps the apex).
  static ConeWall from_apex(const Vec3& apex, const Vec3& axis, double half_angle, double z_bottom,
                            double z_top, bool inside = true);

  void find_contacts(const Vec3& c, double r, double range,
                     std::vector<WallContactPoint>& out) const override;
  SurfaceMesh surface(double resolution) const override;
  std::string kind() const override { return "cone"; }

  const Vec3& axis_point() const { return point_; }
  const Vec3& axis() const { return axis_; }
  double z_bottom() const { return zb_; }
  double z_top() const { return zt_; }
  double r_bottom() const { return rb_; }
  double r_top() const { return rt_; }
  bool inside() const { return inside_; }
  double radius_at(double z) const;  // along the generatrix line, z measured from axis_point
  bool bounding_sphere(Vec3& centre, double& radius) const override;
  bool revolution_profile(RevolutionProfile& out) const override;  // its generatrix

 protected:
  void apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) override;
  bool record_body_shape() override;
  void place_body_shape() override;

 private:
  void meridian(const Vec3& c, double t, double s, const Vec3& er, double r, double range,
                int feature0, std::vector<WallContactPoint>& out) const;

  Vec3 point_, axis_, ref_;
  Vec3 body_point_ = Vec3::Zero(), body_axis_ = Vec3::UnitZ(), body_ref_ = Vec3::UnitX();
  double zb_, rb_, zt_, rt_;
  bool inside_;
  // Generatrix in the meridian plane (z, rho): unit direction (gz, gr), length len_, and the
  // unit normal (nz, nr) = (gr, -gz) pointing into the cone.
  double gz_, gr_, len_, nz_, nr_;
};

}  // namespace regolith
