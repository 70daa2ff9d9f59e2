#include "world/world.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "contact/kernel.hpp"

namespace regolith {

int World::add_sphere(const Vec3& x, double radius, int material, const Vec3& v) {
  if (!x.allFinite() || !v.allFinite())
    throw std::invalid_argument("particle: position and velocity must be finite");
  if (!(radius > 0 && std::isfinite(radius)))
    throw std::invalid_argument("particle.radius: must be a positive number");
  if (material < 0 || material >= materials_.size())
    throw std::invalid_argument("particle.material: no material with index " + std::to_string(material));
  predicted_ = false;
  const int i = p_.add(x, radius, materials_.material(material).density, material, v);
  wall_hist_.emplace_back();
  if (need_k_lin_) k_self_.push_back(materials_.material(material).youngs_modulus * 2 * radius);
  return i;
}

Wall& World::add_wall(std::unique_ptr<Wall> w) {
  if (!w) throw std::invalid_argument("wall: null");
  if (w->material < 0 || w->material >= materials_.size())
    throw std::invalid_argument("wall." + w->name + ".material: no material with index " +
                                std::to_string(w->material));
  walls_.push_back(std::move(w));
  return *walls_.back();
}

double World::critical_time_step() const {
  double t = 1e300;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Material& m = materials_.material(p_.material[i]);
    const double r = p_.radius[i];
    if (model_.normal == NormalModel::Hertz) {
      // Rayleigh wave time across the particle (the usual Hertz bound, e.g. EDEM, LIGGGHTS).
      const double G = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
      t = std::min(t, kPi * r * std::sqrt(m.density / G) / (0.1631 * m.poisson_ratio + 0.8766));
    } else {
      // Period of the stiffest spring on the lightest sphere: normal (unloading for the
      // hysteretic law) or tangential acting on rotation (I = 2/5 m r^2 makes it 2.5x stiffer).
      double k = m.youngs_modulus * 2 * r, ratio = 1, unload = 1;
      for (int b = 0; b < materials_.size(); ++b) {
        const PairCoeffs& pc = model_.pair(p_.material[i], b);
        ratio = std::max(ratio, 2.5 * pc.tangential_ratio);
        if (model_.normal == NormalModel::HystereticLinear) unload = std::max(unload, pc.unload_ratio);
      }
      k *= std::max(ratio, unload);
      t = std::min(t, kPi / std::sqrt(k / p_.mass[i]));
    }
  }
  return t;
}

void World::initialise() { initialise(false); }

void World::reinitialise() { initialise(true); }

void World::initialise(bool hold_springs) {
  predicted_ = false;
  materials_.validate();
  model_ = ContactModel(spec_);
  model_.prepare(materials_);
  if (model_.layout().stride > kMaxHistory)
    throw std::invalid_argument("contact: history of this composition exceeds the wall store");
  if (p_.size() == 0) throw std::invalid_argument("particles: the world has no particles");
  if (!settings_.gravity.allFinite()) throw std::invalid_argument("gravity: must be finite");
  if (!(settings_.time_step_safety > 0 && settings_.time_step_safety <= 0.5))
    throw std::invalid_argument("time_step_safety: must lie in (0, 0.5]");
  if (settings_.threads < 1) throw std::invalid_argument("threads: must be >= 1");
  if (!(settings_.time_step >= 0)) throw std::invalid_argument("time_step: must be >= 0 (0 = automatic)");
  need_k_lin_ = model_.normal != NormalModel::Hertz || model_.adhesion == AdhesionModel::DistanceFraction;
  k_self_.clear();
  if (need_k_lin_)
    for (std::size_t i = 0; i < p_.size(); ++i)
      k_self_.push_back(materials_.material(p_.material[i]).youngs_modulus * 2 * p_.radius[i]);
  const double tc = critical_time_step();
  if (settings_.time_step > 0) {
    if (settings_.time_step > max_stable_time_step()) {
      std::ostringstream m;
      m << "time_step: " << settings_.time_step << " s exceeds the stability bound "
        << max_stable_time_step() << " s (half the critical time step " << tc
        << " s of the stiffest, smallest particle)";
      throw std::invalid_argument(m.str());
    }
    dt_ = settings_.time_step;
  } else {
    dt_ = settings_.time_step_safety * tc;
  }
  double rmax = 0;
  for (double r : p_.radius) rmax = std::max(rmax, r);
  const double skin = settings_.skin > 0 ? settings_.skin : 0.5 * rmax;
  if (!(skin > 0)) throw std::invalid_argument("skin: must be > 0");
  gap_ = model_.max_interaction_gap(rmax);
  nlist_.configure(skin, gap_, model_.layout().stride, settings_.threads, model_.layout().odd);
  nlist_.build(p_);
  initialised_ = true;
  refresh_packed();  // the first forces see the current velocities
  partition_builds_ = ~std::uint64_t(0);
  const double dt = dt_;
  if (hold_springs) dt_ = 0;  // (the springs advance by the step times the relative velocity)
  try {
    compute_forces(false);
  } catch (...) {
    dt_ = dt;
    throw;
  }
  dt_ = dt;
  for (auto& hook : hooks_) hook->add_forces(*this, 0.0);  // re-apply their state, no increment
}

namespace {

// What one pair contributes: force on i (j gets -f), torques on i and on j, touching or not.
struct PairOut {
  double f[3], ti[3], tj[3];
  int touch;
};

// Any composition: the slot kernel of contact/kernel.hpp.
struct GenericLaw {
  const ContactModel* cm;
  const int* mat;
  const double* k_self;
  bool klin;
  double dt, gap;
  template <class P, class K>
  inline bool eval(std::size_t i, std::size_t j, const P& pi, const P& pj, const K& ki, const K& kj, double dx,
                   double dy, double dz, double dist2, double* h, PairOut& o) const {
    ContactGeometry g;
    ContactResult res;
    const double dist = std::sqrt(dist2);
    const double ri = pi.r, rj = pj.r;
    g.n = Vec3(dx, dy, dz) / dist;
    g.overlap = ri + rj - dist;
    const Vec3 vi(ki.v[0], ki.v[1], ki.v[2]), vj(kj.v[0], kj.v[1], kj.v[2]);
    const Vec3 wi(ki.w[0], ki.w[1], ki.w[2]), wj(kj.w[0], kj.w[1], kj.w[2]);
    g.vrel = vi - vj - (ri * wi + rj * wj).cross(g.n);
    g.wrel = wi - wj;
    g.r_eff = ri * rj / (ri + rj);
    g.m_eff = ki.m * kj.m / (ki.m + kj.m);
    g.m_min = std::min(ki.m, kj.m);
    if (klin) g.k_lin = k_self[i] * k_self[j] / (k_self[i] + k_self[j]);
    const PairCoeffs& pc = cm->pair(mat[i], mat[j]);
    if (!evaluate_contact(*cm, pc, g, dt, h, res)) return false;
    const Vec3 tq = g.n.cross(res.tangential);
    const Vec3 ti = res.rolling_torque - ri * tq, tj = -res.rolling_torque - rj * tq;
    for (int c = 0; c < 3; ++c) {
      o.f[c] = res.force[c];
      o.ti[c] = ti[c];
      o.tj[c] = tj[c];
    }
    o.touch = g.overlap > 0;
    return true;
  }
};

// Hertz + dashpot + mindlin_history or linear_coulomb (+ a rolling spring): hertz_mindlin_pair()
// of contact/kernel.hpp.
template <bool Rolling, bool Coulomb, bool OneMaterial>
struct HertzMindlinLaw {
  const HertzMindlinCoeffs* coeffs;
  int nmat;
  const int* mat;
  double dt;
  int lt, lr;  // history offsets of the tangential and rolling slots
  static constexpr double gap = 0;
  template <class P, class K>
  inline bool eval(std::size_t i, std::size_t j, const P& pi, const P& pj, const K& ki, const K& kj, double dx,
                   double dy, double dz, double dist2, double* h, PairOut& o) const {
    const HertzMindlinCoeffs& c = OneMaterial ? coeffs[0] : coeffs[std::size_t(mat[i]) * nmat + mat[j]];
    PairForces r;
    if (!hertz_mindlin_pair<Rolling, Coulomb>(c, dx, dy, dz, dist2, pi.r, pj.r, ki.m, kj.m, ki.v, ki.w, kj.v, kj.w, dt,
                                     h + lt, h + (Rolling ? lr : 0), r))
      return false;
    for (int k = 0; k < 3; ++k) {
      o.f[k] = r.f[k];
      o.ti[k] = r.ti[k];
      o.tj[k] = r.tj[k];
    }
    o.touch = 1;
    return true;
  }
};

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A particle's position and radius, as the pair screens read them.
struct PosRad {
  double x, y, z, r;
};
inline PosRad pos_rad(const Vec3* x, const double* r, std::size_t i) { return {x[i].x(), x[i].y(), x[i].z(), r[i]}; }

// Rows per chunk of the parallel loops that run drift_rows / kick_rows outside compute_forces.
constexpr long kRowChunk = 1024;

inline void add3(Vec3& a, const double* b) {
  a[0] += b[0];
  a[1] += b[1];
  a[2] += b[2];
}
inline void sub3(Vec3& a, const double* b) {
  a[0] -= b[0];
  a[1] -= b[1];
  a[2] -= b[2];
}

// The pairs of inner row i (pi: its position and radius) whose surfaces are within gap:
// touching(e, j, pj, dx, dy, dz, dist2) for each (pj: j's position and radius), in row order, after every pair of the row has
// been screened: a pair that starts touching gets a pool slot (history zero), one that
// separated has its history forgotten. The screen marks a chunk's touching pairs in a mask
// instead of branching pair by pair: about one pair in five touches, in no pattern a predictor
// learns, and each mispredicted branch also cut short the overlap of the partners' loads. Only
// a pair that starts or stops touching (rare) takes a branch of its own.
template <class Touching>
inline void screen_row(NeighborList& nl, NeighborList::InnerPair* row, std::uint32_t len, const PosRad& pi,
                       const Vec3* X, const double* R, double gap, Touching&& touching) {
  for (std::uint32_t c0 = 0; c0 < len; c0 += 64) {
    NeighborList::InnerPair* const e0 = row + c0;
    const std::uint32_t m = std::min<std::uint32_t>(64, len - c0);
    std::uint64_t mask = 0;
    for (std::uint32_t k = 0; k < m; ++k) {
      NeighborList::InnerPair& e = e0[k];
      const std::uint32_t ref = e.ref;
      const PosRad pj = pos_rad(X, R, e.j);
      const double dx = pi.x - pj.x, dy = pi.y - pj.y, dz = pi.z - pj.z;
      const double dist2 = dx * dx + dy * dy + dz * dz;
      const double reach = pi.r + pj.r + gap;
      const bool touch = !(dist2 >= reach * reach);
      const bool live = !(ref & NeighborList::kFlags);  // the pair holds live history
      if (touch != live) {
        if (touch) nl.touch(e);
        else nl.release(e);
      }
      mask |= std::uint64_t(touch) << k;
    }
    while (mask) {  // the marked pairs again (their data now in cache), the same arithmetic
      NeighborList::InnerPair& e = e0[__builtin_ctzll(mask)];
      mask &= mask - 1;
      const std::uint32_t j = e.j;
      const PosRad pj = pos_rad(X, R, j);
      const double dx = pi.x - pj.x, dy = pi.y - pj.y, dz = pi.z - pj.z;
      touching(e, j, pj, dx, dy, dz, dx * dx + dy * dy + dz * dz);
    }
  }
}

}  // namespace

void World::refresh_packed() {
  const long n = long(p_.size());
  kin_.resize(n);
#pragma omp parallel for num_threads(settings_.threads) schedule(static)
  for (long i = 0; i < n; ++i) {
    Kin& k = kin_[i];
    for (int c = 0; c < 3; ++c) {
      k.v[c] = p_.v[i][c];
      k.w[c] = p_.w[i][c];
    }
    k.m = p_.mass[i];
    k.pad = 0;
  }
}

// Rows of each thread: contiguous, balanced by an estimate of each row's cost; the window of
// foreign partners each thread must buffer. The estimate, in rough nanoseconds of this engine's
// loops: a particle's drift and kick, each listed pair's screening, each pair in contact (its
// flag carried by the list) and each wall contact (the general contact kernel), so that the
// dense base of a pile and the particles on a plate do not all land on one thread.
void World::prepare_partition() {
  const int T = settings_.threads;
  const long n = long(p_.size());
  if (int(row_bounds_.size()) == T + 1 && row_bounds_.back() == n && int(tbuf_.size()) == T &&
      partition_builds_ == nlist_.builds())
    return;
  const auto& off = nlist_.offsets();
  const auto& part = nlist_.partners();
  row_bounds_.assign(T + 1, 0);
  row_bounds_[T] = n;
  if (T > 1) {
    constexpr double kParticle = 25, kListed = 2, kTouching = 30, kWallContact = 150;
    const std::vector<std::uint8_t>& act = nlist_.active_flags();
    // a pair costs in the row that evaluates it: its lower index (the inner list's orientation)
    std::vector<double> cost(std::size_t(n) + 1, 0.0);
    const bool flags = act.size() == part.size();
    for (long i = 0; i < n; ++i) {
      cost[std::size_t(i) + 1] += kParticle + kWallContact * double(wall_hist_[std::size_t(i)].size());
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k)
        cost[std::size_t(std::min<long>(i, long(part[k]))) + 1] += kListed + (flags ? kTouching * act[k] : 0.0);
    }
    for (long i = 0; i < n; ++i) cost[std::size_t(i) + 1] += cost[std::size_t(i)];
    for (int t = 1; t < T; ++t) {
      const double target = cost[std::size_t(n)] * t / T;
      row_bounds_[t] = long(std::lower_bound(cost.begin() + row_bounds_[t - 1], cost.end(), target) - cost.begin());
      row_bounds_[t] = std::min(std::max(row_bounds_[t], row_bounds_[t - 1]), n);
      if (bodies_) {  // to the start of a body's rows (the fused pass integrates a body on one thread)
        const int* const body = p_.body.data();
        long& r = row_bounds_[t];
        while (r > 0 && r < n && body[r] >= 0 && body[r] == body[r - 1]) ++r;
      }
    }
  }
  derive_partition_windows();
}

void World::restore_thread_rows(const std::vector<long>& rows) {
  const int T = settings_.threads;
  const long n = long(p_.size());
  if (int(rows.size()) != T + 1 || rows.front() != 0 || rows.back() != n ||
      nlist_.offsets().size() != std::size_t(n) + 1 || !std::is_sorted(rows.begin(), rows.end()))
    return;
  row_bounds_ = rows;
  derive_partition_windows();
}

void World::derive_partition_windows() {
  const int T = settings_.threads;
  const long n = long(p_.size());
  const auto& off = nlist_.offsets();
  const auto& part = nlist_.partners();
  tbuf_.resize(T);
  long window = 0;
  // A pair is evaluated in the row of its lower index (the inner list's orientation), so a
  // thread buffers the partners ahead of its range that its rows reach; a thread's scan of its
  // own list rows also finds pairs that a lower thread evaluates (a partner behind the row).
  std::vector<long> reach_lo(std::size_t(T), n), reach_hi(std::size_t(T), -1);
#pragma omp parallel num_threads(T)
  {
    const int tid = omp_get_thread_num();
    const long lo = row_bounds_[tid], hi = row_bounds_[tid + 1];
    std::vector<long> a(std::size_t(T), n), b(std::size_t(T), -1);
    long reach = 0;
    for (long i = lo; i < hi; ++i)
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
        const long j = long(part[k]);
        const long row = std::min(i, j), partner = std::max(i, j);
        reach = std::max(reach, partner - row);
        if (T == 1) continue;
        const int owner = row >= lo ? tid
                                    : int(std::upper_bound(row_bounds_.begin(), row_bounds_.end(), row) -
                                          row_bounds_.begin()) - 1;
        if (partner >= row_bounds_[owner + 1]) {
          a[std::size_t(owner)] = std::min(a[std::size_t(owner)], partner);
          b[std::size_t(owner)] = std::max(b[std::size_t(owner)], partner);
        }
      }
#pragma omp critical(regolith_window)
    {
      window = std::max(window, reach);
      for (int u = 0; u < T; ++u) {
        reach_lo[std::size_t(u)] = std::min(reach_lo[std::size_t(u)], a[std::size_t(u)]);
        reach_hi[std::size_t(u)] = std::max(reach_hi[std::size_t(u)], b[std::size_t(u)]);
      }
    }
  }
  for (int t = 0; t < T; ++t) {
    ThreadBuffer& tb = tbuf_[t];
    const long a = reach_lo[std::size_t(t)], b = reach_hi[std::size_t(t)];
    tb.lo = b >= a ? a : 0;
    tb.hi = b >= a ? b + 1 : 0;
    tb.f.resize(std::size_t(tb.hi - tb.lo));
    tb.t.resize(std::size_t(tb.hi - tb.lo));
    tb.c.resize(std::size_t(tb.hi - tb.lo));
  }
  window_ = window;
  // zones of each thread: the rows that other threads' pairs reach (read and add to). Every pair
  // is evaluated at its lower index, so only lower threads reach a thread's rows, and only at the
  // low end of its range; the rest, the interior, only its own pairs touch
  zones_.assign(2 * std::size_t(T), 0);
  const int* const body = p_.body.data();
  // whether a row starts a body's rows (or is a free sphere, or the end)
  auto boundary = [&](long r) { return r <= 0 || r >= n || body[r] < 0 || body[r] != body[r - 1]; };
  for (int t = 0; t < T; ++t) {
    const long lo = row_bounds_[t], hi = row_bounds_[t + 1];
    long zl = lo;
    for (int u = 0; u < t; ++u)
      if (tbuf_[u].hi > tbuf_[u].lo) zl = std::max(zl, std::min(tbuf_[u].hi, hi));
    if (bodies_)  // a body's rows lie wholly in the zone or wholly in the interior
      while (zl < hi && !boundary(zl)) ++zl;
    zones_[2 * t] = zl;
    zones_[2 * t + 1] = hi;
  }
  body_rows_ = false;
  body_span_ = 0;
  if (bodies_ && bodies_->members_contiguous(p_)) {
    body_rows_ = true;
    for (int t = 1; t < T; ++t) body_rows_ = body_rows_ && boundary(row_bounds_[t]);
    for (long i = 0, run = 0; i < n; ++i) {
      run = body[i] >= 0 && i > 0 && body[i] == body[i - 1] ? run + 1 : 1;
      body_span_ = std::max(body_span_, run);
    }
  }
  partition_builds_ = nlist_.builds();
}

template <class Law>
std::size_t World::pair_rows(const Law& law, long lo, long hi, long own_lo, long own_hi, int tid) {
  NeighborList& nl = nlist_;
  double* const pool = nl.pool();
  const std::size_t stride = std::size_t(nlist_.stride());
  const Vec3* const X = p_.x.data();
  const double* const R = p_.radius.data();
  const KinView kin = tbuf_[tid].kin;
  Vec3* F = p_.f.data();
  Vec3* M = p_.t.data();
  int* C = p_.contacts.data();
  ThreadBuffer& tb = tbuf_[tid];
  const std::size_t span = std::size_t(own_hi - own_lo);
  std::size_t touching = 0;
  PairOut o;
  NeighborList::InnerPair* const inner = nlist_.inner_pairs();
  const std::uint32_t* const ioff = nlist_.inner_offsets();
  for (long li = lo; li < hi; ++li) {
    const std::size_t i = std::size_t(li);
    const PosRad pi = pos_rad(X, R, i);
    const Kin& ki = kin[i];
    double fi[3] = {0, 0, 0}, ti[3] = {0, 0, 0};
    int ci = 0;
    screen_row(nl, inner + ioff[i], ioff[i + 1] - ioff[i], pi, X, R, law.gap,
               [&](NeighborList::InnerPair& e, std::size_t j, const PosRad& pj, double dx, double dy, double dz,
                   double dist2) {
                 double* h = pool + std::size_t(e.ref) * stride;  // (touching: a slot)
                 if (!law.eval(i, j, pi, pj, ki, kin[j], dx, dy, dz, dist2, h, o)) {
                   nl.release(e);
                   return;
                 }
                 for (int c = 0; c < 3; ++c) {
                   fi[c] += o.f[c];
                   ti[c] += o.ti[c];
                 }
                 ci += o.touch;
                 if (j - std::size_t(own_lo) < span) {
                   sub3(F[j], o.f);
                   add3(M[j], o.tj);
                   C[j] += o.touch;
                 } else {
                   const std::size_t b = j - std::size_t(tb.lo);
                   sub3(tb.f[b], o.f);
                   add3(tb.t[b], o.tj);
                   tb.c[b] += o.touch;
                 }
               });
    add3(F[i], fi);
    add3(M[i], ti);
    C[i] += ci;
    touching += std::size_t(ci);
  }
  return touching;
}

namespace {
// Where a batch's results go: pair history and flags, forces/torques/counts of the own rows and
// the thread's buffer for the partners outside them. Passed by value so that the scatter loop
// keeps everything in registers.
struct BatchSink {
  double* pool;
  NeighborList* nl;
  NeighborList::InnerPair* inner;
  std::size_t stride;
  int lt, lr;
  bool rolling;
  double* F;  // xyz per particle
  double* M;
  int* C;
  double* BF;  // buffer, xyz per particle of [blo, ...)
  double* BM;
  int* BC;
  std::size_t lo, span, blo;
};

// Evaluates a batch and scatters it, in gathering order. Returns the number of touching pairs.
// Kept out of line: the screening loop that fills batches stays small and in registers.
template <bool Rolling, bool Coulomb>
__attribute__((noinline)) std::size_t evaluate_batch(const HertzMindlinCoeffs& c, double dt, HertzMindlinBatch& b,
                                                     const std::uint32_t* bi, const std::uint32_t* bj,
                                                     const std::uint32_t* bk, int nb, const BatchSink s) {
  hertz_mindlin_batch<Rolling, Coulomb>(c, b, nb, dt);
  std::size_t touching = 0;
  const std::size_t stride = s.stride;
  const int lt = s.lt, lr = s.lr;
  for (int l = 0; l < nb; ++l) {
    const std::size_t i = bi[l], j = bj[l];
    NeighborList::InnerPair& e = s.inner[bk[l]];
    if (b.touch[l] == 0) {  // not touching after all (rounding at the rim): as a separated pair
      s.nl->release(e);
      continue;
    }
    double* h = s.pool + std::size_t(e.ref) * stride;
    const double fx = b.fx[l], fy = b.fy[l], fz = b.fz[l];
    h[lt] = b.htx[l];
    h[lt + 1] = b.hty[l];
    h[lt + 2] = b.htz[l];
    if (s.rolling) {
      h[lr] = b.hrx[l];
      h[lr + 1] = b.hry[l];
      h[lr + 2] = b.hrz[l];
    }
    double* fi = s.F + 3 * i;
    double* ti = s.M + 3 * i;
    fi[0] += fx;
    fi[1] += fy;
    fi[2] += fz;
    ti[0] += b.tix[l];
    ti[1] += b.tiy[l];
    ti[2] += b.tiz[l];
    ++s.C[i];
    double *fj, *tj;
    int* cj;
    if (j - s.lo < s.span) {
      fj = s.F + 3 * j;
      tj = s.M + 3 * j;
      cj = s.C + j;
    } else {
      fj = s.BF + 3 * (j - s.blo);
      tj = s.BM + 3 * (j - s.blo);
      cj = s.BC + (j - s.blo);
    }
    fj[0] -= fx;
    fj[1] -= fy;
    fj[2] -= fz;
    tj[0] += b.tjx[l];
    tj[1] += b.tjy[l];
    tj[2] += b.tjz[l];
    ++*cj;
    ++touching;
  }
  return touching;
}
}  // namespace

// The Hertzian fast path for grains of one material (coefficients c), evaluated in SIMD batches:
// the rows are screened pair by pair, touching candidates are gathered into a HertzMindlinBatch,
// and each full batch is evaluated at once (hertz_mindlin_batch) and scattered into forces,
// torques and history in the order it was gathered.
template <bool Rolling, bool Coulomb>
std::size_t World::pair_rows_batched(const HertzMindlinCoeffs& c, long lo, long hi, long own_lo, long own_hi,
                                     int tid) {
  constexpr int kCap = HertzMindlinBatch::kCapacity;
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
  NeighborList& nl = nlist_;
  double* const pool = nl.pool();
  const std::size_t stride = std::size_t(nlist_.stride());
  const int lt = model_.layout().tangential, lr = model_.layout().rolling;
  const Vec3* const X = p_.x.data();
  const double* const R = p_.radius.data();
  ThreadBuffer& tb = tbuf_[tid];
  const KinView kin = tb.kin;
  const bool rolling = Rolling && c.mur > 0;
  const double dt = dt_;
  NeighborList::InnerPair* const inner = nlist_.inner_pairs();
  const BatchSink sink{pool, &nl, inner, stride, lt, lr, rolling, p_.f.data()->data(), p_.t.data()->data(),
                       p_.contacts.data(), tb.f.empty() ? nullptr : tb.f.data()->data(),
                       tb.t.empty() ? nullptr : tb.t.data()->data(), tb.c.data(), std::size_t(own_lo),
                       std::size_t(own_hi - own_lo), std::size_t(tb.lo)};
  HertzMindlinBatch& b = batches_[std::size_t(tid)];  // (a member, not thread_local: no TLS lookups)
  std::uint32_t bi[kCap], bj[kCap], bk[kCap];
  int nb = 0;
  std::size_t touching = 0;
  const std::uint32_t* const ioff = nlist_.inner_offsets();
  // The partners' kinematics, radii and history are gathered when the batch is full, not when a
  // pair is found touching, so that the screen stays a short loop of loads and compares (a
  // prefetch of them from the screen was measured slower: bench/README).
  auto flush = [&] {
    for (int l = 0; l < nb; ++l) {
      const Kin& ki = kin[bi[l]];
      const Kin& kj = kin[bj[l]];
      const double ri = R[bi[l]], rj = R[bj[l]];
      b.ri[l] = ri;
      b.rj[l] = rj;
      const double* h = pool + std::size_t(inner[bk[l]].ref) * stride;  // (touched: a slot)
      b.mi[l] = ki.m;
      b.mj[l] = kj.m;
      b.dvx[l] = ki.v[0] - kj.v[0];
      b.dvy[l] = ki.v[1] - kj.v[1];
      b.dvz[l] = ki.v[2] - kj.v[2];
      b.cwx[l] = ri * ki.w[0] + rj * kj.w[0];
      b.cwy[l] = ri * ki.w[1] + rj * kj.w[1];
      b.cwz[l] = ri * ki.w[2] + rj * kj.w[2];
      b.dwx[l] = ki.w[0] - kj.w[0];
      b.dwy[l] = ki.w[1] - kj.w[1];
      b.dwz[l] = ki.w[2] - kj.w[2];
      b.htx[l] = h[lt];
      b.hty[l] = h[lt + 1];
      b.htz[l] = h[lt + 2];
      if (rolling) {
        b.hrx[l] = h[lr];
        b.hry[l] = h[lr + 1];
        b.hrz[l] = h[lr + 2];
      }
    }
    touching += evaluate_batch<Rolling, Coulomb>(c, dt, b, bi, bj, bk, nb, sink);
    nb = 0;
  };
  for (long li = lo; li < hi; ++li) {
    const std::size_t i = std::size_t(li);
    const PosRad pi = pos_rad(X, R, i);
    screen_row(nl, inner + ioff[i], ioff[i + 1] - ioff[i], pi, X, R, 0.0,
               [&](NeighborList::InnerPair& e, std::uint32_t j, const PosRad&, double dx, double dy, double dz,
                   double dist2) {
                 b.dx[nb] = dx;
                 b.dy[nb] = dy;
                 b.dz[nb] = dz;
                 b.d2[nb] = dist2;
                 bi[nb] = std::uint32_t(i);
                 bj[nb] = j;
                 bk[nb] = std::uint32_t(&e - inner);
                 if (++nb == kCap) flush();
               });
  }
  if (nb) flush();
  return touching;
}

bool World::update_wall_reach(const std::vector<WallScreen>& planes) {
  WallReach& r = wall_reach_;
  const std::size_t nw = walls_.size(), n = p_.size();
  const std::vector<Vec3>& xb = nlist_.build_positions();
  int screens = 0;
  for (std::size_t k = 0; k < nw; ++k)
    if (walls_[k]->enabled) {
      if (!planes[k].any()) return r.valid = false;
      ++screens;
    }
  if (!settings_.wall_reach || screens > 8 || xb.size() != n || n == 0) return r.valid = false;
  bool same = r.valid && r.builds == nlist_.builds() && r.n == n && r.gap == gap_ && r.walls.size() == nw;
  for (std::size_t k = 0; k < nw && same; ++k) {
    const WallScreen &a = r.screens[k], &b = planes[k];
    same = r.walls[k] == walls_[k].get() && bool(r.enabled[k]) == walls_[k]->enabled && a.plane == b.plane &&
           a.revolution == b.revolution && a.sphere == b.sphere;
    if (!same || !walls_[k]->enabled) continue;
    double travel = 0;  // how much nearer the wall can have come to any point since the set was made
    if (b.plane) {
      same = a.nx == b.nx && a.ny == b.ny && a.nz == b.nz;  // a turned plane: make the set again
      travel = std::abs((b.px - a.px) * b.nx + (b.py - a.py) * b.ny + (b.pz - a.pz) * b.nz);
    } else if (b.revolution) {
      // a turned axis or a new extent: make the set again; else the axis point's shift and the
      // radii's changes bound how much nearer the surface came
      same = a.ux == b.ux && a.uy == b.uy && a.uz == b.uz && a.z0 == b.z0 && a.z1 == b.z1;
      travel = std::sqrt((b.ax - a.ax) * (b.ax - a.ax) + (b.ay - a.ay) * (b.ay - a.ay) + (b.az - a.az) * (b.az - a.az)) +
               std::max(std::abs(b.r0 - a.r0), std::abs(b.r1 - a.r1));
    } else {
      travel = std::sqrt((b.cx - a.cx) * (b.cx - a.cx) + (b.cy - a.cy) * (b.cy - a.cy) + (b.cz - a.cz) * (b.cz - a.cz)) +
               std::abs(b.radius - a.radius);
    }
    same = same && travel <= r.allowance;
  }
  if (same) return true;
  // Make the set. A particle lies within the rebuild distance of its build position while the list
  // stands, plus at most one step's travel in the step whose drift passes it (max_step_travel).
  double rmax = 0;
  for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, p_.radius[i]);
  r.allowance = nlist_.skin();
  const double margin = (std::sqrt(nlist_.rebuild_distance2()) + settings_.max_step_travel * rmax + r.allowance) *
                            (1 + 1e-9) + 1e-12;
  r.rows.clear();
  for (std::size_t i = 0; i < n; ++i) {
    bool near = !wall_hist_[i].empty();
    const Vec3& x = xb[i];
    const double rad = p_.radius[i];
    for (std::size_t k = 0; k < nw && !near; ++k)
      near = walls_[k]->enabled && planes[k].reaches(x, rad, gap_, margin);
    if (near) r.rows.push_back(std::uint32_t(i));
  }
  r.builds = nlist_.builds();
  r.n = n;
  r.gap = gap_;
  r.walls.resize(nw);
  r.enabled.resize(nw);
  for (std::size_t k = 0; k < nw; ++k) {
    r.walls[k] = walls_[k].get();
    r.enabled[k] = walls_[k]->enabled;
  }
  r.screens = planes;
  return r.valid = true;
}

void World::wall_forces_range(long lo, long hi, int tid, const WallScreen* planes,
                              const HertzMindlinCoeffs* fast, const std::vector<std::uint32_t>* reach) {
  const std::size_t nw = walls_.size();
  if (nw == 0) return;
  const ContactModel& cm = model_;
  const int stride = cm.layout().stride;
  const int lt = cm.layout().tangential, lr = cm.layout().rolling;
  const bool rolling = cm.rolling != RollingModel::None;
  const bool coulomb = cm.tangential == TangentialModel::LinearCoulomb;
  const std::size_t nmat = std::size_t(materials_.size());
  const double dt = dt_;
  static thread_local std::vector<WallContactPoint> pts;
  static thread_local std::vector<WallContactState> next;
  ContactGeometry g;
  ContactResult res;
  const KinView kin = tbuf_[std::size_t(tid)].kin;
  Vec3* wf = wall_f_.data() + std::size_t(tid) * nw;
  Vec3* wt = wall_t_.data() + std::size_t(tid) * nw;
  std::size_t* wc = wall_c_.data() + std::size_t(tid) * nw;
  // A wall's screen (world/wall_screen.hpp) skips only particles its find_contacts would find
  // nothing for: skipping them changes no bit.
  auto screened_out = [&](const WallScreen& ps, const Vec3& x, double r) { return !ps.reaches(x, r, gap_); };
  // The enabled walls, when every one has a screen, screened together (else every particle goes
  // through).
  WallScreen scr[8];
  int nscr = 0;
  bool screenable = true;
  for (std::size_t k = 0; k < nw; ++k) {
    if (!walls_[k]->enabled) continue;
    if (!planes[k].any() || nscr == 8) screenable = false;
    else scr[nscr++] = planes[k];
  }
  // history carried to an adjacent feature (Wall::features_adjacent) is taken from each old
  // entry at most once; entries past the 64th are never carried over
  std::uint64_t carried = 0;
  const std::uint32_t* row = nullptr;  // with reach: the rows of [lo, hi) in it, else every row
  long count = hi - lo;
  if (reach) {
    row = std::lower_bound(reach->data(), reach->data() + reach->size(), std::uint32_t(lo));
    count = std::lower_bound(row, reach->data() + reach->size(), std::uint32_t(hi)) - row;
  }
  // Each grain's history is its own heap block: fetch the one a few rows ahead, or every visit
  // waits on a miss (the loop's largest cost on a bed, whose floor layer all holds history).
  constexpr long kAhead = 8;
  for (long q = 0; q < count; ++q) {
    const std::size_t i = row ? std::size_t(row[q]) : std::size_t(lo + q);
    if (q + kAhead < count) {
      const auto& ahead = wall_hist_[row ? std::size_t(row[q + kAhead]) : std::size_t(lo + q + kAhead)];
      if (!ahead.empty()) __builtin_prefetch(ahead.data());
    }
    auto& hist = wall_hist_[i];
    if (screenable && hist.empty()) {  // nothing to carry or drop: skip it if no wall can reach it
      const Vec3& x = p_.x[i];
      const double r = p_.radius[i];
      bool reach = false;
      for (int k = 0; k < nscr; ++k) reach |= !screened_out(scr[k], x, r);
      if (!reach) continue;
    }
    const Vec3 xi = p_.x[i];
    const double ri = p_.radius[i];
    const Kin& ki = kin[i];
    const Vec3 vi(ki.v[0], ki.v[1], ki.v[2]), wi(ki.w[0], ki.w[1], ki.w[2]);
    next.clear();
    carried = 0;
    for (std::size_t wi_ = 0; wi_ < nw; ++wi_) {
      const Wall& wall = *walls_[wi_];
      if (!wall.enabled) continue;
      if (screened_out(planes[wi_], xi, ri)) continue;
      pts.clear();
      wall.find_contacts(xi, ri, gap_, pts);
      bool touches = false;
      for (const auto& c : pts) {
        WallContactState st{int(wi_), c.feature, {}};
        st.h.fill(0.0);
        bool found = false;
        for (const auto& old : hist)
          if (old.wall == int(wi_) && old.feature == c.feature) { st.h = old.h; found = true; break; }
        if (!found && planes[wi_].follows && stride) {
          // A feature new to this grain: take over the springs of a contact on an adjacent
          // feature of the same wall that has ended this step (one contact slid across an edge).
          for (std::size_t k = 0; k < hist.size() && k < 64; ++k) {
            const auto& old = hist[k];
            if (old.wall != int(wi_) || (carried >> k & 1)) continue;
            bool live = false;
            for (const auto& c2 : pts) live |= c2.feature == old.feature;
            if (live || !wall.features_adjacent(old.feature, c.feature)) continue;
            st.h = old.h;
            carried |= std::uint64_t(1) << k;
            break;
          }
        }
        // the fast path's law (hertz_mindlin_law) on plain doubles: the wall as a body of
        // infinite radius and mass
        if (fast) {
          const double s = ri - c.distance;
          if (!(s > 0)) continue;
          const Vec3& n = c.normal;
          const Vec3 cp = xi - ri * n;
          const Vec3 vrel = vi - ri * wi.cross(n) - wall.velocity_at(cp);
          const Vec3 wrel = wi - wall.angular_velocity;
          double fn, ft[3], mr[3];
          const HertzMindlinCoeffs& hc = fast[std::size_t(p_.material[i]) * nmat + std::size_t(wall.material)];
          double* h = st.h.data();
          if (rolling && coulomb)
            hertz_mindlin_law<true, true>(hc, n.x(), n.y(), n.z(), s, vrel.x(), vrel.y(), vrel.z(), wrel.x(),
                                          wrel.y(), wrel.z(), ri, ki.m, dt, h + lt, h + lr, fn, ft, mr);
          else if (rolling)
            hertz_mindlin_law<true, false>(hc, n.x(), n.y(), n.z(), s, vrel.x(), vrel.y(), vrel.z(), wrel.x(),
                                           wrel.y(), wrel.z(), ri, ki.m, dt, h + lt, h + lr, fn, ft, mr);
          else if (coulomb)
            hertz_mindlin_law<false, true>(hc, n.x(), n.y(), n.z(), s, vrel.x(), vrel.y(), vrel.z(), 0, 0, 0, ri,
                                           ki.m, dt, h + lt, h, fn, ft, mr);
          else
            hertz_mindlin_law<false, false>(hc, n.x(), n.y(), n.z(), s, vrel.x(), vrel.y(), vrel.z(), 0, 0, 0, ri,
                                            ki.m, dt, h + lt, h, fn, ft, mr);
          const Vec3 f(fn * n.x() + ft[0], fn * n.y() + ft[1], fn * n.z() + ft[2]);
          const Vec3 m(mr[0], mr[1], mr[2]);
          p_.f[i] += f;
          p_.t[i] += m - ri * n.cross(Vec3(ft[0], ft[1], ft[2]));
          ++p_.contacts[i];
          touches = true;
          wf[wi_] -= f;
          wt[wi_] += (cp - wall.origin).cross(-f) - m;
          next.push_back(st);
          continue;
        }
        g.n = c.normal;
        g.overlap = ri - c.distance;
        const Vec3 cp = xi - ri * g.n;
        g.vrel = vi - ri * wi.cross(g.n) - wall.velocity_at(cp);
        g.wrel = wi - wall.angular_velocity;
        g.r_eff = ri;
        g.m_eff = ki.m;
        g.m_min = ki.m;
        if (need_k_lin_) {
          const double kw = materials_.material(wall.material).youngs_modulus * 2 * ri;
          g.k_lin = k_self_[i] * kw / (k_self_[i] + kw);
        }
        const PairCoeffs& pc = cm.pair(p_.material[i], wall.material);
        if (!evaluate_contact(cm, pc, g, dt, st.h.data(), res)) continue;
        p_.f[i] += res.force;
        const Vec3 tq = -ri * g.n.cross(res.tangential);
        p_.t[i] += res.rolling_torque + tq;
        if (g.overlap > 0) {
          ++p_.contacts[i];
          touches = true;
        }
        wf[wi_] -= res.force;
        wt[wi_] += (cp - wall.origin).cross(-res.force) - res.rolling_torque;
        if (stride) next.push_back(st);
      }
      if (touches) ++wc[wi_];
    }
    // copied, not swapped: each grain keeps its own block, so blocks stay where they were made
    // (in row order after a load or a sort) instead of wandering through the heap, one miss each
    if (!hist.empty() || !next.empty()) hist.assign(next.begin(), next.end());
  }
}

// First half kick and drift of velocity Verlet (free spheres), the packed copies of the pair loop,
// the loads reset to gravity (preset) and the rebuild screens of the neighbour list. The update
// is written with explicit fma so that kick_rows' prediction of it is exact to the bit.
inline void World::drift_rows(long lo, long hi, bool preset, int& moved, int& moved_inner, const KinView* kin) {
  const double dt = dt_, h = 0.5 * dt_;
  const long n = long(p_.size());
  const std::vector<Vec3>& xb = nlist_.build_positions();
  // (clump members are screened where their bodies place them: start_bodies, step())
  const bool screen = long(xb.size()) == n && nlist_.offsets().size() == std::size_t(n) + 1;
  const double lim2 = nlist_.rebuild_distance2();
  const std::vector<Vec3>& xin = nlist_.inner_positions();
  const bool screen_inner = nlist_.inner_valid() && long(xin.size()) == n;
  const double lim2_inner = nlist_.inner_rebuild_distance2();
  const Vec3 g = settings_.gravity;
  const KinView kv = kin ? *kin : plain_kin();
  for (long i = lo; i < hi; ++i) {
    const double m = p_.mass[i], hm = h / m, hi_ = h / p_.inertia[i];
    const double* f = p_.f[i].data();
    const double* t = p_.t[i].data();
    double* v = p_.v[i].data();
    double* w = p_.w[i].data();
    double* x = p_.x[i].data();
    Kin& k = kv.at(std::size_t(i));
    const bool free = p_.body[i] < 0;
    for (int c = 0; c < 3; ++c) {
      double vc = v[c], wc = w[c];
      if (free) {
        vc = std::fma(hm, f[c], vc);
        wc += hi_ * t[c];
        v[c] = vc;
        w[c] = wc;
        x[c] = std::fma(dt, vc, x[c]);
      }
      // velocities predicted at the end of the step, for the dashpots
      k.v[c] = vc + hm * f[c];
      k.w[c] = wc + hi_ * t[c];
    }
    k.m = m;
    if (preset) {  // the loads of the step start from gravity (compute_forces adds the contacts)
      double* fw = p_.f[i].data();
      double* tw = p_.t[i].data();
      fw[0] = free ? m * g[0] : 0.0;
      fw[1] = free ? m * g[1] : 0.0;
      fw[2] = free ? m * g[2] : 0.0;
      tw[0] = tw[1] = tw[2] = 0.0;
      p_.contacts[i] = 0;
    }
    const double x0 = x[0], x1 = x[1], x2 = x[2];
    if (!free) continue;
    if (screen) {
      const double* b = xb[i].data();
      const double a0 = x0 - b[0], a1 = x1 - b[1], a2 = x2 - b[2];
      if (a0 * a0 + a1 * a1 + a2 * a2 > lim2) moved = 1;
    }
    if (screen_inner) {
      const double* b = xin[i].data();
      const double a0 = x0 - b[0], a1 = x1 - b[1], a2 = x2 - b[2];
      if (a0 * a0 + a1 * a1 + a2 * a2 > lim2_inner) moved_inner = 1;
    }
  }
}

inline void World::kick_rows(long lo, long hi, bool predict, int& flagged, int& next_build, int& next_inner) {
  const double dt = dt_, h = 0.5 * dt_, dt2 = dt_ * dt_, lim = settings_.max_step_travel, lim2 = 0.98 * lim * lim;
  const std::vector<Vec3>& xb = nlist_.build_positions();
  const std::vector<Vec3>& xin = nlist_.inner_positions();
  const double lb2 = nlist_.rebuild_distance2(), li2 = nlist_.inner_rebuild_distance2();
  for (long i = lo; i < hi; ++i) {
    if (p_.body[i] >= 0) continue;
    Vec3& v = p_.v[i];
    v += (h / p_.mass[i]) * p_.f[i];
    p_.w[i] += (h / p_.inertia[i]) * p_.t[i];
    const double r = p_.radius[i];
    if (!(v.squaredNorm() * dt2 <= lim2 * r * r) || !std::isfinite(p_.x[i].sum())) flagged = 1;
    if (predict) {  // where the next drift_rows will put the particle, to the bit
      const double hm = h / p_.mass[i];
      const double* f = p_.f[i].data();
      const double* x = p_.x[i].data();
      double y[3];
      for (int c = 0; c < 3; ++c) y[c] = std::fma(dt, std::fma(hm, f[c], v[c]), x[c]);
      const double* b = xb[i].data();
      const double* q = xin[i].data();
      const double a0 = y[0] - b[0], a1 = y[1] - b[1], a2 = y[2] - b[2];
      const double c0 = y[0] - q[0], c1 = y[1] - q[1], c2 = y[2] - q[2];
      if (a0 * a0 + a1 * a1 + a2 * a2 > lb2) next_build = 1;
      if (c0 * c0 + c1 * c1 + c2 * c2 > li2) next_inner = 1;
    }
  }
}

void World::start_bodies(long lo, long hi, int& moved, int& moved_inner) {
  const int* const body = p_.body.data();
  const double dt = dt_;
  bodies_->first_half_rows(p_, lo, hi, dt);
  const std::vector<Vec3>& xb = nlist_.build_positions();
  const std::vector<Vec3>& xin = nlist_.inner_positions();
  const double lb2 = nlist_.rebuild_distance2(), li2 = nlist_.inner_rebuild_distance2();
  for (long i = lo; i < hi; ++i) {
    if (body[i] < 0) continue;
    const double* x = p_.x[i].data();
    const double* b = xb[i].data();
    const double* q = xin[i].data();
    const double a0 = x[0] - b[0], a1 = x[1] - b[1], a2 = x[2] - b[2];
    const double c0 = x[0] - q[0], c1 = x[1] - q[1], c2 = x[2] - q[2];
    if (a0 * a0 + a1 * a1 + a2 * a2 > lb2) moved = 1;
    if (c0 * c0 + c1 * c1 + c2 * c2 > li2) moved_inner = 1;
  }
}

void World::finish_bodies(long lo, long hi, bool second, bool predict, int& flagged, int& next_build,
                          int& next_inner) {
  const int* const body = p_.body.data();
  const long n = long(p_.size());
  const double dt = dt_, dt2 = dt_ * dt_, lim = settings_.max_step_travel, lim2 = 0.98 * lim * lim;
  const std::vector<Vec3>& xb = nlist_.build_positions();
  const std::vector<Vec3>& xin = nlist_.inner_positions();
  const double lb = std::sqrt(nlist_.rebuild_distance2()), li = std::sqrt(nlist_.inner_rebuild_distance2());
  if (second) bodies_->second_half_rows(p_, lo, hi, dt, settings_.gravity);
  for (long e = lo; e < hi; ++e) {
    const int bi = body[e];
    if (bi < 0 || (e + 1 < n && body[e + 1] == bi)) continue;  // not the last row of a body
    long first = e;
    while (first > 0 && body[first - 1] == bi) --first;
    // |x' - x_list| <= |x - x_list| + travel: the next first half leaves both lists valid when
    // that stays within their rebuild distances (with room for the rounding of the placement)
    const double travel = predict ? bodies_->travel_bound(std::size_t(bi), dt) * (1 + 1e-6) + 1e-12 : 0;
    const double rb = lb - travel, ri = li - travel;
    for (long i = first; i <= e; ++i) {
      const double r = p_.radius[i];
      if (!(p_.v[i].squaredNorm() * dt2 <= lim2 * r * r) || !std::isfinite(p_.x[i].sum())) flagged = 1;
      if (!predict) continue;
      const double* x = p_.x[i].data();
      const double* b = xb[i].data();
      const double* q = xin[i].data();
      const double a0 = x[0] - b[0], a1 = x[1] - b[1], a2 = x[2] - b[2];
      const double c0 = x[0] - q[0], c1 = x[1] - q[1], c2 = x[2] - q[2];
      if (!(rb > 0 && a0 * a0 + a1 * a1 + a2 * a2 <= rb * rb)) next_build = 1;
      if (!(ri > 0 && c0 * c0 + c1 * c1 + c2 * c2 <= ri * ri)) next_inner = 1;
    }
  }
}

// One force evaluation over the thread partition. Each thread sums the pairs of its rows, then
// (T > 1) the other threads' contributions to its particles, then the walls, then kicks.
//
// The fused pass (fused = true, from step()) also drifts: each thread sweeps its rows in blocks,
// drifting ahead of the block by the list's window (the largest j - i of a pair), evaluating the
// block's pairs, and kicking (walls first) the block's particles, whose every pair is then done:
// the inner list evaluates a pair in the row of its lower index, so no later row reaches back.
// Each particle is thus drifted, paired and kicked while its data is still in cache, instead of
// three sweeps over all arrays. The rows that other threads' pairs reach
// (zones, at the low end of a thread's range; derive_partition_windows) are drifted before a
// barrier and kicked after the buffers are reduced. Per particle the operations and their order are
// those of the unfused pass (which visits the walls of a thread's interior before its zones for
// that reason), so the two give the same bits and either may be taken at any step.
//
// Clumps take the fused pass when each body's members lie in consecutive rows and no thread's
// rows or zone split a body (body_rows_; the sort and the partition keep it so): a drift then
// ends at a body's last row, the body's first half follows the drift of its rows (which makes
// the members' packed copies from the last step's state, as the plain loops' drift does before
// BodyDynamics::first_half), and its second half follows the finish of its last row, when every
// member's load is complete. Per body the arithmetic is that of first_half / second_half.
void World::compute_forces(bool kick, bool fused) {
  const int T = settings_.threads;
  const long n = long(p_.size());
  if (long(kin_.size()) != n) refresh_packed();
  if (!nlist_.inner_valid()) nlist_.build_inner(p_);
  prepare_partition();
  const std::size_t nw = walls_.size();
  for (auto& w : walls_) {
    w->force.setZero();
    w->torque.setZero();
    w->contacts = 0;
  }
  wall_f_.assign(std::size_t(T) * nw, Vec3::Zero());
  wall_t_.assign(std::size_t(T) * nw, Vec3::Zero());
  wall_c_.assign(std::size_t(T) * nw, 0);
  std::vector<WallScreen> planes(nw);
  for (std::size_t k = 0; k < nw; ++k) planes[k] = screen_of(*walls_[k]);
  const std::vector<std::uint32_t>* reach = update_wall_reach(planes) ? &wall_reach_.rows : nullptr;
  const ContactModel& cm = model_;
  const bool fast = hertz_mindlin_fast_path(cm) && !need_k_lin_ && gap_ == 0 && !settings_.force_general_kernel;
  const int nmat = materials_.size();
  if (fast) {
    fast_coeffs_.resize(std::size_t(nmat) * nmat);
    for (int a = 0; a < nmat; ++a)
      for (int b = 0; b < nmat; ++b) fast_coeffs_[std::size_t(a) * nmat + b] = fast_coeffs(cm, cm.pair(a, b));
  }
  const GenericLaw generic{&cm, p_.material.data(), k_self_.data(), need_k_lin_, dt_, gap_};
  // The batched pair loop takes one coefficient set: the grains' common material, if they have one
  // (a wall's material does not count: walls have their own loop).
  // A fused pass follows a step that nothing touched since (no particle, material or list
  // accessor was called: World::touched), so the last evaluation's answer still holds.
  int grain_mat = nmat == 1 ? 0 : -1;
  if (fused && fast && nmat > 1 && grain_mat_n_ == n) {
    grain_mat = grain_mat_;
  } else if (fast && nmat > 1 && n > 0) {
    const int* mat = p_.material.data();
    const int m0 = mat[0];
    bool same = true;
    for (std::size_t i = 1; i < std::size_t(n) && same; ++i) same = mat[i] == m0;
    if (same) grain_mat = m0;
  }
  grain_mat_ = grain_mat;
  grain_mat_n_ = n;
  const bool one_mat = grain_mat >= 0;
  const int lt = cm.layout().tangential, lr = cm.layout().rolling;
  const bool rolling = cm.rolling != RollingModel::None;
  const bool coulomb = cm.tangential == TangentialModel::LinearCoulomb;
  const Vec3 grav = settings_.gravity;
  // the rebuild screens of the next drift can be predicted when nothing moves particles between
  // the kick and the next drift and both lists exist; clump members, which their bodies' next
  // first half places, from a bound on that travel (finish_bodies: in the fused pass, and in
  // step() after the plain loops' second half), when their rows allow the fused pass at all
  const bool predict = kick && (!bodies_ || body_rows_) && hooks_.empty() &&
                       nlist_.build_positions().size() == std::size_t(n) &&
                       nlist_.inner_positions().size() == std::size_t(n);
  const bool fused_bodies = fused && bodies_;  // (step() fuses clumps only with body_rows_)
  const long W = window_;
  if (fast && batches_.size() < std::size_t(T)) batches_.resize(std::size_t(T));
  std::size_t touching = 0;
  int flagged = 0, next_build = 0, next_inner = 0, moved = 0, moved_inner = 0;
  const bool preset = forces_preset_ || fused;
  forces_preset_ = false;
  nlist_.mark_pool_dirty();  // the pair loops write the history pool
  const bool profile = settings_.profile_phases && !fused;
  std::size_t ring_rows = 0;
#pragma omp parallel num_threads(T) reduction(+ : touching, ring_rows) \
    reduction(| : flagged, next_build, next_inner, moved, moved_inner)
  {
    const int tid = omp_get_thread_num();
    const long lo = row_bounds_[tid], hi = row_bounds_[tid + 1];
    // zone: [lo, zl) may receive pairs of lower threads; [zl, hi) is the interior
    const long zl = zones_[2 * tid];
    constexpr long kBlock = 256;  // rows per block of the fused sweep
    {
      // The fused sweep drifts at most kBlock + W rows ahead of the rows it finishes, so a ring
      // of that many Kin never overwrites one still to be read.
      ThreadBuffer& tb = tbuf_[tid];
      tb.kin = plain_kin();
      std::size_t cap = 1;
      while (cap < std::size_t(W + kBlock + body_span_ + 1)) cap <<= 1;  // (a drift ends with a body)
      if (fused && cap < std::size_t(hi - zl)) {
        if (tb.ring.size() != cap) tb.ring.resize(cap);
        tb.kin = KinView{kin_.data(), tb.ring.data(), cap - 1, std::size_t(zl), std::size_t(hi - zl)};
        ring_rows += std::size_t(hi - zl);
      }
    }
    auto pairs = [&](long a, long b) {
      if (a >= b) return;
      if (fast) {
        const HertzMindlinCoeffs* co = fast_coeffs_.data();
        const int* mat = p_.material.data();
        if (one_mat) {
          const HertzMindlinCoeffs& c = co[std::size_t(grain_mat) * nmat + grain_mat];
          if (rolling && coulomb) touching += pair_rows_batched<true, true>(c, a, b, lo, hi, tid);
          else if (rolling) touching += pair_rows_batched<true, false>(c, a, b, lo, hi, tid);
          else if (coulomb) touching += pair_rows_batched<false, true>(c, a, b, lo, hi, tid);
          else touching += pair_rows_batched<false, false>(c, a, b, lo, hi, tid);
        } else {
          if (rolling && coulomb)
            touching += pair_rows(HertzMindlinLaw<true, true, false>{co, nmat, mat, dt_, lt, lr}, a, b, lo, hi, tid);
          else if (rolling)
            touching += pair_rows(HertzMindlinLaw<true, false, false>{co, nmat, mat, dt_, lt, lr}, a, b, lo, hi, tid);
          else if (coulomb)
            touching += pair_rows(HertzMindlinLaw<false, true, false>{co, nmat, mat, dt_, lt, lr}, a, b, lo, hi, tid);
          else
            touching += pair_rows(HertzMindlinLaw<false, false, false>{co, nmat, mat, dt_, lt, lr}, a, b, lo, hi, tid);
        }
      } else {
        touching += pair_rows(generic, a, b, lo, hi, tid);
      }
    };
    auto finish = [&](long a, long b) {  // walls, then the second half kick
      if (a >= b) return;
      wall_forces_range(a, b, tid, planes.data(), fast ? fast_coeffs_.data() : nullptr, reach);
      if (kick) kick_rows(a, b, predict, flagged, next_build, next_inner);
      if (fused_bodies) finish_bodies(a, b, true, predict, flagged, next_build, next_inner);
    };
    if (!preset)  // (step() already did this in its first loop when it could)
      for (long i = lo; i < hi; ++i) {
        p_.f[i] = p_.body[i] < 0 ? Vec3(p_.mass[i] * grav) : Vec3::Zero();
        p_.t[i].setZero();
        p_.contacts[i] = 0;
      }
    ThreadBuffer& tb = tbuf_[tid];
    std::fill(tb.f.begin(), tb.f.end(), Vec3::Zero());
    std::fill(tb.t.begin(), tb.t.end(), Vec3::Zero());
    std::fill(tb.c.begin(), tb.c.end(), 0);
    if (!fused) {
      const double t0 = profile ? seconds_now() : 0;
      pairs(lo, hi);
      if (profile && tid == 0) phases_.pairs += seconds_now() - t0;
    } else {
      const int* const body = p_.body.data();
      if (T > 1) {
        drift_rows(lo, zl, true, moved, moved_inner);
        if (fused_bodies) start_bodies(lo, zl, moved, moved_inner);
#pragma omp barrier
      }
      long drifted = zl, kicked = zl;  // next particle to drift / to finish, in [zl, hi)
      for (long b0 = lo; b0 < hi; b0 += kBlock) {
        const long b1 = std::min(b0 + kBlock, hi);
        long d = std::min(b1 + W, hi);
        if (fused_bodies)  // to the end of a body's rows: its first half places all its members
          while (d < hi && body[d] >= 0 && body[d] == body[d - 1]) ++d;
        if (d > drifted) {
          drift_rows(drifted, d, true, moved, moved_inner, &tb.kin);
          if (fused_bodies) start_bodies(drifted, d, moved, moved_inner);
          drifted = d;
        }
        pairs(b0, b1);
        const long k = b1;  // every pair of a row lies at or ahead of it
        if (k > kicked) {
          finish(kicked, k);
          kicked = k;
        }
      }
      finish(kicked, hi);
    }
    const double t1 = profile ? seconds_now() : 0;
    if (T > 1) {
#pragma omp barrier
      // the other threads' contributions to this thread's particles, in a fixed order
      for (int u = 0; u < T; ++u) {
        if (u == tid) continue;
        const ThreadBuffer& ub = tbuf_[u];
        const long a = std::max(lo, ub.lo), b = std::min(hi, ub.hi);
        for (long i = a; i < b; ++i) {
          p_.f[i] += ub.f[i - ub.lo];
          p_.t[i] += ub.t[i - ub.lo];
          p_.contacts[i] += ub.c[i - ub.lo];
        }
      }
    }
    if (!fused) finish(zl, hi);
    finish(lo, zl);
    if (profile && tid == 0) phases_.finish += seconds_now() - t1;
  }
  for (int t = 0; t < T; ++t)
    for (std::size_t wi = 0; wi < nw; ++wi) {
      walls_[wi]->force += wall_f_[std::size_t(t) * nw + wi];
      walls_[wi]->torque += wall_t_[std::size_t(t) * nw + wi];
      walls_[wi]->contacts += wall_c_[std::size_t(t) * nw + wi];
    }
  touching_ = touching;
  if (fused) ring_rows_ = ring_rows;
  stability_flag_ = flagged;
  if (fused && moved) {  // a particle passed the rebuild distance unforeseen: rebuild next step
    ++prediction_misses_;
    next_build = 1;
  }
  if (fused && moved_inner) next_inner = 1;
  predicted_ = predict;
  next_build_ = next_build;
  next_inner_ = next_inner;
}

// Counting sort of the particles by cell of the neighbour grid, slowest along the longest extent
// (so that the contiguous row ranges of the threads meet across the smallest sections).
void World::sort_particles() {
  const std::size_t n = p_.size();
  if (n < 2) return;
  double rmax = 0;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < n; ++i) {
    rmax = std::max(rmax, p_.radius[i]);
    lo = lo.cwiseMin(p_.x[i]);
    hi = hi.cwiseMax(p_.x[i]);
  }
  const Vec3 ext = hi - lo;
  if (!ext.allFinite()) return;
  int ax[3] = {0, 1, 2};
  std::sort(ax, ax + 3, [&](int a, int b) { return ext[a] > ext[b] || (ext[a] == ext[b] && a < b); });
  double cell = 2 * rmax + gap_ + nlist_.skin();
  auto dims = [&](double c) {
    return Eigen::Array3i(int(ext.x() / c) + 1, int(ext.y() / c) + 1, int(ext.z() / c) + 1);
  };
  Eigen::Array3i nc = dims(cell);
  while (double(nc.x()) * nc.y() * nc.z() > 4.0 * double(n) + 64) {
    cell *= 1.25;
    nc = dims(cell);
  }
  const std::size_t ncell = std::size_t(nc.x()) * nc.y() * nc.z();
  const double inv = 1.0 / cell;
  std::vector<std::uint32_t> key(n), start(ncell + 1, 0), order(n);
  const int* const body = p_.body.data();
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && body[i] >= 0 && body[i] == body[i - 1]) {
      // a clump's members keep the cell of its first row: the stable sort keeps them together
      key[i] = key[i - 1];
    } else {
      const Vec3 q = (p_.x[i] - lo) * inv;
      int c[3];
      for (int d = 0; d < 3; ++d) c[d] = std::min(int(q[d]), nc[d] - 1);
      key[i] = std::uint32_t((std::size_t(c[ax[0]]) * nc[ax[1]] + c[ax[1]]) * nc[ax[2]] + c[ax[2]]);
    }
    ++start[key[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  bool identity = true;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t at = start[key[i]]++;
    order[at] = std::uint32_t(i);
    identity = identity && at == i;
  }
  if (identity) return;
  // Every per-particle array follows; a new field of Particles must be added here and to
  // remove_particles_if_not (the static_assert below notices a new member).
  static_assert(sizeof(Particles) == 12 * sizeof(std::vector<double>) + sizeof(std::uint64_t),
                "Particles gained a field: permute it in World::sort_particles and remove_particles_if_not");
  auto apply = [&](auto& v) {
    if (v.size() != n) return;
    std::remove_reference_t<decltype(v)> tmp(n);
    for (std::size_t k = 0; k < n; ++k) tmp[k] = std::move(v[order[k]]);
    v.swap(tmp);
  };
  apply(p_.x); apply(p_.v); apply(p_.w); apply(p_.f); apply(p_.t);
  apply(p_.radius); apply(p_.mass); apply(p_.inertia);
  apply(p_.material); apply(p_.body); apply(p_.contacts); apply(p_.id);
  apply(wall_hist_);
  apply(k_self_);
  apply(kin_);
  nlist_.permute(order);
  if (bodies_) bodies_->reordered(order);
  ++reorders_;
}

// rows(lo, hi, a, b) over all particles on the threads, the two flags OR-reduced into a and b:
// on the force partition's rows when it is valid (each thread then drifts and kicks the rows
// whose forces it sums, so a particle's data stays in one core's cache), else in static chunks.
template <class Rows>
void World::sweep_rows(int& a, int& b, Rows rows) {
  const long n = long(p_.size());
  const int T = settings_.threads;
  int fa = 0, fb = 0;
  if (T > 1 && int(row_bounds_.size()) == T + 1 && row_bounds_.back() == n) {
#pragma omp parallel num_threads(T) reduction(| : fa, fb)
    {
      const int tid = omp_get_thread_num();
      rows(row_bounds_[tid], row_bounds_[tid + 1], fa, fb);
    }
  } else {
    const long chunks = (n + kRowChunk - 1) / kRowChunk;
#pragma omp parallel for num_threads(T) schedule(static) reduction(| : fa, fb)
    for (long c = 0; c < chunks; ++c) rows(c * kRowChunk, std::min(n, (c + 1) * kRowChunk), fa, fb);
  }
  a |= fa;
  b |= fb;
}

// One velocity-Verlet step. When the last step's kick predicted that this drift crosses neither
// rebuild distance (and nothing was changed through the world since), the drift is swept along
// with the forces and the kick in one fused pass (compute_forces); otherwise the drift runs as
// its own loop, then the lists are rebuilt as needed, then the forces. Both give the same bits.
void World::step() {
  if (!initialised_) throw std::logic_error("World::step before initialise()");
  const double dt = dt_;
  const long n = long(p_.size());
  const bool profile = settings_.profile_phases;
  const bool fuse = settings_.fused_pass && !profile && predicted_ && !next_build_ && !next_inner_ &&
                    (!bodies_ || body_rows_) &&
                    hooks_.empty() && nlist_.inner_valid() && long(kin_.size()) == n &&
                    nlist_.offsets().size() == std::size_t(n) + 1 &&
                    nlist_.build_positions().size() == std::size_t(n);
  predicted_ = false;
  if (fuse) {
    for (auto& w : walls_) w->advance(dt);
    compute_forces(true, true);
    for (auto& w : walls_) w->accumulate_impulse(dt);
    ++fused_steps_;
    time_ += dt;
    ++steps_;
    if (stability_flag_) check_stability();
    return;
  }
  kin_.resize(n);
  const bool screen = long(nlist_.build_positions().size()) == n && nlist_.offsets().size() == std::size_t(n) + 1;
  int moved = 0, moved_inner = 0;
  // Without clumps nothing reads the old loads after this loop, so it resets them (to gravity)
  // here instead of compute_forces doing so in a loop of its own.
  const bool preset = !bodies_;
  double t0 = profile ? seconds_now() : 0;
  auto lap = [&](double& phase) {  // adds the time since the last lap to phase
    if (!profile) return;
    const double t = seconds_now();
    phase += t - t0;
    t0 = t;
  };
  sweep_rows(moved, moved_inner, [&](long lo, long hi, int& m, int& mi) { drift_rows(lo, hi, preset, m, mi); });
  if (bodies_) {
    bodies_->first_half(p_, dt);
    // the members where their bodies placed them (drift_rows screened the free spheres)
    const std::vector<Vec3>& xb = nlist_.build_positions();
    const std::vector<Vec3>& xin = nlist_.inner_positions();
    const bool screen_inner = nlist_.inner_valid() && long(xin.size()) == n;
    const double lim2 = nlist_.rebuild_distance2(), lim2_inner = nlist_.inner_rebuild_distance2();
    const int* const body = p_.body.data();
#pragma omp parallel for num_threads(settings_.threads) schedule(static) reduction(| : moved, moved_inner)
    for (long i = 0; i < n; ++i) {
      if (body[i] < 0) continue;
      if (screen && (p_.x[i] - xb[i]).squaredNorm() > lim2) moved = 1;
      if (screen_inner && (p_.x[i] - xin[i]).squaredNorm() > lim2_inner) moved_inner = 1;
    }
  }
  for (auto& w : walls_) w->advance(dt);
  lap(phases_.drift);
  if (screen ? moved != 0 : nlist_.needs_build(p_)) {
    if (settings_.spatial_sort && p_.size() >= settings_.spatial_sort_min &&
        (!bodies_ || bodies_->members_contiguous(p_)))
      sort_particles();
    lap(phases_.sort);
    nlist_.build(p_);
    choose_inner_margin();
    lap(phases_.list);
  }
  if (moved_inner || !nlist_.inner_valid()) nlist_.build_inner(p_);
  lap(phases_.inner);
  if (profile) ++phases_.steps;
  forces_preset_ = preset;
  if (hooks_.empty()) {
    compute_forces(true);  // the second half kick fused into the force loop
  } else {                 // force hooks (bonds, membranes) come between the forces and the kick
    compute_forces(false);
    for (auto& hook : hooks_) hook->add_forces(*this, dt);
    kick_after_hooks();
  }
  if (bodies_) {
    bodies_->second_half(p_, dt, settings_.gravity);
    if (predicted_) {  // the members' part of the prediction, as the fused pass makes it
      int nb = 0, ni = 0;
      sweep_rows(nb, ni, [&](long lo, long hi, int& b, int& i) {
        int flagged = 0;  // (check_stability below looks at every particle)
        finish_bodies(lo, hi, false, true, flagged, b, i);
      });
      next_build_ |= nb;
      next_inner_ |= ni;
    }
  }
  for (auto& w : walls_) w->accumulate_impulse(dt);
  time_ += dt;
  ++steps_;
  if (bodies_ || stability_flag_) check_stability();
}

// The inner list (the pairs within a margin of touching) is rebuilt whenever a grain has moved
// half its margin, the list whenever one has moved half the skin: both as often as the fastest
// grain allows. Each inner rebuild looks at every pair of the list and takes a step out of the
// fused pass; a small margin keeps the pairs screened per step few. Where grains are slow (a
// bed, a settling heap) the list stands hundreds of steps and a fifth of the skin costs little;
// in a falling stream (a funnel's discharge) it stands some tens and the inner list would be
// rebuilt every few steps: there the margin grows, up to the skin (every pair of the list, no
// rebuild of its own), so that the inner list stands about kInnerSteps steps. Which pairs the
// force loop screens changes, not which touch nor their order: the same bits, as long as radii
// do not grow between list builds (a grown pair can touch before its inner rebuild, earlier or
// later with another margin; WorldSettings::adaptive_inner_margin).
void World::choose_inner_margin() {
  constexpr double kInnerSteps = 32, kQuiet = 0.2;  // kQuiet: NeighborList's default fraction
  const double stood = double(steps_ - list_built_at_);
  list_built_at_ = steps_;
  const double f = !settings_.adaptive_inner_margin
                       ? 0.0
                       : std::clamp(kInnerSteps / std::max(stood, 1.0), kQuiet, 1.0);
  if (f == inner_fraction_) return;
  inner_fraction_ = f;
  nlist_.set_inner_margin(f * nlist_.skin());  // (0: the list's default)
}

// The kick of compute_forces(true), run after the force hooks: second half kick of velocity
// Verlet for free spheres and the same cheap instability screen.
void World::kick_after_hooks() {
  int flagged = 0, unused = 0;
  sweep_rows(flagged, unused, [&](long lo, long hi, int& f, int&) {
    int no_build = 0, no_inner = 0;  // (no prediction with hooks: the next drift screens)
    kick_rows(lo, hi, false, f, no_build, no_inner);
  });
  stability_flag_ = flagged;
}

void World::check_stability() const {
  const long n = long(p_.size());
  double worst = 0;
  long at = -1;
  bool bad = false;
  for (long i = 0; i < n; ++i) {
    const double travel = p_.v[i].norm() * dt_ / p_.radius[i];
    if (!std::isfinite(travel) || !p_.x[i].allFinite()) { bad = true; at = i; break; }
    if (travel > worst) { worst = travel; at = i; }
  }
  if (bad || worst > settings_.max_step_travel) {
    std::ostringstream m;
    m << "simulation stopped at step " << steps_ << " (t = " << time_ << " s): particle " << p_.id[at];
    if (bad) m << " has a non-finite position or velocity";
    else
      m << " (radius " << p_.radius[at] << " m, at " << p_.x[at].x() << ", " << p_.x[at].y() << ", " << p_.x[at].z()
        << " m, " << p_.v[at].norm() << " m/s) moved " << worst << " of its radius in one step (limit "
        << settings_.max_step_travel << "): the time step " << dt_ << " s is too large for this contact stiffness, "
        << "or energy is being injected";
    throw SimulationError(m.str());
  }
}

double World::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.body[i] < 0) e += 0.5 * p_.mass[i] * p_.v[i].squaredNorm() + 0.5 * p_.inertia[i] * p_.w[i].squaredNorm();
  if (bodies_) e += bodies_->kinetic_energy();
  return e;
}

double World::max_speed() const {
  double v = 0;
  for (const auto& x : p_.v) v = std::max(v, x.norm());
  return v;
}

std::size_t World::memory_bytes() const {
  const std::size_t n = p_.size();
  std::size_t b = n * (5 * sizeof(Vec3) + 3 * sizeof(double) + 3 * sizeof(int) + 8);
  b += nlist_.memory_bytes() + k_self_.capacity() * 8;
  b += kin_.capacity() * sizeof(Kin);
  for (const auto& tb : tbuf_) b += tb.ring.capacity() * sizeof(Kin);
  for (const auto& tb : tbuf_) b += tb.f.capacity() * sizeof(Vec3) * 2 + tb.c.capacity() * sizeof(int);
  for (const auto& h : wall_hist_) b += sizeof(h) + h.capacity() * sizeof(WallContactState);
  return b;
}

std::size_t World::remove_particles_if_not(const std::function<bool(std::size_t)>& keep) {
  predicted_ = false;
  const std::size_t n = p_.size();
  std::vector<long> new_index(n, -1);
  std::size_t out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.body[i] >= 0 || keep(i)) {
      new_index[i] = long(out);
      if (out != i) {
        p_.x[out] = p_.x[i]; p_.v[out] = p_.v[i]; p_.w[out] = p_.w[i];
        p_.f[out] = p_.f[i]; p_.t[out] = p_.t[i];
        p_.radius[out] = p_.radius[i]; p_.mass[out] = p_.mass[i]; p_.inertia[out] = p_.inertia[i];
        p_.material[out] = p_.material[i]; p_.body[out] = p_.body[i];
        p_.contacts[out] = p_.contacts[i]; p_.id[out] = p_.id[i];
        wall_hist_[out] = std::move(wall_hist_[i]);
        if (!k_self_.empty()) k_self_[out] = k_self_[i];
      }
      ++out;
    }
  }
  const std::size_t removed = n - out;
  if (removed) {
    auto cut = [out](auto& v) { v.resize(out); };
    cut(p_.x); cut(p_.v); cut(p_.w); cut(p_.f); cut(p_.t); cut(p_.radius); cut(p_.mass);
    cut(p_.inertia); cut(p_.material); cut(p_.body); cut(p_.contacts); cut(p_.id);
    cut(wall_hist_);
    if (!k_self_.empty()) cut(k_self_);
    nlist_.renumber(new_index);
    if (initialised_) nlist_.build(p_);
  }
  return removed;
}

}  // namespace regolith
