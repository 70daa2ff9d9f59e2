// The linear parallel bond (seed 002 eqs. 1-6) as a force hook; see parallel_bond.hpp.
#include "world/parallel_bond.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "world/world.hpp"

namespace regolith {

// ----------------------------------------------------------------------------- parameters
const std::vector<std::string>& ParallelBondParams::names() {
  static const std::vector<std::string> n = {"normal_stiffness", "shear_stiffness", "radius_multiplier",
                                             "normal_strength",  "shear_strength",  "friction_angle_deg",
                                             "moment_factor",    "creation_gap"};
  return n;
}

double* ParallelBondParams::field(const std::string& k) {
  if (k == "normal_stiffness") return &normal_stiffness;
  if (k == "shear_stiffness") return &shear_stiffness;
  if (k == "radius_multiplier") return &radius_multiplier;
  if (k == "normal_strength") return &normal_strength;
  if (k == "shear_strength") return &shear_strength;
  if (k == "friction_angle_deg") return &friction_angle_deg;
  if (k == "moment_factor") return &moment_factor;
  if (k == "creation_gap") return &creation_gap;
  return nullptr;
}

void ParallelBondParams::validate(const std::string& where) const {
  auto need = [&](bool ok, const char* key, const char* what) {
    if (!ok) throw std::invalid_argument(where + "." + key + ": " + what);
  };
  auto fin = [](double x) { return std::isfinite(x); };
  need(fin(normal_stiffness) && normal_stiffness >= 0, "normal_stiffness", "must be a finite number >= 0 (Pa/m)");
  need(fin(shear_stiffness) && shear_stiffness >= 0, "shear_stiffness", "must be a finite number >= 0 (Pa/m)");
  need(fin(radius_multiplier) && radius_multiplier > 0, "radius_multiplier", "must be a positive number");
  need(normal_strength > 0, "normal_strength", "must be > 0 (Pa; .inf = unbreakable in tension)");
  need(shear_strength > 0, "shear_strength", "must be > 0 (Pa; .inf = unbreakable in shear)");
  need(fin(friction_angle_deg) && friction_angle_deg >= 0 && friction_angle_deg < 90, "friction_angle_deg",
       "must lie in [0, 90) degrees");
  need(fin(moment_factor) && moment_factor >= 0 && moment_factor <= 1, "moment_factor", "must lie in [0, 1]");
  need(fin(creation_gap) && creation_gap >= 0, "creation_gap", "must be a finite number >= 0 (m)");
}

void ParallelBondParams::read_yaml(const YAML::Node& n, const std::string& where) {
  if (!n || n.IsNull()) return;
  if (!n.IsMap()) throw std::invalid_argument(where + ": must be a map");
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    double* f = field(k);
    if (!f) {
      std::string list;
      for (const auto& x : names()) list += (list.empty() ? "" : ", ") + x;
      throw std::invalid_argument(where + "." + k + ": unknown key (valid here: " + list + ")");
    }
    try {
      *f = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(where + "." + k + ": expected a number, got '" +
                                  (kv.second.IsScalar() ? kv.second.Scalar() : std::string("?")) + "'");
    }
  }
  validate(where);
}

std::string ParallelBondParams::to_yaml() const {
  std::ostringstream s;
  s.precision(17);
  auto num = [&](double v) {
    if (std::isinf(v)) s << (v > 0 ? ".inf" : "-.inf");
    else s << v;
  };
  s << "{";
  const auto& n = names();
  ParallelBondParams copy = *this;
  for (std::size_t i = 0; i < n.size(); ++i) {
    s << (i ? ", " : "") << n[i] << ": ";
    num(*copy.field(n[i]));
  }
  s << "}";
  return s.str();
}

// ---------------------------------------------------------------------------------- model
ParallelBondModel::ParallelBondModel(const ParallelBondParams& p) : params_(p) { params_.validate(); }

void ParallelBondModel::refresh_index(const Particles& p, std::uint64_t reorders, bool force) {
  if (!force && reorders == seen_reorders_ && p.size() == seen_size_ && !index_.empty()) return;
  std::uint64_t max_id = 0;
  for (std::uint64_t id : p.id) max_id = std::max(max_id, id);
  index_.assign(p.size() ? max_id + 1 : 0, -1);
  for (std::size_t i = 0; i < p.size(); ++i) index_[p.id[i]] = long(i);
  seen_reorders_ = reorders;
  seen_size_ = p.size();
  ++index_rebuilds_;
}

bool ParallelBondModel::has_bond(std::uint64_t a, std::uint64_t b) const {
  if (a > b) std::swap(a, b);
  return pairs_.count({a, b}) != 0;
}

bool ParallelBondModel::add_bond(const World& w, std::size_t i, std::size_t j) {
  const Particles& p = w.particles();
  if (i == j || i >= p.size() || j >= p.size()) return false;
  std::uint64_t a = p.id[i], b = p.id[j];
  if (a > b) {
    std::swap(a, b);
    std::swap(i, j);
  }
  if (has_bond(a, b)) return false;
  ParallelBond bd;
  bd.id_a = a;
  bd.id_b = b;
  bd.radius = params_.radius_multiplier * std::min(p.radius[i], p.radius[j]);
  const double R2 = bd.radius * bd.radius;
  bd.area = kPi * R2;
  bd.inertia = 0.25 * kPi * R2 * R2;
  bd.polar = 0.5 * kPi * R2 * R2;
  const Vec3 d = p.x[j] - p.x[i];
  const double dist = d.norm();
  bd.n = dist > 0 ? Vec3(d / dist) : Vec3::UnitZ();
  bd.point = p.x[i] + (p.radius[i] + 0.5 * (dist - p.radius[i] - p.radius[j])) * bd.n;
  bd.tau_limit = params_.shear_strength;
  bonds_.push_back(bd);
  pairs_.insert({a, b});
  ++intact_;
  return true;
}

std::size_t ParallelBondModel::bond_pairs_within(const World& w, double gap,
                                                 const std::function<bool(std::size_t, std::size_t)>& filter) {
  if (gap < 0) gap = params_.creation_gap;
  if (!(gap >= 0) || !std::isfinite(gap)) throw std::invalid_argument("bond.creation_gap: must be >= 0");
  const Particles& p = w.particles();
  const std::size_t n = p.size();
  if (n < 2) return 0;
  double rmax = 0;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t i = 0; i < n; ++i) {
    rmax = std::max(rmax, p.radius[i]);
    lo = lo.cwiseMin(p.x[i]);
    hi = hi.cwiseMax(p.x[i]);
  }
  double cell = 2 * rmax + gap;
  const Vec3 ext = hi - lo;
  auto dims = [&](double c) {
    return Eigen::Array3i(int(ext.x() / c) + 1, int(ext.y() / c) + 1, int(ext.z() / c) + 1);
  };
  Eigen::Array3i nc = dims(cell);
  while (double(nc.x()) * nc.y() * nc.z() > 4.0 * double(n) + 64) {
    cell *= 1.25;
    nc = dims(cell);
  }
  const std::size_t ncell = std::size_t(nc.x()) * nc.y() * nc.z();
  std::vector<std::uint32_t> start(ncell + 1, 0), items(n), cell_of(n);
  auto cell_index = [&](int x, int y, int z) { return (std::size_t(z) * nc.y() + y) * nc.x() + x; };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = (p.x[i] - lo) / cell;
    const int cx = std::min(int(q.x()), nc.x() - 1), cy = std::min(int(q.y()), nc.y() - 1),
              cz = std::min(int(q.z()), nc.z() - 1);
    cell_of[i] = std::uint32_t(cell_index(cx, cy, cz));
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) items[fill[cell_of[i]]++] = std::uint32_t(i);
  }
  std::size_t made = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 q = (p.x[i] - lo) / cell;
    const int cx = std::min(int(q.x()), nc.x() - 1), cy = std::min(int(q.y()), nc.y() - 1),
              cz = std::min(int(q.z()), nc.z() - 1);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, nc.z() - 1); ++z)
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, nc.y() - 1); ++y)
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nc.x() - 1); ++x) {
          const std::size_t c = cell_index(x, y, z);
          for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
            const std::size_t j = items[k];
            if (p.id[j] <= p.id[i]) continue;  // each pair once
            const double reach = p.radius[i] + p.radius[j] + gap;
            if ((p.x[j] - p.x[i]).squaredNorm() > reach * reach) continue;
            if (filter && !filter(i, j)) continue;
            if (add_bond(w, i, j)) ++made;
          }
        }
  }
  refresh_index(p, w.reorders(), true);
  return made;
}

void ParallelBondModel::add_forces(World& w, double dt) {
  if (bonds_.empty()) return;
  Particles& p = w.particles();
  refresh_index(p, w.reorders(), false);
  const double kn = params_.normal_stiffness, ks = params_.shear_stiffness, beta = params_.moment_factor;
  const double sig_c = params_.normal_strength, coh = params_.shear_strength;
  const double tan_phi = std::tan(params_.friction_angle_deg * kPi / 180.0);
  const double now = w.time() + dt;  // the forces are those at the end of this step
  bool stale = false;
  for (ParallelBond& b : bonds_) {
    if (!b.intact()) continue;
    long ia = index_of(b.id_a), ib = index_of(b.id_b);
    if (ia < 0 || ib < 0 || p.id[std::size_t(ia)] != b.id_a || p.id[std::size_t(ib)] != b.id_b) {
      if (!stale) {  // indices changed without a reorder (particles removed): rebuild once
        refresh_index(p, w.reorders(), true);
        stale = true;
      }
      ia = index_of(b.id_a);
      ib = index_of(b.id_b);
      if (ia < 0 || ib < 0) {
        b.state = ParallelBond::State::Lost;
        --intact_;
        ++lost_;
        continue;
      }
    }
    const std::size_t i = std::size_t(ia), j = std::size_t(ib);
    const Vec3 d = p.x[j] - p.x[i];
    const double dist = d.norm();
    if (!(dist > 0)) continue;
    const Vec3 n = d / dist;
    const double ra = p.radius[i], rb = p.radius[j];
    const Vec3 xc = p.x[i] + (ra + 0.5 * (dist - ra - rb)) * n;
    if (dt > 0) {
      // carry the shear force and bending moment with the turning contact plane
      if (b.n.squaredNorm() > 0 && (b.n - n).squaredNorm() > 0) {
        const Quat q = Quat::FromTwoVectors(b.n, n);
        b.fs = q * b.fs;
        b.mb = q * b.mb;
      }
      b.fs -= b.fs.dot(n) * n;
      b.mb -= b.mb.dot(n) * n;
      // eq. 2: displacement increment of B's side of the contact point relative to A's side
      const Vec3 vc = (p.v[j] + p.w[j].cross(xc - p.x[j])) - (p.v[i] + p.w[i].cross(xc - p.x[i]));
      const Vec3 du = vc * dt;
      const double dun = du.dot(n);
      const Vec3 dus = du - dun * n;
      b.fn += kn * b.area * dun;  // eq. 1 (tension positive)
      b.fs += ks * b.area * dus;
      // eqs. 4-5: twist and bending from the relative rotation
      const Vec3 dth = (p.w[j] - p.w[i]) * dt;
      const double dthn = dth.dot(n);
      b.mt += ks * b.polar * dthn;
      b.mb += kn * b.inertia * (dth - dthn * n);
    }
    b.n = n;
    b.point = xc;
    // eq. 6: edge stresses and the strengths
    b.sigma = b.fn / b.area + beta * b.mb.norm() * b.radius / b.inertia;
    b.tau = b.fs.norm() / b.area + beta * std::fabs(b.mt) * b.radius / b.polar;
    b.tau_limit = coh - (b.fn / b.area) * tan_phi;
    ParallelBond::State broke = ParallelBond::State::Intact;
    if (b.sigma >= sig_c) broke = ParallelBond::State::BrokenTension;
    else if (b.tau >= b.tau_limit) broke = ParallelBond::State::BrokenShear;
    if (broke != ParallelBond::State::Intact) {
      b.state = broke;
      b.broken_at = now;
      --intact_;
      if (broke == ParallelBond::State::BrokenTension) ++broken_tension_;
      else ++broken_shear_;
      if (on_break) on_break(b);
      continue;
    }
    const Vec3 fa = b.fn * n + b.fs;      // on A; B receives -fa
    const Vec3 ma = b.mt * n + b.mb;      // on A; B receives -ma
    p.f[i] += fa;
    p.f[j] -= fa;
    p.t[i] += (xc - p.x[i]).cross(fa) + ma;
    p.t[j] += (xc - p.x[j]).cross(-fa) - ma;
  }
}

double ParallelBondModel::max_normal_stiffness() const {
  double k = 0;
  for (const auto& b : bonds_)
    if (b.intact()) k = std::max(k, params_.normal_stiffness * b.area);
  return k;
}

double ParallelBondModel::critical_time_step(const Particles& p) const {
  double t = std::numeric_limits<double>::infinity();
  const double kfac = std::max(params_.normal_stiffness, 2.5 * params_.shear_stiffness);
  if (!(kfac > 0)) return t;
  for (const auto& b : bonds_) {
    if (!b.intact()) continue;
    const long ia = index_of(b.id_a), ib = index_of(b.id_b);
    if (ia < 0 || ib < 0 || std::size_t(ia) >= p.size() || std::size_t(ib) >= p.size()) continue;
    const double ma = p.mass[std::size_t(ia)], mb = p.mass[std::size_t(ib)];
    const double m = ma * mb / (ma + mb);
    t = std::min(t, kPi / std::sqrt(kfac * b.area / m));
  }
  return t;
}

}  // namespace regolith
