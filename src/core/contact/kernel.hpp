#pragma once
// The contact kernel: kinematics in, force and torques out, history updated in place. One inline
// function, slots evaluated in a fixed order; the switch values are loop-invariant, so the
// branches cost next to nothing in the pair loop.
#include <algorithm>
#include <cmath>

#include "contact/contact_model.hpp"
#include "world/types.hpp"

namespace regolith {

// What a contact knows before the force law runs (computed once per contact by the caller).
struct ContactGeometry {
  Vec3 n;          // unit normal, from the other body towards particle i
  double overlap;  // > 0 when touching, < 0 a gap
  Vec3 vrel;       // velocity of i's contact point relative to the other body's contact point
  Vec3 wrel;       // angular velocity of i minus that of the other body
  double r_eff;    // R*
  double m_eff;    // m*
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
    } else if (cm.adhesion == AdhesionModel::DistanceFraction) {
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
      case TangentialModel::MindlinDeresiewicz: {  // history = tangential displacement s_T
        Vec3 st = Vec3(h[0], h[1], h[2]) + dt * vt;
        const double smax = pc.md_smax_factor * s;
        double m = st.norm();
        if (smax > 0 && m > 0) {
          if (m > smax) { st *= smax / m; m = smax; }
          const double rem = 1 - m / smax;
          const Vec3 fel = -flim * (1 - rem * std::sqrt(rem)) / m * st;
          const Vec3 fdamp = pc.tangential_damping *
                             std::sqrt(6 * flim * g.m_eff / smax) * std::sqrt(std::sqrt(rem)) * vt;
          ft = fel + fdamp;
          const double fm = ft.norm();
          if (fm > flim) ft *= flim / fm;
          kt = 1.5 * flim / smax;  // initial slope of eq. 15
        } else if (smax > 0) {
          kt = 1.5 * flim / smax;
        }
        h[0] = st.x(); h[1] = st.y(); h[2] = st.z();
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

}  // namespace regolith
