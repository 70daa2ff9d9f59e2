// A soil bin: set-up and preparation (pluviation, settling, plate compaction, levelling) and
// its measurements. Save, load and reset are in bed_io.cpp.
#include "terrain/bed.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/wall.hpp"
#include "io/yaml_section.hpp"
#include "terrain/bed_impl.hpp"
#include "world/insertion.hpp"
#include "world/size_distribution.hpp"

namespace regolith {

namespace fs = std::filesystem;

namespace {

// Solid fraction assumed for a pluviated deposit when sizing what to rain in; the top-up after
// settling corrects a wrong guess.
constexpr double kPackingGuess = 0.60;

// Volume of the part of a sphere (centre height zc, radius r) below the plane z = h.
double sphere_volume_below(double zc, double r, double h) {
  const double d = h - (zc - r);  // cap height from the bottom
  if (d <= 0) return 0;
  if (d >= 2 * r) return 4.0 / 3.0 * kPi * r * r * r;
  return kPi * d * d * (3 * r - d) / 3.0;
}

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ull + k + 0x632be59bd9b4e019ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

namespace bed_detail {

void build_world(Bed::Impl& b) {
  const BedDescription& d = b.desc;
  WorldSettings s;
  s.gravity = d.gravity;
  s.threads = d.threads;
  s.time_step_safety = d.time_step_safety;
  auto configure = [&](World& w) {
    MaterialTable& mt = w.materials();
    b.grain_mat = mt.add(b.material.material);
    b.wall_mat = mt.add(b.material.wall_material);
    mt.set_default_interaction(b.material.particle_wall);
    mt.set_interaction(b.grain_mat, b.grain_mat, b.material.particle_particle);
    mt.set_interaction(b.grain_mat, b.wall_mat, b.material.particle_wall);
    w.set_contact_model(b.material.contact);
  };
  // The time step of the smallest grain the distribution can draw, derived once.
  {
    World probe(s);
    configure(probe);
    probe.add_sphere(Vec3::Zero(), 0.5 * b.dmin, b.grain_mat);
    probe.initialise();
    s.time_step = probe.dt();
  }
  b.world = std::make_unique<World>(s);
  World& w = *b.world;
  configure(w);
  const double L = d.length, W = d.width;
  auto plane = [&](const char* name, const Vec3& point, const Vec3& normal) -> PlaneWall& {
    auto& p = w.emplace_wall<PlaneWall>(point, normal);
    p.name = name;
    p.material = b.wall_mat;
    return p;
  };
  plane("floor", Vec3(0.5 * L, 0, 0), Vec3(0, 0, 1));
  plane("wall_x_min", Vec3(0, 0, 0), Vec3(1, 0, 0));
  plane("wall_x_max", Vec3(L, 0, 0), Vec3(-1, 0, 0));
  plane("wall_y_min", Vec3(0.5 * L, -0.5 * W, 0), Vec3(0, 1, 0));
  plane("wall_y_max", Vec3(0.5 * L, 0.5 * W, 0), Vec3(0, -1, 0));
  if (d.compaction.enabled) {
    // Parked far above the bin and disabled until the compaction moves it in.
    auto& plate = plane("compaction_plate", Vec3(0.5 * L, 0, 4 * d.depth * d.pluviation.overfill + 10 * b.dmax),
                        Vec3(0, 0, -1));
    plate.enabled = false;
  }
  b.bed_walls = w.walls().size();
  if (b.clumps()) ClumpSet::of(w).set_threads(d.threads);  // (a loaded bed's checkpoint brings the bodies)
}

HeightMap bin_height_map(const Bed::Impl& b, double resolution) {
  double res = resolution > 0 ? resolution : b.desc.height_map_resolution > 0 ? b.desc.height_map_resolution : b.d50;
  const int nx = std::max(1, int(std::ceil(b.desc.length / res - 1e-9)));
  const int ny = std::max(1, int(std::ceil(b.desc.width / res - 1e-9)));
  return surface_height_map(std::as_const(*b.world).particles(), 0.0, -0.5 * b.desc.width, nx, ny, res);
}

BedStats measure(const Bed::Impl& b) {
  BedStats s = b.prepared;
  const Particles& p = std::as_const(*b.world).particles();
  s.particles = p.size();
  s.time_step = b.world->dt();
  const HeightMap m = bin_height_map(b, 0);
  double sum = 0, sum2 = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t n = 0;
  for (float z : m.z)
    if (!std::isnan(z)) {
      sum += z;
      sum2 += double(z) * z;
      lo = std::min(lo, double(z));
      hi = std::max(hi, double(z));
      ++n;
    }
  s.surface_mean = n ? sum / double(n) : 0;
  s.surface_std = n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / double(n)) / double(n - 1))) : 0;
  s.surface_min = n ? lo : 0;
  s.surface_max = n ? hi : 0;
  const double h = s.surface_mean, A = b.desc.length * b.desc.width;
  const double rho = b.material.material.density;
  double v = 0, vcore = 0;
  // A clump member's share of its grain's volume: the union's volume over its spheres' (they
  // overlap), exact for grains wholly below a cut, a close estimate for those it cuts.
  std::vector<double> share;
  const auto* clumps = dynamic_cast<const ClumpSet*>(std::as_const(*b.world).body_dynamics());
  if (clumps)
    for (int t = 0; t < clumps->templates(); ++t) {
      const ClumpTemplate& T = clumps->clump_template(t);
      double sum = 0;
      for (double r : T.radii) sum += 4.0 / 3.0 * kPi * r * r * r;
      share.push_back(T.volume / sum);
    }
  auto share_of = [&](std::size_t k) {
    return clumps && p.body[k] >= 0 ? share[std::size_t(clumps->template_of(std::size_t(p.body[k])))] : 1.0;
  };
  s.grains = clumps ? clumps->bodies() + std::size_t(std::count(p.body.begin(), p.body.end(), -1)) : p.size();
  const double margin = 2 * b.d50;
  const double zlo = margin, zhi = h - margin;
  const double xlo = margin, xhi = b.desc.length - margin, ylo = -0.5 * b.desc.width + margin, yhi = -ylo;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double zc = p.x[k].z(), r = p.radius[k], f = share_of(k);
    v += f * sphere_volume_below(zc, r, h);
    const double x = p.x[k].x(), y = p.x[k].y();
    if (zhi > zlo && x >= xlo && x <= xhi && y >= ylo && y <= yhi)
      vcore += f * (sphere_volume_below(zc, r, zhi) - sphere_volume_below(zc, r, zlo));
  }
  s.grain_volume = v;
  s.porosity = h > 0 ? 1 - v / (A * h) : 1;
  s.bulk_density = h > 0 ? rho * v / (A * h) : 0;
  const double core = (xhi - xlo) * (yhi - ylo) * (zhi - zlo);
  s.core_porosity = (zhi > zlo && xhi > xlo && yhi > ylo) ? 1 - vcore / core : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace bed_detail

// ---------------------------------------------------------------------------- preparation

namespace {

class Preparation {
 public:
  Preparation(Bed::Impl& b, const BedProgressFn& progress) : b_(b), w_(*b.world), progress_(progress) {}

  void run() {
    const auto t0 = std::chrono::steady_clock::now();
    const BedDescription& d = b_.desc;
    const double A = d.length * d.width;
    const double fill_height = d.depth * (d.levelling.enabled ? d.pluviation.overfill : 1.0);
    pluviate(A * fill_height * kPackingGuess);
    settle("settling");
    // Top up while the settled deposit is short of the fill height (a looser packing than guessed).
    for (int round = 0; round < 3 && d.levelling.enabled; ++round) {
      const BedStats s = bed_detail::measure(b_);
      const double need = d.depth + b_.dmax;
      if (s.surface_mean - s.surface_std >= need) break;
      const double solid = std::max(0.3, 1 - s.porosity);
      pluviate(inserted_volume_ + A * (fill_height + b_.dmax - s.surface_mean) * solid);
      settle("settling");
    }
    if (d.compaction.enabled) {
      compact();
      settle("settling");
    }
    if (d.levelling.enabled) {
      level();
      settle("levelling");
    }
    b_.prepared.inserted = inserted_;
    b_.prepared.simulated_seconds = w_.time();
    b_.prepared.preparation_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const BedStats s = bed_detail::measure(b_);
    if (d.levelling.enabled && s.surface_mean < d.depth - b_.d50)
      b_.prepared.warnings.push_back("the levelled surface lies at " + number_text(s.surface_mean, 4) +
                                     " m, below bin.depth " + number_text(d.depth, 4) +
                                     " m: raise pluviation.overfill (compaction sank the deposit)");
    emit("done", 1, "prepared: " + std::to_string(s.grains) + " grains" +
                        (b_.clumps() ? " (" + std::to_string(s.particles) + " spheres)" : std::string()));
  }

 private:
  void emit(const std::string& phase, double fraction, const std::string& msg) {
    if (!progress_) return;
    BedProgress p;
    p.phase = phase;
    p.fraction = std::clamp(fraction, 0.0, 1.0);
    p.message = msg;
    progress_(p);
  }

  std::uint64_t steps_for(double seconds) const {
    return std::max<std::uint64_t>(1, std::uint64_t(std::llround(seconds / w_.dt())));
  }

  double top_of_grains() const {
    const Particles& p = std::as_const(w_).particles();
    double t = 0;
    for (std::size_t k = 0; k < p.size(); ++k) t = std::max(t, p.x[k].z() + p.radius[k]);
    return t;
  }

  // Kinetic energy per grain of the settling criterion; spin about the vertical is left out: no
  // contact law here resists twisting, so a grain can spin in place on the surface forever.
  double ke_per_grain() const {
    // Clumps: their whole kinetic energy, per clump (a clump resting on several contacts does
    // resist twisting)
    if (b_.clumps()) return w_.kinetic_energy() / double(std::max<std::size_t>(1, clumps().bodies()));
    const Particles& p = std::as_const(w_).particles();
    double e = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec3& om = p.w[k];
      e += 0.5 * p.mass[k] * p.v[k].squaredNorm() + 0.5 * p.inertia[k] * (om.x() * om.x() + om.y() * om.y());
    }
    return p.size() ? e / double(p.size()) : 0;
  }

  // Rain layers in until target_volume of solid has been inserted, one layer every
  // layer mass / (deposition_rate x area) seconds.
  void pluviate(double target_volume) {
    const BedDescription& d = b_.desc;
    const double A = d.length * d.width, rho = b_.material.material.density;
    const double g = -d.gravity.z();
    const double t = d.pluviation.layer_thickness > 0 ? d.pluviation.layer_thickness : 2 * b_.dmax;
    // clumps: each in the slot of the sphere that holds the widest class
    const SizeDistribution psd = b_.clumps() ? SizeDistribution::monodisperse(b_.dmax)
                                             : d.size_distribution(b_.material.size_distribution_yaml, b_.material.d50);
    const double v_impact2 = 2 * g * d.pluviation.drop_height;
    const double start_volume = inserted_volume_;
    double next = w_.time();
    while (inserted_volume_ < target_volume) {
      if (w_.initialised() && w_.time() < next) w_.run(steps_for(next - w_.time()));
      const double z0 = top_of_grains() + 0.5 * b_.dmax;
      InsertionOptions io;
      io.volume_fraction = d.pluviation.layer_volume_fraction;
      io.seed = mix_seed(d.seed, layers_);
      io.method = InsertionOptions::Method::Random;
      io.gap = 0.02 * b_.dmax;
      const Region region = Region::box(Vec3(0, -0.5 * d.width, z0), Vec3(d.length, 0.5 * d.width, z0 + t));
      InsertionResult ins = fill_region(region, psd, io);
      if (ins.placed() == 0) throw std::runtime_error("pluviation: no grain fits a layer: " + ins.shortfall);
      // Grains start with the speed that makes their free fall onto the deposit (estimated from
      // the volume inserted) end at the impact speed of a fall from drop_height.
      const double surface = inserted_volume_ / (A * kPackingGuess);
      const double fall = std::max(0.0, z0 + 0.5 * t - surface);
      const double v0 = std::sqrt(std::max(0.0, v_impact2 - 2 * g * fall));
      double vol = 0;
      if (b_.clumps()) {
        vol = add_clumps(ins, Vec3(0, 0, -v0));
      } else {
        add_to_world(w_, ins, b_.grain_mat, Vec3(0, 0, -v0));
        for (double r : ins.radius) vol += 4.0 / 3.0 * kPi * r * r * r;
      }
      inserted_volume_ += vol;
      inserted_ += ins.placed();
      ++layers_;
      w_.initialise();  // the time step is fixed (build_world), so only the lists are rebuilt
      next = w_.time() + vol * rho / (d.pluviation.deposition_rate * A);
      emit("pluviation", (inserted_volume_ - start_volume) / std::max(1e-30, target_volume - start_volume),
           "layer " + std::to_string(layers_) + ": " + std::to_string(w_.particles().size()) + " grains");
    }
    if (w_.time() < next) w_.run(steps_for(next - w_.time()));
  }

  ClumpSet& clumps() const { return ClumpSet::of(w_); }

  // A layer's slots filled with clumps, each of a class drawn by number and in a uniformly
  // random orientation, from streams of the layer's own; returns their solid volume.
  double add_clumps(const InsertionResult& ins, const Vec3& v) {
    ClumpSet& cs = clumps();
    const ClumpMix& mix = b_.clump_mix;
    if (clump_template_.empty())
      for (const ClumpTemplate& t : mix.templates) clump_template_.push_back(cs.add_template(t));
    const std::uint64_t seed = mix_seed(b_.desc.seed, layers_);
    std::mt19937_64 turn(seed ^ 0x9e3779b97f4a7c15ull), classes(seed ^ 0x6a09e667f3bcc909ull);
    double vol = 0;
    for (std::size_t k = 0; k < ins.placed(); ++k) {
      const std::size_t c = mix.templates.size() > 1 ? mix.pick(SizeDistribution::unit(classes())) : 0;
      cs.add(w_, clump_template_[c], b_.grain_mat, ins.x[k], random_rotation(turn), v);
      vol += mix.templates[c].volume;
    }
    return vol;
  }

  void settle(const std::string& phase) {
    const SettlingSettings& s = b_.desc.settling;
    const double t0 = w_.time(), thr = s.kinetic_energy_per_grain;
    const std::uint64_t chunk = steps_for(0.005);
    while (true) {
      w_.run(chunk);
      const double e = ke_per_grain(), el = w_.time() - t0;
      const double frac = std::max(el / s.max_time, e > thr ? std::log(thr) / std::log(std::max(e, 1e-300)) : 1.0);
      emit(phase, frac, "kinetic energy per grain " + number_text(e, 3) + " J after " + number_text(el, 3) + " s");
      if (el >= s.min_time && e < thr) return;
      if (el >= s.max_time) {
        b_.prepared.warnings.push_back(phase + ": stopped at max_time " + number_text(s.max_time, 4) +
                                       " s with kinetic energy per grain " + number_text(e, 3) + " J (threshold " +
                                       number_text(thr, 3) + " J)");
        return;
      }
    }
  }

  void compact() {
    const CompactionSettings& c = b_.desc.compaction;
    const double A = b_.desc.length * b_.desc.width;
    auto* plate = static_cast<PlaneWall*>(w_.walls()[b_.bed_walls - 1].get());
    // Move the parked plate to just above the grains.
    const double z_start = top_of_grains() + 0.25 * b_.dmax;
    const double dz = z_start - plate->point().z();
    plate->velocity = Vec3(0, 0, dz / w_.dt());
    plate->advance(w_.dt());
    plate->velocity = Vec3(0, 0, -c.speed);
    plate->enabled = true;
    const double t0 = w_.time();
    const std::uint64_t chunk = steps_for(0.001);
    const Particles& p = std::as_const(w_).particles();
    bool reached = false;
    while (w_.time() - t0 < c.max_time) {
      double fz = 0;
      for (std::uint64_t k = 0; k < chunk; ++k) {
        w_.step();
        fz += plate->force.z();
      }
      const double pressure = std::max(0.0, fz / double(chunk) / A);  // the grains push the plate up
      const double zp = plate->point().z();
      double mass = 0;  // (a clump's members each carry its mass: counted once, at its centre)
      if (b_.clumps()) {
        for (std::size_t c = 0; c < clumps().bodies(); ++c)
          if (clumps().state(c).x.z() < zp) mass += clumps().mass(c);
      } else {
        for (std::size_t k = 0; k < p.size(); ++k)
          if (p.x[k].z() < zp) mass += p.mass[k];
      }
      const double density = mass / (A * zp);
      const double pr = pressure;
      emit("compaction", c.target_bulk_density > 0 ? density / c.target_bulk_density : pr / c.target_pressure,
           "plate at " + number_text(zp, 4) + " m, pressure " + number_text(pr, 3) + " Pa, bulk density " +
               number_text(density, 4) + " kg/m^3");
      if ((c.target_bulk_density > 0 && density >= c.target_bulk_density) ||
          (c.target_bulk_density == 0 && pr >= c.target_pressure)) {
        reached = true;
        break;
      }
    }
    if (!reached)
      b_.prepared.warnings.push_back("compaction: target not reached within max_time " + number_text(c.max_time, 4) + " s");
    // Lift until the plate is clear of every grain, then park it.
    plate->velocity = Vec3(0, 0, c.speed);
    const double t1 = w_.time();
    while (w_.time() - t1 < c.max_time + 1) {
      w_.run(chunk);
      if (plate->point().z() > top_of_grains() + 0.5 * b_.dmax) break;
    }
    plate->velocity = Vec3::Zero();
    plate->enabled = false;
  }

  void level() {
    const double h = b_.desc.depth;
    const Particles& p = std::as_const(w_).particles();
    // (clumps by their centre of mass, whole)
    const std::size_t removed =
        b_.clumps() ? clumps().remove_if(w_, [&](std::size_t c) { return clumps().state(c).x.z() > h; })
                    : w_.remove_particles_if_not([&](std::size_t k) { return p.x[k].z() <= h; });
    emit("levelling", 1, std::to_string(removed) + " grains above " + number_text(h, 4) + " m removed");
    if (w_.particles().size() == 0) throw std::runtime_error("levelling: no grain lies below bin.depth");
  }

  Bed::Impl& b_;
  World& w_;
  const BedProgressFn& progress_;
  double inserted_volume_ = 0;
  std::size_t inserted_ = 0;
  std::uint64_t layers_ = 0;
  std::vector<int> clump_template_;  // the ClumpSet's template index of each class
};

}  // namespace

// ---------------------------------------------------------------------------- Bed

Bed::Bed() : impl_(std::make_unique<Impl>()) {}
Bed::~Bed() = default;

BedDescription Bed::read_description(const std::string& path) { return read_bed_description(path); }

namespace bed_detail {
// Reads the material, checks the description against it and fills the scale fields.
void check_against_material(Bed::Impl& b) {
  const BedDescription& d = b.desc;
  const std::string file = d.source.empty() ? "bed description" : d.source;
  auto fail = [&](const std::string& key, const std::string& what) {
    throw std::invalid_argument(file + ": " + key + ": " + what);
  };
  try {
    d.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file + ": " + e.what());
  }
  try {
    b.material = read_calibrated_material(d.material_file);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file + ": material: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(file + ": material: " + e.what());
  }
  SizeDistribution psd = SizeDistribution::monodisperse(1);
  try {
    psd = d.size_distribution(b.material.size_distribution_yaml, b.material.d50);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file + ": " + e.what());
  }
  b.d50 = psd.d50();
  b.dmin = psd.min();
  b.dmax = psd.max();
  // The grains' shape, and the material's: a material is calibrated for one shape of grain.
  const std::string calibrated = b.material.shape.empty() ? "sphere" : b.material.shape;
  b.shape = d.shape.empty() ? calibrated : d.shape;
  const std::string shape_key = d.shape.empty() ? "material particles.shape" : "particles.shape";
  auto same_shape = [](const std::string& x, const std::string& y) {
    std::error_code ec;
    return x == y || (x != "sphere" && y != "sphere" && fs::equivalent(x, y, ec));
  };
  if (!same_shape(b.shape, calibrated) && !d.force)
    fail("particles.shape", "the bed's grains are '" + b.shape + "', the material " + d.material_file +
                                " was calibrated with '" + calibrated +
                                "' grains: calibrate the material with this shape, or set force: true");
  b.clump_mix = ClumpMix();
  if (b.shape != "sphere") {
    std::error_code ec;
    if (!fs::is_regular_file(b.shape, ec))
      fail(shape_key, "'" + b.shape + "' is neither 'sphere' nor a clump template or shape-class mix file");
    ClumpMix mix;
    try {
      mix = ClumpMix::load(b.shape);
    } catch (const std::exception& e) {
      fail(shape_key, e.what());
    }
    if (psd.min() != psd.max())
      fail("particles.size_distribution",
           "clump grains take one equivalent diameter (its d50): give a monodisperse distribution, or none for the "
           "material's d50");
    // each class at the equivalent diameter d50 (as the angle-of-repose protocol scales them); a
    // grain's slot in the rain is the sphere that holds the widest class
    const double bound = mix.scale_to_equivalent_diameter(b.d50);
    double smallest = std::numeric_limits<double>::infinity();
    for (const ClumpTemplate& t : mix.templates)
      for (double r : t.radii) smallest = std::min(smallest, r);
    b.clump_mix = std::move(mix);
    b.dmin = 2 * smallest;
    b.dmax = 2 * bound * 1.0001;
  }
  if (b.material.d50 > 0) {
    const double ratio = std::max(b.d50 / b.material.d50, b.material.d50 / b.d50);
    if (ratio > d.scale_tolerance * (1 + 1e-12) && !d.force)
      fail("particles.size_distribution",
           "the bed's d50 " + number_text(b.d50, 4) + " m differs from the calibration's d50 " +
               number_text(b.material.d50, 4) + " m (" + d.material_file + ") by a factor " + number_text(ratio, 3) +
               ", more than particles.scale_tolerance " + number_text(d.scale_tolerance, 3) +
               ": calibrate the material at this scale, or set force: true");
  }
  const double min_depth = 4 * b.dmax;
  if (d.depth < min_depth)
    fail("bin.depth", number_text(d.depth, 4) + " m is below 4 largest grain diameters (" + number_text(min_depth, 4) +
                          " m): the bed would not hold its grains");
  if (d.length < min_depth) fail("bin.length", "must be at least 4 largest grain diameters (" + number_text(min_depth, 4) + " m)");
  if (d.width < min_depth) fail("bin.width", "must be at least 4 largest grain diameters (" + number_text(min_depth, 4) + " m)");
}
}  // namespace bed_detail

std::unique_ptr<Bed> Bed::prepare(const BedDescription& d, const BedProgressFn& progress) {
  std::unique_ptr<Bed> bed(new Bed());
  Impl& b = *bed->impl_;
  b.desc = d;
  bed_detail::check_against_material(b);
  bed_detail::reference_of(d.material_file, b.material_kind, b.material_ref);
  bed_detail::build_world(b);
  Preparation(b, progress).run();
  b.initial_map = bed_detail::bin_height_map(b, 0);
  b.reset_checkpoint = bed_detail::checkpoint_bytes(*b.world);
  return bed;
}

World& Bed::world() { return *impl_->world; }
const World& Bed::world() const { return *impl_->world; }
const BedDescription& Bed::description() const { return impl_->desc; }
BedStats Bed::stats() const { return bed_detail::measure(*impl_); }
HeightMap Bed::height_map(double resolution) const { return bed_detail::bin_height_map(*impl_, resolution); }
const HeightMap& Bed::initial_height_map() const { return impl_->initial_map; }
double Bed::length() const { return impl_->desc.length; }
double Bed::width() const { return impl_->desc.width; }
double Bed::depth() const { return impl_->desc.depth; }
const CalibratedMaterial& Bed::material() const { return impl_->material; }
int Bed::grain_material() const { return impl_->grain_mat; }
int Bed::wall_material() const { return impl_->wall_mat; }
std::size_t Bed::bed_walls() const { return impl_->bed_walls; }
double Bed::d50() const { return impl_->d50; }
double Bed::max_diameter() const { return impl_->dmax; }
const std::string& Bed::material_reference_kind() const { return impl_->material_kind; }
const std::string& Bed::material_reference() const { return impl_->material_ref; }

}  // namespace regolith
