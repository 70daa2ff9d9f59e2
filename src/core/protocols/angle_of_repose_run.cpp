// The angle-of-repose run: a World driven through fill -> settle -> discharge -> rest ->
// measure for one AorConfig (run_angle_of_repose). The configuration, result files, progress
// lines and batches are in angle_of_repose.cpp.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/cone_wall.hpp"
#include "geometry/cylinder_wall.hpp"
#include "geometry/wall.hpp"
#include "io/vtk.hpp"
#include "io/yaml_section.hpp"
#include "protocols/angle_of_repose.hpp"
#include "protocols/process_batch.hpp"
#include "world/clumps.hpp"
#include "world/insertion.hpp"
#include "world/size_distribution.hpp"
#include "world/world.hpp"

namespace regolith {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// What a clogged funnel's error tells the user to change.
constexpr const char* kClogHint =
    " (grains arched over the outlet: widen geometry.funnel_outlet_diameter or lower the rolling/static friction or "
    "the adhesion)";

enum class Phase { Settle, Discharge, Rest, Done };
const char* phase_name(Phase p) {
  switch (p) {
    case Phase::Settle: return "settle";
    case Phase::Discharge: return "discharge";
    case Phase::Rest: return "rest";
    case Phase::Done: return "measure";
  }
  return "?";
}

class Runner {
 public:
  Runner(const AorConfig& c, const AorProgressFn& fn, AorResult& r) : c_(c), progress_(fn), res_(r) {}

  void run() {
    build();
    loop();
    measure();
    emit(Phase::Done, true);
  }

  void write_outputs() {
    if (c_.output_dir.empty()) return;
    const std::string dir = c_.output_dir;
    try {
      fs::create_directories(dir);
      {
        std::ofstream f(dir + "/config.yaml");
        f << c_.to_yaml();
      }
      if (measured_) {
        res_.measurement.write_profile_csv(dir + "/profile.csv");
        res_.measurement.write_section_csv(dir + "/section.csv");
        plot(dir + "/section.csv", dir + "/section.png");
      }
      if (world_ && world_->initialised()) {
        if (!vtk_) vtk_ = std::make_unique<VtkSeries>(dir + "/vtk");
        if (vtk_last_time_ != world_->time()) vtk_->write(*world_);
      }
    } catch (const std::exception& e) {
      res_.warnings.push_back(std::string("output: ") + e.what());
    }
  }

 private:
  // ---------------------------------------------------------------- set-up
  void build() {
    WorldSettings s;
    s.gravity = Vec3(0, 0, -c_.gravity);
    s.time_step = c_.time_step;
    s.time_step_safety = c_.time_step_safety;
    s.threads = c_.threads;
    world_ = std::make_unique<World>(s);
    World& w = *world_;
    Material pm = c_.material, wm = c_.wall_material;
    if (wm.name == pm.name) wm.name += "_wall";
    mp_ = w.materials().add(pm);
    mw_ = w.materials().add(wm);
    w.materials().set_default_interaction(c_.particle_particle);
    w.materials().set_interaction(mp_, mp_, c_.particle_particle);
    w.materials().set_interaction(mp_, mw_, c_.particle_wall);
    w.materials().set_interaction(mw_, mw_, c_.particle_wall);
    w.set_contact_model(c_.contact);

    SizeDistribution psd = c_.size_distribution();
    d50_ = c_.size_distribution_yaml.empty() ? c_.d50 : psd.d50();
    double unit_volume = kPi / 6 * psd.moment(3);  // mean volume of one filled sphere
    if (c_.shape != "sphere") {
      // one template, or a mix of shape classes by number; each class at the equivalent
      // diameter d50, the fill's slots sized for the widest
      mix_ = ClumpMix::load(c_.shape_path());
      const double br = mix_.scale_to_equivalent_diameter(c_.d50);
      psd = SizeDistribution::monodisperse(2 * br * 1.0001);
      unit_volume = kPi / 6 * std::pow(2 * br, 3);
      clumps_ = true;
    }
    dmax_ = psd.max();
    plate_r_ = 0.5 * c_.plate_diameter;
    auto& plate = w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3(0, 0, 1), plate_r_);
    plate.name = "plate";
    plate.material = mw_;
    if (clumps_) {
      // Clumps cannot be deleted by the world: the ones that leave the plate land here.
      auto& catcher = w.emplace_wall<PlaneWall>(Vec3(0, 0, -10 * dmax_), Vec3(0, 0, 1));
      catcher.name = "catch";
      catcher.material = mw_;
    }
    const double needed = double(c_.particles) * unit_volume / c_.fill_max_volume_fraction;
    InsertionOptions io;
    io.count = c_.particles;
    io.seed = c_.seed;
    io.method = c_.fill_method == "lattice"  ? InsertionOptions::Method::Lattice
                : c_.fill_method == "random" ? InsertionOptions::Method::Random
                                             : InsertionOptions::Method::Auto;
    io.bottom_up = true;
    io.gap = 0.01 * dmax_;
    InsertionResult ins;
    if (c_.method == "cylinder_lift") {
      const double rc = 0.5 * c_.cylinder_diameter;
      double h = c_.cylinder_height;
      const double cap = kPi * rc * rc * h;
      if (needed > cap) h = needed / (kPi * rc * rc);
      ins = fill_extending([&](double hh) { return Region::cylinder(Vec3::Zero(), rc, hh); }, h, psd, io);
      if (h > c_.cylinder_height * (1 + 1e-12))
        res_.warnings.push_back("cylinder extended from " + number_text(c_.cylinder_height, 4) + " m to " + number_text(h, 4) +
                                " m to hold " + std::to_string(c_.particles) + " particles");
      auto& cyl = w.emplace_wall<CylinderWall>(Vec3::Zero(), Vec3(0, 0, 1), rc, true, 0.0, h);
      cyl.name = "cylinder";
      cyl.material = mw_;
      cylinder_ = &cyl;
      outlet_z_ = std::numeric_limits<double>::infinity();
    } else {
      const double H = c_.method == "funnel_lifted" ? c_.lift_gap_diameters * d50_ : c_.funnel_height;
      const double ro = 0.5 * c_.funnel_outlet_diameter, rt = 0.5 * c_.funnel_top_diameter;
      const double hc = c_.funnel_cone_height;
      double hz = c_.funnel_cylinder_height;
      const double cap = kPi * hc * (ro * ro + ro * rt + rt * rt) / 3 + kPi * rt * rt * hz;
      if (needed > cap) hz += (needed - cap) / (kPi * rt * rt);
      ins = fill_extending([&](double hh) { return Region::funnel(Vec3(0, 0, H), ro, rt, hc, hh); }, hz, psd, io);
      if (hz > c_.funnel_cylinder_height * (1 + 1e-12))
        res_.warnings.push_back("funnel cylinder extended from " + number_text(c_.funnel_cylinder_height, 4) + " m to " +
                                number_text(hz, 4) + " m to hold " + std::to_string(c_.particles) + " particles");
      if (c_.funnel_outlet_diameter < 5 * dmax_)
        res_.warnings.push_back("funnel outlet is only " + number_text(c_.funnel_outlet_diameter / dmax_, 3) +
                                " particle diameters wide: the flow may arch and stop");
      auto& cone = w.emplace_wall<ConeWall>(Vec3(0, 0, H), Vec3(0, 0, 1), 0.0, ro, hc, rt, true);
      cone.name = "funnel_cone";
      funnel_.push_back(&cone);
      if (hz > 0) {
        auto& cyl = w.emplace_wall<CylinderWall>(Vec3(0, 0, H + hc), Vec3(0, 0, 1), rt, true, 0.0, hz);
        cyl.name = "funnel_cylinder";
        funnel_.push_back(&cyl);
      }
      auto& lid = w.emplace_wall<PlaneWall>(Vec3(0, 0, H + hc + hz), Vec3(0, 0, -1), rt + dmax_);
      lid.name = "funnel_lid";
      funnel_.push_back(&lid);
      auto& capw = w.emplace_wall<PlaneWall>(Vec3(0, 0, H), Vec3(0, 0, 1), ro + dmax_);
      capw.name = "cap";
      cap_ = &capw;
      funnel_.push_back(&capw);
      for (Wall* f : funnel_) f->material = mw_;
      outlet_z_ = H;
    }
    if (!ins.complete())
      throw std::runtime_error("fill: only " + std::to_string(ins.placed()) + " of " + std::to_string(c_.particles) +
                               " particles placed: " + ins.shortfall);
    if (clumps_) {
      ClumpSet& cs = ClumpSet::of(w);
      cs.set_threads(c_.threads);
      std::vector<int> ti;
      for (const ClumpTemplate& t : mix_.templates) ti.push_back(cs.add_template(t));
      std::mt19937_64 rng(c_.seed ^ 0x9e3779b97f4a7c15ull);
      // the classes from a stream of their own, so one template's orientations are those of any mix
      std::mt19937_64 classes(c_.seed ^ 0x6a09e667f3bcc909ull);
      std::uniform_real_distribution<double> u(0, 1);
      std::vector<std::size_t> count(ti.size(), 0);
      for (std::size_t k = 0; k < ins.placed(); ++k) {
        const std::size_t c = ti.size() > 1 ? mix_.pick(u(classes)) : 0;
        cs.add(w, ti[c], mp_, ins.x[k], random_rotation(rng));
        ++count[c];
      }
      for (std::size_t c = 0; c < ti.size(); ++c) res_.metrics["clumps_" + mix_.templates[c].name] += double(count[c]);
      units_ = ins.placed();
    } else {
      add_to_world(w, ins, mp_);
    }
    w.initialise();
    res_.metrics["time_step_s"] = w.dt();
  }

  template <class MakeRegion>
  InsertionResult fill_extending(MakeRegion make, double& h, const SizeDistribution& psd, const InsertionOptions& io) {
    InsertionResult ins;
    for (int attempt = 0; attempt < 6; ++attempt) {
      ins = fill_region(make(h), psd, io);
      if (ins.complete()) return ins;
      h = h * 1.35 + dmax_;
    }
    return ins;
  }

  // ---------------------------------------------------------------- observables
  std::size_t units() const {
    if (!clumps_) return std::as_const(*world_).particles().size();
    return units_;
  }
  // Kinetic energy of the stop criterion, per particle (per clump). Spin about the vertical is left
  // out for free spheres: no contact law here resists twisting, so a lone sphere on the plate can
  // spin in place forever without moving; it is no sign of a pile that is still forming.
  double criterion_ke() const {
    if (clumps_) return world_->kinetic_energy();
    const Particles& p = std::as_const(*world_).particles();
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& w = p.w[i];
      e += 0.5 * p.mass[i] * p.v[i].squaredNorm() + 0.5 * p.inertia[i] * (w.x() * w.x() + w.y() * w.y());
    }
    return e;
  }
  double ke_per_unit() const { return criterion_ke() / double(std::max<std::size_t>(units(), 1)); }
  std::size_t count_in_source() const {
    const Particles& p = std::as_const(*world_).particles();
    std::size_t n = 0;
    if (cylinder_) {
      for (std::size_t i = 0; i < p.size(); ++i) n += p.x[i].z() > cylinder_bottom() ? 1 : 0;
    } else {
      for (std::size_t i = 0; i < p.size(); ++i) n += p.x[i].z() > outlet_z_ ? 1 : 0;
    }
    return n;
  }
  double cylinder_bottom() const { return cylinder_->axis_point().z() + cylinder_->z0(); }
  double top_of_particles() const {
    const Particles& p = std::as_const(*world_).particles();
    double t = 0;
    for (std::size_t i = 0; i < p.size(); ++i) t = std::max(t, p.x[i].z() + p.radius[i]);
    return t;
  }
  std::size_t count_slow() const {
    const Particles& p = std::as_const(*world_).particles();
    std::size_t n = 0;
    for (const auto& v : p.v) n += v.squaredNorm() < 1e-4 ? 1 : 0;  // below 1 cm/s
    return n;
  }
  // Highest resting particle top below the funnel outlet (funnel_lifted).
  double pile_tip() const {
    const Particles& p = std::as_const(*world_).particles();
    const double gap = c_.lift_gap_diameters * d50_;
    const double vslow = std::max(0.02, 0.25 * std::sqrt(2 * c_.gravity * gap));
    double tip = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.x[i].z() > outlet_z_ - 0.5 * dmax_ || p.contacts[i] == 0) continue;
      if (p.v[i].squaredNorm() > vslow * vslow) continue;
      tip = std::max(tip, p.x[i].z() + p.radius[i]);
    }
    return tip;
  }

  void remove_lost() {
    const Particles& p = std::as_const(*world_).particles();
    const double zlim = -2 * dmax_;
    std::size_t lost = 0;
    for (std::size_t i = 0; i < p.size(); ++i) lost += (p.x[i].z() < zlim && p.body[i] < 0) ? 1 : 0;
    if (lost) lost_ += world_->remove_particles_if_not([&](std::size_t i) { return p.x[i].z() >= zlim; });
    if (std::as_const(*world_).particles().size() == 0) throw std::runtime_error("every particle left the plate");
  }

  void set_funnel_velocity(double vz) {
    for (Wall* f : funnel_) f->velocity = Vec3(0, 0, vz);
  }

  void emit(Phase ph, bool force = false) {
    if (!progress_) return;
    AorProgress p;
    p.phase = phase_name(ph);
    p.simulated_time = world_->time();
    p.kinetic_energy = world_->kinetic_energy();
    p.particles = std::as_const(*world_).particles().size();
    p.settled = count_slow();
    double f = 0;
    switch (ph) {
      case Phase::Settle: f = 0.05 * std::min(1.0, world_->time() / std::max(2 * c_.min_settle_time, 0.05)); break;
      case Phase::Discharge:
        f = 0.05 + 0.8 * (source0_ > 0 ? 1.0 - double(source_last_) / double(source0_) : 0.0);
        break;
      case Phase::Rest: {
        const double ke = ke_per_unit();
        double x = 0;
        if (ke_rest0_ > c_.stop_ke_per_particle && ke > 0)
          x = std::log(ke_rest0_ / ke) / std::log(ke_rest0_ / c_.stop_ke_per_particle);
        f = 0.85 + 0.14 * std::clamp(x, 0.0, 1.0);
        break;
      }
      case Phase::Done: f = 0.99; break;
    }
    f = std::max(f, std::min(0.99, world_->time() / c_.max_time));
    fraction_ = std::max(fraction_, std::min(f, 0.99));
    p.fraction_done = force && ph == Phase::Done ? 1.0 : fraction_;
    progress_(p);
  }

  // ---------------------------------------------------------------- phases
  void loop() {
    World& w = *world_;
    const double dt = w.dt();
    const std::uint64_t check_every = std::max<std::uint64_t>(1, std::uint64_t(std::llround(c_.check_interval / dt)));
    const std::uint64_t progress_every =
        std::max<std::uint64_t>(1, std::uint64_t(std::llround(c_.progress_interval / dt)));
    Phase ph = Phase::Settle;
    double phase_start = 0, last_change = 0;
    int below = 0;
    double next_vtk = c_.vtk_interval > 0 ? 0 : std::numeric_limits<double>::infinity();
    if (!c_.output_dir.empty() && c_.vtk_interval > 0) vtk_ = std::make_unique<VtkSeries>(c_.output_dir + "/vtk");
    if (progress_) {
      AorProgress p;
      p.phase = "fill";
      p.particles = w.particles().size();
      progress_(p);
    }
    bool terminated = false;
    std::uint64_t k = 0;
    while (ph != Phase::Done) {
      if (w.time() >= c_.max_time) {
        std::ostringstream m;
        m << "max_time " << c_.max_time << " s reached in phase '" << phase_name(ph)
          << "' before the kinetic-energy criterion (KE per particle " << ke_per_unit() << " J, threshold "
          << (ph == Phase::Settle ? c_.settle_ke_per_particle : c_.stop_ke_per_particle)
          << " J); the pile is measured as it is";
        res_.warnings.push_back(m.str());
        break;
      }
      if (w.time() >= next_vtk && vtk_) {
        vtk_->write(w);
        vtk_last_time_ = w.time();
        next_vtk += c_.vtk_interval;
      }
      w.step();
      ++k;
      if (k % check_every == 0) {
        remove_lost();
        const double t = w.time();
        const double ke = ke_per_unit();
        switch (ph) {
          case Phase::Settle:
            below = (t - phase_start >= c_.min_settle_time && ke < c_.settle_ke_per_particle) ? below + 1 : 0;
            if (below >= 2) {
              res_.metrics["settle_end_time_s"] = t;
              open_source();
              source0_ = source_last_ = count_in_source();
              ph = Phase::Discharge;
              phase_start = last_change = t;
              below = 0;
            }
            break;
          case Phase::Discharge: {
            const std::size_t n = count_in_source();
            if (n != source_last_) {
              source_last_ = n;
              last_change = t;
            }
            if (cylinder_) {
              if (cylinder_->enabled && cylinder_bottom() > top_of_particles() + 0.5 * dmax_) {
                cylinder_->enabled = false;
                cylinder_->velocity = Vec3::Zero();
                source_last_ = 0;
              }
              if (!cylinder_->enabled) to_rest(ph, t, ke);
            } else {
              if (c_.method == "funnel_lifted") steer_funnel();
              if (n == 0 || t - last_change >= c_.stall_time) {
                if (n > 0) stalled_ = true;
                set_funnel_velocity(0);
                to_rest(ph, t, ke);
              }
            }
            break;
          }
          case Phase::Rest:
            if (!cylinder_) {
              const std::size_t n = count_in_source();
              if (n != source_last_) source_last_ = n;
            }
            below = ke < c_.stop_ke_per_particle ? below + 1 : 0;
            if (below >= 2) {
              terminated = true;
              ph = Phase::Done;
            }
            break;
          case Phase::Done: break;
        }
      }
      if (k % progress_every == 0 && ph != Phase::Done) emit(ph);
    }
    res_.metrics["terminated_on_ke"] = terminated ? 1 : 0;
    res_.metrics["kinetic_energy_per_particle_j"] = ke_per_unit();
    res_.metrics["particles_lost"] = double(lost_);
    if (!cylinder_) {
      const std::size_t n = count_in_source();
      res_.metrics["particles_in_funnel"] = double(n);
      res_.metrics["funnel_outlet_height_m"] = outlet_z_;
      if (n > 0 && ph == Phase::Done)
        res_.warnings.push_back(std::to_string(n) + " particles stayed in the funnel" +
                                (stalled_ ? " (the flow stopped: the pile reached the outlet or the grains arched)"
                                          : ""));
    }
    res_.steps = w.steps();
    res_.simulated_time = w.time();
    emit(Phase::Done);
  }

  void open_source() {
    if (cylinder_) {
      cylinder_->velocity = Vec3(0, 0, c_.lift_speed);
    } else {
      cap_->enabled = false;
    }
  }

  void to_rest(Phase& ph, double t, double ke) {
    ph = Phase::Rest;
    ke_rest0_ = ke;
    res_.metrics["discharge_end_time_s"] = t;
  }

  // funnel_lifted: keep the outlet lift_gap_diameters d50 above the resting pile tip; the funnel
  // only rises, at most at lift_speed.
  void steer_funnel() {
    const double target = pile_tip() + c_.lift_gap_diameters * d50_;
    const double tau = 0.05;  // s, response time of the lift
    const double vz = std::clamp((target - outlet_z_) / tau, 0.0, c_.lift_speed);
    set_funnel_velocity(vz);
    outlet_z_ = static_cast<ConeWall*>(funnel_.front())->axis_point().z();
  }

  // ---------------------------------------------------------------- measurement
  void measure() {
    const Particles& p = std::as_const(*world_).particles();
    std::vector<Eigen::Vector3d> x;
    std::vector<double> r;
    double mass = 0;
    std::vector<double> radial;
    if (!cylinder_) outlet_z_ = static_cast<ConeWall*>(funnel_.front())->axis_point().z();
    // Grains in flight are not the pile: moving faster than v_flight and either touching nothing
    // (a grain bouncing off the pile, a thin stream) or falling, more down than sideways (a dense
    // stream below a funnel that has not emptied when run.max_time ends the run; grains running
    // down a slope of less than 45 deg stay). Kept, the stream's top would be taken for the apex
    // and the crop band would follow it.
    const double v_flight = std::max(0.02, 0.25 * std::sqrt(2 * c_.gravity * d50_));
    std::size_t in_flight = 0;
    double tip = 0;  // of every grain out of the funnel, a stream's too (the clog check below)
    std::vector<char> body_touches;  // a clump touches something when any of its members does
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.body[i] >= 0 && p.contacts[i] > 0) {
        if (std::size_t(p.body[i]) >= body_touches.size()) body_touches.resize(std::size_t(p.body[i]) + 1, 0);
        body_touches[std::size_t(p.body[i])] = 1;
      }
    const auto touches = [&](std::size_t i) {
      if (p.body[i] < 0) return p.contacts[i] > 0;
      return std::size_t(p.body[i]) < body_touches.size() && body_touches[std::size_t(p.body[i])] != 0;
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& c = p.x[i];
      if (c.z() <= 0 || c.z() >= outlet_z_) continue;  // below the plate, or still in the funnel
      if (c.head<2>().norm() > plate_r_ + dmax_) continue;
      tip = std::max(tip, c.z());
      const Vec3& v = p.v[i];
      const bool falling = -v.z() > v.head<2>().norm();
      if (v.squaredNorm() > v_flight * v_flight && (falling || !touches(i))) {
        ++in_flight;
        continue;
      }
      x.push_back(c);
      r.push_back(p.radius[i]);
      radial.push_back(c.head<2>().norm());
      if (!clumps_) mass += p.mass[i];
    }
    res_.particles = x.size();
    res_.metrics["particles_in_pile"] = double(x.size());
    res_.metrics["particles_in_flight"] = double(in_flight);
    if (!clumps_) res_.metrics["pile_mass_kg"] = mass;
    if (!radial.empty()) {
      std::sort(radial.begin(), radial.end());
      res_.metrics["pile_radius_m"] = radial[std::size_t(0.97 * double(radial.size() - 1))];
    }
    AorMeasureOptions o = c_.measure;
    o.axis_x_m = 0;
    o.axis_y_m = 0;
    o.plate_z_m = 0;
    o.d50_m = d50_;
    if (x.empty()) {
      const std::size_t held = cylinder_ ? 0 : count_in_source();
      if (held > 0)
        throw std::runtime_error("the funnel clogged: all " + std::to_string(held) +
                                 " particles left in the world stayed in it, none reached the plate" + kClogHint);
      throw std::runtime_error("measurement: no particles on the plate");
    }
    if (!cylinder_) {
      // A funnel that kept most of its grains while the pile stays well below the outlet has
      // clogged (the grains arched over it): what lies on the plate is a spill, not a pile, and
      // an angle of it would mislead a calibration. (A pile that grew up to the outlet ends the
      // ISO test legitimately and is measured; a lifted funnel rises ahead of its pile, so there
      // most grains held is a clog wherever the tip is.)
      const std::size_t held = count_in_source();
      const std::size_t out = x.size() + in_flight;
      if (held > out && (tip < outlet_z_ - 3 * d50_ || c_.method == "funnel_lifted"))
        throw std::runtime_error("the funnel clogged: " + std::to_string(held) + " of " +
                                 std::to_string(held + out) + " particles stayed in it while the pile tip is " +
                                 std::to_string((outlet_z_ - tip) / d50_).substr(0, 5) + " d50 below the outlet" +
                                 kClogHint);
    }
    try {
      res_.measurement = measure_angle_of_repose(x, r, o);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("measurement: ") + e.what());
    }
    measured_ = true;
    const AorMeasurement& m = res_.measurement;
    for (const auto& wtxt : m.warnings) res_.warnings.push_back("measurement: " + wtxt);
    res_.angle_deg = m.mean_deg;
    res_.angle_std_deg = m.std_deg;
    res_.metrics["angle_of_repose_deg"] = m.mean_deg;
    res_.metrics["angle_of_repose_std_deg"] = m.std_deg;
    res_.metrics["profile_angle_deg"] = m.profile_angle_deg;
    res_.metrics["pile_height_m"] = m.pile_height_m;
    res_.metrics["crop_top_m"] = m.crop_top_m;
    res_.metrics["crop_bottom_m"] = m.crop_bottom_m;
    res_.metrics["crop_reduced"] = m.crop_reduced ? 1 : 0;
    res_.metrics["sides_fitted"] = m.n_sides_fitted;
    res_.ok = true;
  }

  void plot(const std::string& csv, const std::string& png) {
    const std::string py = "/usr/bin/python3";
#ifdef REGOLITH_SOURCE_DIR
    const std::string script = std::string(REGOLITH_SOURCE_DIR) + "/scripts/plot_aor_section.py";
#else
    const std::string script = "scripts/plot_aor_section.py";
#endif
    if (!is_executable_file(py) || !fs::exists(script)) {
      res_.warnings.push_back("section.png not written: " + py + " or " + script + " is missing");
      return;
    }
    ProcessJob job;
    job.argv = {py, script, csv, png};
    job.env = {"MPLBACKEND=Agg"};
    const ProcessOutcome o = run_process(job, 120);
    if (!o.success())
      res_.warnings.push_back("section.png not written (" + o.describe() + "): " + o.stderr_end(300));
  }

  const AorConfig& c_;
  const AorProgressFn& progress_;
  AorResult& res_;
  std::unique_ptr<World> world_;
  std::unique_ptr<VtkSeries> vtk_;
  double vtk_last_time_ = -1;
  int mp_ = 0, mw_ = 0;
  double d50_ = 0, dmax_ = 0, plate_r_ = 0, outlet_z_ = 0;
  bool clumps_ = false, measured_ = false, stalled_ = false;
  ClumpMix mix_;
  std::size_t units_ = 0, lost_ = 0, source0_ = 0, source_last_ = 0;
  double ke_rest0_ = 0, fraction_ = 0;
  CylinderWall* cylinder_ = nullptr;
  PlaneWall* cap_ = nullptr;
  std::vector<Wall*> funnel_;  // cone first
};

}  // namespace

AorResult run_angle_of_repose(const AorConfig& config, const AorProgressFn& progress) {
  const auto t0 = Clock::now();
  AorResult res;
  std::unique_ptr<Runner> runner;
  try {
    config.validate();
    runner = std::make_unique<Runner>(config, progress, res);
    runner->run();
  } catch (const SimulationError& e) {
    res.ok = false;
    res.error = std::string("simulation unstable: ") + e.what();
  } catch (const std::exception& e) {
    res.ok = false;
    res.error = e.what();
  }
  if (runner) runner->write_outputs();
  res.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
  res.metrics["wall_time_s"] = res.wall_time;
  res.metrics["simulated_time_s"] = res.simulated_time;
  res.metrics["steps"] = double(res.steps);
  if (!config.output_dir.empty()) {
    try {
      write_aor_result_yaml(res, config.output_dir + "/result.yaml");
    } catch (const std::exception& e) {
      res.warnings.push_back(std::string("output: ") + e.what());
    }
  }
  return res;
}

}  // namespace regolith
