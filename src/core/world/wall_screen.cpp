#include "world/wall_screen.hpp"

namespace regolith {

WallScreen screen_of(const Wall& wall) {
  WallScreen ps;
  Vec3 c;
  double rad;
  Wall::RevolutionProfile rp;
  if (const auto* pw = dynamic_cast<const PlaneWall*>(&wall)) {
    ps.plane = true;
    ps.px = pw->point().x(), ps.py = pw->point().y(), ps.pz = pw->point().z();
    ps.nx = pw->normal().x(), ps.ny = pw->normal().y(), ps.nz = pw->normal().z();
  } else if (wall.revolution_profile(rp)) {
    ps.revolution = true;
    ps.ax = rp.point.x(), ps.ay = rp.point.y(), ps.az = rp.point.z();
    ps.ux = rp.axis.x(), ps.uy = rp.axis.y(), ps.uz = rp.axis.z();
    ps.z0 = rp.z0, ps.r0 = rp.r0, ps.z1 = rp.z1, ps.r1 = rp.r1;
  } else if (wall.bounding_sphere(c, rad)) {
    ps.sphere = true;
    ps.cx = c.x(), ps.cy = c.y(), ps.cz = c.z(), ps.radius = rad;
  }
  ps.follows = wall.history_follows();
  return ps;
}

}  // namespace regolith
