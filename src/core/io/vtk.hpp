#pragma once
// VTK output that ParaView opens directly: particles as POLYDATA vertices with their point data
// (radius, velocity, angular_velocity, force, contacts, id, material), walls as triangle meshes in
// a file of their own, and .pvd collections that give every frame its simulated time.
//
// Two encodings: XML PolyData (.vtp, raw appended binary, the default: compact and exact; the time
// is also a TimeValue field array) and legacy binary (.vtk, big-endian as that format requires;
// time and step as TIME / CYCLE field arrays, and a .vtk.series file lists the frames with times
// for ParaView >= 5.5, whose .pvd reader is meant for XML files).
#include <cstddef>
#include <string>
#include <vector>

namespace regolith {

class World;

enum class VtkFormat { Xml, Legacy };

// One-file writers; the world's clock is stored in the file.
void write_particles_vtp(const World& w, const std::string& path);
void write_particles_legacy(const World& w, const std::string& path);
// resolution: tessellation length of curved walls (m); <= 0 picks twice the largest radius.
// Disabled walls are left out. Cell data: wall (index), force (the wall's total load, N).
void write_walls_vtp(const World& w, const std::string& path, double resolution = 0);
void write_walls_legacy(const World& w, const std::string& path, double resolution = 0);

// Collection file of (time, file) frames; `files` relative to the .pvd's folder.
struct VtkFrame {
  double time;
  std::string file;
};
void write_pvd(const std::string& path, const std::vector<VtkFrame>& frames);
void write_vtk_series(const std::string& path, const std::vector<VtkFrame>& frames);

// A time series in one folder: particles_NNNNNN.{vtp,vtk}, walls_NNNNNN.{vtp,vtk}, and
// particles.pvd / walls.pvd rewritten after every frame, so an interrupted run stays viewable.
class VtkSeries {
 public:
  explicit VtkSeries(std::string folder, VtkFormat format = VtkFormat::Xml, bool walls = true,
                     double wall_resolution = 0);
  void write(const World& w);  // creates the folder on first use; throws std::runtime_error
  std::size_t frames() const { return particle_frames_.size(); }
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
  VtkFormat format_;
  bool walls_;
  double resolution_;
  std::vector<VtkFrame> particle_frames_, wall_frames_;
};

}  // namespace regolith
