// The recycling window of long drives (terrain/bed_window.hpp): it keeps the particle count
// bounded, moves the end walls with it, keeps ids unique and does not blow the bed up; the
// ground it lays down is as dense as the prepared bed's interior and its surface repeats the
// template slab's. (A wheel driven through a recycled bed:
// test_bullet_recycled_bed.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include "geometry/wall.hpp"
#include "terrain/bed.hpp"
#include "terrain/bed_window.hpp"
#include "test_bed_support.hpp"
#include "world/world.hpp"

using namespace regolith;
using regolith::bed_test::micro_description;

namespace {

// Grain volume per bin volume in [x0, x1) x the bin's width x [0, z1), counting the grains by
// centre (the same rule for the two regions compared).
double solid_fraction(const Particles& p, double x0, double x1, double width, double z1) {
  double v = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.x[k].x() >= x0 && p.x[k].x() < x1 && p.x[k].z() < z1) v += 4.0 / 3.0 * M_PI * std::pow(p.radius[k], 3);
  return v / ((x1 - x0) * width * z1);
}

double plane_x(const World& w, const char* name) {
  for (const auto& wall : w.walls())
    if (wall->name == name) return static_cast<const PlaneWall&>(*wall).point().x();
  return NAN;
}

}  // namespace

TEST(BedWindow, KeepsTheCountBoundedAndMovesItsWalls) {
  std::unique_ptr<Bed> bed = Bed::prepare(micro_description());
  World& w = bed->world();
  const std::size_t n0 = w.particles().size();
  BedWindow win(*bed, 0.009, 0.006);
  EXPECT_GT(win.template_grains(), 5u);
  EXPECT_DOUBLE_EQ(win.x_min(), 0.0);
  EXPECT_EQ(win.follow(0.010), 0);  // 0.010 - 0 < 0.006 + 0.009
  double x = 0.010;
  for (int k = 0; k < 6; ++k) {
    x += 0.009;
    EXPECT_EQ(win.follow(x), 1) << k;
    w.run(200);
    // bounded: one slab out, one slab's template in
    EXPECT_LT(double(w.particles().size()), 1.25 * double(n0));
    EXPECT_GT(double(w.particles().size()), 0.75 * double(n0));
  }
  EXPECT_EQ(win.shifts(), 6u);
  EXPECT_NEAR(win.x_min(), 6 * 0.009, 1e-12);
  EXPECT_NEAR(plane_x(w, "wall_x_min"), win.x_min(), 1e-12);
  EXPECT_NEAR(plane_x(w, "wall_x_max"), win.x_max(), 1e-12);
  // every grain inside the moved bin; no two grains overlap by more than a fraction of a radius
  // (inserted grains sit where their template sat, behind the old front wall)
  const Particles& p = w.particles();
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_GT(p.x[k].x(), win.x_min()) << k;
    EXPECT_LT(p.x[k].x(), win.x_max()) << k;
  }
  // ids stay unique (they key the contact history)
  std::vector<std::uint64_t> ids(p.id.begin(), p.id.end());
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end());
  // the bed did not blow up: no grain faster than one falling two grain diameters into a seam
  w.run(2000);
  EXPECT_LT(w.max_speed(), std::sqrt(2 * 9.81 * 2 * bed->max_diameter()));
}

TEST(BedWindow, InsertedSlabsHoldTheTemplatesGrains) {
  // The ground the window lays down must be as dense as the bed it continues: each shift inserts
  // the template slab's grains, those of its rear face that overlap the old front face smaller,
  // and they grow back to the template's radii. Counted against the template (an independent
  // count: the grains of the prepared bed's front slab), at most a few per cent go missing.
  std::unique_ptr<Bed> bed = Bed::prepare(micro_description());
  World& w = bed->world();
  const double d = bed->max_diameter(), width = bed->description().width, z1 = 0.7 * bed->description().depth;
  const Particles p0 = w.particles();  // the prepared bed, before the window moves
  const double interior = solid_fraction(p0, 1.5 * d, bed->length() - 1.5 * d, width, z1);
  BedWindow win(*bed, 0.009, 0.006);
  const double rmin = 0.5 * 2.5e-3;  // the description's smallest grain
  double x = 0.015;
  const std::uint64_t per = std::uint64_t(2e-3 / w.dt());
  for (int k = 0; k < 5; ++k) {
    x += 0.009;
    for (int c = 0; c < 60; ++c) {  // growth: 2 % of a radius per call, as far as there is room
      win.follow(x);
      w.run(per);
    }
  }
  for (int c = 0; c < 200 && win.growing() > 0; ++c) {  // the last copy's grains finish growing
    win.follow(x);
    w.run(per);
  }
  EXPECT_GE(win.shifts(), 5u);
  EXPECT_GT(win.shrunk(), 0u) << "no rear-face grain met the old front face";
  EXPECT_EQ(win.growing(), 0u) << "grains still below their template's radius";
  EXPECT_GE(double(win.inserted()), 0.97 * double(win.shifts() * win.template_grains()))
      << win.inserted() << " inserted of " << win.shifts() << " x " << win.template_grains();
  const Particles& p = std::as_const(w).particles();
  // every grain back to its template's size but the few caged by neighbours that did not give way
  std::size_t small = 0;
  for (std::size_t k = 0; k < p.size(); ++k) small += p.radius[k] < rmin * (1 - 1e-12) ? 1 : 0;
  EXPECT_LE(small, win.stalled());
  EXPECT_LE(double(win.stalled()), 0.02 * double(win.inserted()));
  w.run(1000);
  // As much ground per metre as the prepared bed's interior, and as dense (independent measures:
  // the same sums on the bed before the window was made). The ground: the whole copies clear of
  // the rear wall, up to the front wall (a copy's front-face grains lean into the gap before
  // the wall until the next copy arrives); the density: their solid fraction below z1, away from
  // both end walls, which scatters by a few per cent with the settling on a stretch this short.
  const double slab = win.slab();
  double x0 = bed->length();
  while (x0 < win.x_min() + 1.5 * d) x0 += slab;
  const double copies = std::round((win.front() - x0) / slab);
  ASSERT_GE(copies, 2.0);
  const double per_copy = solid_fraction(p, x0, win.x_max(), width, 1.0) * (win.x_max() - x0) / copies;
  const double per_slab0 = solid_fraction(p0, 1.5 * d, bed->length() - 1.5 * d, width, 1.0) * slab;
  const double laid = solid_fraction(p, x0, win.front() - 1.5 * d, width, z1);
  std::printf("solid fraction below %.1f mm: prepared interior %.4f, laid down %.4f; grain volume per slab: laid down / "
              "prepared interior %.4f over %.0f copies (inserted %zu, relocated %zu, shrunk %zu, stalled %zu)\n",
              1e3 * z1, interior, laid, per_copy / per_slab0, copies, win.inserted(), win.relocated(), win.shrunk(),
              win.stalled());
  EXPECT_NEAR(per_copy, per_slab0, 0.03 * per_slab0);
  EXPECT_NEAR(laid, interior, 0.05 * interior);
  EXPECT_LT(w.max_speed(), std::sqrt(2 * 9.81 * 2 * bed->max_diameter()));
}

TEST(BedWindow, RefusesASlabAsLongAsTheBin) {
  std::unique_ptr<Bed> bed = Bed::prepare(micro_description());
  EXPECT_THROW(BedWindow(*bed, 0.02, 0.005), std::invalid_argument);
}

TEST(BedWindow, RefusesABinWithNoInteriorSlab) {
  // 7 mm is below half a 15 mm bin, but no 7 mm cut lies a grain diameter and a half clear of
  // both end walls (grains up to 3.5 mm: 7 + 10.5 > 15 mm)
  BedDescription d = micro_description();
  d.length = 0.015;
  std::unique_ptr<Bed> bed = Bed::prepare(d);
  ASSERT_LE(bed->max_diameter(), 3.5e-3 + 1e-12);
  ASSERT_GT(0.007 + 3 * bed->max_diameter(), 0.015);
  try {
    BedWindow win(*bed, 0.007, 0.004);
    ADD_FAILURE() << "a window with no interior template slab was made";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too short for an interior slab"), std::string::npos) << e.what();
  }
}

TEST(BedWindow, TakesTheTemplateFromTheInterior) {
  std::unique_ptr<Bed> bed = Bed::prepare(micro_description());
  BedWindow win(*bed, 0.009, 0.006);
  const double d = bed->max_diameter();
  EXPECT_GE(win.template_from(), 1.5 * d - 1e-12);
  EXPECT_LE(win.template_from() + win.slab(), bed->length() - 1.5 * d + 1e-12);
  // after a shift the front wall clears the template's front face, which is a cut: its grains
  // reach past it
  World& w = bed->world();
  std::uint64_t before = 0;
  for (std::uint64_t id : w.particles().id) before = std::max(before, id + 1);
  ASSERT_EQ(win.follow(0.016), 1);
  EXPECT_NEAR(win.front(), bed->length() + 0.009, 1e-12);
  EXPECT_GE(win.x_max(), win.front());
  EXPECT_LT(win.x_max() - win.front(), bed->max_diameter());
  // Left free, that face has no ground ahead to lean on and the copy spreads into the gap before
  // the front wall; the window holds the copy's grains within a largest diameter of it where they
  // went in, and lets them go when the next copy arrives against them.
  std::vector<std::uint64_t> face;
  std::vector<Vec3> at;
  {
    const Particles& p = std::as_const(w).particles();
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p.id[k] >= before && p.x[k].x() > win.front() - d) {
        face.push_back(p.id[k]);
        at.push_back(p.x[k]);
      }
  }
  ASSERT_GT(face.size(), 3u);
  EXPECT_EQ(win.held(), face.size());
  auto moved = [&](double& most) {
    const Particles& p = std::as_const(w).particles();
    most = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const auto f = std::find(face.begin(), face.end(), p.id[k]);
      if (f != face.end()) most = std::max(most, (p.x[k] - at[std::size_t(f - face.begin())]).norm());
    }
  };
  const std::uint64_t per = std::uint64_t(2e-3 / w.dt());
  for (int c = 0; c < 20; ++c) {  // 40 ms: a free cut face slumps by a good part of a grain
    EXPECT_EQ(win.follow(0.016), 0);
    w.run(per);
  }
  double most = 0;
  moved(most);
  EXPECT_LT(most, 1e-7) << "a held grain moved";
  ASSERT_EQ(win.follow(0.025), 1);  // the next copy: the face is let go, the new one held
  EXPECT_GT(win.held(), 3u);
  for (int c = 0; c < 20; ++c) {
    win.follow(0.025);
    w.run(per);
  }
  moved(most);
  EXPECT_GT(most, 1e-7) << "the old face was not let go";
  EXPECT_LT(w.max_speed(), std::sqrt(2 * 9.81 * 2 * d));
}

TEST(BedWindow, ExtendedSurfaceRepeatsTheTemplateSlab) {
  std::unique_ptr<Bed> bed = Bed::prepare(micro_description());
  const double slab = 0.009;
  BedWindow win(*bed, slab, 0.006);
  const HeightMap& m0 = bed->initial_height_map();
  const HeightMap m = win.extended_surface(m0, 0.08);
  ASSERT_EQ(m.ny, m0.ny);
  ASSERT_GE(m.x0 + m.nx * m.resolution, 0.08 - 1e-12);
  const double front = bed->length(), h = m0.resolution;
  int compared = 0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double x = m.x0 + (i + 0.5) * h;
      if (x < front) {  // inside the bin: the initial map itself
        ASSERT_TRUE(std::isnan(m.at(i, j)) == std::isnan(m0.at(i, j)));
        if (!std::isnan(m0.at(i, j))) EXPECT_EQ(m.at(i, j), m0.at(i, j));
        continue;
      }
      // k slabs past the front: the cell of the template slab (an interior cut [a, a + slab) of
      // the prepared bin) at the same offset into its slab
      const double into = std::fmod(x - front, slab);
      const int src = int(std::floor((win.template_from() + into - m0.x0) / h));
      if (src < 0 || src >= m0.nx || std::isnan(m0.at(src, j))) continue;
      EXPECT_EQ(m.at(i, j), m0.at(src, j)) << "cell " << i << ", " << j;
      ++compared;
    }
  EXPECT_GT(compared, 50);
}
