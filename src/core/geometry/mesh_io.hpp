#pragma once
// Triangle meshes from files, for MeshWall: STL (ASCII and binary) and Wavefront OBJ (v and f
// statements; polygons are triangulated, negative indices count back from the last vertex).
// Errors are std::runtime_error "<path>:<line>: <what>" (binary STL: "<path>: triangle <k> ...").
#include <string>

#include "geometry/wall.hpp"

namespace regolith {

// By extension (.stl or .obj, any case). Coordinates are multiplied by `scale` (> 0), e.g. 1e-3
// for a CAD file in millimetres. STL vertices that are bit-identical are merged into one.
SurfaceMesh load_mesh(const std::string& path, double scale = 1.0);
SurfaceMesh load_stl(const std::string& path, double scale = 1.0);  // detects ASCII / binary
SurfaceMesh load_obj(const std::string& path, double scale = 1.0);

// Writers (round trips, exporting a wall). Binary STL stores floats; the others 17 digits.
void save_stl(const std::string& path, const SurfaceMesh& mesh, bool binary = true);
void save_obj(const std::string& path, const SurfaceMesh& mesh);

// Splits a planar polygon (indices into `vertices`, in order) into triangles of the same winding;
// ear clipping, so concave polygons work. Appends to `out`.
void triangulate_polygon(const std::vector<Vec3>& vertices, const std::vector<int>& polygon,
                         std::vector<std::array<int, 3>>& out);

}  // namespace regolith
