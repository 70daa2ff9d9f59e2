#pragma once
// Triangle-mesh boundary (a hopper from CAD, a wheel, a terrain patch). Triangles are two-sided:
// the contact normal points from the surface towards the sphere centre, so an open plate works
// from both sides and a closed box from inside or outside.
//
// Which closest points are contacts. Each triangle within reach has one closest point to the
// centre: in its face, on an edge or at a vertex. Taking all of them counts a sphere over an edge
// shared by two triangles twice, and over a fan vertex once per triangle. The rule here keeps one
// contact per local minimum of the distance over the whole surface:
//   - a closest point inside a face is kept;
//   - a closest point p on an edge or vertex of triangle T is dropped when another triangle that
//     contains p has its own closest point elsewhere: the distance over a triangle is convex, so
//     that triangle is nearer and p is not a minimum;
//   - closest points that coincide (both triangles of an edge reporting the same point) are kept
//     once, by the lowest triangle index, so the owner does not flicker with rounding.
// "Contains" is geometric (within a tolerance), so STL triangle soups need no vertex welding. At a
// concave edge the shallower overlap of the two faces is dropped, as on a smooth surface.
// The feature id of a contact is its triangle index. The contact history follows a grain across
// the mesh: when its contact moves to a triangle that shares a vertex with the one it was on
// (positions within the tolerance, so soups work too), the world carries the friction and rolling
// springs over (features_adjacent), as one contact sliding on one surface.
//
// The mesh and a uniform grid of its triangles live in the mesh's own frame; motion only updates
// the pose x_world = rotation * x_local + position, so a moving mesh never re-bins its triangles.
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/wall.hpp"

namespace regolith {

class MeshWall : public Wall {
 public:
  // Throws std::invalid_argument for no triangles, an index out of range, a non-finite vertex or
  // a mesh whose triangles all have zero area. Zero-area triangles are kept but never touched.
  // cell_size: edge of the grid cells (0 = about the mean triangle size). Cells of about a
  // particle diameter are fastest when particles are much larger than the triangles.
  explicit MeshWall(SurfaceMesh mesh, double cell_size = 0);

  void find_contacts(const Vec3& c, double r, double range,
                     std::vector<WallContactPoint>& out) const override;
  SurfaceMesh surface(double resolution) const override;  // the triangles, world coordinates
  std::string kind() const override { return "mesh"; }
  bool bounding_sphere(Vec3& centre, double& radius) const override;
  bool history_follows() const override { return true; }
  // Triangles a and b share a vertex (or are the same triangle).
  bool features_adjacent(int a, int b) const override;

  std::size_t triangle_count() const { return mesh_.triangles.size(); }
  std::size_t vertex_count() const { return mesh_.vertices.size(); }
  Vec3 vertex(std::size_t i) const { return rotation_ * mesh_.vertices.at(i) + position_; }
  const SurfaceMesh& local_mesh() const { return mesh_; }  // as given, in the mesh frame
  const Quat& pose_rotation() const { return rotation_; }
  const Vec3& pose_position() const { return position_; }

  void set_cell_size(double h);  // rebuilds the grid; 0 = automatic
  double cell_size() const { return h_; }
  std::array<int, 3> grid_dims() const { return {n_[0], n_[1], n_[2]}; }

 protected:
  void apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) override;
  bool record_body_shape() override;
  void place_body_shape() override;

 private:
  struct Tri {
    Vec3 a, e1, e2, n;   // corner, edges a->b and a->c, unit normal
    Vec3 m1, m2;         // barycentric of q: beta = (q-a).m1, gamma = (q-a).m2
    double i1, i2, i3;   // 1 / squared length of edges a->b, a->c, b->c
    double hb, hg, ha;   // 1 / heights over the edges where beta, gamma, 1-beta-gamma vanish
    Vec3 lo, hi;         // bounding box: a cheap cull before the closest point
    bool degenerate;
  };
  static bool closest(const Tri& t, const Vec3& q, Vec3& p);  // true: p inside the face
  static bool contains(const Tri& t, const Vec3& p, double eps);  // p within eps of t
  void build_grid(double h, std::size_t max_cells);
  std::size_t cell_of(int x, int y, int z) const { return (std::size_t(z) * n_[1] + y) * n_[0] + x; }
  // Index range of the cells that the box [a, b] overlaps (mesh frame); false when none.
  bool cell_range(const Vec3& a, const Vec3& b, int i0[3], int i1[3]) const;

  SurfaceMesh mesh_;
  std::vector<Tri> tris_;
  Quat rotation_ = Quat::Identity();
  Vec3 position_ = Vec3::Zero();
  double tol_scale_ = 0;  // length for the coincidence tolerance (mesh size and position)
  // grid: cell (i,j,k) covers lo_ + h_ [i,i+1) x [j,j+1) x [k,k+1); triangles in CSR lists
  Vec3 lo_ = Vec3::Zero();
  double h_ = 0;
  int n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cell_start_, cell_tris_;
  // the triangles sharing a vertex with each triangle, sorted (CSR)
  std::vector<std::uint32_t> adj_start_, adj_;
  Vec3 local_centre_ = Vec3::Zero();  // bounding sphere, mesh frame
  double local_radius_ = 0;
  Quat body_rotation_ = Quat::Identity();  // the mesh pose relative to the body frame
  Vec3 body_position_ = Vec3::Zero();
  void build_adjacency();
};

}  // namespace regolith
