#include "world/insertion.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include "world/clumps.hpp"
#include "world/world.hpp"

namespace regolith {
namespace {

void require(bool ok, const std::string& where, const std::string& key, const std::string& what) {
  if (!ok) throw std::invalid_argument(where + "." + key + ": " + what);
}
bool finite_pos(double x) { return std::isfinite(x) && x > 0; }

// Distance from p to the segment ab in the (rho, z) half-plane.
double segment_distance(double pr, double pz, double ar, double az, double br, double bz) {
  const double dr = br - ar, dz = bz - az, l2 = dr * dr + dz * dz;
  double t = l2 > 0 ? ((pr - ar) * dr + (pz - az) * dz) / l2 : 0.0;
  t = std::min(std::max(t, 0.0), 1.0);
  const double er = pr - (ar + t * dr), ez = pz - (az + t * dz);
  return std::sqrt(er * er + ez * ez);
}

// A uniform cell grid over a box, with singly linked cell lists (head/next), for overlap queries.
class Grid {
 public:
  Grid(const Vec3& lo, const Vec3& hi, double cell, std::size_t expected) : lo_(lo) {
    const Vec3 ext = hi - lo;
    cell_ = cell;
    auto dims = [&](double c) {
      return Eigen::Array3i(int(ext.x() / c) + 1, int(ext.y() / c) + 1, int(ext.z() / c) + 1);
    };
    n_ = dims(cell_);
    // Keep the grid at a few cells per sphere, so sparse fills of big regions stay cheap.
    while (double(n_.x()) * n_.y() * n_.z() > 8.0 * double(expected) + 4096) {
      cell_ *= 1.25;
      n_ = dims(cell_);
    }
    head_.assign(std::size_t(n_.x()) * n_.y() * n_.z(), -1);
  }
  Eigen::Array3i cell_of(const Vec3& p) const {
    Eigen::Array3i c;
    for (int a = 0; a < 3; ++a) c[a] = std::min(std::max(int((p[a] - lo_[a]) / cell_), 0), n_[a] - 1);
    return c;
  }
  void insert(const Vec3& p, double r) {
    const Eigen::Array3i c = cell_of(p);
    const std::size_t k = index(c);
    x_.push_back(p);
    r_.push_back(r);
    next_.push_back(head_[k]);
    head_[k] = int(x_.size()) - 1;
  }
  // True when (p, r) comes closer than gap to a stored sphere.
  bool overlaps(const Vec3& p, double r, double gap) const {
    const Eigen::Array3i c = cell_of(p);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = c.z() + dz;
      if (z < 0 || z >= n_.z()) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = c.y() + dy;
        if (y < 0 || y >= n_.y()) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = c.x() + dx;
          if (x < 0 || x >= n_.x()) continue;
          for (int j = head_[index(Eigen::Array3i(x, y, z))]; j >= 0; j = next_[j]) {
            const double reach = r + r_[j] + gap;
            if ((x_[j] - p).squaredNorm() < reach * reach) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  std::size_t index(const Eigen::Array3i& c) const {
    return (std::size_t(c.z()) * n_.y() + c.y()) * n_.x() + c.x();
  }
  Vec3 lo_;
  double cell_;
  Eigen::Array3i n_;
  std::vector<int> head_, next_;
  std::vector<Vec3> x_;
  std::vector<double> r_;
};

double u01(std::mt19937_64& g) { return SizeDistribution::unit(g()); }

}  // namespace

// ------------------------------------------------------------------------------- region
Region Region::box(const Vec3& lo, const Vec3& hi) {
  Region r;
  r.shape = Shape::Box;
  r.lo = lo;
  r.hi = hi;
  r.validate("region");
  return r;
}
Region Region::funnel(const Vec3& base, double rb, double rt, double hc, double hz) {
  Region r;
  r.shape = Shape::Funnel;
  r.base = base;
  r.r_bottom = rb;
  r.r_top = rt;
  r.cone_height = hc;
  r.cylinder_height = hz;
  r.validate("region");
  return r;
}
Region Region::cylinder(const Vec3& base, double radius, double height) {
  return funnel(base, radius, radius, 0.0, height);
}
Region Region::frustum(const Vec3& base, double rb, double rt, double height) {
  return funnel(base, rb, rt, height, 0.0);
}

void Region::validate(const std::string& w) const {
  if (shape == Shape::Box) {
    require(lo.allFinite(), w, "min", "must be a finite point");
    require(hi.allFinite() && (hi - lo).minCoeff() > 0, w, "max", "must exceed min on every axis");
    return;
  }
  require(base.allFinite(), w, "base", "must be a finite point");
  require(std::isfinite(r_bottom) && r_bottom >= 0, w, "r_bottom", "must be >= 0 (m)");
  require(finite_pos(r_top) || (r_top == 0 && cylinder_height == 0 && r_bottom > 0), w, "r_top",
          "must be > 0 (m), or 0 for an inverted cone without a cylinder part");
  require(std::isfinite(cone_height) && cone_height >= 0, w, "cone_height", "must be >= 0 (m)");
  require(std::isfinite(cylinder_height) && cylinder_height >= 0, w, "cylinder_height", "must be >= 0 (m)");
  require(cone_height + cylinder_height > 0, w, "height", "must be > 0 (m)");
  require(cone_height > 0 || r_bottom == r_top, w, "r_bottom", "must equal r_top without a cone part");
}

double Region::clearance(const Vec3& c) const {
  if (shape == Shape::Box) return std::min((c - lo).minCoeff(), (hi - c).minCoeff());
  // Axisymmetric: the nearest surface point lies in the meridian half-plane through c.
  const double rho = std::hypot(c.x() - base.x(), c.y() - base.y()), z = c.z() - base.z();
  const double z1 = cone_height, z2 = cone_height + cylinder_height;
  const double R = z < z1 ? r_bottom + (r_top - r_bottom) * z / cone_height : r_top;
  double d = 1e300;
  d = std::min(d, segment_distance(rho, z, 0, 0, r_bottom, 0));
  if (cone_height > 0) d = std::min(d, segment_distance(rho, z, r_bottom, 0, r_top, z1));
  if (cylinder_height > 0) d = std::min(d, segment_distance(rho, z, r_top, z1, r_top, z2));
  d = std::min(d, segment_distance(rho, z, r_top, z2, 0, z2));
  const bool inside = z >= 0 && z <= z2 && rho <= R;
  return inside ? d : -d;
}

double Region::volume() const {
  if (shape == Shape::Box) return (hi - lo).prod();
  const double a = r_bottom, b = r_top;
  return kPi * cone_height * (a * a + a * b + b * b) / 3 + kPi * b * b * cylinder_height;
}

void Region::bounds(Vec3& l, Vec3& h) const {
  if (shape == Shape::Box) {
    l = lo;
    h = hi;
    return;
  }
  const double R = std::max(r_bottom, r_top);
  l = base - Vec3(R, R, 0);
  h = base + Vec3(R, R, cone_height + cylinder_height);
}

Region Region::from_yaml(const YAML::Node& n, const std::string& w) {
  if (!n || !n.IsMap()) throw std::invalid_argument(w + ": must be a map with a 'shape'");
  const std::string shape = n["shape"] ? n["shape"].as<std::string>() : "";
  auto num = [&](const char* k) {
    require(bool(n[k]), w, k, "is required for a " + shape);
    try {
      return n[k].as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(w + "." + k + ": must be a number");
    }
  };
  auto vec = [&](const char* k) {
    require(n[k] && n[k].IsSequence() && n[k].size() == 3, w, k, "must be a list [x, y, z]");
    return Vec3(n[k][0].as<double>(), n[k][1].as<double>(), n[k][2].as<double>());
  };
  Region r;
  if (shape == "box") {
    r.shape = Shape::Box;
    r.lo = vec("min");
    r.hi = vec("max");
  } else if (shape == "cylinder") {
    r.shape = Shape::Funnel;
    r.base = vec("base");
    r.r_bottom = r.r_top = num("radius");
    r.cylinder_height = num("height");
  } else if (shape == "frustum" || shape == "cone") {
    r.shape = Shape::Funnel;
    r.base = vec("base");
    r.r_bottom = num("r_bottom");
    r.r_top = num("r_top");
    r.cone_height = num("height");
  } else if (shape == "funnel") {
    r.shape = Shape::Funnel;
    r.base = vec("base");
    r.r_bottom = num("r_bottom");
    r.r_top = num("r_top");
    r.cone_height = num("cone_height");
    r.cylinder_height = num("cylinder_height");
  } else {
    throw std::invalid_argument(w + ".shape: '" + shape + "' is not one of box, cylinder, frustum, funnel");
  }
  r.validate(w);
  return r;
}

// ------------------------------------------------------------------------------- options
void InsertionOptions::validate(const std::string& w) const {
  if (count == 0)
    require(std::isfinite(volume_fraction) && volume_fraction > 0 && volume_fraction <= 0.74, w,
            "volume_fraction", "must lie in (0, 0.74] when count is 0");
  require(count <= (std::size_t(1) << 31), w, "count", "must be below 2^31");
  require(std::isfinite(gap) && gap >= 0, w, "gap", "must be >= 0 (m)");
  require(attempts >= 1, w, "attempts", "must be >= 1");
  require(give_up_after >= 1, w, "give_up_after", "must be >= 1");
  require(std::isfinite(lattice_spacing) && lattice_spacing >= 1, w, "lattice_spacing", "must be >= 1");
  require(std::isfinite(auto_lattice_fraction) && auto_lattice_fraction > 0, w, "auto_lattice_fraction",
          "must be > 0");
}

InsertionOptions InsertionOptions::from_yaml(const YAML::Node& n, const std::string& w) {
  InsertionOptions o;
  if (!n || !n.IsMap()) throw std::invalid_argument(w + ": must be a map");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    try {
      if (k == "count") o.count = kv.second.as<std::size_t>();
      else if (k == "volume_fraction") o.volume_fraction = kv.second.as<double>();
      else if (k == "seed") o.seed = kv.second.as<std::uint64_t>();
      else if (k == "gap") o.gap = kv.second.as<double>();
      else if (k == "attempts") o.attempts = kv.second.as<int>();
      else if (k == "give_up_after") o.give_up_after = kv.second.as<int>();
      else if (k == "auto_lattice_fraction") o.auto_lattice_fraction = kv.second.as<double>();
      else if (k == "lattice_spacing") o.lattice_spacing = kv.second.as<double>();
      else if (k == "bottom_up") o.bottom_up = kv.second.as<bool>();
      else if (k == "method") {
        const std::string m = kv.second.as<std::string>();
        if (m == "auto") o.method = Method::Auto;
        else if (m == "random") o.method = Method::Random;
        else if (m == "lattice") o.method = Method::Lattice;
        else throw std::invalid_argument(w + ".method: '" + m + "' is not one of auto, random, lattice");
      } else if (k == "region" || k == "size_distribution" || k == "material" || k == "velocity") {
        // read by the caller
      } else {
        throw std::invalid_argument(w + "." + k + ": is not an insertion option");
      }
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(w + "." + k + ": has the wrong type");
    }
  }
  o.validate(w);
  return o;
}

// ------------------------------------------------------------------------------- filling
namespace {

struct Fill {
  std::vector<Vec3> x;
  std::vector<double> r;
  std::string why;  // empty when all were placed
};

Grid make_grid(const Region& region, double rmax, const InsertionOptions& o, std::size_t n, double& ravoid) {
  Vec3 lo, hi;
  region.bounds(lo, hi);
  ravoid = 0;
  if (o.avoid)
    for (std::size_t i = 0; i < o.avoid->size(); ++i) ravoid = std::max(ravoid, o.avoid->radius[i]);
  Grid g(lo, hi, 2 * std::max(rmax, ravoid) + o.gap, n + (o.avoid ? o.avoid->size() : 0));
  if (o.avoid) {
    const double reach = rmax + ravoid + o.gap;
    for (std::size_t i = 0; i < o.avoid->size(); ++i) {
      const Vec3& p = o.avoid->x[i];
      if ((p - lo).minCoeff() > -reach && (hi - p).minCoeff() > -reach) g.insert(p, o.avoid->radius[i]);
    }
  }
  return g;
}

Fill random_fill(const Region& region, const std::vector<double>& rad, const InsertionOptions& o,
                 std::mt19937_64& rng) {
  Fill f;
  const double rmax = *std::max_element(rad.begin(), rad.end());
  double ravoid;
  Grid grid = make_grid(region, rmax, o, rad.size(), ravoid);
  Vec3 lo, hi;
  region.bounds(lo, hi);
  // Largest first: a late large sphere rarely finds a hole, a late small one usually does.
  std::vector<std::size_t> order(rad.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rad[a] > rad[b]; });
  int failed_in_row = 0;
  std::size_t failed = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double r = rad[order[k]];
    const Vec3 a = lo + Vec3::Constant(r + o.gap), span = (hi - lo) - Vec3::Constant(2 * (r + o.gap));
    bool ok = false;
    for (int t = 0; t < o.attempts && !ok; ++t) {
      const Vec3 c(a.x() + u01(rng) * span.x(), a.y() + u01(rng) * span.y(), a.z() + u01(rng) * span.z());
      if (!region.contains(c, r + o.gap) || grid.overlaps(c, r, o.gap)) continue;
      grid.insert(c, r);
      f.x.push_back(c);
      f.r.push_back(r);
      ok = true;
    }
    if (ok) {
      failed_in_row = 0;
      continue;
    }
    ++failed;
    if (++failed_in_row >= o.give_up_after) {
      failed += order.size() - k - 1;
      break;
    }
  }
  if (failed) {
    std::ostringstream m;
    m << "random addition jammed: " << failed << " of " << rad.size() << " spheres found no free place in "
      << o.attempts << " tries each (the fill is too dense for random addition; use the lattice)";
    f.why = m.str();
  }
  return f;
}

Fill lattice_fill(const Region& region, const std::vector<double>& rad, const InsertionOptions& o,
                  std::mt19937_64& rng) {
  Fill f;
  const double rmax = *std::max_element(rad.begin(), rad.end());
  const double s = (2 * rmax + o.gap) * o.lattice_spacing;  // FCC nearest-neighbour distance
  const double reach = 0.5 * (s - o.gap);                   // a sphere never leaves this ball
  const double A = s * std::sqrt(2.0);                     // cubic cell edge
  double ravoid;
  Grid grid = make_grid(region, reach, o, rad.size(), ravoid);
  Vec3 lo, hi;
  region.bounds(lo, hi);
  static const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<Vec3> sites;
  const Vec3 o0 = lo + Vec3::Constant(reach + o.gap);
  const Eigen::Array3i n(int((hi.x() - lo.x()) / A) + 2, int((hi.y() - lo.y()) / A) + 2,
                         int((hi.z() - lo.z()) / A) + 2);
  for (int k = 0; k < n.z(); ++k)
    for (int b = 0; b < 4; ++b)
      for (int j = 0; j < n.y(); ++j)
        for (int i = 0; i < n.x(); ++i) {
          const Vec3 p = o0 + A * Vec3(i + basis[b][0], j + basis[b][1], k + basis[b][2]);
          if (region.contains(p, reach + o.gap) && !(o.avoid && grid.overlaps(p, reach, o.gap))) sites.push_back(p);
        }
  // Bottom-up keeps layers (z of each site, ties shuffled); otherwise a uniform random subset.
  std::vector<double> key(sites.size());
  for (auto& k : key) k = u01(rng);
  std::vector<std::size_t> order(sites.size());
  std::iota(order.begin(), order.end(), 0);
  if (o.bottom_up)
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return sites[a].z() != sites[b].z() ? sites[a].z() < sites[b].z() : key[a] < key[b];
    });
  else
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  const std::size_t m = std::min(sites.size(), rad.size());
  for (std::size_t k = 0; k < m; ++k) {
    const double r = rad[k];
    // Shake inside the site: |jitter| <= reach - r keeps every pair >= gap apart.
    const double j = reach - r;
    Vec3 d = Vec3::Zero();
    if (j > 0) {
      do {
        d = Vec3(2 * u01(rng) - 1, 2 * u01(rng) - 1, 2 * u01(rng) - 1);
      } while (d.squaredNorm() > 1);
      d *= j;
    }
    f.x.push_back(sites[order[k]] + d);
    f.r.push_back(r);
  }
  if (m < rad.size()) {
    std::ostringstream msg;
    msg << "the lattice has only " << sites.size() << " sites for " << rad.size()
        << " spheres (spacing " << s << " m, set by the largest diameter " << 2 * rmax
        << " m): the region is too small for this request";
    f.why = msg.str();
  }
  return f;
}

}  // namespace

void sort_spatially(std::vector<Vec3>& x, std::vector<double>& radius, double cell) {
  if (x.empty()) return;
  Vec3 lo = x[0];
  for (const auto& p : x) lo = lo.cwiseMin(p);
  const double inv = 1.0 / cell;
  struct Key {
    std::int64_t cz, cy, cx;
    std::size_t i;
  };
  std::vector<Key> keys(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 q = (x[i] - lo) * inv;
    keys[i] = {std::int64_t(q.z()), std::int64_t(q.y()), std::int64_t(q.x()), i};
  }
  std::sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) {
    if (a.cz != b.cz) return a.cz < b.cz;
    if (a.cy != b.cy) return a.cy < b.cy;
    if (a.cx != b.cx) return a.cx < b.cx;
    const Vec3 &p = x[a.i], &q = x[b.i];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a.i < b.i;
  });
  std::vector<Vec3> nx(x.size());
  std::vector<double> nr(x.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    nx[k] = x[keys[k].i];
    nr[k] = radius[keys[k].i];
  }
  x.swap(nx);
  radius.swap(nr);
}

InsertionResult fill_region(const Region& region, const SizeDistribution& psd, const InsertionOptions& o) {
  region.validate("region");
  o.validate("insertion");
  const double V = region.volume();
  {
    // The largest inscribed sphere: box half its shortest edge; an axisymmetric region has it on
    // the axis (its clearance is symmetric), found by a scan of the axis.
    double best;
    if (region.shape == Region::Shape::Box) {
      best = 0.5 * (region.hi - region.lo).minCoeff();
    } else {
      best = 0;
      const double H = region.cone_height + region.cylinder_height;
      for (int k = 0; k <= 1000; ++k) best = std::max(best, region.clearance(region.base + Vec3(0, 0, H * k / 1000.0)));
    }
    if (best < psd.max() / 2 + o.gap)
      throw std::invalid_argument("size_distribution.max: the largest sphere (" + std::to_string(psd.max()) +
                                  " m) does not fit the region (largest inscribed diameter " +
                                  std::to_string(2 * best) + " m)");
  }
  std::mt19937_64 rng(o.seed);
  std::vector<double> rad;
  if (o.count > 0) {
    rad.resize(o.count);
    for (auto& r : rad) r = 0.5 * psd.sample(rng);
  } else {
    // Draw until the next sphere would exceed the target solid volume.
    const double target = o.volume_fraction * V;
    double sum = 0;
    for (;;) {
      const double r = 0.5 * psd.sample(rng);
      const double v = 4.0 / 3.0 * kPi * r * r * r;
      if (sum + v > target && !rad.empty()) break;
      sum += v;
      rad.push_back(r);
      if (rad.size() > (std::size_t(1) << 31))
        throw std::invalid_argument("insertion.volume_fraction: asks for more than 2^31 spheres");
    }
  }
  double solid = 0;
  for (double r : rad) solid += 4.0 / 3.0 * kPi * r * r * r;
  const double phi = solid / V;

  InsertionResult res;
  res.requested = rad.size();
  Fill f;
  using M = InsertionOptions::Method;
  const M method = o.method != M::Auto ? o.method : (phi > o.auto_lattice_fraction ? M::Lattice : M::Random);
  if (method == M::Random) {
    f = random_fill(region, rad, o, rng);
    res.method = "random";
    if (o.method == M::Auto && !f.why.empty()) {
      // Fall back from the same state of the generator, so the result is still one per seed.
      Fill g = lattice_fill(region, rad, o, rng);
      if (g.x.size() >= f.x.size()) {
        f = std::move(g);
        res.method = "lattice";
      }
    }
  } else {
    f = lattice_fill(region, rad, o, rng);
    res.method = "lattice";
  }
  res.x = std::move(f.x);
  res.radius = std::move(f.r);
  res.shortfall = f.why;
  if (!res.x.empty())
    sort_spatially(res.x, res.radius, 2 * *std::max_element(res.radius.begin(), res.radius.end()));
  double placed = 0;
  for (double r : res.radius) placed += 4.0 / 3.0 * kPi * r * r * r;
  res.volume_fraction = placed / V;
  return res;
}

std::size_t add_to_world(World& w, const InsertionResult& s, int material, const Vec3& v) {
  const std::size_t first = w.particles().size();
  for (std::size_t i = 0; i < s.x.size(); ++i) w.add_sphere(s.x[i], s.radius[i], material, v);
  return first;
}

Quat random_rotation(std::mt19937_64& rng) {
  const double u1 = u01(rng), u2 = 2 * kPi * u01(rng), u3 = 2 * kPi * u01(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Quat(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
}

std::size_t add_clumps_to_world(World& w, const ClumpTemplate& shape, const InsertionResult& s, int material,
                                std::uint64_t seed, const Vec3& v) {
  if (!(shape.bounding_radius > 0)) throw std::invalid_argument("clump." + shape.name + ": template has no spheres");
  ClumpSet& cs = ClumpSet::of(w);
  const std::size_t first = cs.bodies();
  std::mt19937_64 rng(seed);
  std::map<double, int> made;  // bounding radius -> template index
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double r = s.radius[i];
    auto it = made.find(r);
    if (it == made.end()) it = made.emplace(r, cs.add_template(shape.scaled(r / shape.bounding_radius))).first;
    const int t = it->second;
    cs.add(w, t, material, s.x[i], random_rotation(rng), v);
  }
  return first;
}

}  // namespace regolith
