// Height maps of a grain surface (terrain/bed.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "base/particles.hpp"
#include "terrain/bed.hpp"

namespace regolith {

double HeightMap::height(double x, double y) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (nx <= 0 || ny <= 0 || !(resolution > 0)) return nan;
  const double u = (x - x0) / resolution, v = (y - y0) / resolution;
  if (!(u >= 0 && u <= nx && v >= 0 && v <= ny)) return nan;
  // between cell centres; within half a cell of the map's edge the edge cells hold
  const double fu = std::clamp(u - 0.5, 0.0, double(nx - 1)), fv = std::clamp(v - 0.5, 0.0, double(ny - 1));
  const int i0 = std::min(int(fu), nx - 1), j0 = std::min(int(fv), ny - 1);
  const int i1 = std::min(i0 + 1, nx - 1), j1 = std::min(j0 + 1, ny - 1);
  const double a = fu - i0, b = fv - j0;
  const int is[4] = {i0, i1, i0, i1}, js[4] = {j0, j0, j1, j1};
  const double ws[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  double sum = 0, wsum = 0;
  for (int k = 0; k < 4; ++k) {
    const float z = at(is[k], js[k]);
    if (std::isnan(z) || ws[k] <= 0) continue;
    sum += ws[k] * z;
    wsum += ws[k];
  }
  return wsum > 0 ? sum / wsum : nan;
}

HeightMap surface_height_map(const Particles& p, double x0, double y0, int nx, int ny, double resolution) {
  HeightMap m;
  m.resolution = resolution;
  m.x0 = x0;
  m.y0 = y0;
  m.nx = std::max(nx, 0);
  m.ny = std::max(ny, 0);
  m.z.assign(std::size_t(m.nx) * std::size_t(m.ny), std::numeric_limits<float>::quiet_NaN());
  if (m.z.empty() || !(resolution > 0)) return m;
  std::vector<double> best(m.z.size(), -std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3& c = p.x[k];
    const double r = p.radius[k];
    // cells whose centre x0 + (i + 0.5) res lies within [c - r, c + r]
    const int ia = std::max(0, int(std::ceil((c.x() - r - x0) / resolution - 0.5)));
    const int ib = std::min(m.nx - 1, int(std::floor((c.x() + r - x0) / resolution - 0.5)));
    const int ja = std::max(0, int(std::ceil((c.y() - r - y0) / resolution - 0.5)));
    const int jb = std::min(m.ny - 1, int(std::floor((c.y() + r - y0) / resolution - 0.5)));
    for (int j = ja; j <= jb; ++j) {
      const double dy = y0 + (j + 0.5) * resolution - c.y();
      for (int i = ia; i <= ib; ++i) {
        const double dx = x0 + (i + 0.5) * resolution - c.x();
        const double h2 = r * r - dx * dx - dy * dy;
        if (h2 < 0) continue;
        double& b = best[std::size_t(j) * m.nx + i];
        b = std::max(b, c.z() + std::sqrt(h2));
      }
    }
  }
  for (std::size_t q = 0; q < best.size(); ++q)
    if (std::isfinite(best[q])) m.z[q] = float(best[q]);
  return m;
}

}  // namespace regolith
