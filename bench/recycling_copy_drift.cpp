// How far the grains of each copy a recycling window inserts (terrain/bed_window.hpp) have moved
// from where they went in when the next copy arrives, by quarter of the slab (rear to front, by
// the position they went in at): mean forward (dx), vertical (dz) and total displacement. Loads a
// saved bed whose description turns recycling on and moves the window SHIFTS slabs (12 calls of
// follow() with 5 ms of stepping each per slab), as bench/recycling_seam_profile.cpp does.
//
//   g++ -O2 -std=gnu++17 -fopenmp -Isrc/core -isystem /usr/include/eigen3 bench/recycling_copy_drift.cpp \
//     -o $BENCH_WORK/drift -Lbuild/devel/lib -lregolith_core -Wl,-rpath,$PWD/build/devel/lib
//   $BENCH_WORK/drift $BENCH_WORK/recycling/window_seed1/bed/bed.yaml 6
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>
#include <cstdlib>
#include <utility>
#include <algorithm>
#include "terrain/bed.hpp"
#include "terrain/bed_window.hpp"
#include "world/world.hpp"
using namespace regolith;
int main(int argc, char** argv) {
  auto bed = Bed::load(argv[1]);
  const int shifts = argc > 2 ? std::atoi(argv[2]) : 6;
  World& w = bed->world();
  BedWindow win(*bed);
  const double slab = win.slab();
  double x = win.x_min() + win.behind() + slab;
  const std::uint64_t per = std::uint64_t(0.005 / w.dt());
  struct In { Vec3 c; double xr; };
  std::unordered_map<std::uint64_t, In> last;  // the newest copy's grains as inserted
  double sum_dx[4] = {0}, sum_dz[4] = {0}, sum_d[4] = {0}; int cnt[4] = {0};
  for (int s = 0; s < shifts; ++s) {
    x += slab;
    // measure the newest copy just before the next shift
    const Particles& p = std::as_const(w).particles();
    if (!last.empty()) {
      for (std::size_t i = 0; i < p.size(); ++i) {
        auto it = last.find(p.id[i]); if (it == last.end()) continue;
        int q = std::min(3, std::max(0, int(std::floor(it->second.xr / slab * 4))));
        Vec3 d = p.x[i] - it->second.c;
        sum_dx[q] += d.x(); sum_dz[q] += d.z(); sum_d[q] += d.norm(); cnt[q]++;
      }
    }
    std::uint64_t id0 = 0; for (std::size_t i = 0; i < p.size(); ++i) id0 = std::max(id0, p.id[i] + 1);
    for (int c = 0; c < 12; ++c) {
      const double front_call = win.front();
      const int moved = win.follow(x);
      if (moved > 1) std::printf("note: %d shifts in one call\n", moved);
      if (moved == 1) {
        last.clear();
        const Particles& pp = std::as_const(w).particles();
        for (std::size_t i = 0; i < pp.size(); ++i) if (pp.id[i] >= id0) last[pp.id[i]] = In{pp.x[i], pp.x[i].x() - front_call};
      }
      w.run(per);
    }
  }
  std::printf("inserted %zu shifts %zu\n", win.inserted(), win.shifts());
  for (int q = 0; q < 4; ++q) std::printf("quarter %d grains %d mean dx %.1f um dz %.1f um |d| %.1f um\n", q, cnt[q], 1e6*sum_dx[q]/cnt[q], 1e6*sum_dz[q]/cnt[q], 1e6*sum_d[q]/cnt[q]);
}
