// The pair loop's fast path (hertz with mindlin_history or linear_coulomb, with epsd2,
// linear_spring_limit or no rolling) against the slot kernel, and the
// engine's performance machinery against the plain path: spatial sorting must keep ids and
// contact history, a fixed thread count must be bit-reproducible.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "contact/kernel.hpp"
#include "geometry/cylinder_wall.hpp"
#include "neighbor/neighbor_list.hpp"
#include "world/reference_problem.hpp"
#include "world/world.hpp"

using namespace regolith;

namespace {

double rel(double a, double b, double scale) { return std::fabs(a - b) / scale; }

// The Hertzian compositions the fast path covers (hertz_mindlin_fast_path).
struct FastComposition {
  const char* tangential;
  const char* rolling;
  bool coulomb() const { return std::string(tangential) == "linear_coulomb"; }
};
const FastComposition kCompositions[] = {{"mindlin_history", "epsd2"},
                                         {"linear_coulomb", "linear_spring_limit"},
                                         {"mindlin_history", "linear_spring_limit"},
                                         {"linear_coulomb", "epsd2"}};

template <bool Rolling>
bool fast_pair(bool coulomb, const HertzMindlinCoeffs& c, const Vec3& d, double ri, double rj, double mi, double mj,
               const Vec3& vi, const Vec3& wi, const Vec3& vj, const Vec3& wj, double dt, double* ht, double* hr,
               PairForces& o) {
  if (coulomb)
    return hertz_mindlin_pair<Rolling, true>(c, d.x(), d.y(), d.z(), d.squaredNorm(), ri, rj, mi, mj, vi.data(),
                                             wi.data(), vj.data(), wj.data(), dt, ht, hr, o);
  return hertz_mindlin_pair<Rolling, false>(c, d.x(), d.y(), d.z(), d.squaredNorm(), ri, rj, mi, mj, vi.data(),
                                            wi.data(), vj.data(), wj.data(), dt, ht, hr, o);
}

class FastKernelComposition : public ::testing::TestWithParam<FastComposition> {};

TEST_P(FastKernelComposition, MatchesSlotKernel) {
  const FastComposition fc = GetParam();
  MaterialTable mt;
  Material m;
  m.youngs_modulus = 45e6;
  m.poisson_ratio = 0.3;
  mt.add(m);
  Material m2 = m;
  m2.name = "steel";
  m2.youngs_modulus = 70e9;
  m2.poisson_ratio = 0.22;
  mt.add(m2);
  Interaction x;
  x.restitution = 0.3;
  x.friction = 0.5;
  x.rolling_friction = 0.3;
  mt.set_default_interaction(x);
  ContactModelSpec spec;
  spec.normal = "hertz";
  spec.damping = fc.coulomb() ? "seed001" : "restitution";
  spec.tangential = fc.tangential;
  spec.rolling = fc.rolling;
  ContactModel cm(spec);
  cm.prepare(mt);
  ASSERT_TRUE(hertz_mindlin_fast_path(cm));
  const HistoryLayout& L = cm.layout();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), pos(0, 1);
  const double dt = 6.5e-6;
  int sliding = 0, rolling_capped = 0, tested = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int ma = trial % 2, mb = (trial / 2) % 2;
    const PairCoeffs& pc = cm.pair(ma, mb);
    const HertzMindlinCoeffs c = fast_coeffs(cm, pc);
    const double ri = 0.5e-3 + 0.5e-3 * pos(rng), rj = 0.5e-3 + 0.5e-3 * pos(rng);
    const double mi = 2900 * 4.18879 * ri * ri * ri, mj = 2900 * 4.18879 * rj * rj * rj;
    Vec3 dir(u(rng), u(rng), u(rng));
    dir.normalize();
    const double overlap = (ri + rj) * 0.02 * pos(rng);
    const Vec3 d = (ri + rj - overlap) * dir;
    const double vs = trial % 3 == 0 ? 0.01 : 1.0;
    const Vec3 vi(vs * u(rng), vs * u(rng), vs * u(rng)), vj(vs * u(rng), vs * u(rng), vs * u(rng));
    const Vec3 wi(300 * vs * u(rng), 300 * vs * u(rng), 300 * vs * u(rng)),
        wj(300 * vs * u(rng), 300 * vs * u(rng), 300 * vs * u(rng));
    double h0[6];
    const double hs = trial % 4 == 0 ? 0.0 : (trial % 4 == 1 ? 1e-7 : 1e-5);
    for (double& v : h0) v = hs * u(rng);
    for (int k = 0; k < 3 && fc.coulomb(); ++k) h0[k] *= 1e4;  // linear_coulomb keeps a force
    for (int k = 3; k < 6; ++k) h0[k] *= 1e-3;  // a torque-sized rolling history
    // slot kernel
    ContactGeometry g;
    g.n = d / d.norm();
    g.overlap = ri + rj - d.norm();
    g.vrel = vi - vj - (ri * wi + rj * wj).cross(g.n);
    g.wrel = wi - wj;
    g.r_eff = ri * rj / (ri + rj);
    g.m_eff = mi * mj / (mi + mj);
    double hs_[6];
    std::copy(h0, h0 + 6, hs_);
    ContactResult res;
    ASSERT_TRUE(evaluate_contact(cm, pc, g, dt, hs_, res));
    const Vec3 tq = g.n.cross(res.tangential);
    const Vec3 ti = res.rolling_torque - ri * tq, tj = -res.rolling_torque - rj * tq;
    // fast path
    double hf[6];
    std::copy(h0, h0 + 6, hf);
    PairForces o;
    ASSERT_TRUE(fast_pair<true>(fc.coulomb(), c, d, ri, rj, mi, mj, vi, wi, vj, wj, dt, hf + L.tangential,
                                hf + L.rolling, o));
    const double fs = res.force.norm() + 1e-300, ts = std::max(ti.norm(), tj.norm()) + 1e-300;
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(rel(o.f[k], res.force[k], fs), 1e-10) << "trial " << trial;
      EXPECT_LT(rel(o.ti[k], ti[k], ts), 1e-10) << "trial " << trial;
      EXPECT_LT(rel(o.tj[k], tj[k], ts), 1e-10) << "trial " << trial;
    }
    const double hts = Vec3(hs_[0], hs_[1], hs_[2]).norm() + 1e-300, hrs = Vec3(hs_[3], hs_[4], hs_[5]).norm() + 1e-300;
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(rel(hf[L.tangential + k], hs_[L.tangential + k], hts), 1e-11) << "trial " << trial;
      EXPECT_LT(rel(hf[L.rolling + k], hs_[L.rolling + k], hrs), 1e-11) << "trial " << trial;
    }
    const double fn = res.force.dot(g.n);
    if (res.tangential.norm() >= pc.friction * fn * (1 - 1e-9)) ++sliding;
    if (res.rolling_torque.norm() >= pc.rolling_friction * g.r_eff * fn * (1 - 1e-9)) ++rolling_capped;
    ++tested;
  }
  // both regimes of both caps were exercised
  EXPECT_GT(sliding, tested / 20);
  EXPECT_LT(sliding, tested - tested / 20);
  EXPECT_GT(rolling_capped, tested / 20);
  EXPECT_LT(rolling_capped, tested - tested / 20);
  // not touching
  PairForces o;
  double h[6] = {0};
  const Vec3 z = Vec3::Zero();
  EXPECT_FALSE(fast_pair<true>(fc.coulomb(), fast_coeffs(cm, cm.pair(0, 0)), Vec3(2e-3, 0, 0), 0.5e-3, 0.5e-3, 1, 1,
                               z, z, z, z, dt, h, h + 3, o));
}

// The walls' fast path (hertz_mindlin_law with the wall as a body of infinite radius and mass)
// against the general kernel on the same state: a spinning sphere pressed into a plane that
// moves and turns, over a few steps so that the tangential and rolling history build up and the
// sliding cap is reached. The world's particle load, the wall's load and the history must be the
// general kernel's to rounding.
TEST_P(FastKernelComposition, WallFastPathMatchesSlotKernel) {
  const FastComposition fc = GetParam();
  for (const char* rolling : {fc.rolling, "none"}) {
    World w;
    w.settings().gravity = Vec3::Zero();
    w.settings().time_step = 1e-6;
    w.settings().spatial_sort = false;
    Material m;
    m.youngs_modulus = 45e6;
    m.poisson_ratio = 0.3;
    w.materials().add(m);
    Interaction x;
    x.restitution = 0.3;
    x.friction = 0.3;  // sliding at first, sticking once the sphere is dragged along
    x.rolling_friction = 0.3;
    w.materials().set_default_interaction(x);
    ContactModelSpec spec;
    spec.normal = "hertz";
    spec.damping = "restitution";
    spec.tangential = fc.tangential;
    spec.rolling = rolling;
    w.set_contact_model(spec);
    ASSERT_TRUE(hertz_mindlin_fast_path(w.contact_model()));
    const Vec3 nrm = Vec3(0.1, -0.2, 1).normalized();
    PlaneWall& plane = w.emplace_wall<PlaneWall>(Vec3(0, 0, 0), nrm);
    plane.velocity = Vec3(0.5, -0.2, 0.0);  // fast enough to slide within the steps below
    plane.angular_velocity = Vec3(0.0, 0.0, 3.0);
    plane.origin = Vec3(0.01, 0.0, 0.0);
    const double r = 1e-3;
    w.add_sphere(nrm * (r - 2e-5), r, 0, Vec3(0.05, 0.03, -0.01) - 0.5 * nrm);
    w.particles().w[0] = Vec3(40, -25, 10);
    w.initialise();  // the first forces: the step -1 of the loop below
    const ContactModel& cm = w.contact_model();
    const PairCoeffs& pc = cm.pair(0, 0);
    const int stride = cm.layout().stride;
    std::vector<double> h(std::size_t(stride), 0.0);  // the general kernel's own history
    int sliding = 0;
    for (int step = -1; step < 40; ++step) {
      // the state that the force evaluation sees: initialise() takes the velocities as given; a
      // step drifts, then takes the predicted end-of-step velocities
      const Particles& p = w.particles();
      const double dt = w.dt(), hs = 0.5 * dt, mass = p.mass[0], inertia = p.inertia[0];
      Vec3 xn = p.x[0], vp = p.v[0], wp = p.w[0];
      if (step >= 0) {
        const Vec3 v_half = p.v[0] + (hs / mass) * p.f[0], w_half = p.w[0] + (hs / inertia) * p.t[0];
        xn = p.x[0] + dt * v_half;
        vp = v_half + (hs / mass) * p.f[0];
        wp = w_half + (hs / inertia) * p.t[0];
        w.step();
      }
      const Vec3 pp = plane.point(), n = plane.normal();
      const double dist = (xn - pp).dot(n);
      ContactGeometry g;
      g.n = n;
      g.overlap = r - dist;
      const Vec3 cp = xn - r * n;
      g.vrel = vp - r * wp.cross(n) - plane.velocity_at(cp);
      g.wrel = wp - plane.angular_velocity;
      g.r_eff = r;
      g.m_eff = mass;
      g.m_min = mass;
      ContactResult res;
      ASSERT_TRUE(evaluate_contact(cm, pc, g, dt, h.data(), res)) << rolling << " step " << step;
      const Vec3 t_ref = res.rolling_torque - r * n.cross(res.tangential);
      const double fs = res.force.norm(), ts = t_ref.norm() + 1e-300;
      EXPECT_LT((w.particles().f[0] - res.force).norm() / fs, 1e-9) << rolling << " step " << step;
      EXPECT_LT((w.particles().t[0] - t_ref).norm() / ts, 1e-9) << rolling << " step " << step;
      EXPECT_LT((plane.force + res.force).norm() / fs, 1e-9) << rolling << " step " << step;
      const Vec3 wt_ref = (cp - plane.origin).cross(-res.force) - res.rolling_torque;
      EXPECT_LT((plane.torque - wt_ref).norm() / (wt_ref.norm() + 1e-300), 1e-9) << rolling << " step " << step;
      ASSERT_EQ(w.wall_history()[0].size(), 1u);
      const auto& wh = w.wall_history()[0][0].h;
      for (int k = 0; k < stride; ++k)
        EXPECT_NEAR(wh[std::size_t(k)], h[std::size_t(k)], 1e-9 * (std::fabs(h[std::size_t(k)]) + 1e-12))
            << rolling << " step " << step << " history " << k;
      if (res.tangential.norm() >= pc.friction * res.force.dot(n) * (1 - 1e-9)) ++sliding;
    }
    EXPECT_GT(sliding, 0) << rolling;  // both regimes of the Coulomb cap were exercised
    EXPECT_LT(sliding, 41) << rolling;
  }
}

TEST_P(FastKernelComposition, BatchMatchesPair) {
  const FastComposition fc = GetParam();
  MaterialTable mt;
  mt.add(Material{});
  Interaction x;
  x.restitution = 0.3;
  x.friction = 0.5;
  x.rolling_friction = 0.3;
  mt.set_default_interaction(x);
  ContactModelSpec spec;
  spec.tangential = fc.tangential;
  spec.rolling = fc.rolling;
  ContactModel cm(spec);
  cm.prepare(mt);
  const HertzMindlinCoeffs c = fast_coeffs(cm, cm.pair(0, 0));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), pos(0, 1);
  const double dt = 6.5e-6;
  static HertzMindlinBatch b;
  int touching = 0;
  for (int round = 0; round < 50; ++round) {
    const int n = 1 + round % HertzMindlinBatch::kCapacity;
    std::vector<PairForces> ref(n);
    std::vector<std::array<double, 6>> href(n);
    std::vector<int> tref(n);
    for (int l = 0; l < n; ++l) {
      const double ri = 0.5e-3 + 0.5e-3 * pos(rng), rj = 0.5e-3 + 0.5e-3 * pos(rng);
      const double mi = 2900 * 4.18879 * ri * ri * ri, mj = 2900 * 4.18879 * rj * rj * rj;
      Vec3 dir(u(rng), u(rng), u(rng));
      dir.normalize();
      const Vec3 d = (ri + rj) * (1 - 0.03 * pos(rng) + (l % 5 == 0 ? 0.04 : 0.0)) * dir;  // some apart
      const double vs = l % 3 == 0 ? 0.01 : 1.0;
      Vec3 vi, vj, wi, wj;
      for (int k = 0; k < 3; ++k) {
        vi[k] = vs * u(rng); vj[k] = vs * u(rng); wi[k] = 300 * vs * u(rng); wj[k] = 300 * vs * u(rng);
      }
      std::array<double, 6> h;
      const double hs = l % 4 == 0 ? 0.0 : 1e-6;
      for (int k = 0; k < 6; ++k) h[k] = hs * u(rng) * (k < 3 ? (fc.coulomb() ? 1e4 : 1) : 1e-3);
      b.dx[l] = d.x(); b.dy[l] = d.y(); b.dz[l] = d.z(); b.d2[l] = d.squaredNorm();
      b.ri[l] = ri; b.rj[l] = rj; b.mi[l] = mi; b.mj[l] = mj;
      b.dvx[l] = vi.x() - vj.x(); b.dvy[l] = vi.y() - vj.y(); b.dvz[l] = vi.z() - vj.z();
      b.cwx[l] = ri * wi.x() + rj * wj.x(); b.cwy[l] = ri * wi.y() + rj * wj.y(); b.cwz[l] = ri * wi.z() + rj * wj.z();
      b.dwx[l] = wi.x() - wj.x(); b.dwy[l] = wi.y() - wj.y(); b.dwz[l] = wi.z() - wj.z();
      b.htx[l] = h[0]; b.hty[l] = h[1]; b.htz[l] = h[2]; b.hrx[l] = h[3]; b.hry[l] = h[4]; b.hrz[l] = h[5];
      href[l] = h;
      tref[l] = fast_pair<true>(fc.coulomb(), c, d, ri, rj, mi, mj, vi, wi, vj, wj, dt, href[l].data(),
                                href[l].data() + 3, ref[l]);
    }
    if (fc.coulomb()) hertz_mindlin_batch<true, true>(c, b, n, dt);
    else hertz_mindlin_batch<true, false>(c, b, n, dt);
    for (int l = 0; l < n; ++l) {
      ASSERT_EQ(b.touch[l] != 0, tref[l] != 0) << "lane " << l;
      if (!tref[l]) continue;
      ++touching;
      const double fs = std::sqrt(ref[l].f[0] * ref[l].f[0] + ref[l].f[1] * ref[l].f[1] + ref[l].f[2] * ref[l].f[2]) + 1e-300;
      const double got_f[3] = {b.fx[l], b.fy[l], b.fz[l]}, got_ti[3] = {b.tix[l], b.tiy[l], b.tiz[l]},
                   got_tj[3] = {b.tjx[l], b.tjy[l], b.tjz[l]};
      const double got_h[6] = {b.htx[l], b.hty[l], b.htz[l], b.hrx[l], b.hry[l], b.hrz[l]};
      double ts = 1e-300, hts = 1e-300, hrs = 1e-300;
      for (int k = 0; k < 3; ++k) {
        ts = std::max({ts, std::fabs(ref[l].ti[k]), std::fabs(ref[l].tj[k])});
        hts = std::max(hts, std::fabs(href[l][k]));
        hrs = std::max(hrs, std::fabs(href[l][3 + k]));
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(rel(got_f[k], ref[l].f[k], fs), 1e-10);
        EXPECT_LT(rel(got_ti[k], ref[l].ti[k], ts), 1e-10);
        EXPECT_LT(rel(got_tj[k], ref[l].tj[k], ts), 1e-10);
        EXPECT_LT(rel(got_h[k], href[l][k], hts), 1e-10);
        EXPECT_LT(rel(got_h[3 + k], href[l][3 + k], hrs), 1e-10);
      }
    }
  }
  EXPECT_GT(touching, 500);
}

INSTANTIATE_TEST_SUITE_P(Hertzian, FastKernelComposition, ::testing::ValuesIn(kCompositions),
                         [](const ::testing::TestParamInfo<FastComposition>& i) {
                           return std::string(i.param.tangential) + "_" + i.param.rolling;
                         });

// The calibrated beds' composition (hertz, seed001 damping, linear_coulomb, linear_spring_limit)
// on the world's fast path against the same world on the general kernel: a heap of grains of one
// material on a floor of another (the batched pair loop with its common-material coefficients) must
// follow the general kernel's trajectory to rounding.
TEST(FastKernel, CalibratedCompositionWorldFollowsGeneralKernel) {
  auto run = [](bool general) {
    World w;
    w.settings().gravity = Vec3(0, 0, -200);
    w.settings().time_step = 5e-6;
    w.settings().skin = 0.4e-3;
    w.settings().threads = 1;
    w.settings().force_general_kernel = general;
    Material grain;
    grain.youngs_modulus = 45e6;
    grain.poisson_ratio = 0.3;
    grain.density = 2900;
    w.materials().add(grain);
    Material steel;
    steel.name = "steel";
    steel.youngs_modulus = 200e9;
    steel.poisson_ratio = 0.3;
    steel.density = 7850;
    const int wall_mat = w.materials().add(steel);
    Interaction x;
    x.restitution = 0.2;
    x.friction = 0.7;
    x.rolling_friction = 0.6;
    w.materials().set_default_interaction(x);
    ContactModelSpec spec;
    spec.normal = "hertz";
    spec.damping = "seed001";
    spec.tangential = "linear_coulomb";
    spec.rolling = "linear_spring_limit";
    w.set_contact_model(spec);
    PlaneWall& floor = w.emplace_wall<PlaneWall>(Vec3(0, 0, 0), Vec3(0, 0, 1));
    floor.material = wall_mat;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    const double r = 0.75e-3, a = 1.55e-3;
    for (int k = 0; k < 400; ++k) {
      const int ix = k % 8, iy = (k / 8) % 8, iz = k / 64;
      w.add_sphere(Vec3(ix * a + 1e-5 * u(rng), iy * a + 1e-5 * u(rng), r + iz * a + 1e-5 * u(rng)),
                   r * (1 + 0.1 * u(rng)), 0, Vec3(0.05 * u(rng), 0.05 * u(rng), 0.0));
    }
    w.initialise();
    for (int s = 0; s < 600; ++s) w.step();
    return std::make_pair(w.particles().x, w.contact_model().layout().stride);
  };
  const auto fast = run(false), general = run(true);
  ASSERT_EQ(fast.first.size(), general.first.size());
  double worst = 0, moved = 0;
  for (std::size_t i = 0; i < fast.first.size(); ++i) {
    worst = std::max(worst, (fast.first[i] - general.first[i]).norm());
    moved = std::max(moved, std::fabs(fast.first[i].z() - (0.75e-3 + double(i / 64) * 1.55e-3)));
  }
  EXPECT_GT(moved, 1e-4);     // the heap fell and rearranged: the test is not trivially equal
  EXPECT_LT(worst, 1e-9);     // metres: the two kernels agree to rounding over 600 steps
}

// A loose, moving heap of spheres on a plate: enough particles for sorting, fast enough for
// several neighbour rebuilds.
void build_heap(World& w, int threads, bool sort, int n = 1200) {
  w.settings().gravity = Vec3(0, 0, -500);  // a strong pull packs the heap within a few hundred steps
  w.settings().time_step = 6.5e-6;
  w.settings().skin = 0.4e-3;
  w.settings().threads = threads;
  w.settings().spatial_sort = sort;
  w.settings().spatial_sort_min = 0;
  use_reference_law_on_floor(w);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const double r = 0.75e-3, a = 1.52e-3;
  const int side = 12;
  for (int k = 0; k < n; ++k) {
    const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
    const Vec3 x0(ix * a + 1e-5 * u(rng), iy * a + 1e-5 * u(rng), r + iz * a + 1e-5 * u(rng));
    w.add_sphere(x0, r * (1 + 0.05 * u(rng)), 0, Vec3(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)));
  }
  w.initialise();
}

TEST(EngineMachinery, SpatialSortKeepsIdentityAndHistory) {
  World a, b;
  build_heap(a, 1, false);
  build_heap(b, 1, true);
  a.run(400);
  b.run(400);
  EXPECT_GT(b.reorders(), 0u);
  EXPECT_EQ(a.reorders(), 0u);
  EXPECT_GT(b.neighbors().builds(), 2u);
  const Particles& pa = a.particles();
  const Particles& pb = b.particles();
  ASSERT_EQ(pa.size(), pb.size());
  std::vector<std::size_t> at(pb.size());
  bool moved_index = false;
  for (std::size_t i = 0; i < pb.size(); ++i) {
    at[pb.id[i]] = i;
    moved_index = moved_index || pb.id[i] != i;
  }
  EXPECT_TRUE(moved_index);
  double worst = 0, worst_v = 0, vmax = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const std::size_t j = at[pa.id[i]];
    EXPECT_EQ(pa.radius[i], pb.radius[j]);
    worst = std::max(worst, (pa.x[i] - pb.x[j]).norm());
    worst_v = std::max(worst_v, (pa.v[i] - pb.v[j]).norm());
    vmax = std::max(vmax, pa.v[i].norm());
  }
  // only the order of force summation differs: rounding-level differences
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_v, 1e-9 * vmax);
  EXPECT_EQ(a.touching_pairs(), b.touching_pairs());
  // the contact history went along: same non-zero pair histories per id pair
  auto hist_map = [](World& w) {
    std::map<std::pair<std::uint64_t, std::uint64_t>, std::vector<double>> h;
    const auto& off = w.neighbors().offsets();
    const auto& part = w.neighbors().partners();
    const NeighborList& nl = w.neighbors();
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
        const double* x = nl.history(k);
        std::vector<double> v(x, x + nl.stride());
        bool nz = false;
        for (double e : v) nz = nz || e != 0;
        if (nz) h[{w.particles().id[i], w.particles().id[part[k]]}] = v;
      }
    return h;
  };
  const auto ha = hist_map(a), hb = hist_map(b);
  ASSERT_EQ(ha.size(), hb.size());
  ASSERT_GT(ha.size(), 100u);
  for (const auto& kv : ha) {
    auto it = hb.find(kv.first);
    ASSERT_TRUE(it != hb.end());
    // per slot (3 components), relative to the slot's magnitude: rounding grows in a dense heap
    for (std::size_t c0 = 0; c0 + 3 <= kv.second.size(); c0 += 3) {
      const double mag = Vec3(kv.second[c0], kv.second[c0 + 1], kv.second[c0 + 2]).norm();
      for (std::size_t c = c0; c < c0 + 3; ++c) EXPECT_NEAR(kv.second[c], it->second[c], 1e-6 * mag);
    }
  }
  // wall history followed its particle
  for (std::size_t i = 0; i < pa.size(); ++i)
    EXPECT_EQ(a.wall_history()[i].size(), b.wall_history()[at[pa.id[i]]].size());
}

TEST(EngineMachinery, FixedThreadCountIsBitReproducible) {
  for (int threads : {1, 2}) {
    World a, b;
    build_heap(a, threads, true);
    build_heap(b, threads, true);
    a.run(300);
    b.run(300);
    EXPECT_GT(a.reorders(), 0u);
    for (std::size_t i = 0; i < a.particles().size(); ++i) {
      ASSERT_EQ(a.particles().id[i], b.particles().id[i]);
      ASSERT_EQ(a.particles().x[i], b.particles().x[i]) << "threads " << threads;
      ASSERT_EQ(a.particles().w[i], b.particles().w[i]) << "threads " << threads;
    }
  }
}

TEST(EngineMachinery, ThreadCountsAgreeToRounding) {
  World a, b;
  build_heap(a, 1, true);
  build_heap(b, 2, true);
  a.run(300);
  b.run(300);
  std::vector<std::size_t> at(b.particles().size());
  for (std::size_t i = 0; i < at.size(); ++i) at[b.particles().id[i]] = i;
  double worst = 0;
  for (std::size_t i = 0; i < at.size(); ++i)
    worst = std::max(worst, (a.particles().x[i] - b.particles().x[at[a.particles().id[i]]]).norm());
  EXPECT_LT(worst, 1e-12);
}

// Every grain's identity, position, velocity and spin (and load, if asked) the same to the bit.
::testing::AssertionResult same_grains(const World& a, const World& b, bool loads = false) {
  const Particles& pa = a.particles();
  const Particles& pb = b.particles();
  if (pa.size() != pb.size()) return ::testing::AssertionFailure() << "particle counts differ";
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.id[i] != pb.id[i]) return ::testing::AssertionFailure() << "row " << i << ": the ids differ";
    if (pa.x[i] != pb.x[i] || pa.v[i] != pb.v[i] || pa.w[i] != pb.w[i] || (loads && pa.f[i] != pb.f[i]))
      return ::testing::AssertionFailure() << "row " << i << " (id " << pa.id[i] << ") differs";
  }
  return ::testing::AssertionSuccess();
}

// The fused pass of World::step (drift, pairs and kick in one sweep) must give the bits of the
// separate loops, at one, two and three threads (zones at thread boundaries, buffer reduction;
// three: a middle thread with zones at both ends).
TEST(EngineMachinery, FusedPassGivesTheSameBits) {
  // (1200 particles: the window's ring keeps the packed copies of one thread's rows; 6000: of
  // every thread's interior rows, at three threads too)
  for (auto [threads, n] : {std::pair{1, 1200}, {2, 1200}, {3, 1200}, {2, 6000}, {3, 6000}}) {
    World a, b;
    build_heap(a, threads, true, n);
    build_heap(b, threads, true, n);
    b.settings().fused_pass = false;
    for (int k = 0; k < 30; ++k) {
      a.run(10);
      b.run(10);
      ASSERT_EQ(a.walls()[0]->force, b.walls()[0]->force) << "threads " << threads << " step " << a.steps();
    }
    EXPECT_GT(a.fused_steps(), 150u) << "threads " << threads;
    EXPECT_EQ(b.fused_steps(), 0u);
    EXPECT_EQ(a.prediction_misses(), 0u);
    if (n == 1200 && threads == 1) EXPECT_EQ(a.ring_rows(), std::size_t(n));
    if (n == 6000) EXPECT_GT(a.ring_rows(), std::size_t(n) / 2) << "threads " << threads;
    EXPECT_GT(a.reorders(), 0u);
    EXPECT_EQ(a.reorders(), b.reorders());
    EXPECT_EQ(a.touching_pairs(), b.touching_pairs());
    ASSERT_TRUE(same_grains(a, b, true)) << "threads " << threads;
  }
}

// The wall loop's reach set (WorldSettings::wall_reach) skips only particles that no wall can
// reach before the next list build: with walls that move (a piston coming down through the heap's
// top, a bounded pin pushed across it, a side plane sliding along itself, a tube shrinking onto
// it) and one switched off
// midway, every particle and every wall load must keep the bits of the loop that visits all rows.
TEST(EngineMachinery, WallReachSetGivesTheSameBits) {
  // A still lattice of separate grains (no gravity: the list stands until a wall sets grains
  // moving), swept by walls that come from afar: the reach set made before they arrive must be
  // made again as they travel.
  for (int threads : {1, 2}) {
    World a, b;
    for (World* w : {&a, &b}) {
      w->settings().wall_reach = w == &a;
      w->settings().gravity = Vec3::Zero();
      w->settings().time_step = 6.5e-6;
      w->settings().skin = 0.4e-3;
      w->settings().threads = threads;
      w->settings().spatial_sort_min = 0;
      use_reference_law_on_floor(*w);
      const double r = 0.75e-3, a_ = 2.5e-3;
      for (int ix = 0; ix < 10; ++ix)
        for (int iy = 0; iy < 10; ++iy)
          for (int iz = 0; iz < 5; ++iz)  // heights staggered over 0.5 mm: the walls meet grains at every phase
            w->add_sphere(Vec3(ix * a_, iy * a_, r + 1e-5 + iz * a_ + 0.5e-3 * ((ix * 7 + iy * 3) % 10) / 10.0), r, 0);
      w->initialise();
      auto& side = w->emplace_wall<PlaneWall>(Vec3(-r - 1e-5, 0, 0), Vec3(1, 0, 0));
      side.velocity = Vec3(0, 0.3, 0);  // along itself: the plane stays, its point moves
      auto& piston = w->emplace_wall<PlaneWall>(Vec3(0, 0, 0.03), Vec3(0, 0, -1));
      piston.velocity = Vec3(0, 0, -3.0);  // reaches the top layer (11.5 mm) after 6 ms, the first to arrive
      auto& pin = w->emplace_wall<CylinderWall>(Vec3(-32e-3, 11e-3, 0), Vec3(0, 0, 1), 1.5e-3, false, 0.0, 0.02);
      pin.velocity = Vec3(3.0, 0, 0);  // bounded (screened by its distance): meets the lattice after 10 ms
      // a tube closing in on the still lattice (its radius, not its pose, moves the surface),
      // from 1.2 mm beyond the corner grains (outside the first reach set): it meets them after
      // 15 steps, before the piston's travel has the set made again, and stops at 20
      auto& tube = w->emplace_wall<CylinderWall>(Vec3(11.25e-3, 11.25e-3, 0), Vec3(0, 0, 1), 17.86e-3, true, 0.0, 0.02);
      tube.set_radial_velocity(-12.0);
    }
    std::size_t met[5] = {0, 0, 0, 0, 0};  // the most grains each wall touched at once
    for (int k = 0; k < 170; ++k) {
      if (k == 2)
        for (World* w : {&a, &b}) static_cast<CylinderWall&>(*w->walls()[4]).set_radial_velocity(0);
      if (k == 100) a.walls()[2]->velocity = b.walls()[2]->velocity = Vec3::Zero();  // the piston stops 1 mm in
      if (k == 160) a.walls()[1]->enabled = b.walls()[1]->enabled = false;
      a.run(10);
      b.run(10);
      for (std::size_t wi = 0; wi < a.walls().size(); ++wi) {
        ASSERT_EQ(a.walls()[wi]->force, b.walls()[wi]->force) << "threads " << threads << " wall " << wi << " step " << a.steps();
        ASSERT_EQ(a.walls()[wi]->contacts, b.walls()[wi]->contacts) << "threads " << threads << " wall " << wi;
        met[wi] = std::max(met[wi], a.walls()[wi]->contacts);
      }
    }
    EXPECT_GT(met[2], 10u) << "the piston met too few grains";
    EXPECT_GT(met[3], 2u) << "the pin met too few grains";
    EXPECT_GT(met[4], 2u) << "the tube met too few grains";
    EXPECT_GT(std::as_const(a).neighbors().builds(), 1u) << "the walls set no grain moving";
    ASSERT_TRUE(same_grains(a, b)) << "threads " << threads;
  }
}

// A falling stream (a heap thrown down onto its floor at 1.5 m/s) makes the list stand only
// some tens of steps: the inner margin must grow to the whole skin (World::choose_inner_margin),
// so that the inner list is rebuilt far less often, and the grains keep the bits of the fixed
// fifth-of-the-skin margin, at one and two threads.
TEST(EngineMachinery, InnerMarginFollowsTheListAndKeepsTheBits) {
  for (int threads : {1, 2}) {
    World a, b;
    for (World* w : {&a, &b}) {
      build_heap(*w, threads, true, 1200);
      w->settings().adaptive_inner_margin = w == &a;
      for (auto& v : w->particles().v) v.z() -= 1.5;
    }
    const double skin = a.neighbors().skin();
    double widest = 0;
    for (int k = 0; k < 40; ++k) {
      a.run(10);
      b.run(10);
      widest = std::max(widest, std::as_const(a).neighbors().inner_margin());
      ASSERT_EQ(std::as_const(b).neighbors().inner_margin(), 0.2 * skin);
      ASSERT_EQ(a.walls()[0]->force, b.walls()[0]->force) << "threads " << threads << " step " << a.steps();
    }
    EXPECT_EQ(widest, skin) << "threads " << threads;
    EXPECT_GT(std::as_const(b).neighbors().builds(), 10u) << "the stream did not move the list";
    EXPECT_LT(2 * std::as_const(a).neighbors().inner_builds(), std::as_const(b).neighbors().inner_builds());
    ASSERT_TRUE(same_grains(a, b)) << "threads " << threads;
  }
}

// A particle moved through a reference held across steps is not seen by the prediction: the
// fused drift notices it past the rebuild distance, counts a miss and the next step rebuilds.
// The same move through a fresh particles() call is seen before the step (no miss).
// Profiling the phases takes the plain loops: the same bits as the fused pass, every step
// counted, and the phase times are parts of the elapsed time.
TEST(EngineMachinery, PhaseProfileKeepsTheBitsAndAddsUp) {
  for (int threads : {1, 2}) {
    World a, b;
    build_heap(a, threads, true);
    build_heap(b, threads, true);
    b.settings().profile_phases = true;
    a.run(200);
    const auto t0 = std::chrono::steady_clock::now();
    b.run(200);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GT(a.fused_steps(), 100u);
    EXPECT_EQ(b.fused_steps(), 0u);
    const Particles& pa = std::as_const(a).particles();
    const Particles& pb = std::as_const(b).particles();
    for (std::size_t i = 0; i < pa.size(); ++i) {
      ASSERT_EQ(pa.x[i], pb.x[i]) << "threads " << threads;
      ASSERT_EQ(pa.v[i], pb.v[i]) << "threads " << threads;
    }
    const PhaseTimes& ph = b.phase_times();
    EXPECT_EQ(ph.steps, 200u);
    EXPECT_EQ(a.phase_times().steps, 0u);
    const double parts[] = {ph.drift, ph.sort, ph.list, ph.inner, ph.pairs, ph.finish};
    double sum = 0;
    for (double t : parts) {
      EXPECT_GE(t, 0.0);
      sum += t;
    }
    EXPECT_GT(ph.drift, 0.0);
    EXPECT_GT(ph.pairs, 0.0);
    EXPECT_GT(ph.list, 0.0);  // the heap moves: its lists were rebuilt
    EXPECT_LE(sum, elapsed) << "threads " << threads;
  }
}

TEST(EngineMachinery, EditsBehindTheWorldsBackAreCaught) {
  for (bool held : {true, false}) {
    World w;
    build_heap(w, 1, true);
    w.run(20);
    Particles& p = w.particles();
    w.run(3);  // predictions are valid again
    const auto builds = std::as_const(w).neighbors().builds();
    // the top sphere, lifted by a whole skin: past the rebuild distance (skin / 2)
    std::size_t top = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i].z() > p.x[top].z()) top = i;
    const double skin = std::as_const(w).neighbors().skin();
    if (held) p.x[top].z() += skin;
    else w.particles().x[top].z() += skin;
    w.step();
    w.step();
    EXPECT_EQ(w.prediction_misses(), held ? 1u : 0u);
    EXPECT_GT(std::as_const(w).neighbors().builds(), builds);
  }
}

// The history pool of the inner list: a contact's history lives in a slot while the pair
// touches, is forgotten when it separates (a new touch starts from zero), and every reader of
// the list's history sees the pool's values; a rebuild of the inner list carries them over.
TEST(EngineMachinery, HistoryPoolKeepsAndForgetsHistory) {
  Particles p;
  p.add(Vec3(0, 0, 0), 1e-3, 2500, 0);
  p.add(Vec3(1.9e-3, 0, 0), 1e-3, 2500, 0);  // overlapping
  p.add(Vec3(10e-3, 0, 0), 1e-3, 2500, 0);   // far
  NeighborList nl;
  nl.configure(0.5e-3, 0, 3, 1);
  nl.set_inner_margin(0.5e-3);
  nl.build(p);
  ASSERT_EQ(nl.pairs(), 1u);
  nl.build_inner(p);
  ASSERT_EQ(nl.inner_offsets()[1] - nl.inner_offsets()[0], 1u);  // row 0 holds the pair
  nl.mark_pool_dirty();
  NeighborList::InnerPair& e = nl.inner_pairs()[0];
  double* h = nl.pool() + std::size_t(nl.touch(e)) * 3;
  EXPECT_EQ(h[0], 0.0);  // a new contact starts from zero
  h[0] = 1.5;
  h[2] = -2.0;
  const NeighborList& cnl = nl;
  EXPECT_EQ(cnl.history(0)[0], 1.5);  // readers see the pool
  EXPECT_EQ(cnl.state().history[2], -2.0);
  nl.mark_pool_dirty();
  h = nl.pool() + std::size_t(nl.touch(e)) * 3;
  EXPECT_EQ(h[0], 1.5);  // the touching pair keeps its history
  nl.build_inner(p);     // rebuilt: carried over through the list's record
  NeighborList::InnerPair& e2 = nl.inner_pairs()[0];
  nl.mark_pool_dirty();
  h = nl.pool() + std::size_t(nl.touch(e2)) * 3;
  EXPECT_EQ(h[0], 1.5);
  EXPECT_EQ(h[2], -2.0);
  nl.release(e2);  // separated: forgotten
  EXPECT_EQ(cnl.history(0)[0], 0.0);
  EXPECT_EQ(cnl.history(0)[2], 0.0);
  nl.mark_pool_dirty();
  h = nl.pool() + std::size_t(nl.touch(e2)) * 3;  // touches again: from zero
  EXPECT_EQ(h[0], 0.0);
  EXPECT_EQ(h[2], 0.0);
  h[1] = 4.0;
  nl.build(p);  // a full rebuild carries the pool's value by pair identity
  EXPECT_EQ(cnl.history(0)[1], 4.0);
}

// The list keeps a pair in the row of its smaller id; the inner list in the row of its lower
// storage index. When the two disagree the pool holds the history as seen from the other
// particle: the odd components (vectors of the relative motion) negated, the even ones as they
// are, and the list's record and a rebuilt pool see the values the right way round.
TEST(EngineMachinery, InnerListStoresEachPairAtItsLowerIndex) {
  Particles p;
  p.add(Vec3(0, 0, 0), 1e-3, 2500, 0);
  p.add(Vec3(1.9e-3, 0, 0), 1e-3, 2500, 0);
  p.add(Vec3(3.8e-3, 0, 0), 1e-3, 2500, 0);
  p.id = {2, 0, 1};  // storage order disagrees with id order: particle 1 (id 0) lists both pairs
  NeighborList nl;
  nl.configure(0.5e-3, 0, 3, 1, 0b101u);  // components 0 and 2 odd, 1 even
  nl.set_inner_margin(0.5e-3);
  nl.build(p);
  ASSERT_EQ(nl.pairs(), 2u);
  const auto& off = nl.offsets();
  ASSERT_EQ(off[1] - off[0], 0u);  // particle 0 has the largest id: it lists nothing
  ASSERT_EQ(off[2] - off[1], 2u);  // particle 1 (id 0) lists both pairs
  nl.build_inner(p);
  const std::uint32_t* ioff = nl.inner_offsets();
  ASSERT_EQ(ioff[1] - ioff[0], 1u);  // row 0 holds pair (0, 1), stored the other way round
  ASSERT_EQ(ioff[2] - ioff[1], 1u);  // row 1 holds pair (1, 2)
  ASSERT_EQ(ioff[3] - ioff[2], 0u);
  for (long i = 0; i < 3; ++i)
    for (std::uint32_t m = ioff[i]; m < ioff[i + 1]; ++m) EXPECT_GT(long(nl.inner_pairs()[m].j), i);
  nl.mark_pool_dirty();
  NeighborList::InnerPair& e = nl.inner_pairs()[ioff[0]];
  double* h = nl.pool() + std::size_t(nl.touch(e)) * 3;
  h[0] = 1.5;
  h[1] = 4.0;
  h[2] = -2.0;
  // the list's pair (1, 0), found by its partner (rows are sorted by the partner's id)
  const NeighborList& cnl = nl;
  const std::size_t k01 = cnl.partners()[off[1]] == 0 ? off[1] : off[1] + 1;
  EXPECT_EQ(cnl.history(k01)[0], -1.5);
  EXPECT_EQ(cnl.history(k01)[1], 4.0);
  EXPECT_EQ(cnl.history(k01)[2], 2.0);
  nl.build_inner(p);  // a new pool: the history the inner row's way round again
  NeighborList::InnerPair& e2 = nl.inner_pairs()[nl.inner_offsets()[0]];
  nl.mark_pool_dirty();
  h = nl.pool() + std::size_t(nl.touch(e2)) * 3;
  EXPECT_EQ(h[0], 1.5);
  EXPECT_EQ(h[1], 4.0);
  EXPECT_EQ(h[2], -2.0);
  // A spatial sort swaps particles 0 and 1 in storage: the pair's lower index is now the sphere
  // of id 0, the list's own row, so the pool holds the list's record as it is: the history seen
  // from that sphere, the odd components turned round from what the sphere of id 2 saw.
  std::swap(p.x[0], p.x[1]);
  std::swap(p.id[0], p.id[1]);
  nl.permute({1, 0, 2});
  nl.build_inner(p);
  const std::uint32_t* joff = nl.inner_offsets();
  ASSERT_EQ(joff[1] - joff[0], 2u);  // index 0 (id 0) now evaluates both of its pairs
  std::size_t m01 = joff[0];
  while (nl.inner_pairs()[m01].j != 1) ++m01;
  nl.mark_pool_dirty();
  h = nl.pool() + std::size_t(nl.touch(nl.inner_pairs()[m01])) * 3;
  EXPECT_EQ(h[0], -1.5);
  EXPECT_EQ(h[1], 4.0);
  EXPECT_EQ(h[2], 2.0);
}

// Which history components turn round with the pair: the tangential and rolling vectors, not the
// hysteretic normal law's overlap and force or the JKR neck flag.
TEST(EngineMachinery, OddHistoryIsTheTangentialAndRollingVectors) {
  ContactModelSpec spec;
  spec.normal = "hysteretic_linear";
  spec.tangential = "linear_coulomb";
  spec.rolling = "linear_spring_limit";
  const HistoryLayout l = ContactModel(spec).layout();
  ASSERT_EQ(l.stride, 8);
  EXPECT_EQ(l.odd, 0b11111100u);  // [overlap, force | tangential xyz | rolling xyz]
  ContactModelSpec jkr;
  jkr.adhesion = "jkr";
  const HistoryLayout k = ContactModel(jkr).layout();  // hertz + mindlin_history + jkr
  ASSERT_EQ(k.stride, 4);
  EXPECT_EQ(k.odd, 0b0111u);
}

}  // namespace

// World::reinitialise (used between steps when a bed window adds, removes or resizes grains)
// rebuilds the lists and evaluates the forces with the contact springs as they are; initialise()
// evaluates them as a step does and so advances every touching spring by one step's relative
// motion. A sphere on a plane and a second one beside it, both pushed sideways and held by a
// friction high enough that no contact slides (a sliding contact's spring is cut to the Coulomb
// limit of the current normal force at every evaluation, which moves it either way): the
// springs of the wall and pair contacts, mid-oscillation.
TEST(WorldReinitialise, LeavesTheContactSpringsAsTheyAre) {
  World w;
  use_reference_law_on_floor(w);
  Interaction x;
  x.restitution = 0.3;
  x.friction = 5.0;  // no contact slides
  x.rolling_friction = 0;  // (no rolling spring to hold)
  w.materials().set_default_interaction(x);
  w.settings().gravity = Vec3(0, 0, -9.81);
  w.settings().threads = 1;
  const double r = 1e-3;
  w.add_sphere(Vec3(0, 0, r - 1e-6), r, 0, Vec3(0.002, 0, 0));
  w.add_sphere(Vec3(2 * r - 2e-6, 0, r - 1e-6), r, 0, Vec3(0, 0.002, 0));
  w.initialise();
  w.run(5);
  // every spring by its contact (particle ids and wall feature; a pair's history is antisymmetric,
  // kept with the lower id first), whatever order the rebuilt lists hold them in
  auto springs = [](const World& y) {
    std::map<std::vector<long>, std::vector<double>> s;
    const Particles& p = y.particles();
    for (std::size_t i = 0; i < y.wall_history().size(); ++i)
      for (const auto& c : y.wall_history()[i])
        s[{long(p.id[i]), -1 - c.wall, c.feature}] = std::vector<double>(c.h.begin(), c.h.end());
    const NeighborList& nl = y.neighbors();
    const auto& off = nl.offsets();
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
        long a = long(p.id[i]), b = long(p.id[nl.partners()[k]]);
        std::vector<double> h(nl.history(k), nl.history(k) + nl.stride());
        if (a > b) {
          std::swap(a, b);
          for (double& e : h) e = -e;
        }
        s[{a, b}] = h;
      }
    return s;
  };
  const auto before = springs(w);
  int loaded = 0;
  for (const auto& kv : before)
    for (double v : kv.second) loaded += v != 0;
  ASSERT_GE(loaded, 3) << "wall and pair springs are loaded";
  // the largest change of a spring, relative to that spring's size (evaluating a spring again
  // re-projects it on the tangent plane: rounding-level changes)
  auto change = [&](const decltype(before)& now) {
    double worst = 0;
    for (const auto& kv : before) {
      const auto it = now.find(kv.first);
      if (it == now.end()) return 1e300;
      double size = 0, d = 0;
      for (std::size_t c = 0; c < kv.second.size(); ++c) {
        size = std::max(size, std::abs(kv.second[c]));
        d = std::max(d, std::abs(kv.second[c] - it->second[c]));
      }
      if (size > 0) worst = std::max(worst, d / size);
    }
    return worst;
  };
  w.reinitialise();
  const double held = change(springs(w));
  w.initialise();  // a step's evaluation: the springs move by a step of their relative motion
  const double stepped = change(springs(w));
  std::printf("largest relative change of a spring: reinitialise %.3g, initialise %.3g\n", held, stepped);
  EXPECT_LT(held, 1e-12);
  EXPECT_GT(stepped, 1e-4);
}
