#include "geometry/mesh_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

namespace regolith {
namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open for reading");
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

void check_scale(double scale) {
  if (!(scale > 0 && std::isfinite(scale)))
    throw std::invalid_argument("mesh scale: must be a positive number");
}

// from_chars: locale-independent (a ROS node may run under a locale with decimal commas).
bool to_double(std::string_view s, double& v) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

bool to_long(std::string_view s, long& v) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string quoted(std::string_view s) {
  std::string q(s.substr(0, 40));
  for (char& ch : q)
    if (!std::isprint(static_cast<unsigned char>(ch))) ch = '?';
  return "'" + q + (s.size() > 40 ? "...'" : "'");
}

// Whitespace-separated words with the line each starts on.
class Lexer {
 public:
  explicit Lexer(const std::string& s) : s_(s) {}
  bool next(std::string_view& tok) {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= s_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    tok = std::string_view(s_).substr(start, pos_ - start);
    tok_line_ = line_;
    return true;
  }
  void skip_line() {  // the rest of the current token's line (a solid's name)
    while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
  }
  std::size_t line() const { return tok_line_; }
  std::size_t end_line() const { return line_; }

 private:
  const std::string& s_;
  std::size_t pos_ = 0, line_ = 1, tok_line_ = 1;
};

// Merges bit-identical points (STL lists every triangle's corners separately).
class Welder {
 public:
  explicit Welder(SurfaceMesh& m) : m_(m) {}
  int add(const Vec3& p) {
    const Key k{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};  // + 0.0 turns -0 into +0
    auto [it, fresh] = index_.try_emplace(k, int(m_.vertices.size()));
    if (fresh) m_.vertices.push_back(p);
    return it->second;
  }

 private:
  using Key = std::array<double, 3>;
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 1469598103934665603ull;
      for (double d : k) {
        std::uint64_t b;
        std::memcpy(&b, &d, 8);
        h = (h ^ b) * 1099511628211ull;
      }
      return h;
    }
  };
  SurfaceMesh& m_;
  std::unordered_map<Key, int, Hash> index_;
};

void add_triangle(SurfaceMesh& m, int a, int b, int c) {
  if (a != b && b != c && a != c) m.triangles.push_back({a, b, c});  // repeated corner: no face
}

SurfaceMesh parse_ascii_stl(const std::string& path, const std::string& s, double scale) {
  SurfaceMesh m;
  Welder weld(m);
  Lexer lx(s);
  std::string_view tok;
  auto expect = [&](std::string_view word) {
    if (!lx.next(tok)) fail(path, lx.end_line(), "unexpected end of file, expected '" + std::string(word) + "'");
    if (tok != word) fail(path, lx.line(), "expected '" + std::string(word) + "', got " + quoted(tok));
  };
  auto number = [&](const char* what) {
    if (!lx.next(tok)) fail(path, lx.end_line(), std::string("unexpected end of file in ") + what);
    double v;
    if (!to_double(tok, v)) fail(path, lx.line(), std::string("bad number ") + quoted(tok) + " in " + what);
    return v;
  };
  expect("solid");
  lx.skip_line();
  std::vector<int> corners;
  for (;;) {
    if (!lx.next(tok)) fail(path, lx.end_line(), "unexpected end of file, expected 'endsolid'");
    if (tok == "endsolid") {
      lx.skip_line();
      if (!lx.next(tok)) break;  // several solids may follow each other
      if (tok != "solid") fail(path, lx.line(), "expected 'solid' after 'endsolid', got " + quoted(tok));
      lx.skip_line();
      continue;
    }
    if (tok != "facet") fail(path, lx.line(), "expected 'facet' or 'endsolid', got " + quoted(tok));
    const std::size_t facet_line = lx.line();
    expect("normal");
    for (int k = 0; k < 3; ++k) number("facet normal");  // recomputed from the corners
    expect("outer");
    expect("loop");
    corners.clear();
    for (;;) {
      if (!lx.next(tok)) fail(path, lx.end_line(), "unexpected end of file, expected 'endloop'");
      if (tok == "endloop") break;
      if (tok != "vertex") fail(path, lx.line(), "expected 'vertex' or 'endloop', got " + quoted(tok));
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = scale * number("vertex");
      corners.push_back(weld.add(p));
    }
    if (corners.size() < 3)
      fail(path, facet_line, "facet with " + std::to_string(corners.size()) + " vertices");
    expect("endfacet");
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)  // (non-standard) polygon loops: a fan
      add_triangle(m, corners[0], corners[k], corners[k + 1]);
  }
  return m;
}

std::uint32_t le32(const std::string& s, std::size_t at) {
  const auto* b = reinterpret_cast<const unsigned char*>(s.data() + at);
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
         std::uint32_t(b[3]) << 24;
}

float lefloat(const std::string& s, std::size_t at) {
  const std::uint32_t u = le32(s, at);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

SurfaceMesh parse_binary_stl(const std::string& path, const std::string& s, double scale) {
  const std::uint32_t n = le32(s, 80);
  const std::uint64_t need = 84 + 50ull * n;
  if (s.size() != need)
    throw std::runtime_error(path + ": binary STL header declares " + std::to_string(n) +
                             " triangles (" + std::to_string(need) + " bytes) but the file has " +
                             std::to_string(s.size()) + " bytes" +
                             (s.size() < need ? " (truncated)" : ""));
  SurfaceMesh m;
  Welder weld(m);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::size_t at = 84 + 50ull * k;
    int c[3];
    for (int v = 0; v < 3; ++v) {
      Vec3 p;
      for (int j = 0; j < 3; ++j) p[j] = scale * double(lefloat(s, at + 12 + 12 * v + 4 * j));
      if (!p.allFinite())
        throw std::runtime_error(path + ": binary STL triangle " + std::to_string(k) + " (byte " +
                                 std::to_string(at) + "): non-finite coordinate");
      c[v] = weld.add(p);
    }
    add_triangle(m, c[0], c[1], c[2]);
  }
  return m;
}

bool starts_with_solid(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.compare(i, 5, "solid") == 0;
}

bool has_binary_bytes(const std::string& s, std::size_t from) {
  for (std::size_t i = from; i < s.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(s[i]);
    if (ch < 9 || (ch > 13 && ch < 32) || ch == 127) return true;
  }
  return false;
}

void require_triangles(const std::string& path, const SurfaceMesh& m) {
  if (m.triangles.empty()) throw std::runtime_error(path + ": the file has no triangles");
}

// OBJ statements that carry no triangle geometry: accepted and skipped.
bool ignored_obj_statement(std::string_view k) {
  static const char* const kIgnored[] = {
      "vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib", "l", "p", "mg", "cstype", "deg",
      "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con",
      "bevel", "c_interp", "d_interp", "lod", "maplib", "usemap", "shadow_obj", "trace_obj",
      "ctech", "stech"};
  for (const char* w : kIgnored)
    if (k == w) return true;
  return false;
}

}  // namespace

SurfaceMesh load_stl(const std::string& path, double scale) {
  check_scale(scale);
  const std::string s = read_all(path);
  // Some exporters start binary headers with "solid" too: a binary file is one whose size matches
  // its triangle count and whose body is not text.
  const bool solid = starts_with_solid(s);
  const bool size_fits = s.size() >= 84 && s.size() == 84 + 50ull * le32(s, 80);
  SurfaceMesh m;
  if (size_fits && (!solid || has_binary_bytes(s, 80))) m = parse_binary_stl(path, s, scale);
  else if (solid) m = parse_ascii_stl(path, s, scale);
  else if (s.size() >= 84) m = parse_binary_stl(path, s, scale);  // reports the size mismatch
  else throw std::runtime_error(path + ":1: not an STL file (no 'solid' keyword, too short for binary)");
  require_triangles(path, m);
  return m;
}

SurfaceMesh load_obj(const std::string& path, double scale) {
  check_scale(scale);
  const std::string s = read_all(path);
  SurfaceMesh m;
  struct Face {
    std::size_t begin, end, line;
  };
  std::vector<Face> faces;
  std::vector<long> refs;  // 0-based vertex indices, checked once all vertices are known
  std::size_t line_no = 0, pos = 0;
  std::vector<std::string_view> tok;
  while (pos < s.size()) {
    std::size_t eol = s.find('\n', pos);
    if (eol == std::string::npos) eol = s.size();
    std::string_view line = std::string_view(s).substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    tok.clear();
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const std::size_t b = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > b) tok.push_back(line.substr(b, i - b));
    }
    if (tok.empty()) continue;
    const std::string_view kw = tok[0];
    if (kw == "v") {
      // x y z, optionally w or an r g b colour after them
      if (tok.size() < 4) fail(path, line_no, "vertex needs 3 coordinates, got " + std::to_string(tok.size() - 1));
      Vec3 p;
      for (int k = 0; k < 3; ++k)
        if (!to_double(tok[1 + k], p[k])) fail(path, line_no, "bad coordinate " + quoted(tok[1 + k]));
      m.vertices.push_back(scale * p);
    } else if (kw == "f" || kw == "fo") {
      if (tok.size() < 4) fail(path, line_no, "face needs at least 3 vertices, got " + std::to_string(tok.size() - 1));
      const std::size_t begin = refs.size();
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view ref = tok[k].substr(0, tok[k].find('/'));  // v, v/vt, v//vn, v/vt/vn
        long i;
        if (!to_long(ref, i)) fail(path, line_no, "bad vertex reference " + quoted(tok[k]));
        if (i == 0) fail(path, line_no, "vertex index 0 (OBJ indices start at 1)");
        if (i < 0) {  // relative to the vertices read so far
          i += long(m.vertices.size());
          if (i < 0)
            fail(path, line_no, "vertex reference " + std::string(tok[k]) + " reaches before the first vertex (" +
                                    std::to_string(m.vertices.size()) + " defined so far)");
        } else {
          i -= 1;
        }
        refs.push_back(i);
      }
      faces.push_back({begin, refs.size(), line_no});
    } else if (!ignored_obj_statement(kw)) {
      fail(path, line_no, "unknown statement " + quoted(kw));
    }
  }
  std::vector<int> poly;
  for (const Face& f : faces) {
    poly.clear();
    for (std::size_t k = f.begin; k < f.end; ++k) {
      if (refs[k] >= long(m.vertices.size()))
        fail(path, f.line, "face refers to vertex " + std::to_string(refs[k] + 1) + " but the file has " +
                               std::to_string(m.vertices.size()) + " vertices");
      const int i = int(refs[k]);
      if (poly.empty() || poly.back() != i) poly.push_back(i);
    }
    while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
    triangulate_polygon(m.vertices, poly, m.triangles);
  }
  require_triangles(path, m);
  return m;
}

SurfaceMesh load_mesh(const std::string& path, double scale) {
  const std::size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "stl") return load_stl(path, scale);
  if (ext == "obj") return load_obj(path, scale);
  throw std::runtime_error(path + ": unknown mesh format '." + ext + "' (use .stl or .obj)");
}

void triangulate_polygon(const std::vector<Vec3>& v, const std::vector<int>& poly,
                         std::vector<std::array<int, 3>>& out) {
  const std::size_t n = poly.size();
  if (n < 3) return;
  auto emit = [&](int a, int b, int c) {
    if (a != b && b != c && a != c) out.push_back({a, b, c});
  };
  if (n == 3) {
    emit(poly[0], poly[1], poly[2]);
    return;
  }
  // Newell's normal gives the polygon's plane and winding even when some corners are reflex.
  const Vec3& o = v[poly[0]];
  Vec3 normal = Vec3::Zero();
  double extent = 0;
  for (std::size_t i = 0; i < n; ++i) {
    normal += (v[poly[i]] - o).cross(v[poly[(i + 1) % n]] - o);
    extent = std::max(extent, (v[poly[i]] - o).norm());
  }
  std::vector<int> idx(poly);
  auto fan = [&]() {
    for (std::size_t k = 1; k + 1 < idx.size(); ++k) emit(idx[0], idx[k], idx[k + 1]);
  };
  if (!(normal.norm() > 1e-12 * extent * extent)) return fan();  // collinear: nothing to clip
  const Vec3 nz = normal.normalized(), ux = nz.unitOrthogonal(), uy = nz.cross(ux);
  // In (ux, uy) coordinates the polygon runs counter-clockwise.
  auto p2 = [&](int i) { const Vec3 d = v[i] - o; return Eigen::Vector2d(d.dot(ux), d.dot(uy)); };
  auto cross2 = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const double tiny = 1e-14 * extent * extent;
  while (idx.size() > 3) {
    const std::size_t m = idx.size();
    bool clipped = false;
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      const int ia = idx[(i + m - 1) % m], ib = idx[i], ic = idx[(i + 1) % m];
      const Eigen::Vector2d a = p2(ia), b = p2(ib), c = p2(ic);
      if (cross2(b - a, c - b) <= tiny) continue;  // reflex or flat corner: not an ear
      bool empty = true;  // an ear holds no other corner, boundary included
      for (std::size_t j = 0; j < m && empty; ++j) {
        const int ij = idx[j];
        if (ij == ia || ij == ib || ij == ic) continue;
        const Eigen::Vector2d q = p2(ij);
        if (cross2(b - a, q - a) >= -tiny && cross2(c - b, q - b) >= -tiny && cross2(a - c, q - c) >= -tiny)
          empty = false;
      }
      if (!empty) continue;
      emit(ia, ib, ic);
      idx.erase(idx.begin() + std::ptrdiff_t(i));
      clipped = true;
    }
    if (!clipped) return fan();  // self-intersecting or non-planar: best effort
  }
  emit(idx[0], idx[1], idx[2]);
}

void save_stl(const std::string& path, const SurfaceMesh& mesh, bool binary) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  auto normal = [&](const std::array<int, 3>& t) {
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    return n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
  };
  if (binary) {
    std::string header = "binary STL written by regolith";
    header.resize(80, ' ');
    f.write(header.data(), 80);
    auto put32 = [&](std::uint32_t u) {
      const char b[4] = {char(u & 0xff), char(u >> 8 & 0xff), char(u >> 16 & 0xff), char(u >> 24 & 0xff)};
      f.write(b, 4);
    };
    auto putf = [&](double d) {
      const float x = float(d);
      std::uint32_t u;
      std::memcpy(&u, &x, 4);
      put32(u);
    };
    put32(std::uint32_t(mesh.triangles.size()));
    for (const auto& t : mesh.triangles) {
      const Vec3 n = normal(t);
      for (int k = 0; k < 3; ++k) putf(n[k]);
      for (int c : t)
        for (int k = 0; k < 3; ++k) putf(mesh.vertices[c][k]);
      f.write("\0\0", 2);
    }
  } else {
    f.precision(17);
    f << "solid regolith\n";
    for (const auto& t : mesh.triangles) {
      const Vec3 n = normal(t);
      f << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
      for (int c : t) {
        const Vec3& p = mesh.vertices[c];
        f << "      vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
      }
      f << "    endloop\n  endfacet\n";
    }
    f << "endsolid regolith\n";
  }
  if (!f) throw std::runtime_error(path + ": write failed");
}

void save_obj(const std::string& path, const SurfaceMesh& mesh) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f.precision(17);
  f << "# written by regolith\n";
  for (const Vec3& p : mesh.vertices) f << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& t : mesh.triangles) f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!f) throw std::runtime_error(path + ": write failed");
}

}  // namespace regolith
