#include "world/clumps.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <limits>
#include <unordered_map>
#include <utility>

#include "world/world.hpp"

namespace regolith {

// ------------------------------------------------------------------------------- mass properties
namespace {

struct Moments {  // int 1, int x, int x x^T over a region, per unit density
  double m0 = 0;
  Vec3 m1 = Vec3::Zero();
  Mat3 m2 = Mat3::Zero();
  Moments& operator+=(const Moments& o) {
    m0 += o.m0;
    m1 += o.m1;
    m2 += o.m2;
    return *this;
  }
  Moments& operator-=(const Moments& o) {
    m0 -= o.m0;
    m1 -= o.m1;
    m2 -= o.m2;
    return *this;
  }
};

Moments sphere_moments(const Vec3& c, double r) {
  Moments m;
  m.m0 = 4.0 / 3.0 * kPi * r * r * r;
  m.m1 = m.m0 * c;
  m.m2 = m.m0 * (0.2 * r * r * Mat3::Identity() + c * c.transpose());
  return m;
}

// The cap {z >= d} of the sphere (c, R), z measured along the unit axis e from c.
Moments cap_moments(const Vec3& c, double R, const Vec3& e, double d) {
  auto F0 = [R](double z) { return R * R * z - z * z * z / 3; };
  auto F1 = [R](double z) { return R * R * z * z / 2 - z * z * z * z / 4; };
  auto F2 = [R](double z) { return R * R * z * z * z / 3 - std::pow(z, 5) / 5; };
  auto G = [R](double z) { return std::pow(R, 4) * z - 2 * R * R * z * z * z / 3 + std::pow(z, 5) / 5; };
  const double A0 = kPi * (F0(R) - F0(d)), A1 = kPi * (F1(R) - F1(d)), A2 = kPi * (F2(R) - F2(d));
  const double B = 0.5 * kPi * (G(R) - G(d));  // int rho^2 dV
  Moments m;
  m.m0 = A0;
  m.m1 = A0 * c + A1 * e;
  m.m2 = A0 * c * c.transpose() + A1 * (c * e.transpose() + e * c.transpose()) + A2 * e * e.transpose() +
         0.5 * B * (Mat3::Identity() - e * e.transpose());
  return m;
}

// The lens where two spheres overlap: a cap of each, cut by their radical plane. Exact.
Moments lens_moments(const Vec3& ci, double ri, const Vec3& cj, double rj) {
  const double D = (cj - ci).norm();
  if (D <= std::fabs(ri - rj)) return ri < rj ? sphere_moments(ci, ri) : sphere_moments(cj, rj);
  const Vec3 u = (cj - ci) / D;
  const double t = (D * D + ri * ri - rj * rj) / (2 * D);  // plane, from ci along u
  Moments m = cap_moments(ci, ri, u, t);
  m += cap_moments(cj, rj, -u, D - t);
  return m;
}

struct Chord {
  double lo, hi;
  std::size_t s;
};
void add_interval(double lo, double hi, double sign, double& q0, double& q1, double& q2) {
  q0 += sign * (hi - lo);
  q1 += sign * 0.5 * (hi * hi - lo * lo);
  q2 += sign * (hi * hi * hi - lo * lo * lo) / 3;
}

// The rest of inclusion-exclusion after the pairs: int (chi_union - sum chi_i + sum_{i<j}
// chi_i chi_j) (1, x, x x^T). It vanishes wherever fewer than three spheres overlap, so it is
// integrated on lines along z through an N x N grid over the xy-extent of the triple overlaps,
// each line exactly (chords merged).
Moments triple_remainder(const std::vector<Vec3>& c, const std::vector<double>& r,
                         const std::vector<std::size_t>& s, const std::vector<char>& pair,
                         double x0, double x1, double y0, double y1, int resolution) {
  const std::size_t n = c.size();
  const double h = std::max(x1 - x0, y1 - y0) / resolution;
  const int nx = std::max(1, int(std::ceil((x1 - x0) / h - 1e-9))), ny = std::max(1, int(std::ceil((y1 - y0) / h - 1e-9)));
  const double hx = (x1 - x0) / nx, hy = (y1 - y0) / ny;
  std::vector<Chord> ch;
  double S0 = 0, Sx = 0, Sy = 0, Sz = 0, Sxx = 0, Syy = 0, Sxy = 0, Sxz = 0, Syz = 0, Szz = 0;
  for (int j = 0; j < ny; ++j) {
    const double y = y0 + (j + 0.5) * hy;
    for (int i = 0; i < nx; ++i) {
      const double x = x0 + (i + 0.5) * hx;
      ch.clear();
      for (std::size_t k : s) {
        const double dx = x - c[k].x(), dy = y - c[k].y(), q = r[k] * r[k] - dx * dx - dy * dy;
        if (q <= 0) continue;
        const double hz = std::sqrt(q);
        ch.push_back({c[k].z() - hz, c[k].z() + hz, k});
      }
      if (ch.size() < 3) continue;
      double q0 = 0, q1 = 0, q2 = 0;
      for (std::size_t a = 0; a < ch.size(); ++a) {
        add_interval(ch[a].lo, ch[a].hi, -1, q0, q1, q2);
        for (std::size_t b = a + 1; b < ch.size(); ++b) {
          if (!pair[ch[a].s * n + ch[b].s]) continue;
          const double lo = std::max(ch[a].lo, ch[b].lo), hi = std::min(ch[a].hi, ch[b].hi);
          if (hi > lo) add_interval(lo, hi, +1, q0, q1, q2);
        }
      }
      std::sort(ch.begin(), ch.end(), [](const Chord& p, const Chord& q) { return p.lo < q.lo; });
      double lo = ch[0].lo, hi = ch[0].hi;
      for (std::size_t k = 1; k < ch.size(); ++k) {
        if (ch[k].lo > hi) {
          add_interval(lo, hi, +1, q0, q1, q2);
          lo = ch[k].lo;
          hi = ch[k].hi;
        } else {
          hi = std::max(hi, ch[k].hi);
        }
      }
      add_interval(lo, hi, +1, q0, q1, q2);
      if (q0 == 0 && q1 == 0 && q2 == 0) continue;
      S0 += q0;
      Sx += x * q0;
      Sy += y * q0;
      Sz += q1;
      Sxx += x * x * q0;
      Syy += y * y * q0;
      Sxy += x * y * q0;
      Sxz += x * q1;
      Syz += y * q1;
      Szz += q2;
    }
  }
  const double w = hx * hy;
  Moments m;
  m.m0 = w * S0;
  m.m1 = w * Vec3(Sx, Sy, Sz);
  m.m2 << Sxx, Sxy, Sxz, Sxy, Syy, Syz, Sxz, Syz, Szz;
  m.m2 *= w;
  return m;
}

UnionMassProperties finish(const Moments& m, const Vec3& shift) {
  UnionMassProperties u;
  u.volume = m.m0;
  const Vec3 g = m.m1 / m.m0;
  const Mat3 S = m.m2 - m.m0 * g * g.transpose();
  u.inertia = S.trace() * Mat3::Identity() - S;
  u.centroid = g + shift;
  return u;
}

}  // namespace

UnionMassProperties union_mass_properties(const std::vector<Vec3>& c_in, const std::vector<double>& r,
                                          int resolution) {
  if (c_in.empty() || c_in.size() != r.size())
    throw std::invalid_argument("clump.spheres: need one radius per centre and at least one sphere");
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!(r[i] > 0 && std::isfinite(r[i])) || !c_in[i].allFinite())
      throw std::invalid_argument("clump.spheres: centres must be finite and radii positive");
  if (resolution < 8) throw std::invalid_argument("clump.resolution: must be >= 8");
  // Work about the centre of the bounding box, so the moments do not lose digits to the offset.
  Vec3 lo = c_in[0], hi = c_in[0];
  for (const auto& p : c_in) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 shift = 0.5 * (lo + hi);
  const std::size_t n = c_in.size();
  std::vector<Vec3> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = c_in[i] - shift;
  // Inclusion-exclusion, exact to the pairs: spheres minus the lenses of overlapping pairs.
  Moments m;
  std::vector<char> pair(n * n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    m += sphere_moments(c[i], r[i]);
    for (std::size_t j = i + 1; j < n; ++j)
      if ((c[i] - c[j]).norm() < r[i] + r[j]) {
        pair[i * n + j] = pair[j * n + i] = 1;
        m -= lens_moments(c[i], r[i], c[j], r[j]);
      }
  }
  // Triples of mutually overlapping spheres: the only place the rest is non-zero.
  std::vector<char> in_triple(n, 0);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!pair[i * n + j]) continue;
      for (std::size_t k = j + 1; k < n; ++k) {
        if (!pair[i * n + k] || !pair[j * n + k]) continue;
        in_triple[i] = in_triple[j] = in_triple[k] = 1;
        // The triple region lies in the overlap of the three xy-extents.
        double a0 = -1e300, a1 = 1e300, b0 = -1e300, b1 = 1e300;
        for (std::size_t q : {i, j, k}) {
          a0 = std::max(a0, c[q].x() - r[q]);
          a1 = std::min(a1, c[q].x() + r[q]);
          b0 = std::max(b0, c[q].y() - r[q]);
          b1 = std::min(b1, c[q].y() + r[q]);
        }
        x0 = std::min(x0, a0);
        x1 = std::max(x1, a1);
        y0 = std::min(y0, b0);
        y1 = std::max(y1, b1);
      }
    }
  std::vector<std::size_t> s;
  for (std::size_t i = 0; i < n; ++i)
    if (in_triple[i]) s.push_back(i);
  if (s.empty() || !(x1 > x0 && y1 > y0)) return finish(m, shift);  // exact
  auto with = [&](int res) {
    Moments t = m;
    t += triple_remainder(c, r, s, pair, x0, x1, y0, y1, res);
    return finish(t, shift);
  };
  UnionMassProperties u = with(resolution), coarse = with(std::max(4, resolution / 2));
  u.exact = false;
  // The line rule converges at about first order in the cell size near the rims, so the change
  // on halving the grid bounds the remaining error.
  u.error_estimate = std::max(std::fabs(coarse.volume / u.volume - 1),
                              (coarse.inertia - u.inertia).norm() / u.inertia.norm());
  return u;
}

// ------------------------------------------------------------------------------- templates
ClumpTemplate ClumpTemplate::from_spheres(const std::string& name, const std::vector<Vec3>& centres,
                                          const std::vector<double>& radii, int resolution) {
  const UnionMassProperties u = union_mass_properties(centres, radii, resolution);
  Eigen::SelfAdjointEigenSolver<Mat3> es(u.inertia);
  Mat3 V = es.eigenvectors();
  // A canonical basis: the largest component of each axis positive, right-handed.
  for (int k = 0; k < 3; ++k) {
    Eigen::Index m;
    V.col(k).cwiseAbs().maxCoeff(&m);
    if (V(m, k) < 0) V.col(k) = -V.col(k);
  }
  if (V.determinant() < 0) V.col(2) = -V.col(2);
  ClumpTemplate t;
  t.name = name;
  t.volume = u.volume;
  t.moments = es.eigenvalues();
  t.file_centroid = u.centroid;
  t.file_rotation = Quat(V).normalized();
  t.exact = u.exact;
  t.error_estimate = u.error_estimate;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    t.offsets.push_back(V.transpose() * (centres[i] - u.centroid));
    t.radii.push_back(radii[i]);
    t.bounding_radius = std::max(t.bounding_radius, t.offsets.back().norm() + radii[i]);
  }
  return t;
}

ClumpTemplate ClumpTemplate::from_yaml(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsMap()) throw std::invalid_argument(where + ": must be a map with 'spheres'");
  double unit = 1.0;
  if (n["units"]) {
    const std::string u = n["units"].as<std::string>();
    if (u == "m") unit = 1.0;
    else if (u == "mm") unit = 1e-3;
    else if (u == "um") unit = 1e-6;
    else throw std::invalid_argument(where + ".units: '" + u + "' is not one of m, mm, um");
  }
  const YAML::Node s = n["spheres"];
  if (!s || !s.IsSequence() || s.size() == 0)
    throw std::invalid_argument(where + ".spheres: must be a non-empty list of [x, y, z, radius]");
  std::vector<Vec3> c;
  std::vector<double> r;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::string at = where + ".spheres[" + std::to_string(i) + "]";
    if (!s[i].IsSequence() || s[i].size() != 4) throw std::invalid_argument(at + ": must be [x, y, z, radius]");
    try {
      c.emplace_back(s[i][0].as<double>() * unit, s[i][1].as<double>() * unit, s[i][2].as<double>() * unit);
      r.push_back(s[i][3].as<double>() * unit);
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(at + ": must hold four numbers");
    }
    if (!(r.back() > 0 && std::isfinite(r.back())) || !c.back().allFinite())
      throw std::invalid_argument(at + ": needs a finite centre and a positive radius");
  }
  int res = 256;
  if (n["resolution"]) res = n["resolution"].as<int>();
  if (res < 8) throw std::invalid_argument(where + ".resolution: must be >= 8");
  return from_spheres(n["name"] ? n["name"].as<std::string>() : "clump", c, r, res);
}

namespace {
// A clump or mix file's YAML; std::invalid_argument naming the file when it does not parse.
YAML::Node load_clump_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("clump file " + path + ": " + e.what());
  }
}
}  // namespace

ClumpTemplate ClumpTemplate::load(const std::string& path) { return from_yaml(load_clump_file(path), path); }

ClumpMix ClumpMix::load(const std::string& path) {
  const YAML::Node n = load_clump_file(path);
  ClumpMix mix;
  if (!n.IsMap() || !n["classes"]) {  // a single template
    mix.templates.push_back(ClumpTemplate::from_yaml(n, path));
    mix.fractions.push_back(1.0);
    return mix;
  }
  const YAML::Node classes = n["classes"];
  if (!classes.IsSequence() || classes.size() == 0)
    throw std::invalid_argument(path + ": classes: must be a list of {template, fraction}");
  for (const auto& key : n)
    if (key.first.as<std::string>() != "classes" && key.first.as<std::string>() != "name")
      throw std::invalid_argument(path + ": unknown key '" + key.first.as<std::string>() + "' (classes, name)");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  double sum = 0;
  for (std::size_t k = 0; k < classes.size(); ++k) {
    const YAML::Node c = classes[k];
    const std::string where = path + ": classes[" + std::to_string(k) + "]";
    if (!c.IsMap() || !c["template"] || !c["fraction"])
      throw std::invalid_argument(where + ": needs template and fraction");
    for (const auto& key : c)
      if (key.first.as<std::string>() != "template" && key.first.as<std::string>() != "fraction")
        throw std::invalid_argument(where + ": unknown key '" + key.first.as<std::string>() + "' (template, fraction)");
    double f = 0;
    try {
      f = c["fraction"].as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(where + ".fraction: must be a number");
    }
    if (!(f > 0 && f <= 1)) throw std::invalid_argument(where + ".fraction: must lie in (0, 1]");
    std::filesystem::path t = c["template"].as<std::string>();
    if (t.is_relative()) t = dir / t;
    if (!std::filesystem::exists(t)) throw std::invalid_argument(where + ".template: " + t.string() + " not found");
    mix.templates.push_back(ClumpTemplate::load(t.string()));
    mix.fractions.push_back(f);
    sum += f;
  }
  if (std::abs(sum - 1) > 1e-6)
    throw std::invalid_argument(path + ": classes: the fractions sum to " + std::to_string(sum) + ", not 1");
  return mix;
}

std::size_t ClumpMix::pick(double u) const {
  double c = 0;
  for (std::size_t k = 0; k + 1 < fractions.size(); ++k) {
    c += fractions[k];
    if (u < c) return k;
  }
  return fractions.size() - 1;
}

double ClumpMix::scale_to_equivalent_diameter(double d) {
  double bound = 0;
  for (ClumpTemplate& t : templates) {
    t = t.scaled(d / t.equivalent_diameter());
    for (std::size_t k = 0; k < t.offsets.size(); ++k) bound = std::max(bound, t.offsets[k].norm() + t.radii[k]);
    bound = std::max(bound, t.bounding_radius);
  }
  return bound;
}

std::string ClumpTemplate::to_yaml() const {
  std::ostringstream o;
  char buf[256];
  o << "# Multi-sphere clump template (regolith). Spheres [x, y, z, radius] in metres, in the body\n"
    << "# frame (origin at the centre of mass, axes along the principal axes of inertia).\n"
    << "# Derived on load, listed for reference:\n";
  std::snprintf(buf, sizeof buf, "#   volume %.9g m^3 (union), equivalent diameter %.9g m\n", volume,
                equivalent_diameter());
  o << buf;
  std::snprintf(buf, sizeof buf, "#   principal moments per unit density %.9g %.9g %.9g m^5 (%s)\n", moments.x(),
                moments.y(), moments.z(), exact ? "exact" : "integrated");
  o << buf << "name: " << name << "\nunits: m\nspheres:\n";
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    std::snprintf(buf, sizeof buf, "  - [%.17g, %.17g, %.17g, %.17g]\n", offsets[i].x(), offsets[i].y(),
                  offsets[i].z(), radii[i]);
    o << buf;
  }
  return o.str();
}

void ClumpTemplate::save(const std::string& path) const {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("clump: cannot write " + path);
  f << to_yaml();
}

ClumpTemplate ClumpTemplate::scaled(double s) const {
  if (!(s > 0 && std::isfinite(s))) throw std::invalid_argument("clump.scale: must be a positive number");
  ClumpTemplate t = *this;
  for (auto& x : t.offsets) x *= s;
  for (auto& r : t.radii) r *= s;
  t.volume *= s * s * s;
  t.moments *= std::pow(s, 5);
  t.file_centroid *= s;
  t.bounding_radius *= s;
  return t;
}

double ClumpTemplate::equivalent_diameter() const { return std::cbrt(6 * volume / kPi); }

// ------------------------------------------------------------------------------- rotation
namespace {
// sin x / x and cos x from y = x^2, as Taylor polynomials cut where the first omitted term is
// below 1e-20 of the result (far below rounding): a step turns a body by a small angle, and the
// short polynomial that is exact to rounding at the angles of a DEM step (|x| <= 1e-2) is what a
// step should pay for (the library's sin and cos, or the long polynomial, cost several times
// more). Up to |x| = 1/4 the long polynomial, past it the library's functions. Taking sin x / x
// (not sin x) lets the rotation about L avoid |L| (a root and a division): its half angle
// x = |pi| k enters only as x^2 and (sin x / x) k pi.
constexpr double kShortPolynomialLimit = 1e-4;  // y = x^2 up to which the short polynomial is exact

// |x| <= 1e-2 (y <= kShortPolynomialLimit): omitted y^4 / 362880 and y^4 / 40320 (<= 2.5e-21)
[[gnu::always_inline]] inline void short_sinc_cos(double y, double& sx, double& c) {
  sx = 1 + y * (-1.0 / 6 + y * (1.0 / 120 + y * (-1.0 / 5040)));
  c = 1 + y * (-0.5 + y * (1.0 / 24 + y * (-1.0 / 720)));
}

// beyond kShortPolynomialLimit
inline void long_sinc_cos(double y, double& sx, double& c) {
  if (y <= 0.0625) {  // |x| <= 1/4: omitted terms below 1e-24
    sx = 1 + y * (-1.0 / 6 + y * (1.0 / 120 + y * (-1.0 / 5040 + y * (1.0 / 362880 + y * (-1.0 / 39916800 +
         y * (1.0 / 6227020800 + y * (-1.0 / 1307674368000)))))));
    c = 1 + y * (-0.5 + y * (1.0 / 24 + y * (-1.0 / 720 + y * (1.0 / 40320 + y * (-1.0 / 3628800 +
        y * (1.0 / 479001600 + y * (-1.0 / 87178291200 + y * (1.0 / 20922789888000))))))));
  } else {
    const double x = std::sqrt(y);
    sx = std::sin(x) / x;
    c = std::cos(x);
  }
}
}  // namespace

void free_rotation(Quat& q, Vec3& pi, const Vec3& I, double dt) { free_rotation(q, pi, RotorCoeffs(I), dt); }

// The rotor pieces lane by lane over a run of kLanes bodies (RotorLanes, clumps.hpp), every lane
// the same operations in the same order, so that the compiler can run the lanes in SIMD
// registers and a body's result does not depend on the run it was in or its lane: the same bits
// whichever loop (fused or plain) integrates it. The polynomial is chosen per lane: the short one
// in the vector loop, the long one (or the library's functions) recomputed for the rare lanes
// beyond it. A lane with no turn (h = 0: sin h = 0, cos h = 1 exactly) is left unchanged.
namespace {
// sin x / x and cos x of every lane from y = x^2: the short polynomial for all lanes (in SIMD),
// then the long one for the lanes beyond it.
[[gnu::always_inline]] inline void lanes_sinc_cos(const double* y, double* sx, double* ch) {
  constexpr int n = RotorLanes::kLanes;
  bool beyond = false;
#pragma omp simd reduction(|| : beyond)
  for (int l = 0; l < n; ++l) {
    short_sinc_cos(y[l], sx[l], ch[l]);
    beyond = beyond || !(y[l] <= kShortPolynomialLimit);
  }
  if (beyond)
    for (int l = 0; l < n; ++l)
      if (!(y[l] <= kShortPolynomialLimit)) long_sinc_cos(y[l], sx[l], ch[l]);
}

// One exact turn about body axis k = 2 (z) or 0 (x) of each lane: q = q (cos h + sin h e_k),
// written out for the one non-zero axis, and the other two axes' components of pi turned by -2h.
template <int k>
[[gnu::always_inline]] inline void turn_lanes(RotorLanes& r, const double* h) {
  constexpr int n = RotorLanes::kLanes;
  double h2[n], sx[n], ch[n];
#pragma omp simd
  for (int l = 0; l < n; ++l) h2[l] = h[l] * h[l];
  lanes_sinc_cos(h2, sx, ch);
  double* const pa = k == 2 ? r.p0 : r.p1;
  double* const pb = k == 2 ? r.p1 : r.p2;
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const double sh = sx[l] * h[l], c0 = ch[l];
    const double w = r.w[l], x = r.x[l], y = r.y[l], z = r.z[l];
    if constexpr (k == 2) {
      r.w[l] = w * c0 - z * sh, r.x[l] = x * c0 + y * sh, r.y[l] = y * c0 - x * sh, r.z[l] = z * c0 + w * sh;
    } else {
      r.w[l] = w * c0 - x * sh, r.x[l] = x * c0 + w * sh, r.y[l] = y * c0 + z * sh, r.z[l] = z * c0 - y * sh;
    }
    const double c = c0 * c0 - sh * sh, s2 = 2 * sh * c0, a = pa[l], b = pb[l];
    pa[l] = c * a + s2 * b;
    pb[l] = -s2 * a + c * b;
  }
}
}  // namespace

void RotorLanes::rotate(double dt) {
  // H = |pi|^2 / (2 I1) + sum_{k=0,2} pi_k^2 (1/I_k - 1/I1) / 2. The first term is a Casimir: its
  // flow (a rotation about L at |L| / I1) commutes with the others and is applied whole; the two
  // remaining axis terms are split symmetrically. A symmetric top has one of them exactly zero,
  // so its free motion is integrated exactly; so is a spherical one. Each axis term is an exact
  // rotation about its body axis: the body turns by th = pi_k (1/I_k - 1/I1) tau, body-frame
  // vectors (pi) by -th; h below is th / 2.
  constexpr int n = kLanes;
  double h[n];
#pragma omp simd
  for (int l = 0; l < n; ++l) h[l] = 0.25 * dt * axis2[l] * p2[l];
  turn_lanes<2>(*this, h);
#pragma omp simd
  for (int l = 0; l < n; ++l) h[l] = 0.5 * dt * axis0[l] * p0[l];
  turn_lanes<0>(*this, h);
#pragma omp simd
  for (int l = 0; l < n; ++l) h[l] = 0.25 * dt * axis2[l] * p2[l];
  turn_lanes<2>(*this, h);
  // About pi by the angle |pi| dt / I1 (leaves pi unchanged): q = q (cos a + sin a pi / |pi|) with
  // a = |pi| k, k = dt / (2 I1), and sin a / |pi| = (sin a / a) k; then back to unit length. Each
  // piece is a unit quaternion to rounding, so |q|^2 = 1 + e with e of a few ulps, and one Newton
  // step for 1 / sqrt (1 - e / 2: error 3 e^2 / 8, below 1e-30) is the exact normalisation to
  // rounding at the cost of three multiplications.
  double a2[n], sx[n], ch[n], kk[n];  // (a2: the half angle squared; y is q's component)
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    kk[l] = 0.5 * inv_I1[l] * dt;
    a2[l] = kk[l] * kk[l] * (p0[l] * p0[l] + p1[l] * p1[l] + p2[l] * p2[l]);
  }
  lanes_sinc_cos(a2, sx, ch);
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const double f = sx[l] * kk[l], ux = f * p0[l], uy = f * p1[l], uz = f * p2[l], c = ch[l];
    const double W = w[l], X = x[l], Y = y[l], Z = z[l];
    const double w1 = W * c - X * ux - Y * uy - Z * uz, x1 = W * ux + X * c + Y * uz - Z * uy,
                 y1 = W * uy - X * uz + Y * c + Z * ux, z1 = W * uz + X * uy - Y * ux + Z * c;
    const double e = (w1 * w1 + x1 * x1 + y1 * y1 + z1 * z1) - 1;
    const double r = std::abs(e) <= 1e-8 ? 1 - 0.5 * e : 1 / std::sqrt(1 + e);
    w[l] = w1 * r, x[l] = x1 * r, y[l] = y1 * r, z[l] = z1 * r;
  }
}

void RotorLanes::set(int l, const Quat& q, const Vec3& pi, const RotorCoeffs& c) {
  w[l] = q.w(), x[l] = q.x(), y[l] = q.y(), z[l] = q.z();
  p0[l] = pi.x(), p1[l] = pi.y(), p2[l] = pi.z();
  axis0[l] = c.axis0, axis2[l] = c.axis2, inv_I1[l] = c.inv_I[1];
}

void RotorLanes::clear() {
  for (int l = 0; l < kLanes; ++l) set(l, Quat::Identity(), Vec3::Zero(), RotorCoeffs());
}

void free_rotation(Quat& q, Vec3& pi, const RotorCoeffs& rc, double dt) {
  RotorLanes r;
  r.clear();
  r.set(0, q, pi, rc);
  r.rotate(dt);
  q = r.quat(0);
  pi = Vec3(r.p0[0], r.p1[0], r.p2[0]);
}

// ------------------------------------------------------------------------------- clump set
ClumpSet::Body ClumpSet::body_of_template(int ti, const ClumpTemplate& T, double rho, std::size_t first) {
  return Body{ti, rho * T.volume, rho * T.moments, first, T.offsets.size(), RotorCoeffs(rho * T.moments)};
}

ClumpSet& ClumpSet::of(World& w) {
  if (auto* c = dynamic_cast<ClumpSet*>(w.body_dynamics())) return *c;
  if (w.body_dynamics()) throw std::logic_error("clumps: the world already has other body dynamics");
  auto c = std::make_unique<ClumpSet>();
  ClumpSet& ref = *c;
  w.set_body_dynamics(std::move(c));
  return ref;
}

int ClumpSet::add_template(const ClumpTemplate& t) {
  if (t.offsets.empty() || t.offsets.size() != t.radii.size() || !(t.volume > 0) || !(t.moments.minCoeff() > 0))
    throw std::invalid_argument("clump." + t.name + ": template without spheres or mass properties");
  templates_.push_back(t);
  double reach = 0;
  for (const Vec3& o : t.offsets) reach = std::max(reach, o.norm());
  reach_.push_back(reach);
  return int(templates_.size()) - 1;
}

int ClumpSet::add(World& w, int ti, int material, const Vec3& x, const Quat& q_in, const Vec3& v,
                  const Vec3& omega) {
  if (ti < 0 || ti >= templates()) throw std::invalid_argument("clump.template: no template " + std::to_string(ti));
  if (material < 0 || material >= w.materials().size())
    throw std::invalid_argument("clump.material: no material with index " + std::to_string(material));
  if (!x.allFinite() || !v.allFinite() || !omega.allFinite() || !q_in.coeffs().allFinite() ||
      !(q_in.norm() > 0))
    throw std::invalid_argument("clump: position, orientation and velocities must be finite");
  const ClumpTemplate& T = templates_[std::size_t(ti)];
  const double rho = w.materials().material(material).density;
  const Quat q = q_in.normalized();
  const Mat3 R = q.toRotationMatrix();
  Body b = body_of_template(ti, T, rho, index_.size());
  State s{x, v, q, R * b.I.asDiagonal() * R.transpose() * omega, Vec3::Zero(), Vec3::Zero()};
  const int bi = int(body_.size());
  const double rep = b.I.mean();  // representative member inertia (see the header)
  Particles& p = w.particles();
  for (std::size_t k = 0; k < T.offsets.size(); ++k) {
    const Vec3 r = R * T.offsets[k];
    const std::size_t i = std::size_t(w.add_sphere(x + r, T.radii[k], material, v + omega.cross(r)));
    p.body[i] = bi;
    p.mass[i] = b.mass;
    p.inertia[i] = rep;
    p.w[i] = omega;
    index_.push_back(i);
    id_.push_back(p.id[i]);
  }
  body_.push_back(b);
  state_.push_back(s);
  fresh_.push_back(1);
  travel_.push_back(Travel{});
  slot_.push_back(std::uint32_t(bi));  // (a new body's slot is last: the next sort places it)
  body_of_.push_back(std::uint32_t(bi));
  gravity_ = w.settings().gravity;
  return bi;
}

void ClumpSet::remap(const Particles& p) {
  bool ok = true;
  for (std::size_t k = 0; k < index_.size() && ok; ++k) ok = index_[k] < p.size() && p.id[index_[k]] == id_[k];
  if (ok) return;
  // The World removed or reordered particles: find the members again by their ids.
  std::unordered_map<std::uint64_t, std::size_t> where;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] >= 0) where[p.id[i]] = i;
  for (std::size_t k = 0; k < index_.size(); ++k) {
    auto it = where.find(id_[k]);
    if (it == where.end()) throw std::logic_error("clumps: a member sphere was removed from the world");
    index_[k] = it->second;
  }
}

void ClumpSet::gather_body(const Particles& p, std::size_t bi, const Vec3& g, std::size_t row) {  // bi: a slot
  const Body& b = body_[bi];
  State& s = state_[bi];
  Vec3 F = b.mass * g, T = Vec3::Zero();
  for (std::size_t k = b.first; k < b.first + b.count; ++k) {
    const std::size_t i = row == kIndexed ? index_[k] : row + (k - b.first);
    F += p.f[i];
    T += (p.x[i] - s.x).cross(p.f[i]) + p.t[i];
  }
  s.force = F;
  s.torque = T;
}

namespace {
// A body's rotation matrix R (of q, row-major) and angular velocity w = R (I^-1 (R^T L)), written
// out in scalars: Eigen's small fixed-size products spilled partial vectors to the stack and read
// them back whole, a store-forwarding stall in the bodies' most frequent call (place).
struct BodyFrame {
  double r[9], w[3];
  [[gnu::always_inline]] BodyFrame(const Quat& q, const Vec3& L, const Vec3& inv_I) {
    const double qw = q.w(), qx = q.x(), qy = q.y(), qz = q.z();
    const double tx = 2 * qx, ty = 2 * qy, tz = 2 * qz;
    const double twx = tx * qw, twy = ty * qw, twz = tz * qw, txx = tx * qx, txy = ty * qx, txz = tz * qx,
                 tyy = ty * qy, tyz = tz * qy, tzz = tz * qz;
    r[0] = 1 - (tyy + tzz), r[1] = txy - twz, r[2] = txz + twy;
    r[3] = txy + twz, r[4] = 1 - (txx + tzz), r[5] = tyz - twx;
    r[6] = txz - twy, r[7] = tyz + twx, r[8] = 1 - (txx + tyy);
    const double L0 = L.x(), L1 = L.y(), L2 = L.z();
    const double c0 = (r[0] * L0 + r[3] * L1 + r[6] * L2) * inv_I[0];
    const double c1 = (r[1] * L0 + r[4] * L1 + r[7] * L2) * inv_I[1];
    const double c2 = (r[2] * L0 + r[5] * L1 + r[8] * L2) * inv_I[2];
    w[0] = r[0] * c0 + r[1] * c1 + r[2] * c2;
    w[1] = r[3] * c0 + r[4] * c1 + r[5] * c2;
    w[2] = r[6] * c0 + r[7] * c1 + r[8] * c2;
  }
};
}  // namespace

void ClumpSet::place(Particles& p, std::size_t bi, bool positions, std::size_t row) const {
  const Body& b = body_[bi];
  const State& s = state_[bi];
  const BodyFrame f(s.q, s.L, b.rotor.inv_I);
  const double* const r = f.r;
  const double w0 = f.w[0], w1 = f.w[1], w2 = f.w[2];
  const double x0 = s.x.x(), x1 = s.x.y(), x2 = s.x.z(), v0 = s.v.x(), v1 = s.v.y(), v2 = s.v.z();
  // (the template's offsets: a few templates stay in cache)
  const Vec3* const offsets = templates_[std::size_t(b.tmpl)].offsets.data();
  for (std::size_t k = 0; k < b.count; ++k) {
    const std::size_t i = row == kIndexed ? index_[b.first + k] : row + k;
    const double o0 = offsets[k].x(), o1 = offsets[k].y(), o2 = offsets[k].z();
    const double a0 = r[0] * o0 + r[1] * o1 + r[2] * o2, a1 = r[3] * o0 + r[4] * o1 + r[5] * o2,
                 a2 = r[6] * o0 + r[7] * o1 + r[8] * o2;
    if (positions) p.x[i] = Vec3(x0 + a0, x1 + a1, x2 + a2);
    p.v[i] = Vec3(v0 + (w1 * a2 - w2 * a1), v1 + (w2 * a0 - w0 * a2), v2 + (w0 * a1 - w1 * a0));
    p.w[i] = Vec3(w0, w1, w2);
  }
}

void ClumpSet::first_kick_drift(const Particles& p, std::size_t bi, std::size_t row, double dt) {
  if (fresh_[bi]) {
    // Added before initialise (or since the last step): its loads were never gathered.
    gather_body(p, bi, gravity_, row);
    fresh_[bi] = 0;
  }
  const double h = 0.5 * dt;
  State& s = state_[bi];
  const Body& b = body_[bi];
  s.v += (h / b.mass) * s.force;
  s.L += h * s.torque;
  s.x += dt * s.v;
}

void ClumpSet::first_half_run(Particles& p, const std::size_t* slots, const std::size_t* rows, int m, double dt) {
  RotorLanes r;
  if (m < RotorLanes::kLanes) r.clear();
  for (int k = 0; k < m; ++k) {
    first_kick_drift(p, slots[k], rows[k], dt);
    const State& s = state_[slots[k]];
    r.set(k, s.q, s.q.conjugate() * s.L, body_[slots[k]].rotor);
  }
  r.rotate(dt);  // L in space is unchanged by a free rotation
  for (int k = 0; k < m; ++k) {
    state_[slots[k]].q = r.quat(k);
    place(p, slots[k], true, rows[k]);
  }
}

void ClumpSet::second_motion(const Particles& p, std::size_t bi, std::size_t row, double dt, const Vec3& g) {
  const double h = 0.5 * dt;
  gather_body(p, bi, g, row);
  fresh_[bi] = 0;
  State& s = state_[bi];
  s.v += (h / body_[bi].mass) * s.force;
  s.L += h * s.torque;
  travel_[bi] = {dt, travel_of(bi, dt)};  // while the state is at hand: the World asks for it next
}

namespace {
// Runs of up to kRun bodies: the rotor's lanes (RotorLanes::kLanes); their states stay in L1
// between the run's loops.
constexpr int kRun = RotorLanes::kLanes;
}  // namespace

void ClumpSet::first_half_rows(Particles& p, long lo, long hi, double dt) {
  const int* const body = p.body.data();
  std::size_t slots[kRun], rows[kRun];
  int m = 0;
  auto flush = [&] {
    if (m > 0) first_half_run(p, slots, rows, m, dt);
    m = 0;
  };
  for (long i = lo; i < hi; ++i)
    if (body[i] >= 0 && (i == 0 || body[i - 1] != body[i])) {  // a body's first row
      slots[m] = slot_[std::size_t(body[i])];
      rows[m] = std::size_t(i);
      if (++m == kRun) flush();
    }
  flush();
}

void ClumpSet::second_half_rows(Particles& p, long lo, long hi, double dt, const Vec3& g) {
  const int* const body = p.body.data();
  const long n = long(p.size());
  std::size_t slots[kRun], rows[kRun];
  int m = 0;
  auto flush = [&] {
    for (int k = 0; k < m; ++k) second_motion(p, slots[k], rows[k], dt, g);
    for (int k = 0; k < m; ++k) place(p, slots[k], false, rows[k]);
    m = 0;
  };
  for (long e = lo; e < hi; ++e) {
    const int b = body[e];
    if (b < 0 || (e + 1 < n && body[e + 1] == b)) continue;  // not a body's last row
    long first = e;
    while (first > 0 && body[first - 1] == b) --first;
    slots[m] = slot_[std::size_t(b)];
    rows[m] = std::size_t(first);
    if (++m == kRun) flush();
  }
  flush();
}

void ClumpSet::first_half(Particles& p, double dt) {
  remap(p);
  const long n = long(body_.size());
  const long runs = (n + kRun - 1) / kRun;
#pragma omp parallel for num_threads(threads_) schedule(static) if (threads_ > 1)
  for (long ri = 0; ri < runs; ++ri) {
    std::size_t slots[kRun], rows[kRun];
    const int m = int(std::min<long>(kRun, n - ri * kRun));
    for (int k = 0; k < m; ++k) slots[k] = std::size_t(ri * kRun + k), rows[k] = kIndexed;
    first_half_run(p, slots, rows, m, dt);
  }
}

void ClumpSet::second_half(Particles& p, double dt, const Vec3& g) {
  gravity_ = g;
  const long n = long(body_.size());
#pragma omp parallel for num_threads(threads_) schedule(static) if (threads_ > 1)
  for (long li = 0; li < n; ++li) {
    second_motion(p, std::size_t(li), kIndexed, dt, g);
    place(p, std::size_t(li), false);
  }
}

// The next first half moves the centre by dt v' (v' = v + dt/2 F / m, the kicked velocity) and
// turns the body by at most |L'| dt (|1/I_2 - 1/I_1| + |1/I_0 - 1/I_1| + 1/I_1), the sum of the
// angles of free_rotation's pieces (|pi_k| <= |pi| = |L'|); a turn by theta moves a point at r
// from the centre by at most theta |r|.
double ClumpSet::travel_bound(std::size_t body, double dt) const {
  const std::size_t bi = slot_[body];
  if (travel_[bi].dt == dt) return travel_[bi].bound;  // (second_motion's, the same arithmetic)
  return travel_of(bi, dt);
}

double ClumpSet::travel_of(std::size_t bi, double dt) const {
  const State& s = state_[bi];
  const Body& b = body_[bi];
  const double h = 0.5 * dt;
  if (fresh_[bi]) return std::numeric_limits<double>::infinity();  // its loads are not gathered yet
  const Vec3 v = s.v + (h / b.mass) * s.force;
  const Vec3 L = s.L + h * s.torque;
  const double rate = std::abs(b.rotor.axis2) + std::abs(b.rotor.axis0) + b.rotor.inv_I[1];
  return dt * (v.norm() + L.norm() * rate * reach_[std::size_t(b.tmpl)]);
}

void ClumpSet::reordered(const std::vector<std::uint32_t>& order) {
  std::vector<std::size_t> now(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) now[order[k]] = k;
  for (std::size_t& i : index_)
    if (i < now.size()) i = now[i];  // (an index already stale stays so: remap finds it by id)
  order_slots_by_row();
}

void ClumpSet::order_slots_by_row() {
  const std::size_t n = body_.size();
  std::vector<std::uint32_t> by(n);
  for (std::size_t k = 0; k < n; ++k) by[k] = std::uint32_t(k);
  std::stable_sort(by.begin(), by.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return index_[body_[a].first] < index_[body_[b].first]; });
  bool identity = true;
  for (std::size_t k = 0; k < n && identity; ++k) identity = by[k] == k;
  if (identity) return;
  std::vector<long> same(n);
  for (std::size_t b = 0; b < n; ++b) same[b] = long(b);
  take_slots(by, same);
}

void ClumpSet::take_slots(const std::vector<std::uint32_t>& from, const std::vector<long>& renumber) {
  const std::size_t n = from.size();
  std::vector<Body> body(n);
  std::vector<State> state(n);
  std::vector<char> fresh(n);
  std::vector<Travel> travel(n);
  std::vector<std::size_t> index;
  std::vector<std::uint64_t> id;
  std::vector<std::uint32_t> body_of(n), slot(n);
  index.reserve(index_.size());
  id.reserve(id_.size());
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t o = from[t];
    body[t] = body_[o];
    body[t].first = index.size();
    index.insert(index.end(), index_.begin() + long(body_[o].first), index_.begin() + long(body_[o].first + body_[o].count));
    id.insert(id.end(), id_.begin() + long(body_[o].first), id_.begin() + long(body_[o].first + body_[o].count));
    state[t] = state_[o];
    fresh[t] = fresh_[o];
    travel[t] = travel_[o];
    body_of[t] = std::uint32_t(renumber[body_of_[o]]);
    slot[body_of[t]] = std::uint32_t(t);
  }
  body_.swap(body);
  state_.swap(state);
  fresh_.swap(fresh);
  travel_.swap(travel);
  index_.swap(index);
  id_.swap(id);
  body_of_.swap(body_of);
  slot_.swap(slot);
}

bool ClumpSet::members_contiguous(const Particles& p) {
  remap(p);
  for (const Body& b : body_)
    for (std::size_t k = 1; k < b.count; ++k)
      if (index_[b.first + k] != index_[b.first] + k) return false;
  return true;
}

double ClumpSet::kinetic_energy() const {
  double e = 0;
  for (std::size_t b = 0; b < body_.size(); ++b) {  // summed in body order: the same bits in any slot order
    const std::size_t bi = slot_[b];
    const State& s = state_[bi];
    const Vec3 pi = s.q.conjugate() * s.L;
    e += 0.5 * body_[bi].mass * s.v.squaredNorm() + 0.5 * pi.cwiseProduct(pi).cwiseQuotient(body_[bi].I).sum();
  }
  return e;
}

std::vector<ClumpSet::State> ClumpSet::states() const {
  std::vector<State> s(state_.size());
  for (std::size_t b = 0; b < s.size(); ++b) s[b] = state_[slot_[b]];
  return s;
}

Vec3 ClumpSet::angular_velocity(std::size_t b) const {
  const std::size_t bi = slot(b);
  const BodyFrame f(state_[bi].q, state_[bi].L, body_[bi].rotor.inv_I);  // (as place() sets the members')
  return Vec3(f.w[0], f.w[1], f.w[2]);
}

Mat3 ClumpSet::inertia_space(std::size_t bi) const {
  const Mat3 R = rotation(bi);
  return R * body_[slot(bi)].I.asDiagonal() * R.transpose();
}

std::vector<std::size_t> ClumpSet::members(std::size_t bi) const {
  const Body& b = body_[slot(bi)];
  return std::vector<std::size_t>(index_.begin() + long(b.first), index_.begin() + long(b.first + b.count));
}

std::size_t ClumpSet::remove_if(World& w, const std::function<bool(std::size_t)>& drop) {
  if (w.body_dynamics() != this) throw std::logic_error("clumps.remove_if: these are not the world's clumps");
  Particles& p = w.particles();
  remap(p);
  const std::size_t nb = body_.size();
  std::vector<long> renumber(nb, -1);  // body index -> its index after the removal (-1: removed)
  std::size_t kept = 0;
  for (std::size_t b = 0; b < nb; ++b)
    if (!drop(b)) renumber[b] = long(kept++);
  if (kept == nb) return 0;
  // The removed bodies' members become free spheres, which World::remove_particles_if_not then
  // removes; the kept members take their body's new index.
  std::vector<char> gone(p.size(), 0);
  std::vector<std::uint32_t> kept_slots;  // in slot order, which the kept bodies keep
  for (std::size_t s = 0; s < nb; ++s) {
    const long nbi = renumber[body_of_[s]];
    const Body& b = body_[s];
    for (std::size_t k = b.first; k < b.first + b.count; ++k) {
      const std::size_t i = index_[k];
      if (nbi < 0) gone[i] = 1, p.body[i] = -1;
      else p.body[i] = int(nbi);
    }
    if (nbi >= 0) kept_slots.push_back(std::uint32_t(s));
  }
  take_slots(kept_slots, renumber);
  w.remove_particles_if_not([&](std::size_t i) { return !gone[i]; });
  remap(w.particles());  // the rows moved up
  return nb - kept;
}

ClumpSet::Composition ClumpSet::composition() const {
  Composition c;
  c.templates = templates_;
  for (std::size_t b = 0; b < body_.size(); ++b) {
    const Body& s = body_[slot_[b]];
    c.body_template.push_back(s.tmpl);
    c.member_ids.emplace_back(id_.begin() + long(s.first), id_.begin() + long(s.first + s.count));
  }
  return c;
}

ClumpSet& ClumpSet::adopt(World& w, const Composition& c) {
  const auto* present = dynamic_cast<const ClumpSet*>(std::as_const(w).body_dynamics());
  if (std::as_const(w).body_dynamics() && !(present && present->bodies() == 0))
    throw std::logic_error("clumps.adopt: the world already has body dynamics");
  if (c.body_template.size() != c.member_ids.size())
    throw std::invalid_argument("clumps.adopt: " + std::to_string(c.body_template.size()) + " body templates for " +
                                std::to_string(c.member_ids.size()) + " member lists");
  auto set = std::make_unique<ClumpSet>();
  for (const ClumpTemplate& t : c.templates) set->add_template(t);
  const Particles& p = std::as_const(w).particles();
  std::unordered_map<std::uint64_t, std::size_t> where;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] >= 0) where[p.id[i]] = i;
  for (std::size_t b = 0; b < c.body_template.size(); ++b) {
    const int ti = c.body_template[b];
    const std::string what = "clumps.adopt: body " + std::to_string(b);
    if (ti < 0 || ti >= set->templates()) throw std::invalid_argument(what + ": no template " + std::to_string(ti));
    const ClumpTemplate& T = set->templates_[std::size_t(ti)];
    if (c.member_ids[b].size() != T.offsets.size())
      throw std::invalid_argument(what + ": " + std::to_string(c.member_ids[b].size()) + " members, its template has " +
                                  std::to_string(T.offsets.size()));
    const std::size_t first = set->index_.size();
    for (std::uint64_t id : c.member_ids[b]) {
      auto it = where.find(id);
      if (it == where.end() || p.body[it->second] != int(b))
        throw std::invalid_argument(what + ": no member sphere with id " + std::to_string(id) + " in the world");
      set->index_.push_back(it->second);
      set->id_.push_back(id);
    }
    // the mass properties as add() derives them, from the members' material
    const std::size_t i0 = set->index_[first];
    const Body body = body_of_template(ti, T, w.materials().material(p.material[i0]).density, first);
    if (p.mass[i0] != body.mass)
      throw std::invalid_argument(what + ": its members' mass " + std::to_string(p.mass[i0]) + " kg is not the " +
                                  std::to_string(body.mass) + " kg of its template and material");
    set->body_.push_back(body);
    set->state_.push_back(State{Vec3::Zero(), Vec3::Zero(), Quat::Identity(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
    set->fresh_.push_back(1);
    set->travel_.push_back(Travel{});
    set->slot_.push_back(std::uint32_t(b));
    set->body_of_.push_back(std::uint32_t(b));
  }
  set->gravity_ = w.settings().gravity;
  set->set_threads(w.settings().threads);
  set->order_slots_by_row();
  ClumpSet& ref = *set;
  w.set_body_dynamics(std::move(set));
  return ref;
}

void ClumpSet::place_members(Particles& p) {
  remap(p);
  for (std::size_t bi = 0; bi < body_.size(); ++bi) place(p, bi, true);
}

void ClumpSet::restore(const std::vector<State>& s, Particles& p) {
  if (s.size() != state_.size())
    throw std::invalid_argument("clumps.restore: " + std::to_string(s.size()) + " states for " +
                                std::to_string(state_.size()) + " bodies");
  for (std::size_t b = 0; b < s.size(); ++b) state_[slot_[b]] = s[b];
  std::fill(fresh_.begin(), fresh_.end(), 0);  // the saved loads are the ones to kick with
  std::fill(travel_.begin(), travel_.end(), Travel{});
  place_members(p);
}

}  // namespace regolith
