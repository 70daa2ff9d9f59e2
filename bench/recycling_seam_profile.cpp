// Solid fraction and surface height along x of a recycled bed: the prepared bin's half-slabs
// against those the window laid down (terrain/bed_window.hpp). Loads a saved bed whose description
// turns recycling on, moves the window SHIFTS slabs (12 calls of follow() with 5 ms of stepping
// each per slab, then 60 more for the grown-in grains to finish), and prints both profiles: the
// solid volume of the grains whose centre lies in each half slab below 0.8 of the 20 mm bed's
// depth, over that volume, and the mean of the highest grain top per 3 mm cell. (The 0.05 m bin
// width and 0.02 m depth are those of bench/recycling_bench.sh's beds.) It also prints how far
// the grains of each inserted copy have moved from where they went in by the time the next copy
// arrives, by quarter of the slab (rear to front, by where they went in): mean forward (dx),
// vertical (dz) and total displacement.
//
//   g++ -O2 -std=gnu++17 -fopenmp -Isrc/core -isystem /usr/include/eigen3 bench/recycling_seam_profile.cpp \
//     -o $BENCH_WORK/seam -Lbuild/devel/lib -lregolith_core -Wl,-rpath,$PWD/build/devel/lib
//   $BENCH_WORK/seam $BENCH_WORK/recycling/window_seed1/bed/bed.yaml 6
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <cstdlib>
#include <unordered_map>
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
  const double slab = win.slab(), width = 0.05, depth = 0.02;
  const double cut_z = 0.8 * depth;  // below the rough surface
  auto profile = [&](const char* tag) {
    std::map<long, double> vol;
    std::map<std::pair<long,long>, double> top;  // 3 mm cells: highest grain top
    const Particles& pp = std::as_const(w).particles();
    for (std::size_t i = 0; i < pp.size(); ++i) {
      auto key = std::make_pair(long(std::floor(pp.x[i].x() / 0.003)), long(std::floor((pp.x[i].y() + 0.025) / 0.003)));
      top[key] = std::max(top.count(key) ? top[key] : 0.0, pp.x[i].z() + pp.radius[i]);
    }
    std::map<long, std::pair<double,int>> surf;
    for (auto& [k, h] : top) { long b = long(std::floor((k.first + 0.5) * 0.003 / (slab / 2))); surf[b].first += h; surf[b].second++; }
    const Particles& p = std::as_const(w).particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i].z() < cut_z) vol[long(std::floor(p.x[i].x() / (slab / 2)))] += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
    std::printf("%s grains %zu x %.4f..%.4f\n", tag, p.size(), win.x_min(), win.x_max());
    for (auto& [k, v] : vol) std::printf("  x %.4f-%.4f  solid %.3f  surface %.2f mm\n", k * slab / 2, (k + 1) * slab / 2, v / (slab / 2 * width * cut_z), surf.count(k) ? 1e3 * surf[k].first / surf[k].second : 0.0);
  };
  profile("prepared");
  double x = win.x_min() + win.behind() + slab;
  const std::uint64_t per = std::uint64_t(0.005 / w.dt());
  struct In { Vec3 c; double xr; };
  std::unordered_map<std::uint64_t, In> last;  // the newest copy's grains as they went in
  double sum_dx[4] = {0}, sum_dz[4] = {0}, sum_d[4] = {0};
  int cnt[4] = {0};
  for (int s = 0; s < shifts; ++s) {
    x += slab;
    const Particles& p = std::as_const(w).particles();
    for (std::size_t i = 0; i < p.size(); ++i) {  // the newest copy, before the next arrives
      const auto it = last.find(p.id[i]);
      if (it == last.end()) continue;
      const int q = std::min(3, std::max(0, int(std::floor(it->second.xr / slab * 4))));
      const Vec3 d = p.x[i] - it->second.c;
      sum_dx[q] += d.x(); sum_dz[q] += d.z(); sum_d[q] += d.norm(); cnt[q]++;
    }
    std::uint64_t id0 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) id0 = std::max(id0, p.id[i] + 1);
    for (int c = 0; c < 12; ++c) {
      const double front = win.front();
      const int moved = win.follow(x);
      if (moved == 1) {  // (two in one call: the copies are not told apart, and not measured)
        last.clear();
        const Particles& q = std::as_const(w).particles();
        for (std::size_t i = 0; i < q.size(); ++i)
          if (q.id[i] >= id0) last[q.id[i]] = In{q.x[i], q.x[i].x() - front};
      } else if (moved > 1) {
        last.clear();
      }
      w.run(per);
    }
  }
  for (int c = 0; c < 60; ++c) { win.follow(x); w.run(per); }
  profile("after");
  for (int q = 0; q < 4; ++q)
    std::printf("copy quarter %d: grains %d, moved dx %.1f um dz %.1f um |d| %.1f um\n", q, cnt[q],
                1e6 * sum_dx[q] / cnt[q], 1e6 * sum_dz[q] / cnt[q], 1e6 * sum_d[q] / cnt[q]);
  std::printf("removed %zu inserted %zu shifts %zu template %zu shrunk %zu relocated %zu growing %zu max speed %g\n", win.removed(), win.inserted(), win.shifts(), win.template_grains(), win.shrunk(), win.relocated(), win.growing(), w.max_speed());
}
