// The direct shear protocol: configuration, the box cut out of the bed, the normal-load servo,
// shearing, the Mohr-Coulomb and Janosi fits and the result files (see shear_test.hpp).
#include "protocols/shear_test.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>
#include <sstream>
#include <stdexcept>

#include "geometry/mesh_wall.hpp"
#include "io/config_file.hpp"
#include "io/recordings.hpp"
#include "io/yaml_section.hpp"
#include "protocols/config_checks.hpp"
#include "world/world.hpp"

namespace regolith {

namespace fs = std::filesystem;
using namespace config_checks;

// ============================================================================ configuration
ShearTestConfig ShearTestConfig::from_yaml(const YAML::Node& root, const std::string& file) {
  ShearTestConfig c;
  YamlSection top(root, "", file);
  {
    YamlSection s = top.sub("box");
    s.num("side", c.side);
    s.num("shear_depth", c.shear_depth);
    s.num("flange", c.flange);
    s.num("ring_height", c.ring_height);
    s.finish();
  }
  {
    YamlSection s = top.sub("normal");
    const YAML::Node ns = s.raw("stresses");
    if (ns && !ns.IsNull()) {
      if (!ns.IsSequence()) s.fail(s.field("stresses"), "expected a list of normal stresses in Pa");
      c.normal_stresses.clear();
      for (std::size_t i = 0; i < ns.size(); ++i) {
        try {
          c.normal_stresses.push_back(ns[i].as<double>());
        } catch (const YAML::Exception&) {
          s.fail(s.field("stresses") + "[" + std::to_string(i) + "]", "expected a number (Pa)");
        }
      }
    }
    s.num("servo_gain", c.servo_gain);
    s.num("servo_integral_time", c.servo_integral_time);
    s.num("servo_max_speed", c.servo_max_speed);
    s.num("servo_filter_time", c.servo_filter_time);
    s.num("tolerance", c.tolerance);
    s.num("consolidation_time", c.consolidation_time);
    s.num("max_consolidation_time", c.max_consolidation_time);
    s.finish();
  }
  {
    YamlSection s = top.sub("shear");
    s.num("speed", c.speed);
    s.num("max_displacement", c.max_displacement);
    s.num("output_interval", c.output_interval);
    s.num("residual_window", c.residual_window);
    const YAML::Node ac = s.raw("area_correction");
    if (ac && !ac.IsNull()) {
      try {
        c.area_correction = ac.as<bool>();
      } catch (const YAML::Exception&) {
        s.fail(s.field("area_correction"), "expected true or false");
      }
    }
    s.num("max_inertial_number", c.max_inertial_number);
    s.finish();
  }
  {
    YamlSection s = top.sub("fit");
    const YAML::Node up = s.raw("janosi_up_to_peak");
    if (up && !up.IsNull()) {
      try {
        c.janosi_up_to_peak = up.as<bool>();
      } catch (const YAML::Exception&) {
        s.fail(s.field("janosi_up_to_peak"), "expected true or false");
      }
    }
    s.finish();
  }
  {
    YamlSection s = top.sub("run");
    s.num("progress_interval", c.progress_interval);
    s.str("output_dir", c.output_dir);
    s.finish();
  }
  top.finish();
  config_checks::validate_in_file(c, file);
  return c;
}

ShearTestConfig ShearTestConfig::load(const std::string& path) { return from_yaml(load_yaml_file(path, "cannot read: "), path); }

void ShearTestConfig::validate() const {
  non_negative(side, "box.side", "m");
  non_negative(shear_depth, "box.shear_depth", "m");
  non_negative(flange, "box.flange", "m");
  positive(ring_height, "box.ring_height", "largest grain diameters");
  require(!normal_stresses.empty(), "normal.stresses", "needs at least one normal stress (three for c and phi)");
  for (std::size_t i = 0; i < normal_stresses.size(); ++i)
    positive(normal_stresses[i], "normal.stresses[" + std::to_string(i) + "]", "Pa");
  positive(servo_gain, "normal.servo_gain", "m/s");
  positive(servo_integral_time, "normal.servo_integral_time", "s");
  positive(servo_max_speed, "normal.servo_max_speed", "m/s");
  positive(servo_filter_time, "normal.servo_filter_time", "s");
  require(finite(tolerance) && tolerance > 0 && tolerance < 1, "normal.tolerance", "must lie in (0, 1)");
  non_negative(consolidation_time, "normal.consolidation_time", "s");
  require(finite(max_consolidation_time) && max_consolidation_time >= consolidation_time,
          "normal.max_consolidation_time", "must be >= normal.consolidation_time (s)");
  positive(speed, "shear.speed", "m/s");
  non_negative(max_displacement, "shear.max_displacement", "m");
  positive(output_interval, "shear.output_interval", "m");
  require(finite(residual_window) && residual_window > 0 && residual_window <= 1, "shear.residual_window",
          "must lie in (0, 1]");
  positive(max_inertial_number, "shear.max_inertial_number", "-");
  positive(progress_interval, "run.progress_interval", "s");
}

ShearCurve ShearRun::fit_curve() const {
  ShearCurve c;
  std::ostringstream os;
  os << "sigma " << target_normal_stress << " Pa";
  c.label = os.str();
  c.normal_stress = normal_stress;
  for (const auto& p : curve)
    if (p.displacement >= 0) {
      c.displacement.push_back(p.displacement);
      c.shear_stress.push_back(p.shear_stress);
    }
  return c;
}

// ============================================================================ the run
namespace {

std::string num(double v) { return number_text(v, 4); }

void add_quad(SurfaceMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const int i = int(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {a, b, c, d});
  m.triangles.push_back({i, i + 1, i + 2});
  m.triangles.push_back({i, i + 2, i + 3});
}

// Four vertical walls of a square (centre cx, cy; half side h) from z0 to z1, and a flange of
// width f at height zf around the outside.
SurfaceMesh box_frame(double cx, double cy, double h, double z0, double z1, double zf, double f) {
  SurfaceMesh m;
  const double x0 = cx - h, x1 = cx + h, y0 = cy - h, y1 = cy + h;
  add_quad(m, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1});
  add_quad(m, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1});
  add_quad(m, {x1, y1, z0}, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1});
  add_quad(m, {x0, y1, z0}, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1});
  if (f > 0) {
    add_quad(m, {x0 - f, y0 - f, zf}, {x1 + f, y0 - f, zf}, {x1 + f, y0, zf}, {x0 - f, y0, zf});
    add_quad(m, {x0 - f, y1, zf}, {x1 + f, y1, zf}, {x1 + f, y1 + f, zf}, {x0 - f, y1 + f, zf});
    add_quad(m, {x0 - f, y0, zf}, {x0, y0, zf}, {x0, y1, zf}, {x0 - f, y1, zf});
    add_quad(m, {x1, y0, zf}, {x1 + f, y0, zf}, {x1 + f, y1, zf}, {x1, y1, zf});
  }
  return m;
}

struct Servo {  // proportional-integral on the filtered plate stress
  const ShearTestConfig& c;
  double target = 0, filtered = 0, integral = 0;
  bool started = false;
  double speed(double stress, double dt) {
    const double a = std::min(1.0, dt / c.servo_filter_time);
    filtered = started ? filtered + a * (stress - filtered) : stress;
    started = true;
    const double err = (target - filtered) / target;  // > 0: press harder (move down)
    integral += err * dt;
    const double i_max = c.servo_max_speed * c.servo_integral_time / c.servo_gain;  // anti-windup
    integral = std::clamp(integral, -i_max, i_max);
    const double v = c.servo_gain * (err + integral / c.servo_integral_time);
    return -std::clamp(v, -c.servo_max_speed, c.servo_max_speed);
  }
  double error() const { return (filtered - target) / target; }
};

}  // namespace

ShearTestResult run_shear_test(SoilBin bin, const ShearTestConfig& c, const ShearTestProgressFn& progress) {
  ShearTestResult res;
  const auto t_start = std::chrono::steady_clock::now();
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::size_t keep = none;
  try {
    c.validate();
    if (!bin.world || !bin.world->initialised()) throw std::invalid_argument("bin: the world must be prepared and initialised");
    if (!(bin.d50 > 0)) throw std::invalid_argument("bin.d50: must be > 0");
    if (std::as_const(*bin.world).body_dynamics())
      throw std::invalid_argument(
          "bin: the bed's grains are clumps: the shear box is cut out of the bed and weighed sphere by sphere, "
          "which needs a bed of spheres");
    if (!bin.reset && c.normal_stresses.size() > 1)
      throw std::invalid_argument("normal.stresses: more than one test needs a soil bin that can be reset");
    World& w = *bin.world;
    const double dmax = bin.d_max > 0 ? bin.d_max : bin.d50;
    res.d50 = bin.d50;
    res.grain_density = w.materials().material(bin.grain_material).density;
    res.gravity = w.settings().gravity.norm();
    const double t_begin = w.time();
    const double cx = 0.5 * (bin.x_min + bin.x_max), cy = 0.5 * (bin.y_min + bin.y_max);
    const double side = c.side > 0 ? c.side : 0.8 * std::min(bin.x_max - bin.x_min, bin.y_max - bin.y_min);
    const double max_disp = c.max_displacement > 0 ? c.max_displacement : 0.1 * side;
    const double flange = c.flange > 0 ? c.flange : max_disp + 2 * dmax;
    if (side > std::min(bin.x_max - bin.x_min, bin.y_max - bin.y_min))
      throw std::invalid_argument("box.side: " + num(side) + " m does not fit the bin");
    if (side < 8 * dmax)
      res.warnings.push_back("box.side " + num(side) + " m is under 8 largest grain diameters");
    const std::size_t runs = c.normal_stresses.size();
    for (std::size_t ir = 0; ir < runs; ++ir) {
      if (bin.reset) bin.reset();
      keep = w.walls().size();
      ShearRun run;
      run.target_normal_stress = c.normal_stresses[ir];
      run.side = side;
      const double h = 0.5 * side;
      // the sample: the grains wholly inside the footprint
      {
        const Particles& p = w.particles();
        std::vector<char> inside(p.size());
        for (std::size_t i = 0; i < p.size(); ++i)
          inside[i] = std::fabs(p.x[i].x() - cx) <= h - p.radius[i] && std::fabs(p.x[i].y() - cy) <= h - p.radius[i];
        w.remove_particles_if_not([&](std::size_t i) { return inside[i] != 0; });
      }
      const Particles& p = w.particles();
      if (p.size() < 50) throw std::runtime_error("the box holds only " + std::to_string(p.size()) + " grains");
      run.grains = p.size();
      double top_max = 0;
      const double surface = surface_height_over(p, cx - h, cx + h, cy - h, cy + h, 0, 0.5 * bin.d50, &top_max);
      run.sample_height = surface;
      const double depth = c.shear_depth > 0 ? c.shear_depth : 0.5 * surface;
      if (!(depth < surface - 2 * dmax) || depth < 2 * dmax)
        throw std::invalid_argument("box.shear_depth: " + num(depth) + " m leaves under two grain diameters on one "
                                    "side of the shear plane (sample height " + num(surface) + " m)");
      const double zs = surface - depth;
      run.shear_plane = zs;
      const double z_top = top_max + c.ring_height * dmax;
      MeshWall& lower = w.emplace_wall<MeshWall>(box_frame(cx, cy, h, -dmax, zs, zs, flange), 0.0);
      lower.name = "shear_box_lower";
      lower.material = bin.wall_material;
      MeshWall& ring = w.emplace_wall<MeshWall>(box_frame(cx, cy, h, zs, z_top, zs, flange), 0.0);
      ring.name = "shear_box_ring";
      ring.material = bin.wall_material;
      ring.origin = Vec3(cx, cy, zs);
      PlaneWall& plate = w.emplace_wall<PlaneWall>(Vec3(cx, cy, top_max + 0.25 * bin.d50), Vec3(0, 0, -1));
      plate.name = "shear_box_top";
      plate.material = bin.wall_material;
      const double area0 = side * side;
      Servo servo{c};
      servo.target = run.target_normal_stress;
      const double dt = w.dt();
      const double t0 = w.time();
      double next_progress = c.progress_interval;
      auto report = [&](const char* phase, double disp, double tau, double sigma, double frac) {
        if (!progress) return;
        ShearTestProgress pr;
        pr.run = ir;
        pr.runs = runs;
        pr.phase = phase;
        pr.displacement = disp;
        pr.shear_stress = tau;
        pr.normal_stress = sigma;
        pr.fraction = (double(ir) + frac) / double(runs);
        progress(pr);
      };
      // consolidate
      double within_since = -1;
      while (true) {
        w.step();
        const double stress = plate.force.z() / area0;  // grains push the plate up: +z
        plate.velocity = Vec3(0, 0, servo.speed(std::fabs(stress), dt));
        const double tc = w.time() - t0;
        const bool in_tol = std::fabs(servo.error()) <= c.tolerance;
        if (in_tol && within_since < 0) within_since = tc;
        if (!in_tol) within_since = -1;
        if (tc >= next_progress) {
          next_progress += c.progress_interval;
          report("consolidate", 0, 0, servo.filtered, 0);
        }
        if (tc >= c.consolidation_time && within_since >= 0 && tc - within_since >= 0.25 * c.consolidation_time) break;
        if (tc >= c.max_consolidation_time) {
          res.warnings.push_back("normal stress " + num(run.target_normal_stress) + " Pa: consolidation ended at " +
                                 num(tc) + " s with the servo error " + num(servo.error()));
          break;
        }
      }
      run.consolidation_time = w.time() - t0;
      // weight of the grains above the shear plane, carried by the shear plane with the plate load
      double w_upper = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.x[i].z() > zs) {
          w_upper += p.mass[i];
          ++run.grains_upper;
        }
      w_upper *= res.gravity;
      // shear
      const double z_plate0 = plate.point().z();
      ring.velocity = Vec3(c.speed, 0, 0);
      const double ts = w.time();
      double fs_sum = 0, fn_sum = 0;
      std::size_t n_sum = 0;
      double interval_start = 0;
      next_progress = c.progress_interval;
      const double sqrt_rho = std::sqrt(res.grain_density);
      while (true) {
        w.step();
        const double disp = c.speed * (w.time() - ts);
        const double load = std::fabs(plate.force.z());
        plate.velocity = Vec3(c.speed, 0, servo.speed(load / area0, dt));
        fs_sum += -(ring.force.x() + plate.force.x());
        fn_sum += load;
        ++n_sum;
        if (w.time() - ts > 2 * c.servo_filter_time)
          run.servo_error_max = std::max(run.servo_error_max, std::fabs(servo.error()));
        const bool last = disp >= max_disp;
        if (disp - interval_start >= c.output_interval || last) {
          ShearPoint pt;
          pt.displacement = 0.5 * (interval_start + disp);
          const double area = c.area_correction ? side * (side - pt.displacement) : area0;
          pt.shear_stress = fs_sum / double(n_sum) / area;
          pt.normal_stress = (fn_sum / double(n_sum) + w_upper) / area;
          pt.normal_displacement = plate.point().z() - z_plate0;
          pt.time = w.time() - ts;
          run.curve.push_back(pt);
          fs_sum = fn_sum = 0;
          n_sum = 0;
          interval_start = disp;
        }
        if (w.time() - ts >= next_progress || last) {
          next_progress += c.progress_interval;
          const auto& b = run.curve;
          report("shear", disp, b.empty() ? 0 : b.back().shear_stress, b.empty() ? 0 : b.back().normal_stress,
                 std::min(1.0, disp / max_disp));
        }
        if (last) break;
      }
      // peak, residual, mean normal stress
      double sn = 0, resid = 0;
      std::size_t nres = 0;
      for (const auto& pt : run.curve) {
        sn += pt.normal_stress;
        if (pt.shear_stress > run.peak_shear_stress) {
          run.peak_shear_stress = pt.shear_stress;
          run.displacement_at_peak = pt.displacement;
        }
        if (pt.displacement >= (1 - c.residual_window) * max_disp) {
          resid += pt.shear_stress;
          ++nres;
        }
      }
      run.normal_stress = sn / double(run.curve.size());
      run.residual_shear_stress = nres ? resid / double(nres) : run.curve.back().shear_stress;
      run.inertial_number = c.speed / (10 * bin.d50) * bin.d50 * sqrt_rho / std::sqrt(run.normal_stress);
      if (run.inertial_number > c.max_inertial_number)
        res.warnings.push_back("normal stress " + num(run.target_normal_stress) + " Pa: inertial number " +
                               num(run.inertial_number) + " > shear.max_inertial_number (lower shear.speed)");
      if (run.servo_error_max > 0.2)
        res.warnings.push_back("normal stress " + num(run.target_normal_stress) + " Pa: the normal-load servo strayed up to " +
                               num(100 * run.servo_error_max) + " % while shearing");
      try {
        JanosiFitOptions jo;
        jo.up_to_peak = c.janosi_up_to_peak;
        run.janosi = fit_janosi(run.fit_curve(), jo);
        run.janosi_ok = true;
      } catch (const std::invalid_argument& e) {
        res.warnings.push_back(std::string("Janosi fit of one curve: ") + e.what());
      }
      res.runs.push_back(std::move(run));
      remove_walls_from(w, keep);
      keep = none;
    }
    res.simulated_time = w.time() - t_begin;
    // fits over the normal stresses
    std::vector<double> sig, peak, resid;
    std::vector<ShearCurve> curves;
    for (const auto& r : res.runs) {
      sig.push_back(r.normal_stress);
      peak.push_back(r.peak_shear_stress);
      resid.push_back(r.residual_shear_stress);
      curves.push_back(r.fit_curve());
    }
    try {
      res.peak_cohesionless = fit_shear_envelope(sig, peak, true);
      if (res.runs.size() >= 2) {
        res.peak = fit_shear_envelope(sig, peak);
        res.residual = fit_shear_envelope(sig, resid);
        res.envelope_ok = true;
      }
    } catch (const std::exception& e) {
      res.warnings.push_back(std::string("Mohr-Coulomb fit: ") + e.what());
    }
    try {
      JanosiFitOptions jo;
      jo.up_to_peak = c.janosi_up_to_peak;
      res.janosi_shared = fit_janosi_shared(curves, jo);
      res.janosi_ok = true;
    } catch (const std::invalid_argument& e) {
      res.warnings.push_back(std::string("Janosi fit: ") + e.what());
    }
    auto& m = res.metrics;
    if (res.envelope_ok) {
      m["c_pa"] = res.peak.envelope.c_pa;
      m["phi_deg"] = res.peak.envelope.phi_deg;
      m["c_std_error_pa"] = res.peak.c_std_error_pa;
      m["phi_std_error_deg"] = res.peak.phi_std_error_deg;
      m["residual_c_pa"] = res.residual.envelope.c_pa;
      m["residual_phi_deg"] = res.residual.envelope.phi_deg;
    }
    if (!res.runs.empty()) m["phi_cohesionless_deg"] = res.peak_cohesionless.envelope.phi_deg;
    if (res.janosi_ok) {
      m["K_m"] = res.janosi_shared.k;
      m["K_std_error_m"] = res.janosi_shared.k_std_error;
    }
    for (std::size_t i = 0; i < res.runs.size(); ++i) {
      const std::string k = "run" + std::to_string(i) + "_";
      m[k + "normal_stress_pa"] = res.runs[i].normal_stress;
      m[k + "peak_shear_stress_pa"] = res.runs[i].peak_shear_stress;
      m[k + "residual_shear_stress_pa"] = res.runs[i].residual_shear_stress;
      if (res.runs[i].janosi_ok) m[k + "K_m"] = res.runs[i].janosi.k;
    }
    res.ok = true;
  } catch (const std::exception& e) {
    res.ok = false;
    res.error = e.what();
    if (bin.world && keep != none) remove_walls_from(*bin.world, keep);
  }
  res.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (res.ok && !c.output_dir.empty()) write_shear_test_files(res, c, c.output_dir);
  return res;
}

// ============================================================================ files
namespace {
void emit_envelope(YAML::Emitter& e, const char* key, const ShearEnvelopeFit& f) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "c_pa" << YAML::Value << number_text(f.envelope.c_pa);
  e << YAML::Key << "c_std_error_pa" << YAML::Value << number_text(f.c_std_error_pa);
  e << YAML::Key << "phi_deg" << YAML::Value << number_text(f.envelope.phi_deg);
  e << YAML::Key << "phi_std_error_deg" << YAML::Value << number_text(f.phi_std_error_deg);
  e << YAML::Key << "r_squared" << YAML::Value << number_text(f.envelope.r_squared);
  e << YAML::Key << "rms_residual_pa" << YAML::Value << number_text(f.envelope.rms_residual_pa);
  e << YAML::Key << "cohesion_fixed_zero" << YAML::Value << f.envelope.cohesion_fixed_zero;
  e << YAML::EndMap;
}
}  // namespace

void write_shear_test_files(const ShearTestResult& r, const ShearTestConfig& c, const std::string& dir) {
  fs::create_directories(dir);
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const std::string path = (fs::path(dir) / ("shear_" + std::to_string(i) + ".csv")).string();
    std::ofstream f(path);
    if (!f) throw std::runtime_error(path + ": cannot write");
    f << "shear_displacement_m,shear_stress_pa,normal_stress_pa,normal_displacement_m,time_s\n";
    for (const auto& p : r.runs[i].curve)
      f << number_text(p.displacement) << ',' << number_text(p.shear_stress) << ',' << number_text(p.normal_stress)
        << ',' << number_text(p.normal_displacement) << ',' << number_text(p.time) << '\n';
  }
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "test" << YAML::Value << "direct_shear";
  e << YAML::Key << "ok" << YAML::Value << r.ok;
  e << YAML::Key << "d50_m" << YAML::Value << number_text(r.d50);
  e << YAML::Key << "grain_density_kg_m3" << YAML::Value << number_text(r.grain_density);
  e << YAML::Key << "gravity_m_s2" << YAML::Value << number_text(r.gravity);
  e << YAML::Key << "shear_speed_m_s" << YAML::Value << number_text(c.speed);
  e << YAML::Key << "area_correction" << YAML::Value << c.area_correction;
  e << YAML::Key << "runs" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const ShearRun& s = r.runs[i];
    e << YAML::BeginMap;
    e << YAML::Key << "target_normal_stress_pa" << YAML::Value << number_text(s.target_normal_stress);
    e << YAML::Key << "normal_stress_pa" << YAML::Value << number_text(s.normal_stress);
    e << YAML::Key << "peak_shear_stress_pa" << YAML::Value << number_text(s.peak_shear_stress);
    e << YAML::Key << "displacement_at_peak_m" << YAML::Value << number_text(s.displacement_at_peak);
    e << YAML::Key << "residual_shear_stress_pa" << YAML::Value << number_text(s.residual_shear_stress);
    e << YAML::Key << "servo_error_max" << YAML::Value << number_text(s.servo_error_max);
    e << YAML::Key << "inertial_number" << YAML::Value << number_text(s.inertial_number);
    e << YAML::Key << "consolidation_time_s" << YAML::Value << number_text(s.consolidation_time);
    e << YAML::Key << "box_side_m" << YAML::Value << number_text(s.side);
    e << YAML::Key << "sample_height_m" << YAML::Value << number_text(s.sample_height);
    e << YAML::Key << "shear_plane_m" << YAML::Value << number_text(s.shear_plane);
    e << YAML::Key << "grains" << YAML::Value << s.grains;
    e << YAML::Key << "grains_above_shear_plane" << YAML::Value << s.grains_upper;
    if (s.janosi_ok) {
      e << YAML::Key << "janosi_K_m" << YAML::Value << number_text(s.janosi.k);
      e << YAML::Key << "janosi_tau_max_pa" << YAML::Value << number_text(s.janosi.tau_max[0]);
    }
    e << YAML::Key << "curve" << YAML::Value << ("shear_" + std::to_string(i) + ".csv");
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  if (r.envelope_ok) {
    emit_envelope(e, "mohr_coulomb_peak", r.peak);
    emit_envelope(e, "mohr_coulomb_residual", r.residual);
  }
  if (!r.runs.empty()) emit_envelope(e, "mohr_coulomb_peak_cohesionless", r.peak_cohesionless);
  if (r.janosi_ok) {
    e << YAML::Key << "janosi" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "K_m" << YAML::Value << number_text(r.janosi_shared.k);
    e << YAML::Key << "K_std_error_m" << YAML::Value << number_text(r.janosi_shared.k_std_error);
    e << YAML::Key << "r_squared" << YAML::Value << number_text(r.janosi_shared.r_squared);
    e << YAML::Key << "up_to_peak" << YAML::Value << c.janosi_up_to_peak;
    e << YAML::EndMap;
  }
  e << YAML::Key << "simulated_time_s" << YAML::Value << number_text(r.simulated_time);
  e << YAML::Key << "wall_time_s" << YAML::Value << number_text(r.wall_time);
  e << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const auto& wm : r.warnings) e << wm;
  e << YAML::EndSeq;
  e << YAML::EndMap;
  const std::string path = (fs::path(dir) / "shear.yaml").string();
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write");
  f << e.c_str() << '\n';
}

ShearCurve shear_curve_of(const Recording& r) {
  if (!r.series) throw std::invalid_argument("recording '" + r.id + "': no shear series");
  ShearCurve c;
  c.label = r.id;
  c.normal_stress = r.condition("normal_stress_pa");
  const auto& j = r.series->column("shear_displacement_m");
  const auto& t = r.series->column("shear_stress_pa");
  for (std::size_t i = 0; i < j.size(); ++i)
    if (std::isfinite(j[i]) && std::isfinite(t[i]) && j[i] >= 0) {
      c.displacement.push_back(j[i]);
      c.shear_stress.push_back(t[i]);
    }
  return c;
}

}  // namespace regolith
