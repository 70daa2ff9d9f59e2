#include "terrain/bed_window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/wall.hpp"
#include "io/yaml_section.hpp"
#include "terrain/bed.hpp"
#include "world/world.hpp"

namespace regolith {

namespace {
Wall& bed_wall(World& w, std::size_t bed_walls, const std::string& name) {
  for (std::size_t k = 0; k < bed_walls; ++k)
    if (w.walls()[k]->name == name) return *w.walls()[k];
  throw std::logic_error("bed window: the bed has no wall '" + name + "'");
}

// Moves a wall by d without touching its prescribed velocity (Wall moves only by velocity x dt).
void translate(Wall& wall, const Vec3& d, double dt) {
  const Vec3 v = wall.velocity, om = wall.angular_velocity;
  wall.velocity = d / dt;
  wall.angular_velocity = Vec3::Zero();
  wall.advance(dt);
  wall.velocity = v;
  wall.angular_velocity = om;
}
}  // namespace

BedWindow::BedWindow(Bed& bed, double slab, double behind) : bed_(bed) {
  const double L = bed.length();
  slab_ = slab > 0                          ? slab
          : bed.description().recycling.slab > 0 ? bed.description().recycling.slab
                                                  : std::max(0.1 * L, 3 * bed.max_diameter());
  behind_ = behind > 0 ? behind
            : bed.description().recycling.behind > 0 ? bed.description().recycling.behind
                                                     : 0.25 * L;
  if (!(slab_ < 0.5 * L))
    throw std::invalid_argument("bed window: slab " + number_text(slab_, 4) + " m must be below half the bin length " +
                                number_text(0.5 * L, 4) + " m");
  if (!(behind_ + slab_ < L))
    throw std::invalid_argument("bed window: behind + slab (" + number_text(behind_ + slab_, 4) +
                                " m) must be below the bin length " + number_text(L, 4) + " m");
  World& w = bed.world();
  const Particles& p = std::as_const(w).particles();
  const auto* rear = dynamic_cast<const PlaneWall*>(&bed_wall(w, bed.bed_walls(), "wall_x_min"));
  if (!rear) throw std::logic_error("bed window: wall_x_min is not a plane");
  x_min_ = rear->point().x();
  x_max_ = x_min_ + L;
  x_front0_ = x_max_;
  for (std::size_t k = 0; k < p.size(); ++k) {
    next_id_ = std::max(next_id_, p.id[k] + 1);
    const double x = p.x[k].x(), r = p.radius[k];
    if (x >= x_max_ - slab_ && x < x_max_) {  // by centre: straddlers of the rear face too
      tx_.push_back(Vec3(x - (x_max_ - slab_), p.x[k].y(), p.x[k].z()));
      tr_.push_back(r);
      tv_.push_back(p.v[k]);
      tw_.push_back(p.w[k]);
    }
  }
  if (tx_.empty()) throw std::invalid_argument("bed window: the front slab holds no whole grain");
}

HeightMap BedWindow::extended_surface(const HeightMap& initial, double x_end) const {
  if (initial.nx <= 0 || initial.resolution <= 0) return initial;
  const double h = initial.resolution;
  const int nx = std::max(initial.nx, int(std::ceil((x_end - initial.x0) / h)));
  HeightMap m = initial;
  m.nx = nx;
  m.z.assign(std::size_t(nx) * std::size_t(initial.ny), std::numeric_limits<float>::quiet_NaN());
  for (int j = 0; j < initial.ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double x = initial.x0 + (i + 0.5) * h;  // cell centre
      // beyond the original front: the template slab [front - slab, front) repeated
      if (x >= x_front0_) x = x_front0_ - slab_ + std::fmod(x - x_front0_, slab_);
      const int src = int(std::floor((x - initial.x0) / h));
      if (src >= 0 && src < initial.nx) m.z[std::size_t(j) * nx + i] = initial.at(src, j);
    }
  return m;
}

int BedWindow::follow(double x) {
  int moved = 0;
  World& w = bed_.world();
  while (x - x_min_ > behind_ + slab_) {
    const Particles& p = std::as_const(w).particles();
    const double cut = x_min_ + slab_;
    // every grain not wholly ahead of the new rear wall goes: one left straddling it would start
    // with an overlap of up to its radius against the wall
    removed_ += w.remove_particles_if_not([&](std::size_t k) { return p.x[k].x() - p.radius[k] >= cut; });
    translate(bed_wall(w, bed_.bed_walls(), "wall_x_min"), Vec3(slab_, 0, 0), w.dt());
    translate(bed_wall(w, bed_.bed_walls(), "wall_x_max"), Vec3(slab_, 0, 0), w.dt());
    // The template's rear face straddles x_max: its grains that would overlap a grain already
    // there (the old front slab lay against the wall) are left out.
    std::vector<std::size_t> near;
    const double reach = x_max_ - 2 * bed_.max_diameter();
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.x[k].x() > reach) near.push_back(k);
    std::vector<std::size_t> keep;
    for (std::size_t k = 0; k < tx_.size(); ++k) {
      const Vec3 c = tx_[k] + Vec3(x_max_, 0, 0);
      bool clear = true;
      if (c.x() - tr_[k] < x_max_)
        for (std::size_t j : near)
          if ((p.x[j] - c).squaredNorm() < (p.radius[j] + tr_[k]) * (p.radius[j] + tr_[k])) {
            clear = false;
            break;
          }
      if (clear) keep.push_back(k);
    }
    for (std::size_t k : keep) {
      const int i = w.add_sphere(tx_[k] + Vec3(x_max_, 0, 0), tr_[k], bed_.grain_material(), tv_[k]);
      Particles& q = w.particles();
      q.w[std::size_t(i)] = tw_[k];
      q.id[std::size_t(i)] = next_id_++;
    }
    inserted_ += keep.size();
    x_min_ += slab_;
    x_max_ += slab_;
    ++shifts_;
    ++moved;
    w.initialise();  // lists for the new grains; the time step is the bed's fixed one
  }
  return moved;
}

}  // namespace regolith
