// regolith_bench: the reference speed benchmark (shared/bench/liggghts/README.md), ROS-free.
//
//   regolith_bench --n N --threads T [--work DIR] [--warm 1000] [--steps 4000] [--prepare]
//                  [--clumps TEMPLATE.yaml]
//
// Column collapse: N monodisperse spheres (d = 1.5 mm, rho = 2900) inserted at random without
// overlap into a cylinder of radius 12 mm (N/5000)^(1/3) standing on a plate, fill height
// 80 mm (N/5000)^(1/3); settled under 9.81 m/s^2 until the translational kinetic energy per
// particle is below 1e-11 J (checked every 4000 steps, as LIGGGHTS' in.bench_prep). The settled
// column (positions, velocities, spins, pair and plate contact history) is cached under
// $BENCH_WORK (or --work). The timed run loads it without the cylinder, runs --warm untimed steps
// and times --steps steps at dt = 6.5 us, skin 0.75 mm. Contact law, particle-particle and
// particle-plate alike: hertz + restitution (e = 0.3) + mindlin_history (friction 0.5) + epsd2
// (rolling friction 0.3), E = 45 MPa, nu = 0.3. Prints `particle_steps_per_s <value>` last.
//
// --clumps TEMPLATE.yaml: the same problem built from rigid clumps of that template (a file of
// config/clumps/), scaled so that its largest member has the spheres' radius (0.75 mm): N / members
// clumps (rounded down to whole clumps), the same law between members of different clumps. The
// clumps' bounding spheres are inserted at random without overlap, randomly oriented, into a
// column scaled in radius and height from the spheres' one by the cube root of their bounding
// volume against the spheres' (the spheres' fill fraction, in bounding spheres); settled as the
// spheres (translational kinetic energy of the bodies per member sphere below 1e-11 J) but for at
// most 10 x 4000 steps (--settle-max), and cached as a checkpoint (io/checkpoint). The cost is
// reported per member sphere and step, comparable with the spheres' at the same N.
#include <sched.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/checkpoint.hpp"
#include "world/clumps.hpp"
#include "world/reference_problem.hpp"
#include "world/world.hpp"
#if __has_include("geometry/cylinder_wall.hpp")
#include "geometry/cylinder_wall.hpp"
#define REGOLITH_BENCH_HAVE_CYLINDER 1
#endif

using namespace regolith;

namespace {

constexpr double kRadius = 0.75e-3, kDt = 6.5e-6, kSkin = 0.75e-3;
constexpr double kKeThreshold = 1e-11;
constexpr std::uint64_t kSeed = 86028121;  // the seed of LIGGGHTS' insert/pack in in.bench_prep

#ifndef REGOLITH_BENCH_HAVE_CYLINDER
// Fallback when the core has no cylinder wall. Lateral wall of the column: the inside of an infinite cylinder about the z axis through
// `centre`. The particle side is the inside; the normal points from the surface to the centre.
class ColumnWall : public Wall {
 public:
  ColumnWall(const Vec3& centre, double radius) : centre_(centre), radius_(radius) { origin = centre; }
  void find_contacts(const Vec3& c, double r, double range,
                     std::vector<WallContactPoint>& out) const override {
    const double dx = c.x() - centre_.x(), dy = c.y() - centre_.y();
    const double rho = std::sqrt(dx * dx + dy * dy);
    const double d = radius_ - rho;  // centre to surface, positive inside
    if (d - r >= range || d < -r || rho == 0) return;
    const Vec3 out_dir(dx / rho, dy / rho, 0);
    out.push_back({c + d * out_dir, -out_dir, d, 0});
  }
  SurfaceMesh surface(double) const override { return {}; }
  std::string kind() const override { return "bench_column"; }

 protected:
  void apply_motion(const Vec3& t, const Quat&, const Vec3&) override { centre_ += t; }

 private:
  Vec3 centre_;
  double radius_;
};
#endif

Wall& add_column_wall(World& w, double rc) {
#ifdef REGOLITH_BENCH_HAVE_CYLINDER
  return w.emplace_wall<CylinderWall>(Vec3(0, 0, 0), Vec3(0, 0, 1), rc, true);
#else
  return w.emplace_wall<ColumnWall>(Vec3(0, 0, 0), rc);
#endif
}

struct Args {
  long n = 5000;
  int threads = 1;
  int warm = 1000, steps = 4000;
  std::string work;
  bool prepare_only = false;
  int prep_threads = 1;
  double inner = 0;  // inner-list margin (m), 0 = the engine's default
  bool phases = false;  // time the phases of each step (the plain loops, not the fused pass)
  std::string clumps;   // template file: the column is built from clumps of it
  int fused = 1;        // WorldSettings::fused_pass (0: the plain loops, to measure the fused pass)
  int settle_max = -1;  // settling rounds of 4000 steps at most (-1: 60 for spheres, 10 for clumps)
};

struct Geometry {
  double rc, hins;
};
Geometry geometry(long n) {
  const double s = std::cbrt(double(n) / 5000.0);
  return {0.012 * s, 0.08 * s};
}

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double vm_hwm_bytes() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::atof(line.c_str() + 6);
  return 0;
}

void configure(World& w, int threads) {
  w.settings().gravity = Vec3(0, 0, -9.81);
  w.settings().time_step = kDt;
  w.settings().skin = kSkin;
  w.settings().threads = threads;
  use_reference_law_on_floor(w);  // world/reference_problem.hpp
}

// Random sequential insertion without overlap, fully inside the fill region (as insert/pack
// with all_in yes): n spheres of radius r, x, y in the disc of radius rc - r, z in
// [0.5 mm + r, hins - r], drawn from rng; placed(p) is called for each accepted centre before the
// next is drawn (so draws it makes from the same generator interleave as they always have).
// `what` names the things placed in the error when they do not fit.
std::vector<Vec3> insert_column(long n, const Geometry& g, double r, std::mt19937_64& rng, const char* what,
                                const std::function<void(const Vec3&)>& placed = {}) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double d = 2 * r, zlo = 0.0005 + r, zhi = g.hins - r, rr = g.rc - r;
  const int nx = int(2 * g.rc / d) + 1, nz = int(g.hins / d) + 1;
  std::vector<std::vector<int>> grid(std::size_t(nx) * nx * nz);
  auto cell = [&](const Vec3& p, int& cx, int& cy, int& cz) {
    cx = std::clamp(int((p.x() + g.rc) / d), 0, nx - 1);
    cy = std::clamp(int((p.y() + g.rc) / d), 0, nx - 1);
    cz = std::clamp(int(p.z() / d), 0, nz - 1);
  };
  std::vector<Vec3> pts;
  pts.reserve(std::size_t(n));
  std::uint64_t tries = 0;
  while (long(pts.size()) < n) {
    if (++tries > 2000ull * std::uint64_t(n))
      throw std::runtime_error(std::string("insertion: could not place all ") + what);
    const Vec3 p(rr * (2 * u(rng) - 1), rr * (2 * u(rng) - 1), zlo + (zhi - zlo) * u(rng));
    if (p.x() * p.x() + p.y() * p.y() > rr * rr) continue;
    int cx, cy, cz;
    cell(p, cx, cy, cz);
    bool free = true;
    for (int z = std::max(cz - 1, 0); free && z <= std::min(cz + 1, nz - 1); ++z)
      for (int y = std::max(cy - 1, 0); free && y <= std::min(cy + 1, nx - 1); ++y)
        for (int x = std::max(cx - 1, 0); free && x <= std::min(cx + 1, nx - 1); ++x)
          for (int k : grid[(std::size_t(z) * nx + y) * nx + x])
            if ((pts[k] - p).squaredNorm() < d * d) { free = false; break; }
    if (!free) continue;
    grid[(std::size_t(cz) * nx + cy) * nx + cx].push_back(int(pts.size()));
    pts.push_back(p);
    if (placed) placed(p);
  }
  return pts;
}

double translational_ke(const World& w) {
  const Particles& p = w.particles();
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * p.mass[i] * p.v[i].squaredNorm();
  return e;
}

// ---- cache file: header, particles in id order, then contact history records
struct CacheHeader {
  char magic[8] = {'R', 'G', 'B', 'E', 'N', 'C', 'H', '1'};
  std::int64_t n = 0, pair_records = 0, wall_records = 0, stride = 0, settle_steps = 0;
  double kepp = 0;
};
struct ParticleRecord {
  double x[3], v[3], w[3];
};

std::string template_name(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') + 1);
  return b.substr(0, b.rfind('.'));
}

std::string cache_path(const Args& a) {
  if (!a.clumps.empty())
    return a.work + "/regolith_col_N" + std::to_string(a.n) + "_clumps_" + template_name(a.clumps) + ".ckpt";
  return a.work + "/regolith_col_N" + std::to_string(a.n) + ".bin";
}

// ---- the clump column
struct ClumpColumn {
  ClumpTemplate tmpl;  // scaled: largest member radius kRadius
  long bodies = 0;
  Geometry g;
};

ClumpColumn clump_column(const Args& a) {
  ClumpColumn c;
  const ClumpTemplate t = ClumpTemplate::load(a.clumps);
  c.tmpl = t.scaled(kRadius / *std::max_element(t.radii.begin(), t.radii.end()));
  const long k = long(c.tmpl.radii.size());
  c.bodies = a.n / k;  // N rounded down to whole clumps (the run reports the sphere count it has)
  if (c.bodies < 1) throw std::invalid_argument("--clumps: N is smaller than the template's sphere count");
  const double rb = c.tmpl.bounding_radius;
  const double s = std::cbrt(double(c.bodies) * rb * rb * rb / (double(a.n) * kRadius * kRadius * kRadius));
  const Geometry g0 = geometry(a.n);
  c.g = {g0.rc * s, g0.hins * s};
  return c;
}

// Bounding spheres of radius rb inserted as insert_column's spheres, and random orientations.
void add_clumps(World& w, const ClumpColumn& c) {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  ClumpSet& cs = ClumpSet::of(w);
  cs.set_threads(w.settings().threads);
  const int ti = cs.add_template(c.tmpl);
  insert_column(c.bodies, c.g, c.tmpl.bounding_radius, rng, "clumps", [&](const Vec3& p) {
    Quat q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    cs.add(w, ti, 0, p, q.normalized());
  });
}

// Translational kinetic energy of the bodies (a member carries its body's mass).
double clump_translational_ke(const World& w) {
  const auto& cs = dynamic_cast<const ClumpSet&>(*w.body_dynamics());
  double e = 0;
  for (std::size_t b = 0; b < cs.bodies(); ++b) e += 0.5 * cs.mass(b) * cs.state(b).v.squaredNorm();
  return e;
}

// The prepared clump column: the set-up of prepare_clumps (cylinder included, so that the
// checkpoint's walls match), then the settled state from the cache, then the cylinder goes.
void load_clump_cache(const std::string& path, const Args& a, World& w, CacheHeader& h) {
  const ClumpColumn c = clump_column(a);
  Wall& cyl = add_column_wall(w, c.g.rc);
  cyl.name = "column";
  add_clumps(w, c);
  CheckpointExtras ex;
  restore_checkpoint(w, path, &ex);
  h.settle_steps = std::stoll(ex.at("settle_steps"));
  h.kepp = std::stod(ex.at("kepp"));
  w.walls().pop_back();  // the cylinder, last added
  for (auto& hs : w.wall_history())
    hs.erase(std::remove_if(hs.begin(), hs.end(), [](const World::WallContactState& s) { return s.wall != 0; }),
             hs.end());
  w.initialise();  // first forces without the cylinder
}

int prepare_clumps(const Args& a) {
  const ClumpColumn c = clump_column(a);
  World w;
  configure(w, a.prep_threads);
  add_column_wall(w, c.g.rc).name = "column";
  add_clumps(w, c);
  w.initialise();
  const auto t0 = std::chrono::steady_clock::now();
  w.run(1);
  std::int64_t steps = 1;
  double kepp = clump_translational_ke(w) / double(a.n);
  for (int it = 0; it < (a.settle_max < 0 ? 10 : a.settle_max); ++it) {
    w.run(4000);
    steps += 4000;
    kepp = clump_translational_ke(w) / double(a.n);
    std::printf("prep N %ld clumps %ld step %lld kepp %.3e\n", a.n, c.bodies, (long long)steps, kepp);
    std::fflush(stdout);
    if (kepp < kKeThreshold) break;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("prep N %ld clumps %ld settled after %lld steps (kepp %.3e J, %s) in %.1f s\n", a.n, c.bodies,
              (long long)steps, kepp, kepp < kKeThreshold ? "below 1e-11" : "NOT below 1e-11", s);
  save_checkpoint(w, cache_path(a), {{"settle_steps", std::to_string(steps)}, {"kepp", std::to_string(kepp)}});
  return 0;
}

void write_cache(const std::string& path, World& w, std::int64_t settle_steps, double kepp) {
  const Particles& p = w.particles();
  const std::size_t n = p.size();
  NeighborList& nl = w.neighbors();
  const int stride = nl.stride();
  std::vector<std::size_t> at(n);
  for (std::size_t i = 0; i < n; ++i) at[p.id[i]] = i;
  CacheHeader h;
  h.n = std::int64_t(n);
  h.stride = stride;
  h.settle_steps = settle_steps;
  h.kepp = kepp;
  // pair records: (id_a, id_b) then stride doubles, as seen from a; only non-zero history
  std::vector<char> pairs, walls;
  auto put = [](std::vector<char>& b, const void* src, std::size_t bytes) {
    b.insert(b.end(), static_cast<const char*>(src), static_cast<const char*>(src) + bytes);
  };
  const auto& off = nl.offsets();
  const auto& part = nl.partners();
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const double* hist = nl.history(k);
      if (std::all_of(hist, hist + stride, [](double v) { return v == 0.0; })) continue;
      const std::uint64_t ids[2] = {p.id[i], p.id[part[k]]};
      put(pairs, ids, sizeof ids);
      put(pairs, hist, sizeof(double) * stride);
      ++h.pair_records;
    }
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& s : w.wall_history()[i]) {
      if (s.wall != 0) continue;  // the plate only; the cylinder goes
      const std::uint64_t id = p.id[i];
      const std::int64_t feat = s.feature;
      put(walls, &id, sizeof id);
      put(walls, &feat, sizeof feat);
      put(walls, s.h.data(), sizeof(double) * stride);
      ++h.wall_records;
    }
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  std::ofstream f(tmp, std::ios::binary);
  f.write(reinterpret_cast<const char*>(&h), sizeof h);
  for (std::size_t id = 0; id < n; ++id) {
    const std::size_t i = at[id];
    ParticleRecord r;
    for (int c = 0; c < 3; ++c) { r.x[c] = p.x[i][c]; r.v[c] = p.v[i][c]; r.w[c] = p.w[i][c]; }
    f.write(reinterpret_cast<const char*>(&r), sizeof r);
  }
  f.write(pairs.data(), std::streamsize(pairs.size()));
  f.write(walls.data(), std::streamsize(walls.size()));
  f.close();
  if (!f || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot write " + path);
}

int prepare(const Args& a) {
  if (!a.clumps.empty()) return prepare_clumps(a);
  const Geometry g = geometry(a.n);
  World w;
  configure(w, a.prep_threads);
  add_column_wall(w, g.rc).name = "column";
  std::mt19937_64 rng(kSeed);
  for (const Vec3& x : insert_column(a.n, g, kRadius, rng, "particles")) w.add_sphere(x, kRadius, 0);
  w.initialise();
  const auto t0 = std::chrono::steady_clock::now();
  w.run(1);
  std::int64_t steps = 1;
  double kepp = translational_ke(w) / double(a.n);
  for (int it = 0; it < (a.settle_max < 0 ? 60 : a.settle_max); ++it) {  // as in.bench_prep: up to 60 x 4000 steps
    w.run(4000);
    steps += 4000;
    kepp = translational_ke(w) / double(a.n);
    std::printf("prep N %ld step %lld kepp %.3e\n", a.n, (long long)steps, kepp);
    std::fflush(stdout);
    if (kepp < kKeThreshold) break;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("prep N %ld settled after %lld steps (kepp %.3e J, %s) in %.1f s\n", a.n,
              (long long)steps, kepp, kepp < kKeThreshold ? "below 1e-11" : "NOT below 1e-11", s);
  write_cache(cache_path(a), w, steps, kepp);
  return 0;
}

// Loads the settled column into `w` (plate only) and restores the contact history.
void load_cache(const std::string& path, World& w, CacheHeader& h) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  f.read(reinterpret_cast<char*>(&h), sizeof h);
  if (!f || std::memcmp(h.magic, "RGBENCH1", 8) != 0) throw std::runtime_error("bad cache " + path);
  for (std::int64_t k = 0; k < h.n; ++k) {
    ParticleRecord r;
    f.read(reinterpret_cast<char*>(&r), sizeof r);
    const int i = w.add_sphere(Vec3(r.x[0], r.x[1], r.x[2]), kRadius, 0, Vec3(r.v[0], r.v[1], r.v[2]));
    w.particles().w[i] = Vec3(r.w[0], r.w[1], r.w[2]);
  }
  if (!f) throw std::runtime_error("truncated cache " + path);
  w.initialise();  // builds the lists (particles may be reordered); history restored below
  Particles& p = w.particles();
  NeighborList& nl = w.neighbors();
  const int stride = nl.stride();
  if (stride != h.stride) throw std::runtime_error("cache history stride differs from the model");
  const std::size_t n = p.size();
  std::vector<std::uint32_t> at(n);
  for (std::size_t i = 0; i < n; ++i) at[p.id[i]] = std::uint32_t(i);
  const auto& off = nl.offsets();
  const auto& part = nl.partners();
  std::vector<double> hist(stride);
  std::int64_t restored = 0;
  for (std::int64_t k = 0; k < h.pair_records; ++k) {
    std::uint64_t ids[2];
    f.read(reinterpret_cast<char*>(ids), sizeof ids);
    f.read(reinterpret_cast<char*>(hist.data()), sizeof(double) * stride);
    std::uint32_t a = at[ids[0]], b = at[ids[1]];
    double sign = 1;
    if (a > b) { std::swap(a, b); sign = -1; }  // history vectors are antisymmetric in the pair
    const auto* lo = part.data() + off[a];
    const auto* hi = part.data() + off[a + 1];
    const auto* it = std::lower_bound(lo, hi, b);
    if (it == hi || *it != b) continue;
    double* dst = nl.history(std::size_t(it - part.data()));
    for (int c = 0; c < stride; ++c) dst[c] = sign * hist[c];
    ++restored;
  }
  for (std::int64_t k = 0; k < h.wall_records; ++k) {
    std::uint64_t id;
    std::int64_t feat;
    World::WallContactState s{0, 0, {}};
    s.h.fill(0.0);
    f.read(reinterpret_cast<char*>(&id), sizeof id);
    f.read(reinterpret_cast<char*>(&feat), sizeof feat);
    f.read(reinterpret_cast<char*>(s.h.data()), sizeof(double) * stride);
    s.feature = int(feat);
    w.wall_history()[at[id]].push_back(s);
  }
  if (!f) throw std::runtime_error("truncated cache history " + path);
  if (restored != h.pair_records)
    std::fprintf(stderr, "warning: %lld of %lld pair histories restored\n", (long long)restored,
                 (long long)h.pair_records);
  w.initialise();  // first forces again, now with the history in place
}

// The CPUs this process may run on ("0", "0,1"): the vCPUs of a VM can differ in speed, so a
// one-thread figure means little without it (bench/README.md).
std::string allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return "unknown";
  std::string out;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) out += (out.empty() ? "" : ",") + std::to_string(c);
  return out;
}

int run(const Args& a) {
  const std::string path = cache_path(a);
  if (!std::ifstream(path)) {
    // Settle in a child process so that its memory does not count towards the run's peak.
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      int rc = 1;
      try { rc = prepare(a); } catch (const std::exception& e) { std::fprintf(stderr, "prep: %s\n", e.what()); }
      std::fflush(stdout);
      _exit(rc);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("preparation failed");
  }
  const double base = vm_hwm_bytes();
  World w;
  configure(w, a.threads);
  w.settings().fused_pass = a.fused != 0;
  CacheHeader h;
  if (a.clumps.empty()) load_cache(path, w, h);
  else load_clump_cache(path, a, w, h);
  if (a.inner > 0) {  // a margin by hand: the world's own choice of it (at list builds) off
    w.settings().adaptive_inner_margin = false;
    w.neighbors().set_inner_margin(a.inner);
  }
  if (a.phases) w.settings().profile_phases = true;
  const long n = long(w.particles().size());
  const auto builds0 = w.neighbors().builds();
  auto tw = std::chrono::steady_clock::now();
  w.run(a.warm);
  const double warm_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tw).count();
  const auto builds1 = w.neighbors().builds();
  double touching = 0, pairs = 0;
  const PhaseTimes ph0 = w.phase_times();
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  const World& cw = w;  // read through const: a non-const accessor would drop the fused pass
  for (int k = 0; k < a.steps; ++k) {
    w.step();
    touching += double(cw.touching_pairs());
    pairs += double(cw.neighbors().pairs());
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - c0;
  const double peak = vm_hwm_bytes() - base;
  long wall_contacts = 0;
  for (const auto& hs : w.wall_history()) wall_contacts += long(hs.size());
  const double pps = double(n) * a.steps / s;
  std::printf("engine regolith threads %d particles %ld steps %d loop_s %.3f s_per_step %.4e\n", a.threads, n,
              a.steps, s, s / a.steps);
  std::printf("settled_after_steps %lld settled_kepp %.3e warmup_s %.3f\n", (long long)h.settle_steps, h.kepp,
              warm_s);
  std::printf("contacts_per_particle %.3f (pair contacts x2 / N, window mean; plate contacts at end %ld)\n",
              2 * touching / a.steps / double(n), wall_contacts);
  std::printf("neighbor_pairs_per_particle %.3f rebuilds_in_window %llu rebuilds_in_warmup %llu\n",
              pairs / a.steps / double(n), (unsigned long long)(w.neighbors().builds() - builds1),
              (unsigned long long)(builds1 - builds0));
  std::printf("inner_pairs_per_particle %.3f (at the end) inner_margin_m %.3g inner_builds %llu\n",
              double(w.neighbors().inner_size()) / double(n), w.neighbors().inner_margin(),
              (unsigned long long)w.neighbors().inner_builds());
  std::printf("peak_memory_bytes_per_particle %.1f (VmHWM %.1f MB minus baseline %.1f MB, / N)\n", peak / double(n),
              vm_hwm_bytes() / 1e6, base / 1e6);
  std::printf("kinetic_energy_end %.6e reorders %llu fused_steps %llu prediction_misses %llu pair_window %ld\n", w.kinetic_energy(),
              (unsigned long long)w.reorders(), (unsigned long long)w.fused_steps(),
              (unsigned long long)w.prediction_misses(), w.pair_window());
  // CPU time of the window against wall x threads: well below 1 means the machine was busy
  // with other work (or the threads waited on each other).
  if (!a.clumps.empty())
    std::printf("clumps %zu spheres_per_clump %zu template %s\n", w.body_dynamics()->bodies(),
                std::size_t(n) / std::max<std::size_t>(1, w.body_dynamics()->bodies()), template_name(a.clumps).c_str());
  std::printf("cpu_s_window %.3f cpu_utilisation %.2f cpus_allowed %s\n", cpu, cpu / (s * a.threads),
              allowed_cpus().c_str());
  if (a.phases) {  // where the window's time went, per particle-step
    const PhaseTimes& ph = w.phase_times();
    const double k = 1e9 / (double(n) * a.steps);
    std::printf("phase_ns_per_particle_step drift %.1f sort %.1f list %.1f inner %.1f pairs %.1f finish %.1f "
                "(plain loops; pairs and finish: the first thread)\n",
                k * (ph.drift - ph0.drift), k * (ph.sort - ph0.sort), k * (ph.list - ph0.list),
                k * (ph.inner - ph0.inner), k * (ph.pairs - ph0.pairs), k * (ph.finish - ph0.finish));
  }
  // CPU time per particle-step (all threads): less disturbed than the wall time when other
  // processes share the CPUs (the wall time then includes the waits for a CPU)
  std::printf("cpu_ns_per_particle_step %.2f\n", 1e9 * cpu / (double(n) * a.steps));
  std::printf("ns_per_particle_step %.2f\n", 1e9 * s / (double(n) * a.steps));
  std::printf("particle_steps_per_s %.4e\n", pps);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  const char* env = std::getenv("BENCH_WORK");
  a.work = env && *env ? env : "/tmp/regolith-bench";
  for (int k = 1; k < argc; ++k) {
    const std::string s = argv[k];
    auto next = [&]() -> std::string {
      if (k + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", s.c_str()); std::exit(2); }
      return argv[++k];
    };
    if (s == "--n") a.n = std::stol(next());
    else if (s == "--threads") a.threads = std::stoi(next());
    else if (s == "--warm") a.warm = std::stoi(next());
    else if (s == "--steps") a.steps = std::stoi(next());
    else if (s == "--work") a.work = next();
    else if (s == "--prep-threads") a.prep_threads = std::stoi(next());
    else if (s == "--inner") a.inner = std::stod(next());
    else if (s == "--prepare") a.prepare_only = true;
    else if (s == "--phases") a.phases = true;
    else if (s == "--clumps") a.clumps = next();
    else if (s == "--fused") a.fused = std::stoi(next());
    else if (s == "--settle-max") a.settle_max = std::stoi(next());
    else {
      std::fprintf(stderr,
                   "usage: regolith_bench --n N --threads T [--work DIR] [--warm 1000] [--steps 4000]\n"
                   "                      [--prepare] [--prep-threads 1] [--inner MARGIN_M] [--phases]\n"
                   "                      [--clumps TEMPLATE.yaml] [--fused 0|1] [--settle-max ROUNDS]\n");
      return 2;
    }
  }
  try {
    if (std::system(("mkdir -p '" + a.work + "'").c_str()) != 0) throw std::runtime_error("cannot create " + a.work);
    if (a.prepare_only) return std::ifstream(cache_path(a)) ? 0 : prepare(a);
    return run(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regolith_bench: %s\n", e.what());
    return 1;
  }
}
