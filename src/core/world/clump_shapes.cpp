#include "world/clump_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith {
namespace {

std::vector<Vec3> layout(const Vec3& box, double d, int mb, int mc) {
  const double a = box.x(), b = box.y(), c = box.z();
  std::vector<Vec3> p;
  if (mb * mc == 1) return {0.5 * box};
  for (int k = 0; k < mc; ++k) {
    const double z = mc == 1 ? 0.5 * c : 0.5 * d + k * (c - d) / (mc - 1);
    for (int j = 0; j < mb; ++j) {
      const double y = mb >= 2 ? 0.5 * d + j * (b - d) / (mb - 1) : (k % 2 == 0 ? 0.5 * d : b - 0.5 * d);
      const double x = (j + k) % 2 == 0 ? 0.5 * d : a - 0.5 * d;
      p.emplace_back(x, y, z);
    }
  }
  return p;
}

// Overlap graph connected (touching counts)?
bool connected(const std::vector<Vec3>& p, double d) {
  std::vector<char> seen(p.size(), 0);
  std::vector<std::size_t> stack{0};
  seen[0] = 1;
  std::size_t count = 1;
  const double lim = d * (1 + 1e-9);
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    for (std::size_t j = 0; j < p.size(); ++j)
      if (!seen[j] && (p[i] - p[j]).norm() <= lim) {
        seen[j] = 1;
        ++count;
        stack.push_back(j);
      }
  }
  return count == p.size();
}

double density(const Vec3& box, double d, int mb, int mc, int res) {
  const auto p = layout(box, d, mb, mc);
  return union_mass_properties(p, std::vector<double>(p.size(), 0.5 * d), res).volume / box.prod();
}

struct Candidate {
  int mb, mc;
};

std::vector<Candidate> candidates(ShapeClass cls, const Vec3& box, int nmax) {
  std::vector<Candidate> out;
  const bool cube = box.x() == box.y() && box.y() == box.z();
  switch (cls) {
    case ShapeClass::SphereLike:
      if (cube) out.push_back({1, 1});
      for (int m = 2; m * m <= nmax; ++m) out.push_back({m, m});
      break;
    case ShapeClass::Elongated:
      for (int m = 2; m <= nmax; ++m) out.push_back({1, m});
      break;
    case ShapeClass::Flat:
      for (int m = 2; m * m <= nmax; ++m) {
        out.push_back({m, m});
        if (m * (m + 1) <= nmax) out.push_back({m, m + 1});
      }
      break;
    case ShapeClass::General: {
      for (int mc = 2; mc <= nmax; ++mc)
        for (int mb = 1; mb <= mc && mb * mc <= nmax; ++mb) out.push_back({mb, mc});
      const double want = std::log(box.z() / box.y());
      std::stable_sort(out.begin(), out.end(), [&](const Candidate& p, const Candidate& q) {
        if (p.mb * p.mc != q.mb * q.mc) return p.mb * p.mc < q.mb * q.mc;
        return std::fabs(std::log(double(p.mc) / p.mb) - want) < std::fabs(std::log(double(q.mc) / q.mb) - want);
      });
      break;
    }
  }
  return out;
}

}  // namespace

const char* shape_class_name(ShapeClass c) {
  switch (c) {
    case ShapeClass::SphereLike: return "sphere_like";
    case ShapeClass::Elongated: return "elongated";
    case ShapeClass::Flat: return "flat";
    case ShapeClass::General: return "general";
  }
  return "?";
}

ShapeClass classify_box(double a, double b, double c, double q) {
  if (!(a > 0 && std::isfinite(a) && std::isfinite(c)) || !(a <= b && b <= c))
    throw std::invalid_argument("clump_shape.box: needs 0 < a <= b <= c, got " + std::to_string(a) + ", " +
                                std::to_string(b) + ", " + std::to_string(c));
  if (!(q >= 1 && std::isfinite(q))) throw std::invalid_argument("clump_shape.equal_ratio: must be >= 1");
  const bool ab = b / a <= q, bc = c / b <= q;
  if (ab && bc) return ShapeClass::SphereLike;
  if (ab) return ShapeClass::Elongated;
  if (bc) return ShapeClass::Flat;
  return ShapeClass::General;
}

ShapeModel make_shape_model(double a, double b, double c, const ShapeOptions& o, const std::string& name) {
  const ShapeClass cls = classify_box(a, b, c, o.equal_ratio);
  if (!(o.packing_density > 0 && o.packing_density < 1))
    throw std::invalid_argument("clump_shape.packing_density: must lie in (0, 1)");
  if (!(o.tolerance > 0)) throw std::invalid_argument("clump_shape.tolerance: must be > 0");
  if (o.max_spheres < 1) throw std::invalid_argument("clump_shape.max_spheres: must be >= 1");
  const Vec3 box(a, b, c);
  const double phi = o.packing_density;
  std::ostringstream tried;
  int shown = 0;
  for (const Candidate& k : candidates(cls, box, o.max_spheres)) {
    double d_lo = a, d = -1;
    if (k.mb * k.mc > 1) {
      if (!connected(layout(box, a, k.mb, k.mc), a)) continue;
      // Connectivity only improves with d (spheres grow, centres close in): bisect its onset.
      double lo = 0, hi = a;
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (lo + hi);
        (connected(layout(box, m, k.mb, k.mc), m) ? hi : lo) = m;
      }
      d_lo = hi;
    }
    const int K = k.mb * k.mc > 1 ? 17 : 1;
    std::vector<double> ds(K), g(K);
    for (int i = 0; i < K; ++i) {
      ds[i] = K > 1 ? d_lo + (a - d_lo) * i / (K - 1) : a;
      g[i] = density(box, ds[i], k.mb, k.mc, o.search_resolution) - phi;
    }
    // The largest diameter that matches: scan down for a sign change, then bisect.
    for (int i = K - 1; i > 0 && d < 0; --i) {
      if ((g[i] >= 0) == (g[i - 1] >= 0)) continue;
      double lo = ds[i - 1], hi = ds[i];
      const bool rising = g[i] > g[i - 1];
      for (int it = 0; it < 40; ++it) {
        const double m = 0.5 * (lo + hi);
        const bool above = density(box, m, k.mb, k.mc, o.search_resolution) > phi;
        ((above == rising) ? hi : lo) = m;
      }
      d = 0.5 * (lo + hi);
    }
    if (d < 0) {
      const int best = int(std::min_element(g.begin(), g.end(), [](double x, double y) {
                             return std::fabs(x) < std::fabs(y);
                           }) - g.begin());
      if (std::fabs(g[best]) <= o.tolerance) d = ds[best];
    }
    if (d < 0) {
      if (shown++ < 6) {
        const auto mm = std::minmax_element(g.begin(), g.end());
        tried << " " << k.mb << "x" << k.mc << ": " << *mm.first + phi << ".." << *mm.second + phi << ";";
      }
      continue;
    }
    ShapeModel m;
    m.shape_class = cls;
    m.box = box;
    m.diameter = d;
    m.mb = k.mb;
    m.mc = k.mc;
    m.centres = layout(box, d, k.mb, k.mc);
    m.tmpl = ClumpTemplate::from_spheres(name.empty() ? shape_class_name(cls) : name, m.centres,
                                         std::vector<double>(m.centres.size(), 0.5 * d), o.resolution);
    m.packing_density = m.tmpl.volume / box.prod();
    return m;
  }
  std::ostringstream msg;
  msg << "clump_shape.packing_density: " << phi << " cannot be matched by a " << shape_class_name(cls)
      << " model of at most " << o.max_spheres << " spheres in the box " << a << " x " << b << " x " << c
      << " (densities reachable:" << tried.str() << ")";
  throw std::invalid_argument(msg.str());
}

}  // namespace regolith
