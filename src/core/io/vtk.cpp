#include "io/vtk.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "world/world.hpp"

namespace regolith {
namespace fs = std::filesystem;
namespace {

bool host_little_endian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

std::string num(double x) {  // round-trip precision for times in text
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::ofstream open_out(const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error("vtk: cannot open '" + path + "' for writing");
  return f;
}

void close_checked(std::ofstream& f, const std::string& path) {
  f.close();
  if (!f) throw std::runtime_error("vtk: write to '" + path + "' failed (disk full?)");
}

// Everything a frame holds, gathered once so both encodings write the same numbers.
struct ParticleData {
  double time = 0;
  std::uint64_t step = 0;
  std::size_t n = 0;
  std::vector<double> x, radius, v, w, f;
  std::vector<std::int32_t> contacts, material, body;
  std::vector<std::int64_t> id;
  bool has_bodies = false;
};

void put3(std::vector<double>& out, const Vec3& a) {
  out.push_back(a.x());
  out.push_back(a.y());
  out.push_back(a.z());
}

ParticleData gather_particles(const World& w) {
  const Particles& p = w.particles();
  ParticleData d;
  d.time = w.time();
  d.step = w.steps();
  d.n = p.size();
  for (std::size_t i = 0; i < d.n; ++i) {
    put3(d.x, p.x[i]);
    put3(d.v, p.v[i]);
    put3(d.w, p.w[i]);
    put3(d.f, p.f[i]);
    d.radius.push_back(p.radius[i]);
    d.contacts.push_back(p.contacts[i]);
    d.material.push_back(p.material[i]);
    d.body.push_back(p.body[i]);
    d.id.push_back(std::int64_t(p.id[i]));
    d.has_bodies = d.has_bodies || p.body[i] >= 0;
  }
  return d;
}

struct WallData {
  std::vector<double> points, force;
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::int32_t> wall;
  std::size_t npoints() const { return points.size() / 3; }
  std::size_t ncells() const { return wall.size(); }
};

WallData gather_walls(const World& w, double resolution) {
  if (!(resolution > 0)) {
    double rmax = 0;
    for (double r : w.particles().radius) rmax = std::max(rmax, r);
    resolution = rmax > 0 ? 2 * rmax : 1e-3;
  }
  WallData d;
  for (std::size_t k = 0; k < w.walls().size(); ++k) {
    const Wall& wall = *w.walls()[k];
    if (!wall.enabled) continue;
    const SurfaceMesh m = wall.surface(resolution);
    const std::int64_t base = std::int64_t(d.npoints());
    for (const Vec3& v : m.vertices) put3(d.points, v);
    for (const auto& t : m.triangles) {
      for (int c : t) d.connectivity.push_back(base + c);
      d.offsets.push_back(std::int64_t(d.connectivity.size()));
      d.wall.push_back(std::int32_t(k));
      put3(d.force, wall.force);
    }
  }
  return d;
}

// ------------------------------------------------------------------ XML PolyData, raw appended
// Arrays are declared in the header with their offset into the appended block, then the block
// holds for each one a UInt64 byte count followed by the values in host byte order.
class AppendedWriter {
 public:
  template <class T>
  std::string array(const char* type, const char* name, int comps, const std::vector<T>& v) {
    std::ostringstream h;
    h << "<DataArray type=\"" << type << "\"";
    if (name) h << " Name=\"" << name << "\"";
    if (comps > 1) h << " NumberOfComponents=\"" << comps << "\"";
    h << " format=\"appended\" offset=\"" << blob_.size() << "\"/>\n";
    const std::uint64_t bytes = v.size() * sizeof(T);
    append(&bytes, sizeof bytes);
    if (bytes) append(v.data(), bytes);
    return h.str();
  }
  const std::string& blob() const { return blob_; }

 private:
  void append(const void* p, std::size_t n) { blob_.append(static_cast<const char*>(p), n); }
  std::string blob_;
};

void write_vtp(const std::string& path, const std::string& body, const AppendedWriter& a) {
  std::ofstream f = open_out(path);
  f << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\""
    << (host_little_endian() ? "LittleEndian" : "BigEndian") << "\" header_type=\"UInt64\">\n"
    << "<PolyData>\n"
    << body << "</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  f.write(a.blob().data(), std::streamsize(a.blob().size()));
  f << "\n</AppendedData>\n</VTKFile>\n";
  close_checked(f, path);
}

// ------------------------------------------------------------------ legacy, big-endian binary
class BigEndianWriter {
 public:
  explicit BigEndianWriter(std::ofstream& f) : f_(f) {}
  template <class T>
  void values(const std::vector<T>& v) {
    std::vector<char> buf(v.size() * sizeof(T));
    for (std::size_t i = 0; i < v.size(); ++i) {
      char b[sizeof(T)];
      std::memcpy(b, &v[i], sizeof(T));
      if (host_little_endian()) std::reverse(b, b + sizeof(T));
      std::memcpy(buf.data() + i * sizeof(T), b, sizeof(T));
    }
    f_.write(buf.data(), std::streamsize(buf.size()));
    f_ << "\n";  // the reader expects a line break before the next keyword
  }

 private:
  std::ofstream& f_;
};

void legacy_header(std::ofstream& f, const char* title, double time, std::uint64_t step) {
  f << "# vtk DataFile Version 3.0\n" << title << "\nBINARY\nDATASET POLYDATA\n";
  // ParaView takes a TIME field array as the frame's time.
  f << "FIELD FieldData 2\nTIME 1 1 double\n";
  BigEndianWriter(f).values(std::vector<double>{time});
  f << "CYCLE 1 1 int\n";
  BigEndianWriter(f).values(std::vector<std::int32_t>{std::int32_t(step)});
}

template <class T>
std::vector<T> narrow(const std::vector<std::int64_t>& v) {
  return std::vector<T>(v.begin(), v.end());
}

}  // namespace

void write_particles_vtp(const World& w, const std::string& path) {
  const ParticleData d = gather_particles(w);
  std::vector<std::int64_t> conn(d.n), offs(d.n);
  for (std::size_t i = 0; i < d.n; ++i) {
    conn[i] = std::int64_t(i);
    offs[i] = std::int64_t(i + 1);
  }
  AppendedWriter a;
  std::ostringstream b;
  b << "<FieldData>\n" << a.array("Float64", "TimeValue", 1, std::vector<double>{d.time})
    << a.array("Int64", "Step", 1, std::vector<std::int64_t>{std::int64_t(d.step)}) << "</FieldData>\n";
  b << "<Piece NumberOfPoints=\"" << d.n << "\" NumberOfVerts=\"" << d.n
    << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  b << "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n"
    << a.array("Float64", "radius", 1, d.radius) << a.array("Float64", "velocity", 3, d.v)
    << a.array("Float64", "angular_velocity", 3, d.w) << a.array("Float64", "force", 3, d.f)
    << a.array("Int32", "contacts", 1, d.contacts) << a.array("Int64", "id", 1, d.id)
    << a.array("Int32", "material", 1, d.material);
  if (d.has_bodies) b << a.array("Int32", "body", 1, d.body);
  b << "</PointData>\n<Points>\n" << a.array("Float64", nullptr, 3, d.x) << "</Points>\n"
    << "<Verts>\n" << a.array("Int64", "connectivity", 1, conn) << a.array("Int64", "offsets", 1, offs)
    << "</Verts>\n</Piece>\n";
  write_vtp(path, b.str(), a);
}

void write_particles_legacy(const World& w, const std::string& path) {
  const ParticleData d = gather_particles(w);
  std::ofstream f = open_out(path);
  BigEndianWriter be(f);
  legacy_header(f, "regolith particles", d.time, d.step);
  f << "POINTS " << d.n << " double\n";
  be.values(d.x);
  std::vector<std::int32_t> verts;
  verts.reserve(2 * d.n);
  for (std::size_t i = 0; i < d.n; ++i) {
    verts.push_back(1);
    verts.push_back(std::int32_t(i));
  }
  f << "VERTICES " << d.n << " " << 2 * d.n << "\n";
  be.values(verts);
  f << "POINT_DATA " << d.n << "\n";
  f << "SCALARS radius double 1\nLOOKUP_TABLE default\n";
  be.values(d.radius);
  f << "VECTORS velocity double\n";
  be.values(d.v);
  f << "VECTORS angular_velocity double\n";
  be.values(d.w);
  f << "VECTORS force double\n";
  be.values(d.f);
  f << "SCALARS contacts int 1\nLOOKUP_TABLE default\n";
  be.values(d.contacts);
  // Legacy "long" is not portable in width; 32-bit ids cover any particle count that fits memory.
  f << "SCALARS id int 1\nLOOKUP_TABLE default\n";
  be.values(narrow<std::int32_t>(d.id));
  f << "SCALARS material int 1\nLOOKUP_TABLE default\n";
  be.values(d.material);
  if (d.has_bodies) {
    f << "SCALARS body int 1\nLOOKUP_TABLE default\n";
    be.values(d.body);
  }
  close_checked(f, path);
}

void write_walls_vtp(const World& w, const std::string& path, double resolution) {
  const WallData d = gather_walls(w, resolution);
  AppendedWriter a;
  std::ostringstream b;
  b << "<FieldData>\n" << a.array("Float64", "TimeValue", 1, std::vector<double>{w.time()})
    << "</FieldData>\n";
  b << "<Piece NumberOfPoints=\"" << d.npoints() << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\""
    << " NumberOfStrips=\"0\" NumberOfPolys=\"" << d.ncells() << "\">\n";
  b << "<CellData Scalars=\"wall\" Vectors=\"force\">\n" << a.array("Int32", "wall", 1, d.wall)
    << a.array("Float64", "force", 3, d.force) << "</CellData>\n";
  b << "<Points>\n" << a.array("Float64", nullptr, 3, d.points) << "</Points>\n"
    << "<Polys>\n" << a.array("Int64", "connectivity", 1, d.connectivity)
    << a.array("Int64", "offsets", 1, d.offsets) << "</Polys>\n</Piece>\n";
  write_vtp(path, b.str(), a);
}

void write_walls_legacy(const World& w, const std::string& path, double resolution) {
  const WallData d = gather_walls(w, resolution);
  std::ofstream f = open_out(path);
  BigEndianWriter be(f);
  legacy_header(f, "regolith walls", w.time(), w.steps());
  f << "POINTS " << d.npoints() << " double\n";
  be.values(d.points);
  std::vector<std::int32_t> polys;
  polys.reserve(4 * d.ncells());
  for (std::size_t c = 0; c < d.ncells(); ++c) {
    polys.push_back(3);
    for (int k = 0; k < 3; ++k) polys.push_back(std::int32_t(d.connectivity[3 * c + k]));
  }
  f << "POLYGONS " << d.ncells() << " " << 4 * d.ncells() << "\n";
  be.values(polys);
  f << "CELL_DATA " << d.ncells() << "\n";
  f << "SCALARS wall int 1\nLOOKUP_TABLE default\n";
  be.values(d.wall);
  f << "VECTORS force double\n";
  be.values(d.force);
  close_checked(f, path);
}

namespace {
// Written beside the target and renamed over it, so a reader never sees a half-written index.
// (text ends with a newline; write_file_atomically adds its own)
void replace_file(const std::string& path, const std::string& text) {
  const bool nl = !text.empty() && text.back() == '\n';
  write_file_atomically(path, nl ? text.substr(0, text.size() - 1) : text, "vtk");
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}
}  // namespace

void write_pvd(const std::string& path, const std::vector<VtkFrame>& frames) {
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& fr : frames)
    s << "  <DataSet timestep=\"" << num(fr.time) << "\" group=\"\" part=\"0\" file=\""
      << xml_escape(fr.file) << "\"/>\n";
  s << "</Collection>\n</VTKFile>\n";
  replace_file(path, s.str());
}

void write_vtk_series(const std::string& path, const std::vector<VtkFrame>& frames) {
  std::ostringstream s;
  s << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
  for (std::size_t k = 0; k < frames.size(); ++k)
    s << "    { \"name\" : \"" << json_escape(frames[k].file) << "\", \"time\" : " << num(frames[k].time)
      << " }" << (k + 1 < frames.size() ? "," : "") << "\n";
  s << "  ]\n}\n";
  replace_file(path, s.str());
}

VtkSeries::VtkSeries(std::string folder, VtkFormat format, bool walls, double wall_resolution)
    : folder_(std::move(folder)), format_(format), walls_(walls), resolution_(wall_resolution) {
  if (folder_.empty()) throw std::invalid_argument("output.folder: must not be empty");
}

void VtkSeries::write(const World& w) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw std::runtime_error("vtk: cannot create folder '" + folder_ + "': " + ec.message());
  const bool xml = format_ == VtkFormat::Xml;
  const char* ext = xml ? ".vtp" : ".vtk";
  char idx[32];
  std::snprintf(idx, sizeof idx, "%06zu", particle_frames_.size());
  const std::string pname = std::string("particles_") + idx + ext;
  const fs::path dir(folder_);
  if (xml) write_particles_vtp(w, (dir / pname).string());
  else write_particles_legacy(w, (dir / pname).string());
  particle_frames_.push_back({w.time(), pname});
  write_pvd((dir / "particles.pvd").string(), particle_frames_);
  if (!xml) write_vtk_series((dir / "particles.vtk.series").string(), particle_frames_);
  if (walls_ && !w.walls().empty()) {
    const std::string wname = std::string("walls_") + idx + ext;
    if (xml) write_walls_vtp(w, (dir / wname).string(), resolution_);
    else write_walls_legacy(w, (dir / wname).string(), resolution_);
    wall_frames_.push_back({w.time(), wname});
    write_pvd((dir / "walls.pvd").string(), wall_frames_);
    if (!xml) write_vtk_series((dir / "walls.vtk.series").string(), wall_frames_);
  }
}

}  // namespace regolith
