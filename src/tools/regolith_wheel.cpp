// regolith_wheel: the single-wheel test bed on a DEM soil bed, without ROS.
//
//   regolith_wheel --bed config/beds/default.yaml --slip 0.2 --load 20 --gravity moon --out out/wheel
//   regolith_wheel --bed out/wheel/bed/bed.yaml --sweep 0,0.1,0.2,0.3,0.5,0.7 --out out/sweep
//   regolith_wheel --print-rig-urdf [--radius 0.05 --width 0.04] > urdf/single_wheel_rig.urdf
//
// --bed takes a bed description (prepared here, then saved to <out>/bed/bed.yaml) or a saved bed
// (Bed::save). Each slip runs on the bed as prepared (loaded afresh). Writes per slip a CSV time
// series and a YAML of the steady means (std over the steady window), VTK frames of grains and
// wheel, and for a sweep a recording set of single_wheel recordings (data/recordings/FORMAT.md).
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "coupling/bullet_single_wheel_rig.hpp"
#include "coupling/wong_reece.hpp"
#include "io/vtk.hpp"
#include "terrain/bed.hpp"
#include "terrain/bed_description.hpp"
#include "world/world.hpp"

using namespace regolith;
namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: regolith_wheel --bed <bed description yaml | saved bed yaml> [--slip S | --sweep S1,S2,...]\n"
    "         [--load N] [--gravity earth|moon|mars|G] [--omega RAD_S] [--radius M] [--width M]\n"
    "         [--grousers N --grouser-height M --grouser-thickness M] [--wheel-mass KG] [--mount-mass KG]\n"
    "         [--period S] [--sink-time S] [--ramp-time S] [--drive-time S] [--steady-fraction F]\n"
    "         [--sample-interval S] [--vtk-every S (0: none)] [--threads N] [--out DIR]\n"
    "         [--wong-reece K_C,K_PHI,N,C_PA,PHI_DEG,K_M]  (writes the Wong-Reece prediction beside the runs)\n"
    "       regolith_wheel --print-rig-urdf [--radius M] [--width M] [--wheel-mass KG] [--mount-mass KG]\n";

double to_number(const std::string& key, const std::string& v) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x)) throw std::invalid_argument("--" + key + ": '" + v + "' is not a finite number");
  return x;
}

double gravity_of(const std::string& v) {
  if (v == "earth") return 9.81;
  if (v == "moon") return 1.62;
  if (v == "mars") return 3.71;
  const double g = to_number("gravity", v);
  if (!(g > 0)) throw std::invalid_argument("--gravity: must be earth, moon, mars or a magnitude > 0 m/s^2");
  return g;
}

std::vector<double> list_of(const std::string& key, const std::string& v) {
  std::vector<double> out;
  std::stringstream s(v);
  std::string item;
  while (std::getline(s, item, ',')) out.push_back(to_number(key, item));
  if (out.empty()) throw std::invalid_argument("--" + key + ": empty list");
  return out;
}

std::string fmt(double v, int prec = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}

std::string slip_tag(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "slip_%+.2f", s);
  std::string t = b;
  for (char& c : t)
    if (c == '.') c = '_';
    else if (c == '+') c = 'p';
    else if (c == '-') c = 'm';
  return t;
}

void write_series(const std::string& path, const std::vector<RigSample>& v) {
  std::ofstream f(path);
  f << "time_s,phase,x_m,z_m,sinkage_m,omega_rad_s,carriage_speed_m_s,slip,drawbar_pull_n,ground_fx_n,"
       "normal_load_n,driving_torque_nm,ground_torque_nm,contacts,patch_grains,patch_length_m,patch_width_m,"
       "entry_angle_rad,exit_angle_rad\n";
  f.precision(10);
  for (const RigSample& a : v)
    f << a.time << ',' << a.phase << ',' << a.x << ',' << a.z << ',' << a.sinkage << ',' << a.omega << ','
      << a.carriage_speed << ',' << a.slip << ',' << a.drawbar_pull << ',' << a.ground_fx << ','
      << a.normal_load << ',' << a.driving_torque << ',' << a.ground_torque << ',' << a.contacts << ','
      << a.patch.grains << ',' << a.patch.length << ',' << a.patch.width << ',' << a.patch.entry_angle << ','
      << a.patch.exit_angle << '\n';
}

void emit_stats(YAML::Emitter& e, const char* name, const WindowStats& s) {
  e << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mean" << YAML::Value
    << s.mean << YAML::Key << "std" << YAML::Value << s.std << YAML::Key << "n" << YAML::Value << s.n << YAML::EndMap;
}

struct RunResult {
  double slip = 0;
  RigSteady steady;
  std::string series_csv;
};

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> a;
  for (int i = 1; i < argc; ++i) {
    std::string k = argv[i];
    if (k == "-h" || k == "--help") {
      std::cout << kUsage;
      return 0;
    }
    if (k.rfind("--", 0) != 0) {
      std::cerr << "regolith_wheel: unexpected argument '" << k << "'\n" << kUsage;
      return 2;
    }
    k = k.substr(2);
    if (k == "print-rig-urdf") {
      a[k] = "1";
      continue;
    }
    if (i + 1 >= argc) {
      std::cerr << "regolith_wheel: --" << k << " needs a value\n" << kUsage;
      return 2;
    }
    a[k] = argv[++i];
  }
  static const char* known[] = {"bed", "slip", "sweep", "load", "gravity", "omega", "radius", "width", "grousers",
                                "grouser-height", "grouser-thickness", "wheel-mass", "mount-mass", "period",
                                "sink-time", "ramp-time", "drive-time", "steady-fraction", "sample-interval",
                                "vtk-every", "threads", "out", "print-rig-urdf", "wong-reece"};
  for (const auto& kv : a) {
    bool ok = false;
    for (const char* k : known) ok = ok || kv.first == k;
    if (!ok) {
      std::cerr << "regolith_wheel: unknown option --" << kv.first << "\n" << kUsage;
      return 2;
    }
  }
  try {
    auto num = [&](const std::string& k, double dflt) { return a.count(k) ? to_number(k, a[k]) : dflt; };
    RigSettings s;
    s.geometry.wheel_radius = num("radius", s.geometry.wheel_radius);
    s.geometry.wheel_width = num("width", s.geometry.wheel_width);
    s.geometry.wheel_mass = num("wheel-mass", s.geometry.wheel_mass);
    s.geometry.mount_mass = num("mount-mass", s.geometry.mount_mass);
    if (a.count("print-rig-urdf")) {
      std::cout << single_wheel_rig_urdf(s.geometry);
      return 0;
    }
    if (!a.count("bed")) throw std::invalid_argument("--bed is required");
    if (a.count("slip") && a.count("sweep")) throw std::invalid_argument("give --slip or --sweep, not both");
    const std::vector<double> slips = a.count("sweep") ? list_of("sweep", a["sweep"]) : std::vector<double>{num("slip", 0.2)};
    s.grousers.count = static_cast<int>(num("grousers", 0));
    s.grousers.height = num("grouser-height", 0);
    s.grousers.thickness = num("grouser-thickness", 0);
    s.normal_load = num("load", 0);
    s.angular_velocity = num("omega", s.angular_velocity);
    s.coupling_period = num("period", s.coupling_period);
    s.sink_time = num("sink-time", s.sink_time);
    s.ramp_time = num("ramp-time", s.ramp_time);
    s.drive_time = num("drive-time", s.drive_time);
    s.steady_fraction = num("steady-fraction", s.steady_fraction);
    s.sample_interval = num("sample-interval", s.sample_interval);
    const double vtk_every = num("vtk-every", 0.05);
    const std::string out = a.count("out") ? a["out"] : "out/wheel";
    fs::create_directories(out);

    // The bed: a description is prepared and saved; a saved bed is loaded.
    std::string bed_path = a["bed"];
    const YAML::Node bed_yaml = YAML::LoadFile(bed_path);
    const bool saved = bed_yaml.IsMap() && bed_yaml["checkpoint"];
    if (!saved) {
      BedDescription d = read_bed_description(bed_path);
      if (a.count("gravity")) {
        d.gravity = Vec3(0, 0, -gravity_of(a["gravity"]));
        d.gravity_text = a["gravity"];
      }
      if (a.count("threads")) d.threads = static_cast<int>(num("threads", 2));
      std::cout << "preparing bed " << bed_path << " (" << fmt(d.length) << " x " << fmt(d.width) << " x "
                << fmt(d.depth) << " m, g = " << fmt(-d.gravity.z()) << " m/s^2)" << std::endl;
      int last = -1;
      auto bed = Bed::prepare(d, [&](const BedProgress& p) {
        const int pct = static_cast<int>(p.fraction * 10);
        if (pct != last || p.phase == "done") std::cout << "  bed " << p.phase << " " << pct * 10 << "% " << p.message << std::endl;
        last = pct;
      });
      const BedStats st = bed->stats();
      std::cout << "bed: " << st.particles << " grains, porosity " << fmt(st.porosity, 4) << ", bulk density "
                << fmt(st.bulk_density, 5) << " kg/m^3, surface " << fmt(st.surface_mean, 5) << " +- "
                << fmt(st.surface_std, 3) << " m, prepared in " << fmt(st.preparation_seconds, 4) << " s" << std::endl;
      bed_path = out + "/bed/bed.yaml";
      bed->save(bed_path);
    }
    s.gravity = Vec3(0, 0, -9.81);
    {
      auto probe = Bed::load(bed_path);
      const Vec3 g = probe->world().settings().gravity;
      if (saved && a.count("gravity") && std::abs(-g.z() - gravity_of(a["gravity"])) > 1e-9)
        throw std::invalid_argument("--gravity " + a["gravity"] + " differs from the saved bed's " + fmt(-g.z()) +
                                    " m/s^2: prepare a bed at that gravity");
      s.gravity = g;
      // Fit the drive into the bin: start at 1.5 reach, stop 1.5 reach before the end wall.
      const double reach = s.geometry.wheel_radius + (s.grousers.count > 0 ? s.grousers.height : 0.0);
      const double room = probe->length() - 3.0 * reach;
      double vmax = 0;
      for (double sl : slips) vmax = std::max(vmax, carriage_speed_for_slip(sl, s.angular_velocity, s.geometry.wheel_radius));
      if (vmax * (s.drive_time + 0.5 * s.ramp_time) > room) {
        const double t = std::max(0.0, room / vmax - 0.5 * s.ramp_time);
        std::cout << "drive time cut from " << fmt(s.drive_time) << " s to " << fmt(t) << " s to fit the bin ("
                  << fmt(probe->length()) << " m)" << std::endl;
        s.drive_time = t;
      }
    }

    if (a.count("wong-reece")) {
      // The semi-empirical prediction for the same wheel and load, over the slips run and a grid.
      const std::vector<double> p = list_of("wong-reece", a["wong-reece"]);
      if (p.size() != 6) throw std::invalid_argument("--wong-reece: needs k_c,k_phi,n,c_pa,phi_deg,K_m (6 numbers)");
      WongReeceSoil soil;
      soil.k_c = p[0];
      soil.k_phi = p[1];
      soil.n = p[2];
      soil.cohesion = p[3];
      soil.friction_angle = p[4] * kPi / 180;
      soil.shear_modulus = p[5];
      const WongReeceWheel wheel{s.geometry.wheel_radius, s.geometry.wheel_width};
      const double load = s.normal_load > 0 ? s.normal_load : (s.geometry.wheel_mass + s.geometry.mount_mass) * -s.gravity.z();
      std::ofstream f(out + "/wong_reece.csv");
      f << "slip,entry_angle_rad,sinkage_m,drawbar_pull_n,driving_torque_nm,normal_load_n,pull_coefficient\n";
      f.precision(10);
      for (int k = 0; k <= 18; ++k) {
        const double sl = 0.05 * k;
        WongReeceResult r;
        try {
          r = wong_reece_for_load(soil, wheel, load, sl);
        } catch (const std::invalid_argument& e) {
          std::cout << "Wong-Reece at slip " << fmt(sl) << ": " << e.what() << std::endl;
          continue;
        }
        f << sl << ',' << r.entry_angle << ',' << r.sinkage << ',' << r.drawbar_pull << ',' << r.driving_torque << ','
          << r.normal_load << ',' << r.pull_coefficient() << '\n';
      }
      std::cout << "Wong-Reece prediction (load " << fmt(load) << " N) in " << out << "/wong_reece.csv" << std::endl;
    }

    std::vector<RunResult> results;
    for (double slip : slips) {
      s.slip = slip;
      auto bed = Bed::load(bed_path);
      DrivenBodies bodies(bed->world());
      DrivenBodiesGround ground(bodies, bed->wall_material());
      SingleWheelRig rig(ground, s, bed->initial_height_map(), 0.0);
      rig.set_contact_source(&bed->world(), &bodies.wall(ground.body_index(0)));
      const std::string tag = slip_tag(slip);
      std::unique_ptr<VtkSeries> vtk;
      if (vtk_every > 0) vtk = std::make_unique<VtkSeries>(out + "/vtk_" + tag);
      double next_vtk = 0, next_print = 0;
      const auto t0 = std::chrono::steady_clock::now();
      std::cout << "slip " << fmt(slip) << ": load " << fmt(s.normal_load > 0 ? s.normal_load
                                                          : (s.geometry.wheel_mass + s.geometry.mount_mass) * -s.gravity.z())
                << " N, omega " << fmt(s.angular_velocity) << " rad/s, carriage "
                << fmt(carriage_speed_for_slip(slip, s.angular_velocity, s.geometry.wheel_radius)) << " m/s, period "
                << fmt(s.coupling_period) << " s, DEM dt " << fmt(bed->world().dt()) << " s, "
                << bed->world().particles().size() << " grains" << std::endl;
      const RigSteady st = rig.run_to_steady_state([&](const RigSample& x, double f) {
        if (vtk && x.time >= next_vtk - 1e-12) {
          vtk->write(bed->world());
          next_vtk += vtk_every;
        }
        if (f >= next_print) {
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::printf("  t %.3f s %-5s sinkage %.2f mm  DP %.3f N  load %.3f N  torque %.4f N m  contacts %.0f  (%.0f%%, %.1f s)\n",
                      x.time, x.phase.c_str(), 1e3 * x.sinkage, x.drawbar_pull, x.normal_load, x.driving_torque,
                      x.contacts, 100 * f, wall);
          std::fflush(stdout);
          next_print += 0.05;
        }
      });
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      RunResult r{slip, st, tag + ".csv"};
      write_series(out + "/" + r.series_csv, rig.samples());
      const CoSimTiming& tm = rig.cosim().timing();
      YAML::Emitter e;
      e.SetDoublePrecision(10);
      e << YAML::Comment("Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples");
      e << YAML::BeginMap;
      e << YAML::Key << "ok" << YAML::Value << st.ok;
      e << YAML::Key << "failure" << YAML::Value << st.failure;
      e << YAML::Key << "bed" << YAML::Value << bed_path;
      e << YAML::Key << "grains" << YAML::Value << bed->world().particles().size();
      e << YAML::Key << "gravity_m_s2" << YAML::Value << -s.gravity.z();
      e << YAML::Key << "set_slip" << YAML::Value << slip;
      e << YAML::Key << "normal_load_set_n" << YAML::Value
        << (s.normal_load > 0 ? s.normal_load : (s.geometry.wheel_mass + s.geometry.mount_mass) * -s.gravity.z());
      e << YAML::Key << "wheel_radius_m" << YAML::Value << s.geometry.wheel_radius;
      e << YAML::Key << "wheel_width_m" << YAML::Value << s.geometry.wheel_width;
      e << YAML::Key << "grouser_count" << YAML::Value << s.grousers.count;
      e << YAML::Key << "grouser_height_m" << YAML::Value << s.grousers.height;
      e << YAML::Key << "angular_velocity_rad_s" << YAML::Value << s.angular_velocity;
      e << YAML::Key << "coupling_period_s" << YAML::Value << s.coupling_period;
      e << YAML::Key << "window_s" << YAML::Value << YAML::Flow << YAML::BeginSeq << st.window_start << st.window_end << YAML::EndSeq;
      e << YAML::Key << "travel_m" << YAML::Value << st.travel;
      emit_stats(e, "sinkage_m", st.sinkage);
      emit_stats(e, "slip", st.slip);
      emit_stats(e, "drawbar_pull_n", st.drawbar_pull);
      emit_stats(e, "ground_fx_n", st.ground_fx);
      emit_stats(e, "normal_load_n", st.normal_load);
      emit_stats(e, "driving_torque_nm", st.driving_torque);
      emit_stats(e, "ground_torque_nm", st.ground_torque);
      emit_stats(e, "contacts", st.contacts);
      emit_stats(e, "entry_angle_rad", st.entry_angle);
      emit_stats(e, "exit_angle_rad", st.exit_angle);
      emit_stats(e, "patch_length_m", st.patch_length);
      e << YAML::Key << "wall_seconds" << YAML::Value << wall;
      e << YAML::Key << "simulated_seconds" << YAML::Value << rig.cosim().time();
      e << YAML::Key << "shares" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "ground_dem"
        << YAML::Value << tm.ground_s / wall << YAML::Key << "bullet" << YAML::Value << tm.bullet_s / wall
        << YAML::Key << "exchange" << YAML::Value << tm.exchange_s / wall << YAML::EndMap;
      e << YAML::EndMap;
      std::ofstream(out + "/" + tag + ".yaml") << e.c_str() << "\n";
      std::cout << "slip " << fmt(slip) << (st.ok ? " done" : " FAILED: " + st.failure) << ": sinkage "
                << fmt(1e3 * st.sinkage.mean, 4) << " +- " << fmt(1e3 * st.sinkage.std, 3) << " mm, DP "
                << fmt(st.drawbar_pull.mean, 4) << " +- " << fmt(st.drawbar_pull.std, 3) << " N, load "
                << fmt(st.normal_load.mean, 4) << " N, torque " << fmt(st.driving_torque.mean, 4) << " N m; "
                << fmt(wall, 4) << " s wall for " << fmt(rig.cosim().time(), 4) << " s simulated (DEM "
                << fmt(100 * tm.ground_s / wall, 3) << " %, Bullet " << fmt(100 * tm.bullet_s / wall, 3)
                << " %, exchange " << fmt(100 * tm.exchange_s / wall, 3) << " %)" << std::endl;
      // The recording series: the columns FORMAT.md names for single_wheel.
      std::ofstream rs(out + "/recording_" + r.series_csv);
      rs << "time_s,sinkage_m,slip,drawbar_pull_n,driving_torque_nm\n";
      rs.precision(10);
      for (const RigSample& x : rig.samples())
        if (x.phase == "drive") rs << x.time << ',' << x.sinkage << ',' << x.slip << ',' << x.drawbar_pull << ',' << x.driving_torque << '\n';
      results.push_back(r);
    }

    // A recording set of the steady runs.
    YAML::Emitter m;
    m.SetDoublePrecision(10);
    m << YAML::BeginMap;
    m << YAML::Key << "material" << YAML::Value << ("DEM bed " + bed_path);
    m << YAML::Key << "source" << YAML::Value << "simulation, regolith_wheel single-wheel rig (Bullet + DEM co-simulation)";
    m << YAML::Key << "recordings" << YAML::Value << YAML::BeginSeq;
    int kept = 0;
    for (const RunResult& r : results) {
      if (!r.steady.ok) continue;
      ++kept;
      const double load = s.normal_load > 0 ? s.normal_load : (s.geometry.wheel_mass + s.geometry.mount_mass) * -s.gravity.z();
      m << YAML::BeginMap;
      m << YAML::Key << "id" << YAML::Value << r.series_csv.substr(0, r.series_csv.size() - 4);
      m << YAML::Key << "test" << YAML::Value << "single_wheel";
      m << YAML::Key << "conditions" << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "gravity_m_s2" << YAML::Value << -s.gravity.z() << YAML::Key << "normal_load_n" << YAML::Value << load
        << YAML::Key << "slip" << YAML::Value << r.slip << YAML::Key << "wheel_radius_m" << YAML::Value << s.geometry.wheel_radius
        << YAML::Key << "wheel_width_m" << YAML::Value << s.geometry.wheel_width;
      if (s.grousers.count > 0)
        m << YAML::Key << "grouser_count" << YAML::Value << s.grousers.count << YAML::Key << "grouser_height_m" << YAML::Value
          << s.grousers.height;
      m << YAML::Key << "angular_velocity_rad_s" << YAML::Value << s.angular_velocity << YAML::EndMap;
      m << YAML::Key << "measured" << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "sinkage_m" << YAML::Value << r.steady.sinkage.mean << YAML::Key << "sinkage_m_std" << YAML::Value << r.steady.sinkage.std
        << YAML::Key << "drawbar_pull_n" << YAML::Value << r.steady.drawbar_pull.mean << YAML::Key << "drawbar_pull_n_std"
        << YAML::Value << r.steady.drawbar_pull.std << YAML::Key << "driving_torque_nm" << YAML::Value << r.steady.driving_torque.mean
        << YAML::Key << "driving_torque_nm_std" << YAML::Value << r.steady.driving_torque.std << YAML::EndMap;
      m << YAML::Key << "series" << YAML::Value << ("recording_" + r.series_csv);
      m << YAML::EndMap;
    }
    m << YAML::EndSeq << YAML::EndMap;
    if (kept > 0) std::ofstream(out + "/manifest.yaml") << m.c_str() << "\n";
    std::cout << "wrote " << out << " (" << kept << " of " << results.size() << " runs steady"
              << (kept > 0 ? "; recording set manifest.yaml" : "") << ")" << std::endl;
    return kept == static_cast<int>(results.size()) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "regolith_wheel: " << e.what() << "\n";
    return 1;
  }
}
