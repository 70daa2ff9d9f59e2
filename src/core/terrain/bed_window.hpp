#pragma once
// A window over a long soil bin that follows a body driving along +x, so that the particle count
// stays bounded however far the body travels.
//
// The bin of a prepared Bed is the window. When the followed point (a wheel's centre) lies more
// than `behind` + one slab ahead of the rear wall, the window moves forward by one slab:
//   1. the grains not wholly ahead of x_min + slab are removed: the bed the body has already
//      passed, rut included;
//   2. both end walls (wall_x_min, wall_x_max) move forward by the slab;
//   3. the template slab is inserted in the new space at the front: a copy of a slab cut from the
//      interior of the bed as it was when the window was made (the grains whose centre lies in
//      [a, a + slab), with their velocities), translated, and the front wall moves to just clear
//      its front face. Of the interior cuts at least a grain diameter and a half from both end
//      walls that hold the interior's grain volume per length within 0.25 %, the one whose rear face
//      fits its own front face best (the fewest grains that would have to go in smaller, then the
//      least overlap) is taken, so that the seams between copies are as close to a cut through
//      the prepared packing as one slab allows. A grain of the
//      rear face that would overlap a grain already there goes in at the radius that just clears
//      them, if that is at least 0.35 of its own and half the template's smallest, and grows back
//      to its own by 2 % per call of follow() as far as its neighbours make room (it never
//      overlaps them or a wall by more than 2 % of its radius beyond what they do by themselves);
//      one that would need less is moved to the nearest place within
//      twice its radius where it fits (clear of the walls by its whole radius), else left out.
//      The grains of the new copy within a largest grain diameter of its front face are held
//      where they went in until the next copy arrives (a force hook of the world: the engine's
//      fused pass is off from the first shift while the window lives), and the previous copy's
//      face is let go.
//      Make the window right after Bed::prepare, load or reset.
// What this changes physically: the ground behind the rear wall is gone, so the rut and whatever
// it would still push back are cut off `behind` metres behind the body (keep it longer than the
// disturbed zone behind a wheel, a few wheel radii); the front wall is `length - behind` ahead and
// new ground appears there, never in front of the body's own disturbance as long as that is
// shorter than the distance to the front wall; the inserted slab repeats one piece of the
// prepared bed's interior (its packing and surface) rather than a fresh pluviation, so the laid-
// down ground has the interior's density, not the looser packing a wall leaves beside it; where
// two copies meet, the rear-face grains that overlap are grown in place, pushing their
// neighbours as they grow: a seam whose packing is a relaxed, not a prepared, one. The front
// face of the newest copy is a cut with no ground ahead (the front wall touches only its outermost
// grains): held, it stands in for that ground until the next copy comes, as the prepared bed's
// grains ahead of the cut did; left free, the whole copy spreads forward and settles into the gap
// (bench/results/recycling/README.md). Grains touching the
// moved end walls see a wall jump by one slab: the rear one leaves with its grains, the front one
// moves away from grains that then lean on the inserted slab. The world's time step and grains'
// material do not change.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "base/types.hpp"
#include "terrain/bed.hpp"

namespace regolith {

class BedWindow {
 public:
  // slab: m moved per shift (0 = the description's recycling.slab, else a tenth of the bin
  // length, at least 3 largest grain diameters);
  // behind: m kept behind the followed point (0 = the description's recycling.behind, else a
  // quarter of the bin length). Throws std::invalid_argument when the slab is not below half the
  // bin length, or the template slab holds no grain.
  explicit BedWindow(Bed& bed, double slab = 0, double behind = 0);
  ~BedWindow();  // lets the held face go (removes its force hook from the bed's world)
  BedWindow(const BedWindow&) = delete;
  BedWindow& operator=(const BedWindow&) = delete;

  // Moves the window forward while x - x_min() > behind + slab; returns the slabs moved now.
  int follow(double x);

  // The undisturbed surface of the ground the window will lay down, up to x_end: `initial` (the
  // bed's initial height map, as prepared) with the template slab's cells (those of [a, a + slab)
  // in the prepared bin) repeated beyond the bin's front at every slab, as follow() inserts the
  // template. What a driver measures sinkage
  // against on a long drive.
  HeightMap extended_surface(const HeightMap& initial, double x_end) const;

  // Once the grains inserted smaller have grown back, measures the laid-down ground in `m` (the
  // extended_surface map a driver measures sinkage against): the cells from where it last
  // measured up to half a slab behind the front wall (the front face changes when the next slab
  // arrives) get the surface of the grains there, which have settled below the template's.
  // Returns whether it changed m. Call it after follow(), with the followed body behind the cells.
  bool survey(HeightMap& m);

  double x_min() const { return x_min_; }  // rear wall, m
  double x_max() const { return x_max_; }  // front wall, m
  double front() const { return front_; }  // m, where the next slab's rear face goes (<= x_max)
  double template_from() const { return ta_; }  // m, the template's rear face a in the prepared bin
  double slab() const { return slab_; }
  double behind() const { return behind_; }
  std::size_t shifts() const { return shifts_; }
  std::size_t removed() const { return removed_; }    // grains removed from behind so far
  std::size_t inserted() const { return inserted_; }  // grains inserted ahead so far
  // of those, the rear-face grains inserted smaller than their template (clearing the grains
  // already there) that grow back to it over the next calls to follow()
  std::size_t shrunk() const { return shrunk_; }
  std::size_t relocated() const { return relocated_; }  // of those, moved off a grain already there
  std::size_t growing() const { return growing_.size(); }  // still smaller than their template
  // of the shrunk ones, those that stopped short of their template's radius, caged by neighbours
  // that did not give way
  std::size_t stalled() const { return stalled_; }
  std::size_t template_grains() const { return tx_.size(); }
  std::size_t held() const;  // grains of the newest copy's front face held now

 private:
  Bed& bed_;
  double slab_ = 0, behind_ = 0, x_min_ = 0, x_max_ = 0;
  double front_ = 0;            // where the next slab's rear face goes
  double x_front0_ = 0;         // the bin's front wall as the window was made
  double ta_ = 0;               // the template's rear face in the prepared bin
  double protrusion_ = 0;       // how far the template's grains reach past its front face
  std::vector<Vec3> tx_;        // template positions, x relative to the slab's rear face
  std::vector<double> tr_;      // template radii
  double tr_min_ = 0;           // the smallest of them
  std::vector<Vec3> tv_, tw_;   // template velocities and spins (as prepared: near rest)
  std::uint64_t next_id_ = 0;   // grains inserted get new, unique ids (contact history keys)
  std::size_t shifts_ = 0, removed_ = 0, inserted_ = 0, shrunk_ = 0, relocated_ = 0, stalled_ = 0;
  struct Growing {
    std::uint64_t id;  // Particles::id
    double radius;     // the template's radius it grows back to
    int calls = 0;     // growth steps taken
  };
  std::vector<Growing> growing_;
  // The newest copy's front face (its grains within a largest grain diameter of it) is held where
  // it went in until the next copy arrives (terrain/bed_window.cpp: FrontFaceHold).
  std::shared_ptr<class FrontFaceHold> hold_;
  double surveyed_to_ = 0;  // m: survey() has measured the laid-down cells before this x
  void grow();  // one growth step of the grains inserted smaller
  // Particle i at radius r, with the mass of a grain of that radius but at least the template's
  // smallest grain's (bed_window.cpp says why), and the inertia of that mass at r.
  void set_radius(std::size_t i, double r);
  // How far a grain centred at c is from the side walls, the floor and a front wall at front_wall.
  double wall_room(const Vec3& c, double front_wall) const;
};

}  // namespace regolith
