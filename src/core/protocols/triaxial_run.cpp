// The triaxial run: a World driven through fill -> expand -> compact -> consolidate -> shear for
// one TriaxialConfig (run_triaxial), with the servo controls and the pressure membrane. The
// configuration, result files, progress lines and batches are in triaxial.cpp.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "contact/kernel.hpp"
#include "geometry/cylinder_wall.hpp"
#include "geometry/wall.hpp"
#include "io/yaml_section.hpp"
#include "protocols/config_checks.hpp"
#include "protocols/triaxial.hpp"
#include "world/insertion.hpp"
#include "world/size_distribution.hpp"
#include "world/world.hpp"

namespace regolith {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
using namespace config_checks;

// Normal force of one particle-wall contact from its overlap, by the world's normal law: the
// elastic part and the dashpot (as contact/kernel.hpp computes them), and the tangent stiffness.
struct WallNormalLaw {
  NormalModel model = NormalModel::Hertz;
  PairCoeffs pc;
  double e_particle = 0, e_wall = 0;
  double force(double s, double r, double m, double sdot, double& k) const {
    if (!(s > 0)) {
      k = 0;
      return 0;
    }
    double f = 0;
    if (model == NormalModel::Hertz) {
      const double KH = 4.0 / 3.0 * pc.e_star * std::sqrt(r), sq = std::sqrt(s);
      f = KH * s * sq + pc.damping * std::sqrt(m * KH) * std::sqrt(sq) * sdot;
      k = 1.5 * KH * sq;
    } else {
      const double ki = e_particle * 2 * r, kw = e_wall * 2 * r, K = ki * kw / (ki + kw);
      f = K * s + (model == NormalModel::LinearDashpot ? pc.damping * std::sqrt(m * K) * sdot : 0.0);
      k = K;
    }
    return std::max(f, 0.0);
  }
};

// Flexible boundary: the confining pressure on the outermost particle of each cell of an (angle,
// height) grid over the lateral surface, each pushed radially inwards by pressure x cell area. The
// membrane radius is the mean outer extent (rho + r) of those particles.
class PressureMembrane : public ForceHook {
 public:
  PressureMembrane(double pressure, double cell) : pressure_(pressure), cell_(cell) {}
  double z_bot = 0, z_top = 0;
  double radius() const { return radius_; }
  std::size_t loaded() const { return loaded_; }
  std::string name() const override { return "pressure_membrane"; }
  void add_forces(World& w, double) override {
    Particles& p = w.particles();
    const double H = z_top - z_bot;
    if (!(H > 0) || p.size() == 0) return;
    const double Rg = radius_ > 0 ? radius_ : guess_radius(p);
    const int nt = std::max(6, int(std::lround(2 * kPi * Rg / cell_)));
    const int nz = std::max(1, int(std::lround(H / cell_)));
    best_.assign(std::size_t(nt) * nz, -1);
    ext_.assign(std::size_t(nt) * nz, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.x[i];
      const double rho = std::hypot(x.x(), x.y());
      const double th = std::atan2(x.y(), x.x());
      int a = int(std::floor((th + kPi) / (2 * kPi) * nt));
      a = std::clamp(a, 0, nt - 1);
      int b = int(std::floor((x.z() - z_bot) / H * nz));
      b = std::clamp(b, 0, nz - 1);
      const std::size_t k = std::size_t(b) * nt + a;
      const double e = rho + p.radius[i];
      if (best_[k] < 0 || e > ext_[k]) {
        best_[k] = long(i);
        ext_[k] = e;
      }
    }
    double sum = 0;
    std::size_t filled = 0;
    for (std::size_t k = 0; k < best_.size(); ++k)
      if (best_[k] >= 0) {
        sum += ext_[k];
        ++filled;
      }
    if (!filled) return;
    radius_ = sum / double(filled);
    // the load of an empty cell (a gap between spheres) goes to the others: the total is exact
    const double area = 2 * kPi * radius_ * H / double(filled);
    loaded_ = filled;
    for (std::size_t k = 0; k < best_.size(); ++k) {
      if (best_[k] < 0) continue;
      const std::size_t i = std::size_t(best_[k]);
      const Vec3& x = p.x[i];
      const double rho = std::hypot(x.x(), x.y());
      if (!(rho > 0)) continue;
      const Vec3 er(x.x() / rho, x.y() / rho, 0);
      p.f[i] -= pressure_ * area * er;
    }
    force_total_ = pressure_ * area * double(filled);
  }
  // Lateral stress it applies (the pressure, over the cells that hold a particle).
  double lateral_stress(double H) const {
    return radius_ > 0 && H > 0 ? force_total_ / (2 * kPi * radius_ * H) : 0.0;
  }

 private:
  double guess_radius(const Particles& p) const {
    double m = 0;
    for (std::size_t i = 0; i < p.size(); ++i) m = std::max(m, std::hypot(p.x[i].x(), p.x[i].y()) + p.radius[i]);
    return m;
  }
  double pressure_, cell_, radius_ = 0, force_total_ = 0;
  std::size_t loaded_ = 0;
  std::vector<long> best_;
  std::vector<double> ext_;
};

struct Stresses {
  double top = 0, bot = 0, axial = 0, lateral = 0, mean = 0;
  double k_top = 0, k_bot = 0, k_lat = 0;  // summed contact stiffness on each wall (N/m)
  double radius = 0, height = 0;
};

class Runner {
 public:
  Runner(const TriaxialConfig& c, const TriaxialProgressFn& progress, TriaxialResult& res)
      : c_(c), progress_(progress), res_(res), s3_(c.confining_stress) {}

  void run() {
    res_.confining_stress = s3_;
    res_.porosity_target = c_.porosity;
    build();
    expand();
    compact();
    consolidate();
    shear();
    finish();
  }

  void write_outputs() {
    if (c_.output_dir.empty()) return;
    try {
      fs::create_directories(c_.output_dir);
      std::ofstream(c_.output_dir + "/config.yaml") << c_.to_yaml();
      write_triaxial_curve_csv(res_, c_.output_dir + "/curve.csv");
      if (!res_.snapshot.empty()) write_triaxial_snapshot_csv(res_, c_.output_dir + "/particles.csv");
    } catch (const std::exception& e) {
      res_.warnings.push_back(std::string("output: ") + e.what());
    }
  }

 private:
  // ------------------------------------------------------------------ set-up
  void build() {
    phase_ = "fill";
    psd_ = c_.size_distribution();
    const double R = 0.5 * c_.diameter, H = c_.height;
    const double vcell = kPi * R * R * H;
    const double vmean = kPi / 6 * psd_.moment(3);
    const std::size_t n = c_.sample_spheres(psd_);  // (validate() refused fewer than 20)
    d50_ = psd_.d50();
    vmean_ = vmean;
    // the random fill at initial_scale of the final radii
    const double s0 = c_.initial_scale;
    SizeDistribution small;
    if (c_.size_distribution_yaml.empty())
      small = c_.d_min == c_.d_max ? SizeDistribution::monodisperse(c_.d_min * s0)
                                   : SizeDistribution::uniform(c_.d_min * s0, c_.d_max * s0, SizeBasis::Number);
    else {
      std::vector<double> d = psd_.sample(4096, c_.seed + 17);
      for (auto& x : d) x *= s0;
      small = SizeDistribution::discrete(d, std::vector<double>(d.size(), 1.0), SizeBasis::Number);
    }
    InsertionOptions io;
    io.count = n;
    io.seed = c_.seed;
    io.method = InsertionOptions::Method::Auto;
    const InsertionResult ins = fill_region(Region::cylinder(Vec3::Zero(), R, H), small, io);
    if (!ins.complete()) bad("sample", "could not place the spheres: " + ins.shortfall);
    // final radii: the fill's / s0, scaled so that the solid volume is exactly the target's
    double vs = 0;
    for (double r : ins.radius) vs += 4.0 / 3.0 * kPi * std::pow(r / s0, 3);
    const double fix = std::cbrt((1 - c_.porosity) * vcell / vs);
    WorldSettings ws;
    ws.gravity = Vec3::Zero();
    ws.threads = c_.threads;
    ws.time_step = c_.time_step;
    ws.time_step_safety = c_.time_step_safety;
    w_ = World(ws);
    Material grain = c_.material;
    Material plate = c_.material, memb = c_.material;
    plate.name = "platen";
    memb.name = "membrane";
    w_.materials().add(grain);
    w_.materials().add(plate);
    w_.materials().add(memb);
    set_friction(0.0, 0.0);
    ContactModelSpec spec = c_.contact;
    spec.bond = "none";  // bonds act through the ParallelBondModel hook; the kernel's fast path stays on
    w_.set_contact_model(spec);
    bot_ = &w_.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
    bot_->name = "bottom_plate";
    bot_->material = 1;
    top_ = &w_.emplace_wall<PlaneWall>(Vec3(0, 0, H), -Vec3::UnitZ());
    top_->name = "top_plate";
    top_->material = 1;
    cyl_ = &w_.emplace_wall<CylinderWall>(Vec3::Zero(), Vec3::UnitZ(), R, true);
    cyl_->name = "cylinder";
    cyl_->material = 2;
    target_r_.resize(ins.placed());
    for (std::size_t i = 0; i < ins.placed(); ++i) {
      w_.add_sphere(ins.x[i], ins.radius[i], 0);
      target_r_[i] = ins.radius[i] / s0 * fix;  // ids are the insertion order 0..n-1
    }
    scale_ = s0 / fix;  // current radius / final radius
    vsolid_ = (1 - c_.porosity) * vcell;
    res_.particles = w_.particles().size();
    init_world();
    law_.model = w_.contact_model().normal;
    report(true);
  }

  void set_friction(double mu, double mu_r) {
    Interaction pp = c_.particle_particle;
    pp.friction = mu;
    pp.rolling_friction = mu_r;
    MaterialTable& mt = w_.materials();
    mt.set_default_interaction(pp);
    mt.set_interaction(0, 0, pp);
    mt.set_interaction(0, 1, c_.platen);
    mt.set_interaction(0, 2, c_.membrane);
    mt.set_interaction(1, 1, c_.platen);
    mt.set_interaction(2, 2, c_.membrane);
    mt.set_interaction(1, 2, c_.membrane);
  }

  // (Re)initialise after a change of materials, radii or bonds: the contact table, time step
  // (bonds included), neighbour lists.
  void init_world() {
    w_.settings().time_step = c_.time_step;
    // The growth's rebuild budget (scale_radii: 0.05 skin of growth per list) is counted against
    // the inner list's default margin, which a wider margin would change the contacts of, so the
    // margin stays fixed here (World::choose_inner_margin widens it where lists stand briefly,
    // as they do while the radii grow).
    w_.settings().adaptive_inner_margin = false;
    w_.initialise();
    if (bonds_ && bonds_->intact() > 0) {
      const double tb = c_.time_step_safety * bonds_->critical_time_step(w_.particles());
      if (tb < w_.dt()) {
        w_.settings().time_step = tb;
        w_.initialise();
      }
    }
    law_.model = w_.contact_model().normal;
    law_.e_particle = c_.material.youngs_modulus;
    law_.e_wall = c_.material.youngs_modulus;
    built_at_ = w_.neighbors().builds();
    grown_since_build_ = 0;
  }

  // ------------------------------------------------------------------ measurements
  Stresses measure() {
    Stresses s;
    const Particles& p = w_.particles();
    const double zb = bot_->point().z(), zt = top_->point().z();
    s.height = zt - zb;
    const bool memb = membrane_ != nullptr;
    s.radius = memb ? membrane_->radius() : cyl_->radius();
    const double A = kPi * s.radius * s.radius;
    s.top = top_->force.z() / A;
    s.bot = -bot_->force.z() / A;
    s.axial = c_.axial_measurement == "top" ? s.top : 0.5 * (s.top + s.bot);
    const PairCoeffs& pw = w_.contact_model().pair(0, 1);
    const PairCoeffs& pm = w_.contact_model().pair(0, 2);
    WallNormalLaw lp = law_, lm = law_;
    lp.pc = pw;
    lm.pc = pm;
    const double R = cyl_->radius(), Rdot = cyl_->radial_velocity();
    const double vb = bot_->velocity.z(), vt = top_->velocity.z();
    double flat = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.x[i];
      const double r = p.radius[i], m = p.mass[i];
      double k = 0;
      if (x.z() - zb < r) {
        lp.force(r - (x.z() - zb), r, m, -(p.v[i].z() - vb), k);
        s.k_bot += k;
      }
      if (zt - x.z() < r) {
        lp.force(r - (zt - x.z()), r, m, p.v[i].z() - vt, k);
        s.k_top += k;
      }
      if (!memb) {
        const double rho = std::hypot(x.x(), x.y());
        const double ov = r + rho - R;
        if (ov > 0 && rho > 0) {
          const double vr = (p.v[i].x() * x.x() + p.v[i].y() * x.y()) / rho;
          flat += lm.force(ov, r, m, vr - Rdot, k);
          s.k_lat += k;
        }
      }
    }
    s.lateral = memb ? membrane_->lateral_stress(s.height) : flat / (2 * kPi * R * s.height);
    s.mean = (s.axial + 2 * s.lateral) / 3;
    return s;
  }

  double solid_volume() const {
    double v = 0;
    for (double r : w_.particles().radius) v += 4.0 / 3.0 * kPi * r * r * r;
    return v;
  }
  double porosity(const Stresses& s) const { return 1 - solid_volume() / (kPi * s.radius * s.radius * s.height); }
  // Porosity of the core, one largest diameter away from every boundary (the cell porosity counts
  // the looser layers along the walls, which are thick when the spheres are scaled up): the
  // fraction of a regular grid of points (spacing d_min / 5) in the core that no sphere covers.
  double core_porosity(const Stresses& s) const {
    const Particles& p = w_.particles();
    const double m = psd_.max(), zb = bot_->point().z() + m, zt = top_->point().z() - m, rc = s.radius - m;
    if (!(zt > zb && rc > 0) || p.size() == 0) return NAN;
    double rmax = 0;
    for (double r : p.radius) rmax = std::max(rmax, r);
    const double cell = 2 * rmax, lo = -s.radius - cell, zlo = bot_->point().z() - cell;
    const int nx = int(2 * (s.radius + cell) / cell) + 1, nz = int((top_->point().z() - zlo + cell) / cell) + 1;
    std::vector<std::vector<std::uint32_t>> bins(std::size_t(nx) * nx * nz);
    auto bin = [&](double x, double y, double z) {
      const int a = std::clamp(int((x - lo) / cell), 0, nx - 1), b = std::clamp(int((y - lo) / cell), 0, nx - 1),
                c = std::clamp(int((z - zlo) / cell), 0, nz - 1);
      return (std::size_t(c) * nx + b) * nx + a;
    };
    for (std::size_t i = 0; i < p.size(); ++i) bins[bin(p.x[i].x(), p.x[i].y(), p.x[i].z())].push_back(std::uint32_t(i));
    const double h = psd_.min() / 5;
    std::size_t inside = 0, total = 0;
    for (double z = zb + 0.5 * h; z < zt; z += h)
      for (double y = -rc + 0.5 * h; y < rc; y += h)
        for (double x = -rc + 0.5 * h; x < rc; x += h) {
          if (x * x + y * y > rc * rc) continue;
          ++total;
          const int a = std::clamp(int((x - lo) / cell), 0, nx - 1), b = std::clamp(int((y - lo) / cell), 0, nx - 1),
                    c = std::clamp(int((z - zlo) / cell), 0, nz - 1);
          bool hit = false;
          for (int dc = -1; dc <= 1 && !hit; ++dc)
            for (int db = -1; db <= 1 && !hit; ++db)
              for (int da = -1; da <= 1 && !hit; ++da) {
                const int A = a + da, B = b + db, C = c + dc;
                if (A < 0 || B < 0 || C < 0 || A >= nx || B >= nx || C >= nz) continue;
                for (std::uint32_t i : bins[(std::size_t(C) * nx + B) * nx + A]) {
                  const Vec3 d = p.x[i] - Vec3(x, y, z);
                  if (d.squaredNorm() < p.radius[i] * p.radius[i]) {
                    hit = true;
                    break;
                  }
                }
              }
          if (hit) ++inside;
        }
    return total ? 1 - double(inside) / double(total) : NAN;
  }
  // Translational kinetic energy per particle / (sigma3 x mean particle volume): rattlers may spin
  // for ever (nothing brakes a free sphere's spin), so rotation is left out.
  double ke_ratio() const {
    const Particles& p = w_.particles();
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * p.mass[i] * p.v[i].squaredNorm();
    return e / double(p.size()) / (s3_ * vmean_);
  }

  // ------------------------------------------------------------------ servo controls
  // PI servo of one wall. The proportional part is PFC's: the speed that would correct servo_gain
  // of the stress error in one step, given the summed contact stiffness on the wall; the integral
  // part (integral time 200 steps) removes the lag a moving target (a dilating
  // sample) would leave. Speeds capped at servo_max_strain_rate x length (no wind-up beyond).
  struct Servo {
    double integral = 0;
    void reset() { integral = 0; }
  };
  double servo_speed(Servo& sv, double err_stress, double area, double k_sum, double length) const {
    const double vmax = c_.servo_max_strain_rate * length;
    if (!(k_sum > 0)) {  // nothing touches: close in at full speed (or retreat)
      sv.integral = 0;
      return err_stress > 0 ? vmax : -vmax;
    }
    const double vp = c_.servo_gain * err_stress * area / (k_sum * w_.dt());
    sv.integral = std::clamp(sv.integral + vp / kServoIntegralSteps, -vmax, vmax);
    return std::clamp(vp + sv.integral, -vmax, vmax);
  }
  void servo_plates(const Stresses& s) {
    const double A = kPi * s.radius * s.radius;
    // positive speed = towards the sample; too little stress => close in
    top_->velocity = Vec3(0, 0, -servo_speed(sv_top_, s3_ - s.top, A, s.k_top, 0.5 * s.height));
    bot_->velocity = Vec3(0, 0, servo_speed(sv_bot_, s3_ - s.bot, A, s.k_bot, 0.5 * s.height));
  }
  void servo_cylinder(const Stresses& s) {
    const double A = 2 * kPi * s.radius * s.height;
    cyl_->set_radial_velocity(-servo_speed(sv_lat_, s3_ - s.lateral, A, s.k_lat, s.radius));
  }
  void stop_walls() {
    top_->velocity.setZero();
    bot_->velocity.setZero();
    cyl_->set_radial_velocity(0);
    sv_top_.reset();
    sv_bot_.reset();
    sv_lat_.reset();
  }
  static constexpr double kServoIntegralSteps = 200;
  Servo sv_top_, sv_bot_, sv_lat_;

  // Scales every radius by f (masses and inertias follow); rebuilds the neighbour list when the
  // growth since the last build eats into the skin.
  void scale_radii(double f) {
    Particles& p = w_.particles();
    const double f3 = f * f * f;
    double rmax = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.radius[i] *= f;
      p.mass[i] *= f3;
      p.inertia[i] *= f3 * f * f;
      rmax = std::max(rmax, p.radius[i]);
    }
    scale_ *= f;
    if (w_.neighbors().builds() != built_at_) {
      built_at_ = w_.neighbors().builds();
      grown_since_build_ = 0;
    }
    grown_since_build_ += std::fabs(f - 1) * rmax;
    if (grown_since_build_ > 0.05 * w_.neighbors().skin()) {
      w_.neighbors().build(p);
      built_at_ = w_.neighbors().builds();
      grown_since_build_ = 0;
    }
  }

  void step() {
    w_.step();
    if (membrane_) {
      membrane_->z_bot = bot_->point().z();
      membrane_->z_top = top_->point().z();
    }
    if (progress_ && w_.time() >= next_progress_) {
      next_progress_ = w_.time() + c_.progress_interval;
      report(false);
    }
  }

  void report(bool force) {
    if (!progress_ && !force) return;
    if (!progress_) return;
    TriaxialProgress pr;
    pr.phase = phase_;
    pr.simulated_time = w_.initialised() ? w_.time() : 0;
    if (w_.initialised()) {
      const Stresses s = measure();
      pr.sigma_axial = s.axial;
      pr.sigma_lateral = s.lateral;
      pr.porosity = porosity(s);
    }
    pr.axial_strain = eps_a_;
    pr.deviatoric_stress = q_;
    pr.volumetric_strain = eps_v_;
    pr.fraction_done = fraction_;
    if (std::getenv("REGOLITH_TRIAXIAL_DEBUG") && w_.initialised()) {
      const Particles& p = w_.particles();
      double et = 0, er = 0, vmax = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        et += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        er += 0.5 * p.inertia[i] * p.w[i].squaredNorm();
        vmax = std::max(vmax, p.v[i].norm());
      }
      const Stresses s = measure();
      std::fprintf(stderr, "debug %s t=%.4f ke_ratio=%.3e trans=%.3e rot=%.3e vmax=%.3e top=%.1f bot=%.1f lat=%.1f "
                   "R=%.5f H=%.5f vtop=%.3e vbot=%.3e vR=%.3e ktop=%.3e klat=%.3e dt=%.3e touching=%zu\n",
                   phase_.c_str(), w_.time(), ke_ratio(), et, er, vmax, s.top, s.bot, s.lateral, s.radius, s.height,
                   top_->velocity.z(), bot_->velocity.z(), cyl_->radial_velocity(), s.k_top, s.k_lat, w_.dt(),
                   w_.touching_pairs());
    }
    progress_(pr);
  }

  // ------------------------------------------------------------------ phases
  // Frictionless growth towards the final radii: at full rate (expansion_time for the whole growth)
  // while the spheres are a gas, slowing down as contacts form (mean coordination towards 4) and as
  // the mean wall stress approaches the confining stress; it stops at the final radii or once the
  // packing carries the confining stress (jammed looser than the target).
  void expand() {
    phase_ = "expand";
    set_friction(0.0, 0.0);  // frictionless: no jamming looser than random close packing
    init_world();
    const double rate_max = std::log(1.0 / scale_) / c_.expansion_time;
    const double t0 = w_.time();
    while (scale_ < 1) {
      const Stresses s = measure();
      const double z = 2.0 * double(w_.touching_pairs()) / double(w_.particles().size());
      // jammed (a contact network, not the collisions of a gas, carries the stress): the compact
      // phase takes it from here
      if (s.mean >= s3_ && z >= 5) break;
      const double slow = std::clamp(1 - z / 4, 0.03, 1.0);
      const double f = std::min(1 + rate_max * slow * w_.dt(), 1.0 / scale_);
      scale_radii(f);
      step();
      if (w_.time() - t0 > c_.max_phase_time + c_.expansion_time) {
        res_.warnings.push_back("expand: stopped after " + number_text(w_.time() - t0) + " s at radius scale " + number_text(scale_));
        break;
      }
    }
    if (scale_ >= 1 - 1e-12) {  // the radii now hold the final distribution: set them exactly
      Particles& p = w_.particles();
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double f = target_r_[p.id[i]] / p.radius[i];
        p.radius[i] *= f;
        p.mass[i] *= f * f * f;
        p.inertia[i] *= std::pow(f, 5);
      }
      scale_ = 1;
    }
    fraction_ = 0.1;
  }

  void compact() {
    phase_ = "compact";
    res_.prep_friction = c_.prep_friction >= 0 ? c_.prep_friction : c_.particle_particle.friction;
    set_friction(res_.prep_friction, c_.particle_particle.rolling_friction);
    init_world();
    const double t0 = w_.time();
    double stable_since = -1;
    while (true) {
      const Stresses s = measure();
      const double err = (s3_ - s.mean) / s3_;
      // shrinking only gently: a fast release unjams the packing, which then re-jams loose
      const double rate = c_.compact_strain_rate * std::clamp(err, -0.1, 1.0);
      scale_radii(1 + rate * w_.dt());
      step();
      const double t = w_.time() - t0;
      const bool ok = std::fabs(err) < 0.5 * c_.servo_tolerance && ke_ratio() < c_.equilibrium_ke_ratio;
      if (ok && stable_since < 0) stable_since = t;
      if (!ok) stable_since = -1;
      if (t >= c_.min_phase_time && stable_since >= 0 && t - stable_since >= 0.25 * c_.min_phase_time) break;
      if (t > c_.max_phase_time) {
        res_.warnings.push_back("compact: not in equilibrium after " + number_text(c_.max_phase_time) +
                                " s (mean stress error " + number_text(err) + ", kinetic energy ratio " + number_text(ke_ratio()) + ")");
        break;
      }
    }
    fraction_ = 0.25;
  }

  void consolidate() {
    phase_ = "consolidate";
    set_friction(c_.particle_particle.friction, c_.particle_particle.rolling_friction);
    w_.settings().gravity = Vec3(0, 0, -c_.gravity);
    init_world();
    const double t0 = w_.time();
    double stable_since = -1;
    const bool gravity_on = c_.gravity > 0;
    auto settle = [&](const char* what) {
      while (true) {
        const Stresses s = measure();
        servo_plates(s);
        // Under gravity the bottom plate is a fixed pedestal: it carries sigma3 plus the weight
        // (servoing both plates to sigma3 would let the sample sink for ever).
        if (gravity_on) bot_->velocity.setZero();
        servo_cylinder(s);
        step();
        const double t = w_.time() - t0;
        const double tol = c_.servo_tolerance * 0.5;
        const bool ok = std::fabs(s.top / s3_ - 1) < tol && (gravity_on || std::fabs(s.bot / s3_ - 1) < tol) &&
                        std::fabs(s.lateral / s3_ - 1) < tol && ke_ratio() < c_.equilibrium_ke_ratio;
        if (ok && stable_since < 0) stable_since = t;
        if (!ok) stable_since = -1;
        if (t >= c_.min_phase_time && stable_since >= 0 && t - stable_since >= 0.25 * c_.min_phase_time) break;
        if (t > c_.max_phase_time) {
          res_.warnings.push_back(std::string(what) + ": not in equilibrium after " + number_text(c_.max_phase_time) +
                                  " s (top " + number_text(s.top) + ", bottom " + number_text(s.bot) + ", lateral " + number_text(s.lateral) +
                                  " Pa, kinetic energy ratio " + number_text(ke_ratio()) + ")");
          break;
        }
      }
    };
    settle("consolidate");
    if (c_.bonded()) {
      bonds_ = std::make_shared<ParallelBondModel>(c_.bond);
      res_.bonds_created = bonds_->bond_pairs_within(w_);
      w_.add_force_hook(bonds_);
      const double t_keep = w_.time();
      init_world();  // the bonds may need a shorter time step
      w_.restore_clock(t_keep, w_.steps());
    }
    stop_walls();
    const Stresses s = measure();
    res_.porosity_consolidated = porosity(s);
    res_.porosity_core = core_porosity(s);
    if (std::fabs(res_.porosity_consolidated - c_.porosity) > 0.01)
      res_.warnings.push_back("porosity after consolidation " + number_text(res_.porosity_consolidated) + " differs from the target " +
                              number_text(c_.porosity) + " by more than 0.01 (a target denser than frictionless random close "
                              "packing is not reachable; a looser one needs a higher preparation.prep_friction)");
    fraction_ = 0.3;
  }

  void shear() {
    phase_ = "shear";
    if (c_.lateral == "pressure_membrane") {
      const Stresses s0 = measure();
      membrane_ = std::make_shared<PressureMembrane>(s3_, c_.membrane_cell * psd_.mean());
      membrane_->z_bot = bot_->point().z();
      membrane_->z_top = top_->point().z();
      cyl_->enabled = false;
      cyl_->set_radius(s0.radius * 1.5);  // out of the way
      w_.add_force_hook(membrane_);
      const double t_keep = w_.time();
      init_world();
      w_.restore_clock(t_keep, w_.steps());
    }
    Stresses s = measure();
    const double H0 = s.height, R0 = s.radius, V0 = kPi * R0 * R0 * H0;
    res_.height0 = H0;
    res_.diameter0 = 2 * R0;
    const double rate = c_.axial_strain_rate > 0 ? c_.axial_strain_rate
                                                 : c_.inertial_number / (d50_ * std::sqrt(c_.material.density / s3_));
    res_.axial_strain_rate = rate;
    res_.inertial_number = rate * d50_ * std::sqrt(c_.material.density / s3_);
    top_->velocity = Vec3(0, 0, -rate * H0);
    bot_->velocity.setZero();
    sv_lat_.integral = -0.5 * rate * R0;  // feed-forward: the radial rate of a sample at constant volume
    const double t0 = w_.time();
    const double z_top0 = top_->point().z();
    Particles& p = w_.particles();
    // state by id for the failure picture
    const std::size_t n = p.size();
    std::vector<Vec3> x0(n), rot(n, Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i) x0[p.id[i]] = p.x[i];
    double next = c_.output_strain_interval;
    double sa = 0, sr = 0, se = 0, ke = 0, co = 0;
    long cnt = 0;
    eps_a_ = 0;
    while (eps_a_ < c_.max_axial_strain) {
      if (!membrane_) servo_cylinder(s);
      step();
      const double dt = w_.dt();
      for (std::size_t i = 0; i < n; ++i) rot[p.id[i]] += dt * p.w[i];
      s = measure();
      eps_a_ = (z_top0 - top_->point().z()) / H0;
      sa += s.axial;
      sr += s.lateral;
      se += (s.lateral - s3_) / s3_;
      ++cnt;
      if (eps_a_ >= next || eps_a_ >= c_.max_axial_strain) {
        TriaxialPoint pt;
        pt.axial_strain = eps_a_;
        pt.sigma_axial = sa / double(cnt);
        pt.sigma_lateral = sr / double(cnt);
        pt.deviatoric_stress = pt.sigma_axial - pt.sigma_lateral;
        pt.servo_error = se / double(cnt);
        const double V = kPi * s.radius * s.radius * s.height;
        pt.volumetric_strain = (V0 - V) / V0;
        pt.time = w_.time() - t0;
        pt.coordination = 2.0 * double(w_.touching_pairs()) / double(n);
        pt.bonds_intact = bonds_ ? double(bonds_->intact()) : 0.0;
        pt.kinetic_energy = w_.kinetic_energy();
        res_.curve.push_back(pt);
        q_ = pt.deviatoric_stress;
        eps_v_ = pt.volumetric_strain;
        fraction_ = 0.3 + 0.7 * eps_a_ / c_.max_axial_strain;
        sa = sr = se = ke = co = 0;
        cnt = 0;
        next += c_.output_strain_interval;
      }
    }
    stop_walls();
    res_.snapshot.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      TriaxialParticleState& st = res_.snapshot[p.id[i]];
      st.id = p.id[i];
      st.radius = p.radius[i];
      for (int d = 0; d < 3; ++d) {
        st.x0[d] = x0[p.id[i]][d];
        st.x[d] = p.x[i][d];
      }
      st.rotation = rot[p.id[i]].norm();
    }
    phase_ = "done";
    fraction_ = 1;
  }

  void finish() {
    const auto& cv = res_.curve;
    if (cv.empty()) bad("shear", "no curve point recorded");
    // a blown-up run must stop with its reason, never hand back NaN peaks
    for (const auto& pt : cv)
      if (!std::isfinite(pt.deviatoric_stress) || !std::isfinite(pt.volumetric_strain) || !std::isfinite(pt.servo_error))
        bad("shear", "non-finite stress or strain at axial strain " + number_text(pt.axial_strain) +
                         " (the run became numerically unstable)");
    std::size_t ip = 0;
    for (std::size_t k = 1; k < cv.size(); ++k)
      if (cv[k].deviatoric_stress > cv[ip].deviatoric_stress) ip = k;
    res_.peak_deviatoric_stress = cv[ip].deviatoric_stress;
    res_.axial_strain_at_peak = cv[ip].axial_strain;
    const double from = cv.back().axial_strain - c_.residual_strain_window;
    double sum = 0;
    int m = 0;
    for (const auto& pt : cv)
      if (pt.axial_strain >= from - 1e-12) {
        sum += pt.deviatoric_stress;
        ++m;
      }
    res_.residual_deviatoric_stress = m ? sum / m : cv.back().deviatoric_stress;
    double e1 = 0, e2 = 0, emax = 0;
    for (const auto& pt : cv) {
      e1 += std::fabs(pt.servo_error);
      e2 += pt.servo_error * pt.servo_error;
      emax = std::max(emax, std::fabs(pt.servo_error));
    }
    res_.servo_error_mean = e1 / double(cv.size());
    res_.servo_error_rms = std::sqrt(e2 / double(cv.size()));
    res_.servo_error_max = emax;
    if (emax > c_.servo_tolerance)
      res_.warnings.push_back("servo: lateral stress off by up to " + number_text(100 * emax) + " % (tolerance " +
                              number_text(100 * c_.servo_tolerance) + " %)");
    if (res_.inertial_number > 1e-3)
      res_.warnings.push_back("inertial number " + number_text(res_.inertial_number) +
                              " above 1e-3: the test may not be quasi-static");
    if (bonds_) res_.bonds_broken = bonds_->broken();
    res_.ok = true;
  }

 public:
  void fill_clock() {
    res_.simulated_time = w_.initialised() ? w_.time() : 0;
    res_.steps = w_.initialised() ? w_.steps() : 0;
  }

 private:
  const TriaxialConfig& c_;
  TriaxialProgressFn progress_;
  TriaxialResult& res_;
  double s3_;
  World w_;
  PlaneWall *bot_ = nullptr, *top_ = nullptr;
  CylinderWall* cyl_ = nullptr;
  std::shared_ptr<ParallelBondModel> bonds_;
  std::shared_ptr<PressureMembrane> membrane_;
  SizeDistribution psd_;
  WallNormalLaw law_;
  std::vector<double> target_r_;
  double scale_ = 1, vsolid_ = 0, vmean_ = 0, d50_ = 0;
  std::uint64_t built_at_ = 0;
  double grown_since_build_ = 0;
  std::string phase_ = "fill";
  double next_progress_ = 0, fraction_ = 0, eps_a_ = 0, q_ = 0, eps_v_ = 0;
};

void fill_metrics(TriaxialResult& r) {
  auto& m = r.metrics;
  m["confining_stress_pa"] = r.confining_stress;
  m["peak_deviatoric_stress_pa"] = r.peak_deviatoric_stress;
  m["axial_strain_at_peak"] = r.axial_strain_at_peak;
  m["residual_deviatoric_stress_pa"] = r.residual_deviatoric_stress;
  m["axial_strain_rate_1_s"] = r.axial_strain_rate;
  m["inertial_number"] = r.inertial_number;
  m["porosity_target"] = r.porosity_target;
  m["porosity"] = r.porosity_consolidated;
  m["porosity_core"] = r.porosity_core;
  m["sample_height_m"] = r.height0;
  m["sample_diameter_m"] = r.diameter0;
  m["servo_error_mean"] = r.servo_error_mean;
  m["servo_error_max"] = r.servo_error_max;
  m["servo_error_rms"] = r.servo_error_rms;
  m["prep_friction"] = r.prep_friction;
  m["particles"] = double(r.particles);
  m["bonds_created"] = double(r.bonds_created);
  m["bonds_broken"] = double(r.bonds_broken);
  m["simulated_time_s"] = r.simulated_time;
  m["wall_time_s"] = r.wall_time;
  m["steps"] = double(r.steps);
  if (r.confining_stress > 0 && r.peak_deviatoric_stress > 0) {
    const double s1 = r.confining_stress + r.peak_deviatoric_stress;
    m["peak_friction_angle_deg"] = std::asin((s1 - r.confining_stress) / (s1 + r.confining_stress)) * 180 / kPi;
  }
}

}  // namespace

TriaxialResult run_triaxial(const TriaxialConfig& config, const TriaxialProgressFn& progress) {
  const auto t0 = Clock::now();
  TriaxialResult res;
  res.confining_stress = config.confining_stress;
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
  if (runner) {
    runner->fill_clock();
    runner->write_outputs();
  }
  res.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
  fill_metrics(res);
  if (!config.output_dir.empty()) {
    try {
      write_triaxial_result_yaml(res, config.output_dir + "/result.yaml");
    } catch (const std::exception& e) {
      res.warnings.push_back(std::string("output: ") + e.what());
    }
  }
  return res;
}

}  // namespace regolith
