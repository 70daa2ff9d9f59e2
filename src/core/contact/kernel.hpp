#pragma once
// The contact kernel: kinematics in, force and torques out, history updated in place. One inline
// function, slots evaluated in a fixed order; the switch values are loop-invariant, so the
// branches cost next to nothing in the pair loop.
#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "contact/contact_model.hpp"
#include "base/types.hpp"

namespace regolith {

// What a contact knows before the force law runs (computed once per contact by the caller).
struct ContactGeometry {
  Vec3 n;          // unit normal, from the other body towards particle i
  double overlap;  // > 0 when touching, < 0 a gap
  Vec3 vrel;       // velocity of i's contact point relative to the other body's contact point
  Vec3 wrel;       // angular velocity of i minus that of the other body
  double r_eff;    // R*
  double m_eff;    // m*
  double m_min = 0;  // the lighter body's mass (the particle's own against a wall)
  double k_lin;    // E L: linear loading stiffness of seed 001 eq. 3 (springs in series)
};

struct ContactResult {
  Vec3 force;           // on particle i (the other body receives -force)
  Vec3 tangential;      // tangential part of force, applied at the contact point
  Vec3 rolling_torque;  // on particle i (the other body receives -rolling_torque)
};

namespace detail {
// Keeps a history vector in the current tangent plane with its magnitude, as the contact frame
// turns (LIGGGHTS/LAMMPS do the same).
inline void to_tangent_plane(double* h, const Vec3& n) {
  Vec3 v(h[0], h[1], h[2]);
  const double m2 = v.squaredNorm();
  if (m2 == 0.0) return;
  v -= v.dot(n) * n;
  const double p2 = v.squaredNorm();
  if (p2 > 0.0) v *= std::sqrt(m2 / p2);
  h[0] = v.x(); h[1] = v.y(); h[2] = v.z();
}

// Mindlin-Deresiewicz in units of the sliding force f F_n (tau = -F_T / (f F_n)).
// The virgin curve of seed 001 eq. 15: tau = [1 - (1 - |s|/s_max)^{3/2}] s/|s|, |s| <= s_max.
inline Vec3 md_virgin(const Vec3& s, double smax) {
  const double m = s.norm();
  if (m == 0.0) return Vec3::Zero();
  const double r = 1 - std::min(m, smax) / smax;
  return ((1 - r * std::sqrt(r)) / m) * s;
}
// A Masing branch from the reversal point (s_r, tau_r), at d = s - s_r: the virgin curve doubled
// in force and in reach, tau = tau_r + 2 [1 - (1 - |d|/(2 s_max))^{3/2}] d/|d|. rem receives
// 1 - |d|/(2 s_max) (clamped to [0, 1]).
inline Vec3 md_branch(const Vec3& tau_r, const Vec3& d, double smax, double& rem) {
  const double m = d.norm();
  rem = 1 - std::min(m / (2 * smax), 1.0);
  if (m == 0.0) return tau_r;
  return tau_r + (2 * (1 - rem * std::sqrt(rem)) / m) * d;
}

// JKR contact radius from the approach delta: delta = a^2/R - sqrt(2 pi w a / E*), stable branch.
inline double jkr_contact_radius(double delta, double R, double w, double E) {
  const double q = std::sqrt(2 * kPi * w / E);
  auto f = [&](double a) { return a * a / R - q * std::sqrt(a) - delta; };
  const double ac = std::pow(R / 4 * q, 2.0 / 3.0);
  double a = std::sqrt(R * std::fabs(delta)) + 2 * ac;
  while (f(a) < 0) a *= 2;
  for (int it = 0; it < 50; ++it) {  // Newton from the right of a convex increasing function
    const double da = f(a) / (2 * a / R - 0.5 * q / std::sqrt(a));
    a -= da;
    if (std::fabs(da) < 1e-14 * a) break;
  }
  return std::max(a, ac);
}

inline double jkr_break_approach(double R, double w, double E) {
  const double q = std::sqrt(2 * kPi * w / E);
  const double ac = std::pow(R / 4 * q, 2.0 / 3.0);
  return ac * ac / R - q * std::sqrt(ac);
}
}  // namespace detail

// Returns false when the pair does not interact (the caller then clears its history).
inline bool evaluate_contact(const ContactModel& cm, const PairCoeffs& pc, const ContactGeometry& g,
                             double dt, double* hist, ContactResult& out) {
  const HistoryLayout& L = cm.layout();
  const double s = g.overlap;
  const bool touching = s > 0;
  if (!touching) {
    if (cm.adhesion == AdhesionModel::Jkr) {
      if (hist[L.adhesion] == 0.0 || pc.work_of_adhesion <= 0 ||
          s <= detail::jkr_break_approach(g.r_eff, pc.work_of_adhesion, pc.e_star))
        return false;
    } else if (cm.adhesion == AdhesionModel::DistanceFraction || cm.adhesion == AdhesionModel::WeightFraction) {
      if (-s >= pc.adhesive_distance || pc.adhesive_fraction <= 0) return false;
    } else {
      return false;
    }
  }
  const Vec3& n = g.n;
  const double vn = g.vrel.dot(n);
  const double sdot = -vn;  // rate of overlap

  // ---- normal + damping
  double fn = 0, f_elastic = 0, k_tangent = 0, k_secant = 0;
  if (touching) {
    switch (cm.normal) {
      case NormalModel::HystereticLinear: {
        double* h = hist + L.normal;  // [previous overlap, previous force]
        const double K = g.k_lin, Ku = K * pc.unload_ratio, ds = s - h[0];
        fn = ds > 0 ? std::min(K * s, h[1] + Ku * ds) : std::max(pc.lambda * K * s, h[1] + Ku * ds);
        fn = std::max(fn, 0.0);
        h[0] = s;
        h[1] = fn;
        f_elastic = fn;
        k_tangent = k_secant = K;
        break;
      }
      case NormalModel::LinearDashpot: {
        const double K = g.k_lin;
        f_elastic = K * s;
        fn = f_elastic + pc.damping * std::sqrt(g.m_eff * K) * sdot;
        k_tangent = k_secant = K;
        break;
      }
      case NormalModel::Hertz: {
        const double sq = std::sqrt(s);
        const double KH = (4.0 / 3.0) * pc.e_star * std::sqrt(g.r_eff);
        f_elastic = KH * s * sq;
        fn = f_elastic + pc.damping * std::sqrt(g.m_eff * KH) * std::sqrt(sq) * sdot;
        k_secant = KH * sq;
        k_tangent = 1.5 * k_secant;
        break;
      }
    }
    fn = std::max(fn, 0.0);  // a dashpot pushes, it never pulls
  }

  // ---- adhesion (a signed normal force, negative = attractive)
  double f_adh = 0, f_friction_normal = fn;
  if (cm.adhesion == AdhesionModel::Jkr && pc.work_of_adhesion > 0) {
    const double w = pc.work_of_adhesion;
    const double a = detail::jkr_contact_radius(s, g.r_eff, w, pc.e_star);
    const double f_jkr = 4 * pc.e_star * a * a * a / (3 * g.r_eff) -
                         std::sqrt(8 * kPi * w * pc.e_star * a * a * a);
    f_adh = f_jkr - f_elastic;
    hist[L.adhesion] = 1.0;
    // Friction is bounded by the load plus twice the pull-off force (Thornton; LAMMPS does so).
    f_friction_normal = std::max(fn + f_adh + 2 * 1.5 * kPi * w * g.r_eff, 0.0);
  } else if (cm.adhesion == AdhesionModel::DistanceFraction && pc.adhesive_fraction > 0) {
    const double reach = touching ? pc.adhesive_distance : pc.adhesive_distance + s;
    f_adh = -pc.adhesive_fraction * g.k_lin * reach;
  } else if (cm.adhesion == AdhesionModel::WeightFraction && pc.adhesive_fraction > 0) {
    f_adh = -pc.adhesive_fraction * g.m_min * kStandardGravity;
  }
  const double fn_total = fn + f_adh;

  // ---- tangential
  Vec3 ft = Vec3::Zero();
  double kt = 0;
  if (touching && cm.tangential != TangentialModel::None) {
    double* h = hist + L.tangential;
    detail::to_tangent_plane(h, n);
    const Vec3 vt = g.vrel - vn * n;
    const double flim = pc.friction * f_friction_normal;
    switch (cm.tangential) {
      case TangentialModel::LinearCoulomb: {  // history = elastic tangential force
        kt = pc.tangential_ratio * k_tangent;
        Vec3 fe = Vec3(h[0], h[1], h[2]) - kt * dt * vt;
        const double m = fe.norm();
        if (m > flim) fe *= flim / m;
        ft = fe;
        h[0] = fe.x(); h[1] = fe.y(); h[2] = fe.z();
        break;
      }
      case TangentialModel::MindlinDeresiewicz: {
        // Mindlin-Deresiewicz with Masing's unloading/reloading rule (doc/contact_models.md).
        // History, all vectors of the pair's relative motion: [0-2] the tangential displacement
        // s_T; [3-5] the displacement s_r of the last reversal; [6-8] tau_r = -F_r/(f F_n) there;
        // [9-11] s_0, where the contact last left the virgin curve (zero while on it).
        for (int c = 3; c < 12; c += 3) detail::to_tangent_plane(h + c, n);
        const Vec3 s_old(h[0], h[1], h[2]), ds = dt * vt;
        Vec3 st = s_old + ds, sr(h[3], h[4], h[5]), tr(h[6], h[7], h[8]), s0(h[9], h[10], h[11]);
        const double smax = pc.md_smax_factor * s;
        if (smax > 0) {
          bool branch = s0.squaredNorm() > 0;
          if (!branch && ds.dot(s_old) < 0) {  // reversal on the virgin curve
            tr = detail::md_virgin(s_old, smax);
            sr = s0 = s_old;
            branch = true;
          } else if (branch && ds.dot(s_old - sr) < 0) {  // reversal on a Masing branch
            double unused;
            tr = detail::md_branch(tr, s_old - sr, smax, unused);
            sr = s_old;
          }
          double rem;  // 1 - (travel along the active curve) / (its reach): sets the damping
          Vec3 tau;
          if (branch) {
            tau = detail::md_branch(tr, st - sr, smax, rem);
            const double tm = tau.norm();
            if (tm >= 1 || st.squaredNorm() >= s0.squaredNorm()) {
              // Full sliding, or the branch has come back to the virgin curve (at -s_0, or at s_0
              // when a reloading closes the loop): the memory goes, and the contact continues on
              // the virgin curve from the displacement that carries the same force.
              const double t = std::min(tm, 1.0);
              const double q = std::cbrt(1 - t);
              rem = q * q;  // (1 - |s|/s_max)^{3/2} = 1 - t
              if (t > 0) {
                tau *= t / tm;
                st = ((1 - rem) * smax / t) * tau;
              } else {
                st = Vec3::Zero();
              }
              sr = tr = s0 = Vec3::Zero();
            }
          } else {
            const double m = st.norm();
            if (m > smax) st *= smax / m;
            rem = 1 - std::min(m, smax) / smax;
            tau = detail::md_virgin(st, smax);
          }
          const Vec3 fel = -flim * tau;
          const Vec3 fdamp = pc.tangential_damping *
                             std::sqrt(6 * flim * g.m_eff / smax) * std::sqrt(std::sqrt(rem)) * vt;
          ft = fel + fdamp;
          const double fm = ft.norm();
          if (fm > flim) ft *= flim / fm;
          kt = 1.5 * flim / smax;  // initial slope of eq. 15 (and of every Masing branch)
        }
        h[0] = st.x(); h[1] = st.y(); h[2] = st.z();
        h[3] = sr.x(); h[4] = sr.y(); h[5] = sr.z();
        h[6] = tr.x(); h[7] = tr.y(); h[8] = tr.z();
        h[9] = s0.x(); h[10] = s0.y(); h[11] = s0.z();
        break;
      }
      case TangentialModel::MindlinHistory: {  // history = spring elongation xi
        kt = 8 * pc.g_star * std::sqrt(g.r_eff * s);
        const double gt = -2 * std::sqrt(5.0 / 6.0) * pc.tangential_damping * std::sqrt(kt * g.m_eff);
        Vec3 xi = Vec3(h[0], h[1], h[2]) + dt * vt;
        ft = -kt * xi - gt * vt;
        const double m = ft.norm();
        if (m > flim) {
          ft *= flim / m;
          xi = -(ft + gt * vt) / kt;  // the spring that would give the sliding force
        }
        h[0] = xi.x(); h[1] = xi.y(); h[2] = xi.z();
        break;
      }
      case TangentialModel::None: break;
    }
  }

  // ---- rolling
  Vec3 mr = Vec3::Zero();
  if (touching && cm.rolling != RollingModel::None && pc.rolling_friction > 0) {
    double* h = hist + L.rolling;
    detail::to_tangent_plane(h, n);
    const Vec3 wr = g.wrel - g.wrel.dot(n) * n;
    const double R = g.r_eff;
    const double kr = cm.rolling == RollingModel::LinearSpringLimit
                          ? R * R * (kt > 0 ? kt : pc.tangential_ratio * k_tangent)
                          : 2.25 * k_secant * pc.rolling_friction * pc.rolling_friction * R * R;
    Vec3 m = Vec3(h[0], h[1], h[2]) - kr * dt * wr;
    const double lim = pc.rolling_friction * R * fn;
    const double mm = m.norm();
    if (mm > lim) m *= lim / mm;
    mr = m;
    h[0] = m.x(); h[1] = m.y(); h[2] = m.z();
  }

  out.force = fn_total * n + ft;
  out.tangential = ft;
  out.rolling_torque = mr;
  return true;
}

// ---- fast path of the Hertzian compositions, for the pair loop
// normal hertz (any damping), tangential mindlin_history or linear_coulomb, rolling epsd2,
// linear_spring_limit or none, no adhesion, no bond: evaluate_contact() written out on plain
// doubles, with the square roots shared between slots. With a = sqrt(R* s): k_secant = K_H sqrt(s)
// = 4/3 E* a, and every other stiffness of these laws is a constant times a (mindlin_history's
// k_t = 8 G* a; linear_coulomb's ratio * 3/2 k_secant; the rolling springs are R*^2 times a
// multiple of k_secant); q = sqrt(m* k_secant) gives both dashpots (C_H s^1/4 = damping q;
// sqrt(k_t m*) = sqrt(6 G*/E*) q). Three square roots and two divisions per contact instead of
// eight and four; results agree with evaluate_contact() to rounding (test_fast_kernel).
// The template flag Coulomb picks linear_coulomb (history: the elastic tangential force) over
// mindlin_history (history: the spring elongation).
#if defined(__GNUC__)
#define REGOLITH_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define REGOLITH_ALWAYS_INLINE inline
#endif
struct HertzMindlinCoeffs {
  // kt: tangential stiffness / a; gt: tangential dashpot / q (0 for linear_coulomb);
  // kr: rolling stiffness / (R*^2 k_secant)
  double kh = 0, damp = 0, kt = 0, gt = 0, mu = 0, mur = 0, kr = 0, pad = 0;
  static HertzMindlinCoeffs from(const PairCoeffs& pc, TangentialModel tangential = TangentialModel::MindlinHistory,
                                 RollingModel rolling = RollingModel::Epsd2) {
    HertzMindlinCoeffs c;
    c.kh = 4.0 / 3.0 * pc.e_star;
    c.damp = pc.damping;
    if (tangential == TangentialModel::LinearCoulomb) {
      c.kt = pc.tangential_ratio * 1.5 * c.kh;  // ratio * k_tangent, k_tangent = 3/2 k_secant
      c.gt = 0;
    } else {
      c.kt = 8 * pc.g_star;
      c.gt = -2 * std::sqrt(5.0 / 6.0) * pc.tangential_damping * std::sqrt(c.kt / c.kh);
    }
    c.mu = pc.friction;
    c.mur = pc.rolling_friction;
    // epsd2: 2.25 f_r^2 R*^2 k_secant; linear_spring_limit: R*^2 k_t
    c.kr = rolling == RollingModel::LinearSpringLimit ? c.kt / c.kh : 2.25 * pc.rolling_friction * pc.rolling_friction;
    return c;
  }
};

inline bool hertz_mindlin_fast_path(const ContactModel& cm) {
  return cm.normal == NormalModel::Hertz &&
         (cm.tangential == TangentialModel::MindlinHistory || cm.tangential == TangentialModel::LinearCoulomb) &&
         cm.adhesion == AdhesionModel::None && cm.bond == BondModel::None;
}
inline HertzMindlinCoeffs fast_coeffs(const ContactModel& cm, const PairCoeffs& pc) {
  return HertzMindlinCoeffs::from(pc, cm.tangential, cm.rolling);
}

namespace detail {
REGOLITH_ALWAYS_INLINE void to_tangent_plane3(double* h, double nx, double ny, double nz) {
  double x = h[0], y = h[1], z = h[2];
  const double m2 = x * x + y * y + z * z;
  if (m2 == 0.0) return;
  const double dn = x * nx + y * ny + z * nz;
  x -= dn * nx;
  y -= dn * ny;
  z -= dn * nz;
  const double p2 = x * x + y * y + z * z;
  if (p2 > 0.0) {
    const double sc = std::sqrt(m2 / p2);
    x *= sc;
    y *= sc;
    z *= sc;
  }
  h[0] = x;
  h[1] = y;
  h[2] = z;
}

// Scales (x, y, z) down to length lim when it is longer (a Coulomb or rolling cap); true if it did.
REGOLITH_ALWAYS_INLINE bool cap_length(double& x, double& y, double& z, double lim) {
  const double m2 = x * x + y * y + z * z;
  if (!(m2 > lim * lim)) return false;
  const double sc = lim / std::sqrt(m2);
  x *= sc;
  y *= sc;
  z *= sc;
  return true;
}
}  // namespace detail

struct PairForces {
  double f[3];   // on i (j receives -f)
  double ti[3];  // torque on i
  double tj[3];  // torque on j
};

// The law itself, from the contact's own terms, shared by the pair and the wall forms: unit normal
// n (towards the particle i), overlap s > 0, velocity of i's contact point relative to the other
// body's (vx, vy, vz), relative angular velocity (wx, wy, wz; read only with rolling), effective
// radius R and mass m. Gives the normal force magnitude fn, the tangential force ft and the
// rolling torque mr on i.
template <bool Rolling, bool Coulomb = false>
REGOLITH_ALWAYS_INLINE void hertz_mindlin_law(const HertzMindlinCoeffs& c, double nx, double ny, double nz, double s,
                                              double vx, double vy, double vz, double wx, double wy, double wz,
                                              double R, double m, double dt, double* ht, double* hr, double& fn_out,
                                              double* ft, double* mr) {
  const double vn = vx * nx + vy * ny + vz * nz;
  // normal: K_H s^3/2 + C_H s^1/4 ds/dt with C_H = damping sqrt(m* K_H); a dashpot never pulls
  const double a = std::sqrt(R * s);
  const double ksec = c.kh * a;
  const double q = std::sqrt(m * ksec);
  const double fn = std::max(ksec * s - c.damp * q * vn, 0.0);
  detail::to_tangent_plane3(ht, nx, ny, nz);
  const double tx = vx - vn * nx, ty = vy - vn * ny, tz = vz - vn * nz;
  const double kt = c.kt * a;
  const double flim = c.mu * fn;
  double fx, fy, fz;
  if (Coulomb) {
    // linear_coulomb: the elastic force itself is the history, incremented by -k_t dt v_t, capped
    const double kd = kt * dt;
    fx = ht[0] - kd * tx;
    fy = ht[1] - kd * ty;
    fz = ht[2] - kd * tz;
    detail::cap_length(fx, fy, fz, flim);
    ht[0] = fx;
    ht[1] = fy;
    ht[2] = fz;
  } else {
    // mindlin_history: incremental spring 8 G* a, dashpot -2 sqrt(5/6) eta_T sqrt(k_t m*), cap
    const double gt = c.gt * q;
    double xx = ht[0] + dt * tx, xy = ht[1] + dt * ty, xz = ht[2] + dt * tz;
    fx = -kt * xx - gt * tx;
    fy = -kt * xy - gt * ty;
    fz = -kt * xz - gt * tz;
    if (detail::cap_length(fx, fy, fz, flim)) {  // sliding: the spring that gives the capped force
      const double ikt = 1.0 / kt;
      xx = -(fx + gt * tx) * ikt;
      xy = -(fy + gt * ty) * ikt;
      xz = -(fz + gt * tz) * ikt;
    }
    ht[0] = xx;
    ht[1] = xy;
    ht[2] = xz;
  }
  // rolling: spring c.kr R*^2 k_secant (epsd2 or linear_spring_limit), torque capped at f_r R* F_n
  double mx = 0, my = 0, mz = 0;
  if (Rolling && c.mur > 0) {
    detail::to_tangent_plane3(hr, nx, ny, nz);
    const double wn = wx * nx + wy * ny + wz * nz;
    const double kd = c.kr * ksec * R * R * dt;
    mx = hr[0] - kd * (wx - wn * nx);
    my = hr[1] - kd * (wy - wn * ny);
    mz = hr[2] - kd * (wz - wn * nz);
    detail::cap_length(mx, my, mz, c.mur * R * fn);
    hr[0] = mx;
    hr[1] = my;
    hr[2] = mz;
  }
  fn_out = fn;
  ft[0] = fx;
  ft[1] = fy;
  ft[2] = fz;
  mr[0] = mx;
  mr[1] = my;
  mr[2] = mz;
}

// d = x_i - x_j, dist2 = |d|^2; v, w: (predicted) velocities of i and j. ht, hr: tangential and
// rolling history of the pair (hr unused without rolling). Returns false when not touching (the
// caller clears the history).
template <bool Rolling, bool Coulomb = false>
REGOLITH_ALWAYS_INLINE bool hertz_mindlin_pair(const HertzMindlinCoeffs& c, double dx, double dy, double dz, double dist2,
                               double ri, double rj, double mi, double mj, const double* vi, const double* wi,
                               const double* vj, const double* wj, double dt, double* ht, double* hr,
                               PairForces& o) {
  const double dist = std::sqrt(dist2);
  const double s = ri + rj - dist;
  if (!(s > 0)) return false;
  const double inv = 1.0 / dist;
  const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
  // velocity of i's contact point relative to j's: v_i - v_j - (r_i w_i + r_j w_j) x n
  const double cx = ri * wi[0] + rj * wj[0], cy = ri * wi[1] + rj * wj[1], cz = ri * wi[2] + rj * wj[2];
  const double vx = vi[0] - vj[0] - (cy * nz - cz * ny);
  const double vy = vi[1] - vj[1] - (cz * nx - cx * nz);
  const double vz = vi[2] - vj[2] - (cx * ny - cy * nx);
  const double R = ri * rj / (ri + rj);
  const double m = mi * mj / (mi + mj);
  double fn, ft[3], mr[3];
  hertz_mindlin_law<Rolling, Coulomb>(c, nx, ny, nz, s, vx, vy, vz, wi[0] - wj[0], wi[1] - wj[1], wi[2] - wj[2], R, m, dt, ht,
                             hr, fn, ft, mr);
  const double fx = ft[0], fy = ft[1], fz = ft[2], mx = mr[0], my = mr[1], mz = mr[2];
  o.f[0] = fn * nx + fx;
  o.f[1] = fn * ny + fy;
  o.f[2] = fn * nz + fz;
  const double qx = ny * fz - nz * fy, qy = nz * fx - nx * fz, qz = nx * fy - ny * fx;  // n x f_t
  o.ti[0] = mx - ri * qx;
  o.ti[1] = my - ri * qy;
  o.ti[2] = mz - ri * qz;
  o.tj[0] = -mx - rj * qx;
  o.tj[1] = -my - rj * qy;
  o.tj[2] = -mz - rj * qz;
  return true;
}

// ---- the same law on a batch of contacts, several at once (SIMD)
// The pair loop gathers touching candidates into a batch (structure of arrays), evaluates the
// whole batch with hertz_mindlin_batch() and scatters the results. The arithmetic is that of
// hertz_mindlin_pair() with branches turned into selects; lanes that turn out not touching
// (touch = 0) leave garbage in their outputs and history and must be discarded by the caller.
namespace simd {
#if defined(__AVX512F__)
constexpr int kWidth = 8;
typedef double vd __attribute__((vector_size(64)));
inline vd sqrt(vd x) { return reinterpret_cast<vd>(_mm512_sqrt_pd(reinterpret_cast<__m512d>(x))); }
#elif defined(__AVX__)
constexpr int kWidth = 4;
typedef double vd __attribute__((vector_size(32)));
inline vd sqrt(vd x) { return reinterpret_cast<vd>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x))); }
#elif defined(__SSE2__)
constexpr int kWidth = 2;
typedef double vd __attribute__((vector_size(16)));
inline vd sqrt(vd x) { return reinterpret_cast<vd>(_mm_sqrt_pd(reinterpret_cast<__m128d>(x))); }
#else
constexpr int kWidth = 1;
typedef double vd;
inline vd sqrt(vd x) { return std::sqrt(x); }
#endif
inline vd load(const double* p) {
  vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, const vd& v) { std::memcpy(p, &v, sizeof v); }
inline vd splat(double x) { return vd{} + x; }
template <class M>
inline vd select(const M& m, const vd& a, const vd& b) { return m ? a : b; }
}  // namespace simd

struct alignas(64) HertzMindlinBatch {
  static constexpr int kCapacity = 64;  // a multiple of every SIMD width
  // inputs: d = x_i - x_j, |d|^2, radii, masses, v_i - v_j, r_i w_i + r_j w_j, w_i - w_j;
  // tangential (ht) and rolling (hr) history, replaced by the updated history
  alignas(64) double dx[kCapacity], dy[kCapacity], dz[kCapacity], d2[kCapacity];
  alignas(64) double ri[kCapacity], rj[kCapacity], mi[kCapacity], mj[kCapacity];
  alignas(64) double dvx[kCapacity], dvy[kCapacity], dvz[kCapacity];
  alignas(64) double cwx[kCapacity], cwy[kCapacity], cwz[kCapacity];
  alignas(64) double dwx[kCapacity], dwy[kCapacity], dwz[kCapacity];
  alignas(64) double htx[kCapacity], hty[kCapacity], htz[kCapacity];
  alignas(64) double hrx[kCapacity], hry[kCapacity], hrz[kCapacity];
  // outputs: force on i, torques on i and j, 1 where touching (else 0)
  alignas(64) double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  alignas(64) double tix[kCapacity], tiy[kCapacity], tiz[kCapacity];
  alignas(64) double tjx[kCapacity], tjy[kCapacity], tjz[kCapacity];
  alignas(64) double touch[kCapacity];
  // Fills lanes [n, round up to the SIMD width) with a pair that does not touch.
  int pad(int n) {
    const int m = (n + simd::kWidth - 1) / simd::kWidth * simd::kWidth;
    for (int l = n; l < m; ++l) {
      dx[l] = 1; dy[l] = dz[l] = 0; d2[l] = 1; ri[l] = rj[l] = mi[l] = mj[l] = 1e-3;
      dvx[l] = dvy[l] = dvz[l] = cwx[l] = cwy[l] = cwz[l] = dwx[l] = dwy[l] = dwz[l] = 0;
      htx[l] = hty[l] = htz[l] = hrx[l] = hry[l] = hrz[l] = 0;
    }
    return m;
  }
};

namespace detail {
// to_tangent_plane3 on lanes: keep h in the plane normal to n with its magnitude
inline void to_tangent_plane_v(simd::vd& x, simd::vd& y, simd::vd& z, const simd::vd& nx, const simd::vd& ny,
                               const simd::vd& nz) {
  using namespace simd;
  const vd m2 = x * x + y * y + z * z;
  const vd dn = x * nx + y * ny + z * nz;
  const vd px = x - dn * nx, py = y - dn * ny, pz = z - dn * nz;
  const vd p2 = px * px + py * py + pz * pz;
  const vd zero = splat(0.0), one = splat(1.0);
  const vd sc = select(p2 > zero, sqrt(m2 / select(p2 > zero, p2, one)), one);
  const auto moved = m2 != zero;
  x = select(moved, px * sc, x);
  y = select(moved, py * sc, y);
  z = select(moved, pz * sc, z);
}

// cap_length on lanes: scales (x, y, z) down to length lim where it is longer; returns those lanes.
inline auto cap_length_v(simd::vd& x, simd::vd& y, simd::vd& z, const simd::vd& lim) {
  using namespace simd;
  const vd m2 = x * x + y * y + z * z;
  const auto capped = m2 > lim * lim;
  const vd sc = lim / sqrt(select(capped, m2, splat(1.0)));
  x = select(capped, x * sc, x);
  y = select(capped, y * sc, y);
  z = select(capped, z * sc, z);
  return capped;
}
}  // namespace detail

template <bool Rolling, bool Coulomb = false>
inline void hertz_mindlin_batch(const HertzMindlinCoeffs& c, HertzMindlinBatch& b, int n, double dt) {
  using namespace simd;
  const int m = b.pad(n);
  const vd zero = splat(0.0), one = splat(1.0), vdt = splat(dt);
  const vd kh = splat(c.kh), damp = splat(c.damp), ckt = splat(c.kt), cgt = splat(c.gt), mu = splat(c.mu);
  const vd mur = splat(c.mur), ckr = splat(c.kr);
  const bool rolling = Rolling && c.mur > 0;
  for (int l = 0; l < m; l += kWidth) {
    const vd dx = load(b.dx + l), dy = load(b.dy + l), dz = load(b.dz + l);
    const vd ri = load(b.ri + l), rj = load(b.rj + l);
    const vd dist = sqrt(load(b.d2 + l));
    const vd s0 = ri + rj - dist;
    const auto touch = s0 > zero;
    const vd s = select(touch, s0, zero);
    const vd inv = one / dist;
    const vd nx = dx * inv, ny = dy * inv, nz = dz * inv;
    const vd cx = load(b.cwx + l), cy = load(b.cwy + l), cz = load(b.cwz + l);
    const vd vx = load(b.dvx + l) - (cy * nz - cz * ny);
    const vd vy = load(b.dvy + l) - (cz * nx - cx * nz);
    const vd vz = load(b.dvz + l) - (cx * ny - cy * nx);
    const vd mi = load(b.mi + l), mj = load(b.mj + l);
    const vd R = ri * rj / (ri + rj);
    const vd meff = mi * mj / (mi + mj);
    const vd vn = vx * nx + vy * ny + vz * nz;
    const vd a = sqrt(R * s);
    const vd ksec = kh * a;
    const vd q = sqrt(meff * ksec);
    const vd fn0 = ksec * s - damp * q * vn;
    const vd fn = select(fn0 < zero, zero, fn0);
    // tangential
    vd hx = load(b.htx + l), hy = load(b.hty + l), hz = load(b.htz + l);
    detail::to_tangent_plane_v(hx, hy, hz, nx, ny, nz);
    const vd tx = vx - vn * nx, ty = vy - vn * ny, tz = vz - vn * nz;
    const vd kt = ckt * a;
    const vd flim = mu * fn;
    vd fx, fy, fz;
    if (Coulomb) {  // the elastic force is the history
      const vd kd = kt * vdt;
      fx = hx - kd * tx;
      fy = hy - kd * ty;
      fz = hz - kd * tz;
      detail::cap_length_v(fx, fy, fz, flim);
      store(b.htx + l, fx);
      store(b.hty + l, fy);
      store(b.htz + l, fz);
    } else {
      const vd gt = cgt * q;
      vd xx = hx + vdt * tx, xy = hy + vdt * ty, xz = hz + vdt * tz;
      fx = -kt * xx - gt * tx;
      fy = -kt * xy - gt * ty;
      fz = -kt * xz - gt * tz;
      const auto slide = detail::cap_length_v(fx, fy, fz, flim);
      const vd ikt = one / select(touch, kt, one);
      xx = select(slide, -(fx + gt * tx) * ikt, xx);
      xy = select(slide, -(fy + gt * ty) * ikt, xy);
      xz = select(slide, -(fz + gt * tz) * ikt, xz);
      store(b.htx + l, xx);
      store(b.hty + l, xy);
      store(b.htz + l, xz);
    }
    // rolling
    vd mx = zero, my = zero, mz = zero;
    if (rolling) {
      vd gx = load(b.hrx + l), gy = load(b.hry + l), gz = load(b.hrz + l);
      detail::to_tangent_plane_v(gx, gy, gz, nx, ny, nz);
      const vd wx = load(b.dwx + l), wy = load(b.dwy + l), wz = load(b.dwz + l);
      const vd wn = wx * nx + wy * ny + wz * nz;
      const vd kd = ckr * ksec * R * R * vdt;
      mx = gx - kd * (wx - wn * nx);
      my = gy - kd * (wy - wn * ny);
      mz = gz - kd * (wz - wn * nz);
      detail::cap_length_v(mx, my, mz, mur * R * fn);
      store(b.hrx + l, mx);
      store(b.hry + l, my);
      store(b.hrz + l, mz);
    }
    store(b.fx + l, fn * nx + fx);
    store(b.fy + l, fn * ny + fy);
    store(b.fz + l, fn * nz + fz);
    const vd qx = ny * fz - nz * fy, qy = nz * fx - nx * fz, qz = nx * fy - ny * fx;
    store(b.tix + l, mx - ri * qx);
    store(b.tiy + l, my - ri * qy);
    store(b.tiz + l, mz - ri * qz);
    store(b.tjx + l, -mx - rj * qx);
    store(b.tjy + l, -my - rj * qy);
    store(b.tjz + l, -mz - rj * qz);
    store(b.touch + l, select(touch, one, zero));
  }
}

}  // namespace regolith
