// Clumps in the engine's fast machinery: the fused pass (each body integrated where the sweep
// reaches its member rows) gives the bits of the plain loops; spatial sorting keeps ids, body
// membership and contact history; the rebuild prediction's travel bound holds.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

#include "world/clumps.hpp"
#include "world/reference_problem.hpp"
#include "world/world.hpp"

using namespace regolith;

namespace {

// A loose heap of clumps of the four FJS-1 templates (config/clumps, about 1 mm grains) with a
// free sphere in every fifth slot, thrown onto a plate at random orientations and velocities:
// Hertz-Mindlin with rolling resistance (the fast kernel in batches), several list rebuilds
// and sorts in a few hundred steps.
void build_clump_heap(World& w, int threads, bool sort, bool fused, int slots = 240) {
  w.settings().gravity = Vec3(0, 0, -9.81);
  w.settings().threads = threads;
  w.settings().spatial_sort = sort;
  w.settings().spatial_sort_min = 0;
  w.settings().fused_pass = fused;
  w.settings().time_step_safety = 0.5;
  w.settings().skin = 0.3e-3;
  use_reference_law_on_floor(w);
  ClumpSet& cs = ClumpSet::of(w);
  cs.set_threads(threads);
  double reach = 0;
  for (const char* name : {"fjs1_elongated", "fjs1_flat", "fjs1_general", "fjs1_sphere_like"}) {
    const int t = cs.add_template(ClumpTemplate::load(std::string("config/clumps/") + name + ".yaml"));
    reach = std::max(reach, cs.clump_template(t).bounding_radius);
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 1);
  const double a = 2.0 * reach;
  const int side = 8;
  for (int k = 0; k < slots; ++k) {
    const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
    const Vec3 x0(ix * a + 1e-5 * u(rng), iy * a + 1e-5 * u(rng), reach + iz * a);
    const Vec3 v(0.3 * u(rng), 0.3 * u(rng), 0.1 * u(rng) - 0.3 - 0.8 * iz);  // upper layers faster
    if (k % 5 == 4) {
      w.add_sphere(x0, 0.3e-3 * (1 + 0.1 * u(rng)), 0, v);
      continue;
    }
    const Quat q = Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
    cs.add(w, k % 4, 0, x0, q, v, Vec3(50 * u(rng), 50 * u(rng), 50 * u(rng)));
  }
  w.initialise();
}

const ClumpSet& clumps_of(const World& w) { return dynamic_cast<const ClumpSet&>(*w.body_dynamics()); }

}  // namespace

TEST(ClumpFusedPass, SameBitsAsThePlainLoops) {
  for (int threads : {1, 2, 3}) {
    World a, b;
    build_clump_heap(a, threads, true, true);
    build_clump_heap(b, threads, true, false);
    std::size_t touching = 0;  // summed over the 40 samples
    for (int k = 0; k < 40; ++k) {
      a.run(10);
      b.run(10);
      ASSERT_EQ(a.walls()[0]->force, b.walls()[0]->force) << "threads " << threads << " step " << a.steps();
      touching += std::as_const(a).touching_pairs();
    }
    const World& ca = a;
    const World& cb = b;
    EXPECT_GT(ca.fused_steps(), 150u) << "threads " << threads;  // (the rest: rebuild steps and the one after)
    EXPECT_EQ(cb.fused_steps(), 0u);
    EXPECT_EQ(ca.prediction_misses(), 0u);
    EXPECT_GT(ca.neighbors().builds(), 2u) << "threads " << threads;
    EXPECT_GT(ca.reorders(), 0u);
    EXPECT_EQ(ca.reorders(), cb.reorders());
    EXPECT_EQ(ca.touching_pairs(), cb.touching_pairs());
    EXPECT_GT(touching, 1000u);  // clumps collide throughout
    const Particles& pa = ca.particles();
    const Particles& pb = cb.particles();
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      ASSERT_EQ(pa.id[i], pb.id[i]);
      ASSERT_EQ(pa.x[i], pb.x[i]) << "threads " << threads << " particle " << i;
      ASSERT_EQ(pa.v[i], pb.v[i]) << "threads " << threads;
      ASSERT_EQ(pa.w[i], pb.w[i]) << "threads " << threads;
      ASSERT_EQ(pa.f[i], pb.f[i]) << "threads " << threads;
    }
    const ClumpSet& sa = clumps_of(ca);
    const ClumpSet& sb = clumps_of(cb);
    for (std::size_t k = 0; k < sa.bodies(); ++k) {
      ASSERT_EQ(sa.state(k).x, sb.state(k).x);
      ASSERT_EQ(sa.state(k).v, sb.state(k).v);
      ASSERT_EQ(sa.state(k).q.coeffs(), sb.state(k).q.coeffs());
      ASSERT_EQ(sa.state(k).L, sb.state(k).L);
    }
    EXPECT_EQ(ca.kinetic_energy(), cb.kinetic_energy());
  }
}

TEST(ClumpFusedPass, SortingKeepsIdsMembershipAndHistory) {
  World a, b;
  build_clump_heap(a, 2, false, true);
  build_clump_heap(b, 2, true, true);
  // ids of each body's members as added (ids are handed out in insertion order)
  std::vector<std::vector<std::uint64_t>> ids0;
  for (std::size_t k = 0; k < clumps_of(a).bodies(); ++k) {
    ids0.emplace_back();
    for (std::size_t i : clumps_of(a).members(k)) ids0.back().push_back(std::as_const(a).particles().id[i]);
  }
  a.run(400);
  b.run(400);
  const World& ca = a;
  const World& cb = b;
  EXPECT_EQ(ca.reorders(), 0u);
  EXPECT_GT(cb.reorders(), 0u);
  EXPECT_GT(cb.fused_steps(), 150u);
  const Particles& pa = ca.particles();
  const Particles& pb = cb.particles();
  std::vector<std::size_t> at(pb.size());
  bool moved_index = false;
  for (std::size_t i = 0; i < pb.size(); ++i) {
    at[pb.id[i]] = i;
    moved_index = moved_index || pb.id[i] != i;
  }
  ASSERT_TRUE(moved_index);
  const ClumpSet& sa = clumps_of(ca);
  const ClumpSet& sb = clumps_of(cb);
  // the sort moved bodies past each other (so the set's own per-body storage, kept in row order,
  // was permuted and every call below goes through its body -> slot map)
  bool bodies_reordered = false;
  for (std::size_t k = 1; k < sb.bodies(); ++k) bodies_reordered = bodies_reordered || sb.members(k)[0] < sb.members(k - 1)[0];
  EXPECT_TRUE(bodies_reordered);
  for (std::size_t k = 0; k < sb.bodies(); ++k) {
    const std::vector<std::size_t> m = sb.members(k);
    ASSERT_EQ(m.size(), ids0[k].size());
    const Mat3 R = sb.rotation(k);
    const ClumpTemplate& t = sb.clump_template(sb.template_of(k));
    for (std::size_t j = 0; j < m.size(); ++j) {
      EXPECT_EQ(pb.id[m[j]], ids0[k][j]) << "body " << k;   // the same particle, in member order
      EXPECT_EQ(pb.body[m[j]], int(k));
      EXPECT_EQ(m[j], m[0] + j) << "body " << k;            // members kept in consecutive rows
      // where the body's pose puts that member of the template
      EXPECT_LT((pb.x[m[j]] - sb.state(k).x - R * t.offsets[j]).norm(), 1e-15);
    }
  }
  // only the order of force summation differs: rounding-level differences (regression bound on
  // this heap's growth of rounding over 400 steps)
  double worst = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa.radius[i], pb.radius[at[pa.id[i]]]);
    worst = std::max(worst, (pa.x[i] - pb.x[at[pa.id[i]]]).norm());
  }
  EXPECT_LT(worst, 1e-10);
  for (std::size_t k = 0; k < sa.bodies(); ++k) EXPECT_LT((sa.state(k).x - sb.state(k).x).norm(), 1e-10);
  // the contact history went along with the pairs (by id pair)
  auto hist_map = [](const World& w) {
    std::map<std::pair<std::uint64_t, std::uint64_t>, std::vector<double>> h;
    const NeighborList& nl = w.neighbors();
    const auto& off = nl.offsets();
    const auto& part = nl.partners();
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
        const double* x = nl.history(k);
        std::vector<double> v(x, x + nl.stride());
        bool nz = false;
        for (double e : v) nz = nz || e != 0;
        std::uint64_t p = w.particles().id[i], q = w.particles().id[part[k]];
        if (p > q) {  // history vectors are antisymmetric in the pair
          std::swap(p, q);
          for (double& e : v) e = -e;
        }
        if (nz) h[{p, q}] = v;
      }
    return h;
  };
  const auto ha = hist_map(ca), hb = hist_map(cb);
  ASSERT_EQ(ha.size(), hb.size());
  ASSERT_GT(ha.size(), 30u);
  for (const auto& kv : ha) {
    auto it = hb.find(kv.first);
    ASSERT_TRUE(it != hb.end());
    for (std::size_t c0 = 0; c0 + 3 <= kv.second.size(); c0 += 3) {
      const double mag = Vec3(kv.second[c0], kv.second[c0 + 1], kv.second[c0 + 2]).norm();
      for (std::size_t c = c0; c < c0 + 3; ++c) EXPECT_NEAR(kv.second[c], it->second[c], 1e-6 * mag);
    }
  }
}

// The bound on a step's member travel (ClumpSet::travel_bound) against the travel itself, for a
// fast-spinning asymmetric clump under gravity: never below it, and not so loose that the
// prediction would refuse the fused pass without need.
TEST(ClumpFusedPass, TravelBoundHoldsAndIsTight) {
  World w;
  w.settings().gravity = Vec3(0, 0, -9.81);
  Material m;
  w.materials().add(m);
  ClumpSet& cs = ClumpSet::of(w);
  const int t = cs.add_template(ClumpTemplate::load("config/clumps/fjs1_general.yaml"));
  cs.add(w, t, 0, Vec3(0, 0, 1), Quat(0.3, 0.5, -0.2, 0.8).normalized(), Vec3(0.3, -0.1, 0.2),
         Vec3(400, -900, 250));
  w.initialise();
  w.step();
  double worst_ratio = 0, loosest = 0;
  for (int k = 0; k < 200; ++k) {
    const double bound = cs.travel_bound(0, w.dt());
    const std::vector<std::size_t> mem = cs.members(0);
    std::vector<Vec3> x0;
    for (std::size_t i : mem) x0.push_back(std::as_const(w).particles().x[i]);
    w.step();
    double travel = 0;
    for (std::size_t j = 0; j < mem.size(); ++j)
      travel = std::max(travel, (std::as_const(w).particles().x[mem[j]] - x0[j]).norm());
    worst_ratio = std::max(worst_ratio, travel / bound);
    loosest = std::max(loosest, bound / travel);
  }
  EXPECT_LE(worst_ratio, 1.0);
  EXPECT_LT(loosest, 3.0);
}
