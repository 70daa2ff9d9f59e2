#include "geometry/mesh_wall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace regolith {

MeshWall::MeshWall(SurfaceMesh mesh, double cell_size) : mesh_(std::move(mesh)) {
  if (mesh_.triangles.empty()) throw std::invalid_argument("mesh: no triangles");
  for (std::size_t i = 0; i < mesh_.vertices.size(); ++i)
    if (!mesh_.vertices[i].allFinite())
      throw std::invalid_argument("mesh: vertex " + std::to_string(i) + " is not finite");
  const int nv = int(mesh_.vertices.size());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  tris_.resize(mesh_.triangles.size());
  std::size_t usable = 0;
  for (std::size_t k = 0; k < mesh_.triangles.size(); ++k) {
    const auto& ix = mesh_.triangles[k];
    for (int j : ix)
      if (j < 0 || j >= nv)
        throw std::invalid_argument("mesh: triangle " + std::to_string(k) + " refers to vertex " +
                                    std::to_string(j) + " of " + std::to_string(nv));
    const Vec3 &a = mesh_.vertices[ix[0]], &b = mesh_.vertices[ix[1]], &c = mesh_.vertices[ix[2]];
    Tri& t = tris_[k];
    t.a = a;
    t.e1 = b - a;
    t.e2 = c - a;
    const Vec3 n = t.e1.cross(t.e2);
    const double nn = n.squaredNorm();
    const double longest = std::max({t.e1.squaredNorm(), t.e2.squaredNorm(), (c - b).squaredNorm()});
    // zero area relative to its own size: a sliver or a repeated vertex has no face to touch
    t.degenerate = !(nn > 1e-24 * longest * longest);
    if (t.degenerate) continue;
    ++usable;
    t.n = n / std::sqrt(nn);
    t.m1 = t.e2.cross(n) / nn;
    t.m2 = n.cross(t.e1) / nn;
    t.i1 = 1 / t.e1.squaredNorm();
    t.i2 = 1 / t.e2.squaredNorm();
    t.i3 = 1 / (c - b).squaredNorm();
    const double twice_area = std::sqrt(nn);
    t.hb = t.e2.norm() / twice_area;
    t.hg = t.e1.norm() / twice_area;
    t.ha = (c - b).norm() / twice_area;
    t.lo = a.cwiseMin(b).cwiseMin(c);
    t.hi = a.cwiseMax(b).cwiseMax(c);
    lo = lo.cwiseMin(t.lo);
    hi = hi.cwiseMax(t.hi);
  }
  if (usable == 0) throw std::invalid_argument("mesh: every triangle has zero area");
  tol_scale_ = (hi - lo).norm() + std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  origin = 0.5 * (lo + hi);  // torque and rotation about the box centre unless the user says so
  local_centre_ = origin;
  local_radius_ = 0.5 * (hi - lo).norm();
  set_cell_size(cell_size);
  build_adjacency();
}

// Vertices are welded by position (within the coincidence tolerance), so that an STL soup, whose
// triangles each carry their own corners, has the same neighbours as an indexed mesh.
void MeshWall::build_adjacency() {
  const std::size_t ntri = tris_.size(), nc = 3 * ntri;
  std::vector<Vec3> corner(nc);
  for (std::size_t k = 0; k < ntri; ++k)
    for (int j = 0; j < 3; ++j) corner[3 * k + j] = mesh_.vertices[mesh_.triangles[k][j]];
  std::vector<std::uint32_t> order(nc);
  for (std::size_t i = 0; i < nc; ++i) order[i] = std::uint32_t(i);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = corner[a], &q = corner[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  const double tol = 1e-9 * tol_scale_;
  std::vector<std::uint32_t> weld(nc, ~std::uint32_t(0));
  std::uint32_t ids = 0;
  for (std::size_t a = 0; a < nc; ++a) {
    const std::uint32_t i = order[a];
    if (weld[i] != ~std::uint32_t(0)) continue;
    weld[i] = ids;
    for (std::size_t b = a + 1; b < nc && corner[order[b]].x() - corner[i].x() <= tol; ++b) {
      const std::uint32_t j = order[b];
      if (weld[j] == ~std::uint32_t(0) && (corner[j] - corner[i]).cwiseAbs().maxCoeff() <= tol) weld[j] = ids;
    }
    ++ids;
  }
  // welded vertex -> triangles, then each triangle's neighbours through its three vertices
  std::vector<std::uint32_t> vstart(ids + 1, 0), vtri(nc);
  for (std::size_t c = 0; c < nc; ++c) ++vstart[weld[c] + 1];
  for (std::uint32_t v = 0; v < ids; ++v) vstart[v + 1] += vstart[v];
  std::vector<std::uint32_t> fill(vstart.begin(), vstart.end() - 1);
  for (std::size_t c = 0; c < nc; ++c) vtri[fill[weld[c]]++] = std::uint32_t(c / 3);
  adj_start_.assign(ntri + 1, 0);
  adj_.clear();
  std::vector<std::uint32_t> near;
  for (std::size_t k = 0; k < ntri; ++k) {
    near.clear();
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t v = weld[3 * k + j];
      near.insert(near.end(), vtri.begin() + vstart[v], vtri.begin() + vstart[v + 1]);
    }
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    adj_.insert(adj_.end(), near.begin(), near.end());
    adj_start_[k + 1] = std::uint32_t(adj_.size());
  }
}

bool MeshWall::features_adjacent(int a, int b) const {
  if (a < 0 || b < 0 || std::size_t(a) >= tris_.size() || std::size_t(b) >= tris_.size()) return false;
  return std::binary_search(adj_.begin() + adj_start_[a], adj_.begin() + adj_start_[a + 1], std::uint32_t(b));
}

bool MeshWall::bounding_sphere(Vec3& centre, double& radius) const {
  centre = rotation_ * local_centre_ + position_;
  radius = local_radius_;
  return true;
}

bool MeshWall::record_body_shape() {
  const Quat inv = orientation.conjugate();
  body_rotation_ = (inv * rotation_).normalized();
  body_position_ = inv * (position_ - origin);
  return true;
}

void MeshWall::place_body_shape() {
  rotation_ = (orientation * body_rotation_).normalized();
  position_ = origin + orientation * body_position_;
}

void MeshWall::set_cell_size(double h) {
  if (!(h >= 0 && std::isfinite(h))) throw std::invalid_argument("mesh: cell size must be >= 0");
  const std::size_t ntri = tris_.size();
  if (h > 0) {
    build_grid(h, std::size_t(1) << 24);
    return;
  }
  double sum = 0;
  std::size_t count = 0;
  for (const Tri& t : tris_) {
    if (t.degenerate) continue;
    sum += (t.hi - t.lo).maxCoeff();
    ++count;
  }
  build_grid(sum / double(count), std::clamp<std::size_t>(8 * ntri, 4096, std::size_t(1) << 22));
}

void MeshWall::build_grid(double h, std::size_t max_cells) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Tri& t : tris_) {
    if (t.degenerate) continue;
    lo = lo.cwiseMin(t.lo);
    hi = hi.cwiseMax(t.hi);
  }
  const double diag = (hi - lo).norm();
  h = std::max(h, 1e-9 * diag);
  if (!(h > 0)) h = 1;  // every usable triangle in one point cannot happen; keep h sane anyway
  // A flat plate has zero thickness: pad so that every vertex is strictly inside a cell.
  double cells;
  for (;;) {
    const Vec3 pad = Vec3::Constant(1e-6 * h);
    lo_ = lo - pad;
    cells = 1;
    for (int k = 0; k < 3; ++k) {
      n_[k] = int(std::min(std::floor((hi[k] + pad[k] - lo_[k]) / h) + 1, 1e7));
      cells *= n_[k];
    }
    if (cells <= double(max_cells)) break;
    h *= 1.25;  // too many cells for the memory this mesh deserves: coarsen
  }
  h_ = h;
  const std::size_t ncell = std::size_t(cells);
  cell_start_.assign(ncell + 1, 0);
  // Two passes over the same conservative cover (triangle box, then cells its plane crosses):
  // count, then fill the compressed lists.
  auto cover = [&](std::uint32_t id, auto&& visit) {
    const Tri& t = tris_[id];
    int i0[3], i1[3];
    for (int k = 0; k < 3; ++k) {
      i0[k] = std::clamp(int(std::floor((t.lo[k] - lo_[k]) / h_)), 0, n_[k] - 1);
      i1[k] = std::clamp(int(std::floor((t.hi[k] - lo_[k]) / h_)), 0, n_[k] - 1);
    }
    // the cell box touches the triangle's plane iff the centre is within the box's projected
    // half-width of it
    const double half = 0.5 * h_ * t.n.cwiseAbs().sum() * (1 + 1e-9);
    for (int z = i0[2]; z <= i1[2]; ++z)
      for (int y = i0[1]; y <= i1[1]; ++y)
        for (int x = i0[0]; x <= i1[0]; ++x) {
          const Vec3 centre = lo_ + h_ * Vec3(x + 0.5, y + 0.5, z + 0.5);
          if (std::fabs((centre - t.a).dot(t.n)) > half) continue;
          visit(cell_of(x, y, z));
        }
  };
  for (std::uint32_t id = 0; id < tris_.size(); ++id)
    if (!tris_[id].degenerate) cover(id, [&](std::size_t cell) { ++cell_start_[cell + 1]; });
  for (std::size_t i = 0; i < ncell; ++i) cell_start_[i + 1] += cell_start_[i];
  cell_tris_.assign(cell_start_[ncell], 0);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t id = 0; id < tris_.size(); ++id)
    if (!tris_[id].degenerate) cover(id, [&](std::size_t cell) { cell_tris_[fill[cell]++] = id; });
}

bool MeshWall::closest(const Tri& t, const Vec3& q, Vec3& p) {
  const Vec3 w = q - t.a;
  const double beta = w.dot(t.m1), gamma = w.dot(t.m2);
  if (beta >= 0 && gamma >= 0 && beta + gamma <= 1) {
    p = q - w.dot(t.n) * t.n;  // the foot on the plane
    return true;
  }
  // Outside the face the nearest point is on the boundary: the nearest of the three clamped
  // edge projections (a clamped end is a vertex).
  double best = std::numeric_limits<double>::infinity();
  auto edge = [&](const Vec3& o, const Vec3& e, double inv) {
    const double s = std::clamp((q - o).dot(e) * inv, 0.0, 1.0);
    const Vec3 x = o + s * e;
    const double d2 = (q - x).squaredNorm();
    if (d2 < best) { best = d2; p = x; }
  };
  edge(t.a, t.e1, t.i1);
  edge(t.a, t.e2, t.i2);
  edge(t.a + t.e1, t.e2 - t.e1, t.i3);
  return false;
}

bool MeshWall::contains(const Tri& t, const Vec3& p, double eps) {
  const Vec3 w = p - t.a;
  if (std::fabs(w.dot(t.n)) > eps) return false;
  // barycentric coordinates scaled by the heights are distances to the edge lines
  const double beta = w.dot(t.m1), gamma = w.dot(t.m2);
  return beta >= -eps * t.hb && gamma >= -eps * t.hg && 1 - beta - gamma >= -eps * t.ha;
}

bool MeshWall::cell_range(const Vec3& a, const Vec3& b, int i0[3], int i1[3]) const {
  for (int k = 0; k < 3; ++k) {
    const double lo = (a[k] - lo_[k]) / h_, hi = (b[k] - lo_[k]) / h_;
    if (!(hi >= 0 && lo < n_[k])) return false;  // misses the grid (or NaN)
    i0[k] = std::max(0, int(std::floor(lo)));
    i1[k] = std::min(n_[k] - 1, int(std::floor(hi)));
  }
  return true;
}

void MeshWall::find_contacts(const Vec3& c, double r, double range,
                             std::vector<WallContactPoint>& out) const {
  const double reach = r + range;
  if (!(reach > 0)) return;
  const Vec3 q = rotation_.conjugate() * (c - position_);  // centre in the mesh frame
  int i0[3], i1[3];
  if (!cell_range(q - Vec3::Constant(reach), q + Vec3::Constant(reach), i0, i1)) return;
  // Scratch per thread: World calls this from an OpenMP loop.
  struct Hit {
    Vec3 p;
    double d;
    std::uint32_t tri;
    bool face;
  };
  thread_local std::vector<std::uint32_t> cand;
  thread_local std::vector<Hit> hits;
  thread_local std::vector<std::size_t> kept, order;
  cand.clear();
  for (int z = i0[2]; z <= i1[2]; ++z)
    for (int y = i0[1]; y <= i1[1]; ++y)
      for (int x = i0[0]; x <= i1[0]; ++x) {
        const std::size_t cell = cell_of(x, y, z);
        for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const Tri& t = tris_[cell_tris_[k]];
          // squared distance from q to the triangle's box: most grid neighbours end here
          const Vec3 out_of_box = (t.lo - q).cwiseMax(q - t.hi).cwiseMax(0.0);
          if (out_of_box.squaredNorm() < reach * reach) cand.push_back(cell_tris_[k]);
        }
      }
  if (cand.empty()) return;
  std::sort(cand.begin(), cand.end());  // triangle order makes the owner of a shared point fixed
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  hits.clear();
  for (std::uint32_t id : cand) {
    Vec3 p;
    const bool face = closest(tris_[id], q, p);
    const double d2 = (q - p).squaredNorm();
    if (d2 < reach * reach) hits.push_back({p, std::sqrt(d2), id, face});
  }
  if (hits.empty()) return;
  // Points closer than this are one point: well above rounding at the mesh's coordinates, well
  // below any physical length of the contact.
  const double eps = 1e-9 * r + 1e-12 * tol_scale_, eps2 = eps * eps;
  // An edge or vertex point p is no minimum when a triangle containing p has its own closest
  // point elsewhere; that triangle is then not farther than p, so the hits are scanned nearest
  // first and only up to p's distance.
  order.clear();
  for (std::size_t i = 0; i < hits.size(); ++i) order.push_back(i);
  std::sort(order.begin(), order.end(), [](std::size_t a, std::size_t b) { return hits[a].d < hits[b].d; });
  auto on_nearer_triangle = [&](const Hit& h) {
    for (std::size_t j : order) {
      const Hit& o = hits[j];
      if (o.d > h.d + eps) break;
      if (o.tri == h.tri || (o.p - h.p).squaredNorm() <= eps2) continue;  // same point: dedup below
      const Tri& t = tris_[o.tri];
      if (((t.lo - h.p).array() > eps).any() || ((h.p - t.hi).array() > eps).any()) continue;
      if (contains(t, h.p, eps)) return true;
    }
    return false;
  };
  // Coincident points go to the lowest triangle index (hits are in triangle order), whatever
  // region each triangle found: the owner, and so the contact history, does not flicker when
  // rounding moves the point across a shared edge.
  kept.clear();
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const Hit& h = hits[i];
    bool keep = h.face || !on_nearer_triangle(h);
    for (std::size_t k : kept)
      if (keep && (hits[k].p - h.p).squaredNorm() <= eps2) keep = false;
    if (keep) kept.push_back(i);
  }
  for (std::size_t k : kept) {
    const Hit& h = hits[k];
    const Tri& t = tris_[h.tri];
    Vec3 n;
    double d;
    if (h.face) {
      const double sd = (q - t.a).dot(t.n);
      d = std::fabs(sd);
      n = sd >= 0 ? t.n : Vec3(-t.n);
    } else {
      d = h.d;
      n = d > eps ? Vec3((q - h.p) / d) : t.n;
    }
    if (d - r >= range) continue;
    out.push_back({rotation_ * h.p + position_, rotation_ * n, d, int(h.tri)});
  }
}

SurfaceMesh MeshWall::surface(double) const {
  SurfaceMesh m;
  m.vertices.reserve(mesh_.vertices.size());
  for (const Vec3& v : mesh_.vertices) m.vertices.push_back(rotation_ * v + position_);
  m.triangles = mesh_.triangles;
  return m;
}

void MeshWall::apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) {
  // x' = pivot + R (x - pivot) + T for x = R0 x_local + p0 gives R R0 x_local + (pivot + R(p0 -
  // pivot) + T): compose the pose, leave the mesh and its grid alone.
  position_ = pivot + rotation * (position_ - pivot) + translation;
  rotation_ = (rotation * rotation_).normalized();
}

}  // namespace regolith
