#pragma once
// Reading back the VTK frames a running AoR test writes (io/vtk: XML PolyData with raw appended
// data, particles_NNNNNN.vtp / walls_NNNNNN.vtp listed in particles.pvd / walls.pvd), so the node
// can publish particles and walls while a simulation runs in this or in a child process.
// Only what io/vtk writes is understood: raw appended Float64 / Int32 / Int64 arrays with a
// UInt64 header, in the byte order of this machine.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace regolith::ros_interface {

struct PolyFrame {
  std::string path;
  double time = 0;                              // FieldData TimeValue
  std::vector<double> points;                   // x, y, z per point
  std::map<std::string, std::vector<double>> point_data;  // e.g. radius
  std::vector<std::int64_t> connectivity;       // Polys (triangles) or Verts
  std::vector<std::int64_t> offsets;
  std::vector<double> cell_wall;                // CellData "wall" (walls only)
  std::size_t size() const { return points.size() / 3; }
};

// Throws std::runtime_error naming the file for anything it cannot parse.
PolyFrame read_vtp(const std::string& path);

// The last frame listed in a .pvd collection (path resolved against the .pvd's folder); nullopt
// when the file is absent or lists no frame.
std::optional<std::string> last_pvd_frame(const std::string& pvd_path);

// The most recently modified file called `name` (e.g. particles.pvd) at most `depth` levels below
// `root`; nullopt when there is none.
std::optional<std::string> newest_file_named(const std::string& root, const std::string& name, int depth = 4);

}  // namespace regolith::ros_interface
