#include "vtp_frames.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace regolith::ros_interface {
namespace fs = std::filesystem;
namespace {

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto p = tag.find(key);
  if (p == std::string::npos) return "";
  const auto b = p + key.size();
  const auto e = tag.find('"', b);
  return e == std::string::npos ? "" : tag.substr(b, e - b);
}

struct ArrayRef {
  std::string section;  // FieldData, PointData, CellData, Points, Verts, Polys
  std::string name, type;
  std::size_t offset = 0;
};

template <class T>
std::vector<double> as_doubles(const char* data, std::size_t bytes) {
  std::vector<double> out(bytes / sizeof(T));
  for (std::size_t i = 0; i < out.size(); ++i) {
    T v;
    std::memcpy(&v, data + i * sizeof(T), sizeof(T));
    out[i] = double(v);
  }
  return out;
}

}  // namespace

PolyFrame read_vtp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("vtp: cannot open '" + path + "'");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto app = text.find("<AppendedData");
  if (app == std::string::npos) throw std::runtime_error("vtp: '" + path + "' has no AppendedData");
  const auto underscore = text.find('_', text.find('>', app));
  if (underscore == std::string::npos) throw std::runtime_error("vtp: '" + path + "': no appended block");
  const char* blob = text.data() + underscore + 1;
  const std::size_t blob_size = text.size() - underscore - 1;
  if (text.find("byte_order=\"BigEndian\"") != std::string::npos) {
    const std::uint16_t one = 1;
    unsigned char b;
    std::memcpy(&b, &one, 1);
    if (b == 1) throw std::runtime_error("vtp: '" + path + "' is big-endian");
  }

  std::vector<ArrayRef> arrays;
  std::string section;
  std::size_t pos = 0;
  const std::string header = text.substr(0, app);
  while ((pos = header.find('<', pos)) != std::string::npos) {
    const auto end = header.find('>', pos);
    if (end == std::string::npos) break;
    const std::string tag = header.substr(pos, end - pos + 1);
    pos = end;
    for (const char* s : {"FieldData", "PointData", "CellData", "Points", "Verts", "Polys"}) {
      if (tag.rfind(std::string("<") + s, 0) == 0 &&
          (tag.size() > std::strlen(s) + 1) && (tag[std::strlen(s) + 1] == '>' || tag[std::strlen(s) + 1] == ' '))
        section = s;
    }
    if (tag.rfind("<DataArray", 0) == 0) {
      ArrayRef a;
      a.section = section;
      a.name = attribute(tag, "Name");
      a.type = attribute(tag, "type");
      try {
        a.offset = std::stoull(attribute(tag, "offset"));
      } catch (const std::exception&) {
        throw std::runtime_error("vtp: '" + path + "': DataArray without a numeric offset");
      }
      arrays.push_back(a);
    }
  }

  PolyFrame frame;
  frame.path = path;
  for (const ArrayRef& a : arrays) {
    if (a.offset + 8 > blob_size) throw std::runtime_error("vtp: '" + path + "': truncated (array " + a.name + ")");
    std::uint64_t bytes;
    std::memcpy(&bytes, blob + a.offset, 8);
    if (a.offset + 8 + bytes > blob_size) throw std::runtime_error("vtp: '" + path + "': truncated (array " + a.name + ")");
    const char* d = blob + a.offset + 8;
    std::vector<double> v;
    if (a.type == "Float64") v = as_doubles<double>(d, bytes);
    else if (a.type == "Float32") v = as_doubles<float>(d, bytes);
    else if (a.type == "Int32") v = as_doubles<std::int32_t>(d, bytes);
    else if (a.type == "Int64") v = as_doubles<std::int64_t>(d, bytes);
    else if (a.type == "UInt8") v = as_doubles<std::uint8_t>(d, bytes);
    else continue;
    if (a.section == "Points") frame.points = std::move(v);
    else if (a.section == "PointData") frame.point_data[a.name] = std::move(v);
    else if (a.section == "CellData" && a.name == "wall") frame.cell_wall = std::move(v);
    else if (a.section == "FieldData" && a.name == "TimeValue" && !v.empty()) frame.time = v[0];
    else if ((a.section == "Polys" || a.section == "Verts") && a.name == "connectivity")
      frame.connectivity.assign(v.begin(), v.end());
    else if ((a.section == "Polys" || a.section == "Verts") && a.name == "offsets")
      frame.offsets.assign(v.begin(), v.end());
  }
  if (frame.points.size() % 3 != 0) throw std::runtime_error("vtp: '" + path + "': points not in triples");
  return frame;
}

std::optional<std::string> last_pvd_frame(const std::string& pvd_path) {
  std::ifstream f(pvd_path);
  if (!f) return std::nullopt;
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto p = text.rfind("<DataSet");
  if (p == std::string::npos) return std::nullopt;
  const auto e = text.find('>', p);
  const std::string file = attribute(text.substr(p, e - p), "file");
  if (file.empty()) return std::nullopt;
  return (fs::path(pvd_path).parent_path() / file).string();
}

std::optional<std::string> newest_file_named(const std::string& root, const std::string& name, int depth) {
  std::error_code ec;
  if (root.empty() || !fs::is_directory(root, ec)) return std::nullopt;
  std::optional<std::string> best;
  fs::file_time_type best_time{};
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end;
  for (; it != end && !ec; it.increment(ec)) {
    if (it.depth() > depth) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->path().filename() != name) continue;
    const auto t = fs::last_write_time(it->path(), ec);
    if (ec) {
      ec.clear();
      continue;
    }
    if (!best || t > best_time) {
      best = it->path().string();
      best_time = t;
    }
  }
  return best;
}

}  // namespace regolith::ros_interface
