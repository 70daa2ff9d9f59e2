#pragma once
// A wall's cheap screen for the world's wall loop: a test, without a virtual call, of whether a
// sphere can touch the wall at all, so that the loop skips the far particles (most of them) and
// the reach set (World::WallReach) holds only the near ones. A plane is screened by its own
// contact test, a surface of revolution (cylinder, cone) by its exact distance, any other bounded
// wall by its bounding sphere; a wall with none of these is never screened out.
#include <algorithm>
#include <cmath>

#include "geometry/wall.hpp"

namespace regolith {

struct WallScreen {
  // a PlaneWall's plane
  bool plane = false;
  double px = 0, py = 0, pz = 0, nx = 0, ny = 0, nz = 0;
  // a surface of revolution (Wall::revolution_profile): its axis and meridian segment
  bool revolution = false;
  double ax = 0, ay = 0, az = 0, ux = 0, uy = 0, uz = 0, z0 = 0, r0 = 0, z1 = 0, r1 = 0;
  // any other bounded wall: its bounding sphere (Wall::bounding_sphere), same purpose
  bool sphere = false;
  double cx = 0, cy = 0, cz = 0, radius = 0;
  bool follows = false;  // Wall::history_follows(): carry history to adjacent features
  bool any() const { return plane || revolution || sphere; }
  // Whether the sphere (x, r) can touch the wall within `gap` after either has moved up to
  // `margin` nearer: false only for a plane it lies beyond or behind, a surface of revolution
  // it lies farther from than r + gap + margin, or a bounded wall's sphere it lies outside
  // (with margin 0, what the wall's own contact search finds nothing for); true for a wall
  // with no screen.
  bool reaches(const Vec3& x, double r, double gap, double margin = 0) const {
    if (plane) {
      const double d = (x.x() - px) * nx + (x.y() - py) * ny + (x.z() - pz) * nz;
      return d - r < gap + margin && d >= -r - margin;
    }
    if (revolution) return revolution_reaches(x, r + gap + margin);
    if (!sphere) return true;
    const double dx = x.x() - cx, dy = x.y() - cy, dz = x.z() - cz;
    const double reach = radius + r + gap + margin;
    return dx * dx + dy * dy + dz * dz <= reach * reach * (1 + 1e-12);
  }
  // The centre's distance from the meridian segment, in its own meridian half-plane (where the
  // nearest point of a surface of revolution lies), against `reach`. The tolerance covers the
  // walls' own rounding (their distances come from other arithmetic, about 1e-16 of the
  // coordinates), so a grain they would find is never screened out.
  bool revolution_reaches(const Vec3& x, double reach) const {
    const double dx = x.x() - ax, dy = x.y() - ay, dz = x.z() - az;
    const double t = dx * ux + dy * uy + dz * uz;
    const double qx = dx - t * ux, qy = dy - t * uy, qz = dz - t * uz;
    const double rho = std::sqrt(qx * qx + qy * qy + qz * qz);
    double e_z, e_r;  // from the nearest point of the segment to (t, rho)
    if (r0 == r1) {   // (a cylinder, possibly unbounded)
      e_z = t < z0 ? z0 - t : (t > z1 ? t - z1 : 0.0);
      e_r = rho - r0;
    } else {
      const double gz = z1 - z0, gr = r1 - r0;
      const double f = std::clamp(((t - z0) * gz + (rho - r0) * gr) / (gz * gz + gr * gr), 0.0, 1.0);
      e_z = t - (z0 + f * gz);
      e_r = rho - (r0 + f * gr);
    }
    const double lim = reach * (1 + 1e-9) + 1e-15;
    return e_z * e_z + e_r * e_r <= lim * lim;
  }
};

// The screen of a wall as it stands now.
WallScreen screen_of(const Wall& wall);

}  // namespace regolith
