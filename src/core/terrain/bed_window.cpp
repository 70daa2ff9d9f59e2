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
#include "world/force_hook.hpp"
#include "world/world.hpp"

namespace regolith {

// The grains inserted smaller than their template grow back by kGrowth of their radius per call,
// so the overlaps they make with their neighbours rise by tens of micrometres at a time and the
// packing relaxes around them.
constexpr double kGrowth = 0.02;
// ... and only to overlap what is around it by this fraction of its radius more than it does now;
// one still short of its radius after kMaxGrowthCalls calls stays as it is.
constexpr double kGrowthOverlap = 0.02;
constexpr int kMaxGrowthCalls = 200;
// A template grain whose rear-face clearance is below this fraction of its radius, or below half
// the template's smallest radius, does not go in where its template sat: it is moved to the
// nearest place where it clears that much, or left out where none lies within twice its radius. (A
// grain inserted below the template's smallest radius carries that grain's mass: set_radius.)
constexpr double kMinShrink = 0.35;
// The template's grain volume per length is the prepared interior's within this fraction. Each
// grain of a slab is a fifth of a per cent of it, so a bin's few hundred candidate cuts hold many
// within it; in a wider band the choice by fit takes cuts at its light end, and the laid-down
// ground is that much looser than the bed it continues.
constexpr double kTemplateVolumeTolerance = 0.0025;
// A rear-face grain that does not fit where its template sat is tried at up to this many quarter
// radii from there (nearest first).
constexpr int kRelocationShells = 8;

// Holds grains where they are. Velocity Verlet kicks a grain by f dt / (2 m) after its forces
// and again before its next drift, so a load of -m v / dt, set after the forces, makes its next
// drift velocity zero: from then on it does not move, and the grains against it load it as they
// would a rough wall. The grains are those whose id - first is marked in the mask.
class FrontFaceHold : public ForceHook {
 public:
  void hold(std::uint64_t first, std::vector<std::uint8_t> mask) {
    first_ = first;
    mask_ = std::move(mask);
    count_ = std::size_t(std::count(mask_.begin(), mask_.end(), std::uint8_t(1)));
  }
  std::size_t count() const { return count_; }
  void add_forces(World& w, double dt) override {
    if (count_ == 0) return;
    Particles& p = w.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const std::uint64_t id = p.id[i];
      if (id < first_ || id - first_ >= mask_.size() || !mask_[id - first_]) continue;
      if (dt > 0) {
        p.f[i] = -(p.mass[i] / dt) * p.v[i];
        p.t[i] = -(p.inertia[i] / dt) * p.w[i];
      } else {
        p.f[i].setZero();
        p.t[i].setZero();
      }
    }
  }
  std::string name() const override { return "bed_window_front_face_hold"; }

 private:
  std::uint64_t first_ = 0;
  std::vector<std::uint8_t> mask_;
  std::size_t count_ = 0;
};

std::size_t BedWindow::held() const { return hold_ ? hold_->count() : 0; }

BedWindow::~BedWindow() {
  if (hold_) bed_.world().remove_force_hook(hold_.get());
}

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
// The first of the grains in x order (by_x) whose centre lies at or beyond x.
std::vector<std::size_t>::const_iterator first_at(const Particles& p, const std::vector<std::size_t>& by_x, double x) {
  return std::lower_bound(by_x.begin(), by_x.end(), x, [&](std::size_t k, double v) { return p.x[k].x() < v; });
}

// How far a sphere centred at c can reach before it touches one of the grains [first, last) (their
// indices), at most `cap`: the smallest |x_j - c| - r_j, the gap a grain there leaves it.
template <class It>
double clearance(const Particles& p, It first, It last, const Vec3& c, double cap) {
  for (It j = first; j != last; ++j) cap = std::min(cap, (p.x[*j] - c).norm() - p.radius[*j]);
  return cap;
}

// The grains whose centre lies beyond x (where an inserted or growing grain can meet them).
std::vector<std::size_t> grains_beyond(const Particles& p, double x) {
  std::vector<std::size_t> near;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.x[k].x() > x) near.push_back(k);
  return near;
}

// A cut [a, a + slab) through the prepared packing, scored by how its rear face fits its own front
// face when copies of it are laid one after another (the next copy is the same grains shifted by
// slab): the grains of the rear face that would have to be left out, then the summed radius those
// that go in smaller lose.
struct CutFit {
  double a = 0;
  std::size_t left_out = 0;
  double shrink = 0;
  bool better_than(const CutFit& o) const {
    return left_out != o.left_out ? left_out < o.left_out : shrink < o.shrink;
  }
};

// The grains' x order once, then every candidate's faces by binary search: each candidate costs
// (rear-face grains) x (front-face grains).
CutFit fit_cut(const Particles& p, const std::vector<std::size_t>& by_x, double a, double slab, double reach,
               double min_radius, double min_shrink) {
  const auto rear0 = first_at(p, by_x, a), rear1 = first_at(p, by_x, a + reach);
  const auto front0 = first_at(p, by_x, a + slab - reach), front1 = first_at(p, by_x, a + slab);
  CutFit f;
  f.a = a;
  for (auto i = rear0; i != rear1; ++i) {
    const Vec3 c = p.x[*i] + Vec3(slab, 0, 0);  // the rear-face grain in the next copy
    const double r = p.radius[*i];
    const double clearance = regolith::clearance(p, front0, front1, c, r);
    if (clearance < std::max(min_shrink * r, min_radius))
      ++f.left_out;
    else
      f.shrink += r - clearance;
  }
  return f;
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
  if (std::as_const(w).body_dynamics())
    throw std::invalid_argument("bed window: the bed's grains are clumps: the window copies a slab of the bed "
                                "sphere by sphere, which needs a bed of spheres (recycling.enabled: false)");
  const Particles& p = std::as_const(w).particles();
  const auto* rear = dynamic_cast<const PlaneWall*>(&bed_wall(w, bed.bed_walls(), "wall_x_min"));
  if (!rear) throw std::logic_error("bed window: wall_x_min is not a plane");
  x_min_ = rear->point().x();
  x_max_ = x_min_ + L;
  front_ = x_front0_ = x_max_;
  // The template: of the interior cuts (a grain diameter and a half clear of both end walls,
  // whose packing is looser beside them), the one whose faces fit best.
  const double dmax = bed.max_diameter(), margin = 1.5 * dmax;
  const double lo = x_min_ + margin, hi = x_max_ - margin - slab_;
  if (!(hi >= lo))
    throw std::invalid_argument("bed window: the bin (" + number_text(L, 4) + " m) is too short for an interior slab of " +
                                number_text(slab_, 4) + " m: it needs slab + " + number_text(2 * margin, 4) +
                                " m (three largest grain diameters)");
  double rmin = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> by_x(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    by_x[k] = k;
    rmin = std::min(rmin, p.radius[k]);
    next_id_ = std::max(next_id_, p.id[k] + 1);
  }
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t i, std::size_t j) { return p.x[i].x() < p.x[j].x(); });
  // Grain volume by centre in [a, b): prefix sums over the x order.
  std::vector<double> cum(by_x.size() + 1, 0.0);
  for (std::size_t k = 0; k < by_x.size(); ++k) cum[k + 1] = cum[k] + std::pow(p.radius[by_x[k]], 3);
  const auto volume = [&](double a, double b) {
    const auto at = [&](double x) { return std::size_t(first_at(p, by_x, x) - by_x.begin()); };
    return cum[at(b)] - cum[at(a)];
  };
  // Of the cuts holding the interior's grain volume per length (within kTemplateVolumeTolerance),
  // the best fitting: choosing on the fit alone prefers cuts with sparse faces, a template some
  // 5 % lighter than the ground it continues.
  const double mean = volume(lo, hi + slab_) * slab_ / (hi + slab_ - lo);
  const double step = std::max(0.05 * dmax, (hi - lo) / 2000);  // at most 2,001 candidates
  CutFit best;
  double best_off = std::numeric_limits<double>::infinity();  // the closest volume, when none is within the tolerance
  bool any = false;
  for (int c = 0; lo + c * step <= hi + 1e-12; ++c) {
    const double a = lo + c * step, off = std::abs(volume(a, a + slab_) / mean - 1);
    const bool within = off <= kTemplateVolumeTolerance;
    if (!within && (any || off >= best_off)) continue;
    const CutFit f = fit_cut(p, by_x, a, slab_, dmax, 0.5 * rmin, kMinShrink);
    if (within && (!any || f.better_than(best))) {
      best = f;
      any = true;
    } else if (!within) {
      best = f;
      best_off = off;
    }
  }
  ta_ = best.a;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double x = p.x[k].x(), r = p.radius[k];
    if (x >= ta_ && x < ta_ + slab_) {  // by centre: straddlers of both faces too
      tx_.push_back(Vec3(x - ta_, p.x[k].y(), p.x[k].z()));
      tr_.push_back(r);
      tv_.push_back(p.v[k]);
      tw_.push_back(p.w[k]);
      protrusion_ = std::max(protrusion_, x - ta_ + r - slab_);
    }
  }
  if (tx_.empty()) throw std::invalid_argument("bed window: the template slab holds no grain");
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
      // beyond the original front: the template slab [a, a + slab) repeated
      if (x >= x_front0_) x = ta_ + std::fmod(x - x_front0_, slab_);
      const int src = int(std::floor((x - initial.x0) / h));
      if (src >= 0 && src < initial.nx) m.z[std::size_t(j) * nx + i] = initial.at(src, j);
    }
  return m;
}

// A grain inserted smaller than the template's smallest has that grain's mass until it grows past
// it: its critical time step stays at least that of the prepared bed's smallest grain, which the
// bed's time step is a fifth of. At its own mass, a grain of half that radius caged by several
// stiff contacts went unstable at that step.
void BedWindow::set_radius(std::size_t i, double r) {
  Particles& q = bed_.world().particles();
  const double rm = std::max(r, tr_min_);
  const double m = bed_.world().materials().material(bed_.grain_material()).density * 4.0 / 3.0 * kPi * rm * rm * rm;
  q.radius[i] = r;
  q.mass[i] = m;
  q.inertia[i] = 0.4 * m * r * r;
}

double BedWindow::wall_room(const Vec3& c, double front_wall) const {
  return std::min({0.5 * bed_.description().width - std::abs(c.y()), c.z(), front_wall - c.x()});
}

void BedWindow::grow() {
  if (growing_.empty()) return;
  World& w = bed_.world();
  Particles& q = w.particles();
  std::unordered_map<std::uint64_t, std::size_t> at;
  for (std::size_t i = 0; i < q.size(); ++i) at[q.id[i]] = i;
  // A grain grows only as far as it overlaps its neighbours and the walls by kGrowthOverlap more
  // than it does now: one caged (against the floor, or between grains that do not give way) waits
  // for them to move instead of building an overlap that blows the bed up when it is released.
  double x_low = std::numeric_limits<double>::infinity();
  for (const Growing& g : growing_)
    if (const auto it = at.find(g.id); it != at.end()) x_low = std::min(x_low, q.x[it->second].x());
  const std::vector<std::size_t> near = grains_beyond(q, x_low - 2 * bed_.max_diameter());
  std::vector<Growing> still;
  for (Growing g : growing_) {
    const auto it = at.find(g.id);
    if (it == at.end()) continue;  // removed at the rear before it was grown
    const std::size_t i = it->second;
    const Vec3 c = q.x[i];
    // the grains around it, not itself
    const auto self = std::find(near.begin(), near.end(), i);
    const double room = clearance(q, self + (self != near.end()), near.end(),
                                  c, clearance(q, near.begin(), self, c, wall_room(c, x_max_)));
    const double r0 = q.radius[i];
    const double r = std::max(r0, std::min({g.radius, r0 + kGrowth * g.radius, room + kGrowthOverlap * g.radius}));
    if (r > r0) set_radius(i, r);
    if (r >= g.radius) continue;
    if (++g.calls >= kMaxGrowthCalls) {  // caged for good: it stays at the size it reached
      ++stalled_;
      continue;
    }
    still.push_back(g);
  }
  growing_.swap(still);
  w.reinitialise();  // the lists and per-particle stiffness for the new radii
}

bool BedWindow::survey(HeightMap& m) {
  if (shifts_ == 0 || !growing_.empty() || m.nx <= 0 || m.resolution <= 0) return false;
  const double h = m.resolution;
  const int i0 = std::max(0, int(std::ceil((std::max(surveyed_to_, x_front0_) - m.x0) / h - 1e-9)));
  const int i1 = std::min(m.nx, int(std::floor((front_ - 0.5 * slab_ - m.x0) / h + 1e-9)));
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
    // The front wall moves to clear the new copy's front face (the template's, a cut whose grains
    // reach protrusion_ past it).
    const double wall_before = x_max_;
    translate(bed_wall(w, bed_.bed_walls(), "wall_x_max"), Vec3(front_ + slab_ + protrusion_ - x_max_, 0, 0), w.dt());
    // The template's rear face straddles front_: a grain of it that would overlap a grain already
    // there (the old front face, up to the wall) goes in at the radius that just clears its
    // neighbours and grows back to its own over the next calls (grow()); leaving such grains out
    // made each seam a loose layer (a solid fraction of 0.45 against 0.55 in the half slab behind
    // it), the ground ahead of a wheel some 13 % looser than the bed it continues.
    const std::vector<std::size_t> near = grains_beyond(p, front_ - 2 * bed_.max_diameter());
    struct Placed {
      std::size_t k;  // template grain
      Vec3 c;         // where it goes
      double r;       // the radius it goes in at
    };
    std::vector<Placed> keep;
    std::vector<std::size_t> misfits;
    const auto min_radius = [&](std::size_t k) { return std::max(kMinShrink * tr_[k], 0.5 * tr_min_); };
    for (std::size_t k = 0; k < tx_.size(); ++k) {
      const Vec3 c = tx_[k] + Vec3(front_, 0, 0);
      const double room = c.x() - tr_[k] < wall_before ? clearance(p, near.begin(), near.end(), c, tr_[k]) : tr_[k];
      if (room >= min_radius(k))
        keep.push_back(Placed{k, c, room < tr_[k] ? room * (1 - 1e-9) : tr_[k]});
      else
        misfits.push_back(k);
    }
    // A grain whose centre would sit in one already there is moved to the nearest place around it
    // (up to twice its radius away) where it clears the old grains, the copy's grains placed so far
    // (at their template's radius, to which the shrunk ones grow back) by at least its smallest
    // radius, and the walls (floor, sides, front) by its whole radius, and goes in there: left out, it would be a
    // hole in the seam (a few per cent of a slab's grains).
    const double wall_after = front_ + slab_ + protrusion_;
    std::size_t relocated = 0;
    for (std::size_t k : misfits) {
      const Vec3 c0 = tx_[k] + Vec3(front_, 0, 0);
      double best = -1;
      Vec3 best_c = c0;
      for (int step = 1; step <= kRelocationShells && best < 0; ++step)  // nearest shell first
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              if (dx == 0 && dy == 0 && dz == 0) continue;
              const Vec3 c = c0 + Vec3(dx, dy, dz).normalized() * (0.25 * step * tr_[k]);
              // the walls clear of its full radius: it grows back to it, and a wall does not give way
              if (wall_room(c, wall_after) < tr_[k]) continue;
              double room = clearance(p, near.begin(), near.end(), c, tr_[k]);
              // against the size the copy's grains grow back to, not the size they go in at
              for (const Placed& o : keep) room = std::min(room, (o.c - c).norm() - tr_[o.k]);
              if (room >= min_radius(k) && room > best) {
                best = room;
                best_c = c;
              }
            }
      if (best > 0) {
        keep.push_back(Placed{k, best_c, best < tr_[k] ? best * (1 - 1e-9) : tr_[k]});
        ++relocated;
      }
    }
    // The copy's front face: held where it goes in until the next copy arrives (the one before
    // is let go now, against this copy's rear face). Left free, it has no ground ahead to lean on
    // and the whole copy spreads forward and settles into the gap before the front wall.
    const std::uint64_t first_id = next_id_;
    std::vector<std::uint8_t> face(keep.size(), 0);
    for (std::size_t q = 0; q < keep.size(); ++q)
      face[q] = keep[q].r >= tr_[keep[q].k] && tx_[keep[q].k].x() > slab_ - bed_.max_diameter() ? 1 : 0;
    if (!hold_) {
      hold_ = std::make_shared<FrontFaceHold>();
      w.add_force_hook(hold_);
    }
    hold_->hold(first_id, std::move(face));
    for (const Placed& o : keep) {
      const int i = w.add_sphere(o.c, o.r, bed_.grain_material(), tv_[o.k]);
      Particles& q = w.particles();
      q.w[std::size_t(i)] = tw_[o.k];
      q.id[std::size_t(i)] = next_id_;
      if (o.r < tr_[o.k]) {
        set_radius(std::size_t(i), o.r);
        growing_.push_back(Growing{next_id_, tr_[o.k]});
        ++shrunk_;
      }
      ++next_id_;
    }
    relocated_ += relocated;
    inserted_ += keep.size();
    x_min_ += slab_;
    front_ += slab_;
    x_max_ = front_ + protrusion_;
    ++shifts_;
    ++moved;
    w.reinitialise();  // lists for the new grains; the time step is the bed's fixed one
  }
  return moved;
}

}  // namespace regolith
