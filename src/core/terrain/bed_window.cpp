#include "terrain/bed_window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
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
  tr_min_ = *std::min_element(tr_.begin(), tr_.end());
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

// The grains inserted smaller than their template grow back by kGrowth of their radius per call,
// so the overlaps they make with their neighbours rise by tens of micrometres at a time and the
// packing relaxes around them.
constexpr double kGrowth = 0.02;
// A template grain whose rear-face clearance is below this fraction of its radius, or below half
// the template's smallest radius, is left out: its centre sits in a grain already there. (The
// second bound keeps the inserted grains' critical time step above twice the bed's time step,
// which is a fifth of the smallest prepared grain's.)
constexpr double kMinShrink = 0.35;

void BedWindow::grow() {
  if (growing_.empty()) return;
  World& w = bed_.world();
  Particles& q = w.particles();
  std::unordered_map<std::uint64_t, std::size_t> at;
  for (std::size_t i = 0; i < q.size(); ++i) at[q.id[i]] = i;
  std::vector<Growing> still;
  for (const Growing& g : growing_) {
    const auto it = at.find(g.id);
    if (it == at.end()) continue;  // removed at the rear before it was grown
    const std::size_t i = it->second;
    const double r = std::min(g.radius, q.radius[i] + kGrowth * g.radius);
    const double m = w.materials().material(q.material[i]).density * 4.0 / 3.0 * kPi * r * r * r;
    q.radius[i] = r;
    q.mass[i] = m;
    q.inertia[i] = 0.4 * m * r * r;
    if (r < g.radius) still.push_back(g);
  }
  growing_.swap(still);
  w.initialise();  // the lists and per-particle stiffness for the new radii
}

bool BedWindow::survey(HeightMap& m) {
  if (shifts_ == 0 || !growing_.empty() || m.nx <= 0 || m.resolution <= 0) return false;
  const double h = m.resolution;
  const int i0 = std::max(0, int(std::ceil((std::max(surveyed_to_, x_front0_) - m.x0) / h - 1e-9)));
  const int i1 = std::min(m.nx, int(std::floor((x_max_ - 0.5 * slab_ - m.x0) / h + 1e-9)));
  if (i1 <= i0) return false;
  const HeightMap laid = surface_height_map(std::as_const(bed_.world()).particles(), m.x0 + i0 * h, m.y0, i1 - i0,
                                            m.ny, h);
  for (int j = 0; j < m.ny; ++j)
    for (int i = i0; i < i1; ++i) m.z[std::size_t(j) * m.nx + i] = laid.at(i - i0, j);
  surveyed_to_ = m.x0 + i1 * h;
  return true;
}

int BedWindow::follow(double x) {
  int moved = 0;
  World& w = bed_.world();
  grow();
  while (x - x_min_ > behind_ + slab_) {
    const Particles& p = std::as_const(w).particles();
    const double cut = x_min_ + slab_;
    // every grain not wholly ahead of the new rear wall goes: one left straddling it would start
    // with an overlap of up to its radius against the wall
    removed_ += w.remove_particles_if_not([&](std::size_t k) { return p.x[k].x() - p.radius[k] >= cut; });
    translate(bed_wall(w, bed_.bed_walls(), "wall_x_min"), Vec3(slab_, 0, 0), w.dt());
    translate(bed_wall(w, bed_.bed_walls(), "wall_x_max"), Vec3(slab_, 0, 0), w.dt());
    // The template's rear face straddles x_max: a grain of it that would overlap a grain already
    // there (the old front slab lay against the wall) goes in at the radius that just clears its
    // neighbours and grows back to its own over the next calls (grow()); leaving such grains out
    // made each seam a loose layer (a solid fraction of 0.45 against 0.55 in the half slab behind
    // it), the ground ahead of a wheel some 13 % looser than the bed it continues.
    std::vector<std::size_t> near;
    const double reach = x_max_ - 2 * bed_.max_diameter();
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.x[k].x() > reach) near.push_back(k);
    std::vector<std::pair<std::size_t, double>> keep;  // template grain, radius to insert it at
    for (std::size_t k = 0; k < tx_.size(); ++k) {
      const Vec3 c = tx_[k] + Vec3(x_max_, 0, 0);
      double clearance = tr_[k];
      if (c.x() - tr_[k] < x_max_)
        for (std::size_t j : near) clearance = std::min(clearance, (p.x[j] - c).norm() - p.radius[j]);
      if (clearance >= std::max(kMinShrink * tr_[k], 0.5 * tr_min_)) keep.emplace_back(k, clearance < tr_[k] ? clearance * (1 - 1e-9) : tr_[k]);
    }
    for (const auto& [k, r] : keep) {
      const int i = w.add_sphere(tx_[k] + Vec3(x_max_, 0, 0), r, bed_.grain_material(), tv_[k]);
      Particles& q = w.particles();
      q.w[std::size_t(i)] = tw_[k];
      q.id[std::size_t(i)] = next_id_;
      if (r < tr_[k]) {
        growing_.push_back(Growing{next_id_, tr_[k]});
        ++shrunk_;
      }
      ++next_id_;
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
