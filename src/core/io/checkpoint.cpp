#include "io/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <type_traits>
#include <vector>

#include "geometry/cylinder_wall.hpp"
#include "world/clumps.hpp"
#include "world/world.hpp"

namespace regolith {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'R', 'G', 'L', 'T', 'C', 'K', 'P', 'T'};
constexpr std::uint32_t kByteOrderTag = 0x01020304u;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8;
// Tessellation length for the wall signature: coarse, only needs to be the same on both sides.
constexpr double kSignatureResolution = 0.01;
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
// Eigen vectors are not formally trivially copyable, but a fixed 3-vector is three doubles.
template <class T>
constexpr bool kRaw = std::is_trivially_copyable<T>::value || std::is_same<T, Vec3>::value;

std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "raw value");
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vec(const std::vector<T>& v) {
    static_assert(kRaw<T>, "raw value");
    put<std::uint64_t>(v.size());
    if (!v.empty()) buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_str(const std::string& s) {
    put<std::uint64_t>(s.size());
    buf_.append(s);
  }
  void put_vec3(const Vec3& v) { for (int k = 0; k < 3; ++k) put(v[k]); }
  void section(const char tag[5]) { buf_.append(tag, 4); }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

class Reader {
 public:
  Reader(const std::string& file, const char* p, std::size_t n) : file_(file), p_(p), end_(p + n) {}
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> get_vec(const char* what) {
    const std::uint64_t n = get<std::uint64_t>(what);
    if (n > std::uint64_t(end_ - p_) / sizeof(T)) fail(std::string("impossible length of '") + what + "'");
    static_assert(kRaw<T>, "raw value");
    std::vector<T> v(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), p_, n * sizeof(T));
    p_ += n * sizeof(T);
    return v;
  }
  std::string get_str(const char* what) {
    const std::uint64_t n = get<std::uint64_t>(what);
    need(n, what);
    std::string s(p_, n);
    p_ += n;
    return s;
  }
  Vec3 get_vec3(const char* what) {
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = get<double>(what);
    return v;
  }
  void section(const char tag[5]) {
    need(4, tag);
    if (std::memcmp(p_, tag, 4) != 0)
      fail(std::string("expected section '") + tag + "', found '" + std::string(p_, 4) + "'");
    p_ += 4;
  }
  bool at_end() const { return p_ == end_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError("checkpoint '" + file_ + "': " + why);
  }

 private:
  void need(std::size_t n, const char* what) {
    if (std::size_t(end_ - p_) < n) fail(std::string("payload ends inside '") + what + "'");
  }
  std::string file_;
  const char* p_;
  const char* end_;
};

struct WallRecord {
  std::string kind, name;
  int material = 0;
  Vec3 origin, velocity, angular_velocity, force, torque;
  Quat orientation;
  bool enabled = true;
  std::uint64_t nv = 0, nt = 0;  // signature: surface size, centroid, bounding box
  Vec3 centroid, lo, hi;
  std::vector<double> extra;     // state of the kind beyond the rigid pose (cylinder: radius, rate)
};

// Kind-specific state that advance() changes besides the pose.
std::vector<double> wall_extra(const Wall& w) {
  if (const auto* c = dynamic_cast<const CylinderWall*>(&w)) return {c->radius(), c->radial_velocity()};
  return {};
}

struct WallSignature {
  std::uint64_t nv = 0, nt = 0;
  Vec3 centroid = Vec3::Zero(), lo = Vec3::Zero(), hi = Vec3::Zero();
};

WallSignature signature(const Wall& w) {
  const SurfaceMesh m = w.surface(kSignatureResolution);
  WallSignature s;
  s.nv = m.vertices.size();
  s.nt = m.triangles.size();
  if (m.vertices.empty()) return s;
  s.lo = s.hi = m.vertices[0];
  for (const Vec3& v : m.vertices) {
    s.centroid += v;
    s.lo = s.lo.cwiseMin(v);
    s.hi = s.hi.cwiseMax(v);
  }
  s.centroid /= double(m.vertices.size());
  return s;
}

// Everything read from a file, parsed before the world is touched.
struct Snapshot {
  CheckpointInfo info;
  double dt = 0;
  WorldSettings settings;
  double effective_skin = 0;
  std::vector<std::string> material_names;
  ContactModelSpec spec;
  int stride = 0;
  Particles p;
  std::vector<std::vector<World::WallContactState>> wall_hist;
  NeighborList::State nlist;
  std::vector<WallRecord> walls;
  bool has_clumps = false;
  std::vector<ClumpSet::State> clumps;
  ClumpSet::Composition composition;  // (version 4 and later)
  CheckpointExtras extras;
  std::vector<long> thread_rows;
};

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CheckpointError("checkpoint '" + path + "': cannot open for reading");
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) throw CheckpointError("checkpoint '" + path + "': read error");
  return s;
}

// Checks magic, version, byte order, length and checksum; returns the payload.
std::string open_payload(const std::string& path, std::uint32_t* version) {
  const std::string s = read_file(path);
  auto fail = [&](const std::string& why) { throw CheckpointError("checkpoint '" + path + "': " + why); };
  if (s.size() < kHeaderBytes)
    fail("truncated: " + std::to_string(s.size()) + " bytes, shorter than the header");
  if (std::memcmp(s.data(), kMagic, 8) != 0) fail("not a regolith checkpoint (bad magic)");
  std::uint32_t ver, order;
  std::uint64_t n;
  std::memcpy(&ver, s.data() + 8, 4);
  std::memcpy(&order, s.data() + 12, 4);
  std::memcpy(&n, s.data() + 16, 8);
  if (order != kByteOrderTag) fail("written on a machine of the other byte order");
  if (ver < 1 || ver > kCheckpointVersion)
    fail("format version " + std::to_string(ver) + ", this build reads version " +
         std::to_string(kCheckpointVersion));
  const std::size_t want = kHeaderBytes + n + 8;
  if (s.size() < want)
    fail("truncated: " + std::to_string(s.size()) + " bytes of " + std::to_string(want) +
         " (interrupted write or copy?)");
  if (s.size() > want) fail("has " + std::to_string(s.size() - want) + " stray bytes after the end");
  std::uint64_t h;
  std::memcpy(&h, s.data() + kHeaderBytes + n, 8);
  if (h != fnv1a(s.data() + kHeaderBytes, n)) fail("checksum mismatch: the file is corrupted");
  if (version) *version = ver;
  return s.substr(kHeaderBytes, n);
}

Snapshot parse(const std::string& path) {
  Snapshot s;
  const std::string payload = open_payload(path, &s.info.version);
  Reader r(path, payload.data(), payload.size());

  r.section("CLCK");
  s.info.time = r.get<double>("time");
  s.info.steps = r.get<std::uint64_t>("steps");
  s.dt = r.get<double>("dt");

  r.section("SETT");
  s.settings.gravity = r.get_vec3("gravity");
  s.settings.time_step = r.get<double>("time_step");
  s.settings.time_step_safety = r.get<double>("time_step_safety");
  s.settings.skin = r.get<double>("skin");
  s.settings.max_step_travel = r.get<double>("max_step_travel");
  s.settings.threads = r.get<std::int32_t>("threads");
  s.info.threads = s.settings.threads;
  s.effective_skin = r.get<double>("effective skin");
  s.settings.spatial_sort = r.get<std::uint8_t>("spatial_sort") != 0;
  s.settings.spatial_sort_min = r.get<std::uint64_t>("spatial_sort_min");

  r.section("MODL");
  const std::uint64_t nmat = r.get<std::uint64_t>("material count");
  for (std::uint64_t k = 0; k < nmat; ++k) s.material_names.push_back(r.get_str("material name"));
  s.spec.normal = r.get_str("contact.normal");
  s.spec.damping = r.get_str("contact.damping");
  s.spec.tangential = r.get_str("contact.tangential");
  s.spec.rolling = r.get_str("contact.rolling");
  s.spec.adhesion = r.get_str("contact.adhesion");
  s.spec.bond = r.get_str("contact.bond");
  s.stride = r.get<std::int32_t>("history stride");

  r.section("PART");
  Particles& p = s.p;
  p.x = r.get_vec<Vec3>("x");
  p.v = r.get_vec<Vec3>("v");
  p.w = r.get_vec<Vec3>("w");
  p.f = r.get_vec<Vec3>("f");
  p.t = r.get_vec<Vec3>("t");
  p.radius = r.get_vec<double>("radius");
  p.mass = r.get_vec<double>("mass");
  p.inertia = r.get_vec<double>("inertia");
  p.material = r.get_vec<int>("material");
  p.body = r.get_vec<int>("body");
  p.contacts = r.get_vec<int>("contacts");
  p.id = r.get_vec<std::uint64_t>("id");
  const std::size_t n = p.x.size();
  for (std::size_t len : {p.v.size(), p.w.size(), p.f.size(), p.t.size(), p.radius.size(),
                          p.mass.size(), p.inertia.size(), p.material.size(), p.body.size(),
                          p.contacts.size(), p.id.size()})
    if (len != n) r.fail("particle arrays of unequal length");
  if (s.info.version >= 3) {
    p.next_id = r.get<std::uint64_t>("next id");
    for (std::uint64_t i : p.id)
      if (i >= p.next_id) r.fail("particle id " + std::to_string(i) + " not below the next id " + std::to_string(p.next_id));
  } else {
    p.renumber_from_ids();  // versions 1-2 kept no counter: ids were below the particle count
  }
  for (int m : p.material)
    if (m < 0 || std::uint64_t(m) >= nmat) r.fail("particle material index out of range");
  s.info.particles = n;

  r.section("WHIS");
  const std::uint64_t nh = r.get<std::uint64_t>("wall history count");
  if (nh != n) r.fail("wall history for " + std::to_string(nh) + " particles, not " + std::to_string(n));
  s.wall_hist.resize(n);
  for (auto& hist : s.wall_hist) {
    const std::uint64_t m = r.get<std::uint64_t>("wall history length");
    if (m > 1000000) r.fail("impossible wall history length");
    hist.resize(m);
    for (auto& st : hist) {
      st.wall = r.get<std::int32_t>("wall history wall");
      st.feature = r.get<std::int32_t>("wall history feature");
      for (double& h : st.h) h = r.get<double>("wall history values");
    }
  }

  r.section("NLST");
  s.nlist.x_build = r.get_vec<Vec3>("neighbour build positions");
  s.nlist.offset = r.get_vec<std::uint32_t>("neighbour offsets");
  s.nlist.partner = r.get_vec<std::uint32_t>("neighbour partners");
  s.nlist.history = r.get_vec<double>("neighbour history");
  s.nlist.builds = r.get<std::uint64_t>("neighbour builds");
  if (s.nlist.offset.size() != n + 1 || s.nlist.offset.back() != s.nlist.partner.size() ||
      s.nlist.history.size() != s.nlist.partner.size() * std::size_t(s.stride) ||
      s.nlist.x_build.size() != n)
    r.fail("neighbour list inconsistent with " + std::to_string(n) + " particles");
  for (std::uint32_t j : s.nlist.partner)
    if (j >= n) r.fail("neighbour index out of range");
  if (s.info.version >= 2) {
    r.section("PART");
    for (std::int64_t b : r.get_vec<std::int64_t>("thread partition")) s.thread_rows.push_back(long(b));
  }

  r.section("WALL");
  const std::uint64_t nw = r.get<std::uint64_t>("wall count");
  for (std::uint64_t k = 0; k < nw; ++k) {
    WallRecord w;
    w.kind = r.get_str("wall kind");
    w.name = r.get_str("wall name");
    w.material = r.get<std::int32_t>("wall material");
    w.origin = r.get_vec3("wall origin");
    w.velocity = r.get_vec3("wall velocity");
    w.angular_velocity = r.get_vec3("wall angular velocity");
    for (int c = 0; c < 4; ++c) w.orientation.coeffs()[c] = r.get<double>("wall orientation");
    w.force = r.get_vec3("wall force");
    w.torque = r.get_vec3("wall torque");
    w.enabled = r.get<std::uint8_t>("wall enabled") != 0;
    w.nv = r.get<std::uint64_t>("wall surface vertices");
    w.nt = r.get<std::uint64_t>("wall surface triangles");
    w.centroid = r.get_vec3("wall centroid");
    w.lo = r.get_vec3("wall bounds");
    w.hi = r.get_vec3("wall bounds");
    w.extra = r.get_vec<double>("wall state");
    s.walls.push_back(w);
  }

  r.section("BODY");
  s.has_clumps = r.get<std::uint8_t>("body kind") != 0;
  const std::uint64_t nb = s.has_clumps ? r.get<std::uint64_t>("clump count") : 0;
  if (nb > n) r.fail("more clumps than particles");
  for (std::uint64_t b = 0; b < nb; ++b) {
    ClumpSet::State c;
    c.x = r.get_vec3("clump position");
    c.v = r.get_vec3("clump velocity");
    for (int k = 0; k < 4; ++k) c.q.coeffs()[k] = r.get<double>("clump orientation");
    c.L = r.get_vec3("clump angular momentum");
    c.force = r.get_vec3("clump force");
    c.torque = r.get_vec3("clump torque");
    s.clumps.push_back(c);
  }
  if (s.has_clumps && s.info.version >= 4) {
    ClumpSet::Composition& comp = s.composition;
    const std::uint64_t nt = r.get<std::uint64_t>("clump template count");
    if (nt > n) r.fail("more clump templates than particles");
    for (std::uint64_t k = 0; k < nt; ++k) {
      ClumpTemplate t;
      t.name = r.get_str("clump template name");
      t.offsets = r.get_vec<Vec3>("clump template offsets");
      t.radii = r.get_vec<double>("clump template radii");
      t.volume = r.get<double>("clump template volume");
      t.moments = r.get_vec3("clump template moments");
      t.file_centroid = r.get_vec3("clump template centroid");
      for (int c = 0; c < 4; ++c) t.file_rotation.coeffs()[c] = r.get<double>("clump template rotation");
      t.exact = r.get<std::uint8_t>("clump template exactness") != 0;
      t.error_estimate = r.get<double>("clump template error");
      t.bounding_radius = r.get<double>("clump template bounding radius");
      comp.templates.push_back(std::move(t));
    }
    for (std::uint64_t b = 0; b < nb; ++b) {
      comp.body_template.push_back(r.get<std::int32_t>("clump template index"));
      comp.member_ids.push_back(r.get_vec<std::uint64_t>("clump member ids"));
    }
  }

  r.section("XTRA");
  const std::uint64_t nx = r.get<std::uint64_t>("extras count");
  for (std::uint64_t k = 0; k < nx; ++k) {
    std::string key = r.get_str("extra name");
    s.extras[key] = r.get_str("extra value");
  }
  for (const auto& hist : s.wall_hist)
    for (const auto& st : hist)
      if (st.wall < 0 || std::uint64_t(st.wall) >= nw) r.fail("wall history names a missing wall");
  r.section("END.");
  if (!r.at_end()) r.fail("unexpected data after the end section");
  return s;
}

// Moves a freshly configured wall rigidly from its pose to the saved one (the pivot is its
// current origin), so its world-space geometry follows the saved motion.
void repose(Wall& w, const WallRecord& rec) {
  auto* cyl = dynamic_cast<CylinderWall*>(&w);
  if (cyl && rec.extra.size() != 2) throw CheckpointError("cylinder '" + rec.name + "': no radius saved");
  if (w.posed()) {  // placed from outside (Wall::set_pose): its geometry is a function of the pose, exact
    w.set_pose(rec.origin, rec.orientation, rec.velocity, rec.angular_velocity);
    w.enabled = rec.enabled;
    if (cyl) {
      cyl->set_radius(rec.extra[0]);
      cyl->set_radial_velocity(rec.extra[1]);
    }
    return;
  }
  if (cyl) cyl->set_radial_velocity(0);  // the re-posing step below must not change the radius
  const Quat dq = (rec.orientation * w.orientation.conjugate()).normalized();
  const Eigen::AngleAxisd aa(dq);
  const Vec3 shift = rec.origin - w.origin;
  if (shift.squaredNorm() > 0 || std::fabs(aa.angle()) > 0) {
    w.velocity = shift;
    w.angular_velocity = aa.angle() * aa.axis();
    w.advance(1.0);
  }
  w.origin = rec.origin;
  w.orientation = rec.orientation;
  w.velocity = rec.velocity;
  w.angular_velocity = rec.angular_velocity;
  w.enabled = rec.enabled;
  if (cyl) {
    cyl->set_radius(rec.extra[0]);
    cyl->set_radial_velocity(rec.extra[1]);
  }
}

}  // namespace

void save_checkpoint(const World& w, const std::string& path, const CheckpointExtras& extras) {
  if (!w.initialised()) throw CheckpointError("checkpoint '" + path + "': the world is not initialised");
  // Rigid bodies keep their state behind BodyDynamics; only the ClumpSet's is known here. Refuse
  // other kinds rather than write a file that would not restart exactly.
  const auto* clumps = dynamic_cast<const ClumpSet*>(w.body_dynamics());
  if (w.body_dynamics() && !clumps)
    throw CheckpointError("checkpoint '" + path + "': the world's body dynamics are not clumps and cannot be saved");
  const World& cw = w;
  Writer o;
  o.section("CLCK");
  o.put(cw.time());
  o.put<std::uint64_t>(cw.steps());
  o.put(cw.dt());

  const WorldSettings& st = cw.settings();
  o.section("SETT");
  o.put_vec3(st.gravity);
  o.put(st.time_step);
  o.put(st.time_step_safety);
  o.put(st.skin);
  o.put(st.max_step_travel);
  o.put<std::int32_t>(st.threads);
  o.put(cw.neighbors().skin());
  o.put<std::uint8_t>(st.spatial_sort ? 1 : 0);  // the particle order, hence the summation order
  o.put<std::uint64_t>(st.spatial_sort_min);

  o.section("MODL");
  o.put<std::uint64_t>(std::uint64_t(cw.materials().size()));
  for (int k = 0; k < cw.materials().size(); ++k) o.put_str(cw.materials().material(k).name);
  const ContactModelSpec& spec = cw.contact_model().spec();
  for (const std::string* name : {&spec.normal, &spec.damping, &spec.tangential, &spec.rolling,
                                  &spec.adhesion, &spec.bond})
    o.put_str(*name);
  o.put<std::int32_t>(cw.contact_model().layout().stride);

  const Particles& p = cw.particles();
  o.section("PART");
  o.put_vec(p.x);
  o.put_vec(p.v);
  o.put_vec(p.w);
  o.put_vec(p.f);
  o.put_vec(p.t);
  o.put_vec(p.radius);
  o.put_vec(p.mass);
  o.put_vec(p.inertia);
  o.put_vec(p.material);
  o.put_vec(p.body);
  o.put_vec(p.contacts);
  o.put_vec(p.id);
  o.put<std::uint64_t>(p.next_id);

  o.section("WHIS");
  o.put<std::uint64_t>(cw.wall_history().size());
  for (const auto& hist : cw.wall_history()) {
    o.put<std::uint64_t>(hist.size());
    for (const auto& e : hist) {
      o.put<std::int32_t>(e.wall);
      o.put<std::int32_t>(e.feature);
      for (double h : e.h) o.put(h);
    }
  }

  const NeighborList::State ns = cw.neighbors().state();
  o.section("NLST");
  o.put_vec(ns.x_build);
  o.put_vec(ns.offset);
  o.put_vec(ns.partner);
  o.put_vec(ns.history);
  o.put<std::uint64_t>(ns.builds);
  o.section("PART");  // the summation order of a thread count depends on it
  std::vector<std::int64_t> rows;
  for (long b : cw.thread_rows()) rows.push_back(b);
  o.put_vec(rows);

  o.section("WALL");
  o.put<std::uint64_t>(cw.walls().size());
  for (const auto& wp : cw.walls()) {
    const Wall& wall = *wp;
    o.put_str(wall.kind());
    o.put_str(wall.name);
    o.put<std::int32_t>(wall.material);
    o.put_vec3(wall.origin);
    o.put_vec3(wall.velocity);
    o.put_vec3(wall.angular_velocity);
    for (int c = 0; c < 4; ++c) o.put(wall.orientation.coeffs()[c]);
    o.put_vec3(wall.force);
    o.put_vec3(wall.torque);
    o.put<std::uint8_t>(wall.enabled ? 1 : 0);
    const WallSignature sig = signature(wall);
    o.put<std::uint64_t>(sig.nv);
    o.put<std::uint64_t>(sig.nt);
    o.put_vec3(sig.centroid);
    o.put_vec3(sig.lo);
    o.put_vec3(sig.hi);
    o.put_vec(wall_extra(wall));
  }

  o.section("BODY");
  o.put<std::uint8_t>(clumps ? 1 : 0);
  if (clumps) {
    o.put<std::uint64_t>(clumps->states().size());
    for (const ClumpSet::State& c : clumps->states()) {
      o.put_vec3(c.x);
      o.put_vec3(c.v);
      for (int k = 0; k < 4; ++k) o.put(c.q.coeffs()[k]);
      o.put_vec3(c.L);
      o.put_vec3(c.force);
      o.put_vec3(c.torque);
    }
    // (version 4) the composition, so that a world without clumps can take them back
    const ClumpSet::Composition comp = clumps->composition();
    o.put<std::uint64_t>(comp.templates.size());
    for (const ClumpTemplate& t : comp.templates) {
      o.put_str(t.name);
      o.put_vec(t.offsets);
      o.put_vec(t.radii);
      o.put(t.volume);
      o.put_vec3(t.moments);
      o.put_vec3(t.file_centroid);
      for (int k = 0; k < 4; ++k) o.put(t.file_rotation.coeffs()[k]);
      o.put<std::uint8_t>(t.exact ? 1 : 0);
      o.put(t.error_estimate);
      o.put(t.bounding_radius);
    }
    for (std::size_t b = 0; b < comp.body_template.size(); ++b) {
      o.put<std::int32_t>(comp.body_template[b]);
      o.put_vec(comp.member_ids[b]);
    }
  }

  o.section("XTRA");
  o.put<std::uint64_t>(extras.size());
  for (const auto& kv : extras) {
    o.put_str(kv.first);
    o.put_str(kv.second);
  }
  o.section("END.");

  const std::string& payload = o.bytes();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw CheckpointError("checkpoint '" + path + "': cannot open '" + tmp + "' for writing");
    const std::uint64_t n = payload.size(), h = fnv1a(payload.data(), payload.size());
    f.write(kMagic, 8);
    f.write(reinterpret_cast<const char*>(&kCheckpointVersion), 4);
    f.write(reinterpret_cast<const char*>(&kByteOrderTag), 4);
    f.write(reinterpret_cast<const char*>(&n), 8);
    f.write(payload.data(), std::streamsize(payload.size()));
    f.write(reinterpret_cast<const char*>(&h), 8);
    f.close();
    if (!f) throw CheckpointError("checkpoint '" + path + "': write failed (disk full?)");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw CheckpointError("checkpoint '" + path + "': cannot rename the temporary file: " + ec.message());
}

CheckpointInfo read_checkpoint_info(const std::string& path) { return parse(path).info; }

CheckpointInfo restore_checkpoint(World& w, const std::string& path, CheckpointExtras* extras) {
  Snapshot s = parse(path);
  auto fail = [&](const std::string& why) {
    throw CheckpointError("checkpoint '" + path + "': " + why);
  };
  // ---- set-up checks that need no initialised world
  const MaterialTable& mt = w.materials();
  if (std::size_t(mt.size()) != s.material_names.size())
    fail("saved with " + std::to_string(s.material_names.size()) + " materials, this world has " +
         std::to_string(mt.size()));
  for (int k = 0; k < mt.size(); ++k)
    if (mt.material(k).name != s.material_names[k])
      fail("materials[" + std::to_string(k) + "] is '" + mt.material(k).name + "' here but '" +
           s.material_names[k] + "' in the checkpoint");
  if (w.walls().size() != s.walls.size())
    fail("saved with " + std::to_string(s.walls.size()) + " walls, this world has " +
         std::to_string(w.walls().size()));
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const Wall& wall = *w.walls()[k];
    if (wall.kind() != s.walls[k].kind || wall.name != s.walls[k].name)
      fail("walls[" + std::to_string(k) + "] is " + wall.kind() + " '" + wall.name + "' here but " +
           s.walls[k].kind + " '" + s.walls[k].name + "' in the checkpoint");
  }
  auto* clumps = dynamic_cast<ClumpSet*>(w.body_dynamics());
  if (w.body_dynamics() && !clumps) fail("this world's body dynamics are not clumps");
  // A world without clumps (or with a set of no bodies) takes the saved ones back from the composition (version 4), once
  // the particles are in place; one with clumps must hold as many.
  const bool adopt = (!clumps || clumps->bodies() == 0) && s.has_clumps &&
                     !s.composition.body_template.empty();
  const std::size_t nb = clumps ? clumps->bodies() : 0;
  if (!adopt && (s.has_clumps != (clumps != nullptr) || s.clumps.size() != nb))
    fail("saved with " + std::to_string(s.clumps.size()) + " clumps, this world has " + std::to_string(nb));

  // ---- walls: pose, then check that the geometry is the saved one
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    Wall& wall = *w.walls()[k];
    const WallRecord& rec = s.walls[k];
    repose(wall, rec);
    const WallSignature sig = signature(wall);
    const double scale = 1.0 + (rec.hi - rec.lo).norm();
    const double err = std::max({(sig.centroid - rec.centroid).norm(), (sig.lo - rec.lo).norm(),
                                 (sig.hi - rec.hi).norm()});
    if (sig.nv != rec.nv || sig.nt != rec.nt || !(err <= 1e-9 * scale))
      fail("walls[" + std::to_string(k) + "] ('" + rec.name +
           "') has another geometry than in the checkpoint: was the configuration changed?");
  }

  // ---- particles, then initialise with the saved step and skin so dt and lists match exactly
  Particles& p = w.particles();
  p = s.p;
  w.wall_history() = s.wall_hist;
  if (adopt) {
    try {
      clumps = &ClumpSet::adopt(w, s.composition);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  // Settings that shape the evolution come from the file; threads stay the caller's choice
  // (bit-identity needs the saved count).
  WorldSettings& st = w.settings();
  st.gravity = s.settings.gravity;
  st.time_step_safety = s.settings.time_step_safety;
  st.max_step_travel = s.settings.max_step_travel;
  st.spatial_sort = s.settings.spatial_sort;
  st.spatial_sort_min = s.settings.spatial_sort_min;
  st.time_step = s.dt;
  st.skin = s.effective_skin;
  try {
    w.initialise();
  } catch (const std::invalid_argument& e) {
    st.time_step = s.settings.time_step;
    st.skin = s.settings.skin;
    fail(std::string("the restored world does not initialise: ") + e.what());
  }
  st.time_step = s.settings.time_step;
  st.skin = s.settings.skin;
  if (w.dt() != s.dt) fail("the time step could not be restored exactly");
  const ContactModelSpec& spec = w.contact_model().spec();
  if (spec.normal != s.spec.normal || spec.damping != s.spec.damping ||
      spec.tangential != s.spec.tangential || spec.rolling != s.spec.rolling ||
      spec.adhesion != s.spec.adhesion || spec.bond != s.spec.bond ||
      w.contact_model().layout().stride != s.stride)
    fail("saved with contact model " + s.spec.normal + "/" + s.spec.damping + "/" + s.spec.tangential +
         "/" + s.spec.rolling + "/" + s.spec.adhesion + "/" + s.spec.bond + ", this world uses " +
         spec.normal + "/" + spec.damping + "/" + spec.tangential + "/" + spec.rolling + "/" +
         spec.adhesion + "/" + spec.bond);

  // ---- what initialise() recomputed: forces, counts, contact history, wall loads, clock
  p.f = s.p.f;
  p.t = s.p.t;
  p.contacts = s.p.contacts;
  w.wall_history() = std::move(s.wall_hist);
  w.restore_neighbors(s.nlist);
  w.restore_thread_rows(s.thread_rows);
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    w.walls()[k]->force = s.walls[k].force;
    w.walls()[k]->torque = s.walls[k].torque;
  }
  if (clumps) clumps->restore(s.clumps, p);  // also re-places the members from their bodies
  w.restore_clock(s.info.time, s.info.steps);
  if (extras) *extras = std::move(s.extras);
  return s.info;
}

}  // namespace regolith
