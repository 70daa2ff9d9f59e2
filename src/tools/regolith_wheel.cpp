// regolith_wheel: the single-wheel test bed on a DEM soil bed, without ROS.
//
//   regolith_wheel --bed config/beds/default.yaml --slip 0.2 --load 20 --gravity moon --out out/wheel
//   regolith_wheel --bed out/wheel/bed/bed.yaml --sweep 0,0.1,0.2,0.3,0.5,0.7 --processes 2 --out out/sweep
//   regolith_wheel RUN_CONFIG --result-file FILE [--progress-lines] [--quiet]   (one run of a campaign)
//   regolith_wheel --print-rig-urdf [--radius 0.05 --width 0.04] > urdf/single_wheel_rig.urdf
//
// --bed takes a bed description (prepared here, then saved to <out>/bed/bed.yaml) or a saved bed
// (Bed::save). Each slip runs on the bed as prepared (loaded afresh). Writes per slip a CSV time
// series and a YAML of the steady means (std over the steady window), VTK frames of grains and
// wheel, and for a sweep a recording set of single_wheel recordings (data/recordings/FORMAT.md).
//
// A sweep (or a slip with --campaign-dir or --backend slurm) is a campaign (doc/campaigns.md):
// each slip one run of this program on a configuration file (coupling/bullet_single_wheel_run.hpp),
// on local processes (--processes at once) or a Slurm job array; the files above are written from
// the accepted results. --backend, --campaign-dir, --resume, --max-attempts, --run-timeout and
// --slurm-* as for regolith_triaxial (campaign/campaign_cli.hpp); SIGINT or SIGTERM stops the
// campaign (exit 4), --resume with the same --campaign-dir goes on with it.
// Exit status: 0 every run steady, 1 a run not steady or a bad command line, 2 (one run from a
// configuration) the rig failed, 4 campaign stopped.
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

#include "campaign/campaign_cli.hpp"
#include "coupling/bullet_single_wheel_rig.hpp"
#include "coupling/bullet_single_wheel_run.hpp"
#include "coupling/wong_reece.hpp"
#include "protocols/single_wheel_batch.hpp"
#include "terrain/bed.hpp"
#include "terrain/bed_description.hpp"
#include "world/world.hpp"

using namespace regolith;
namespace fs = std::filesystem;

namespace {

std::string usage() {
  return "usage: regolith_wheel --bed <bed description yaml | saved bed yaml> [--slip S | --sweep S1,S2,...]\n"
         "         [--load N] [--gravity earth|moon|mars|G] [--omega RAD_S] [--radius M] [--width M]\n"
         "         [--grousers N --grouser-height M --grouser-thickness M] [--wheel-mass KG] [--mount-mass KG]\n"
         "         [--period S] [--sink-time S] [--ramp-time S] [--drive-time S] [--steady-fraction F]\n"
         "         [--sample-interval S] [--vtk-every S (0: none)] [--threads N] [--out DIR]\n"
         "         [--wong-reece K_C,K_PHI,N,C_PA,PHI_DEG,K_M]  (writes the Wong-Reece prediction beside the runs)\n"
         "         [--processes N] [--quiet] [campaign flags]\n"
         "       regolith_wheel RUN_CONFIG --result-file FILE [--progress-lines] [--quiet]   (one run of a campaign)\n"
         "       regolith_wheel --print-rig-urdf [--radius M] [--width M] [--wheel-mass KG] [--mount-mass KG]\n"
         "a sweep's slips run as a campaign (doc/campaigns.md), each slip one run:\n" +
         campaign::campaign_flags_usage();
}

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

// The summary line of a finished run.
std::string summary_line(const SingleWheelRunResult& r) {
  const RigSteady& st = r.steady;
  const double wall = r.wall_seconds;
  return "slip " + fmt(r.set_slip) + (r.ok ? " done" : " FAILED: " + r.error) + ": sinkage " +
         fmt(1e3 * st.sinkage.mean, 4) + " +- " + fmt(1e3 * st.sinkage.std, 3) + " mm, DP " +
         fmt(st.drawbar_pull.mean, 4) + " +- " + fmt(st.drawbar_pull.std, 3) + " N, load " +
         fmt(st.normal_load.mean, 4) + " N, torque " + fmt(st.driving_torque.mean, 4) + " N m; " + fmt(wall, 4) +
         " s wall for " + fmt(r.simulated_seconds, 4) + " s simulated (DEM " + fmt(100 * r.share_dem, 3) +
         " %, Bullet " + fmt(100 * r.share_bullet, 3) + " %, exchange " + fmt(100 * r.share_exchange, 3) + " %)";
}

// A run's files in out: slip_*.csv (the samples), slip_*.yaml (steady means, std, wall time and
// shares) and recording_slip_*.csv (the drive's samples in the columns FORMAT.md names).
void write_run_files(const std::string& out, const std::string& bed_path, const SingleWheelRunResult& r) {
  const std::string tag = r.tag;
  write_series(out + "/" + tag + ".csv", r.samples);
  const RigSteady& st = r.steady;
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::Comment("Steady means of a single-wheel run (regolith_wheel); std over the steady window's samples");
  e << YAML::BeginMap;
  e << YAML::Key << "ok" << YAML::Value << st.ok;
  e << YAML::Key << "failure" << YAML::Value << st.failure;
  e << YAML::Key << "bed" << YAML::Value << bed_path;
  e << YAML::Key << "grains" << YAML::Value << r.grains;
  emit_recycling(e, r);  // the window that followed the wheel (terrain/bed_window.hpp)
  e << YAML::Key << "gravity_m_s2" << YAML::Value << r.gravity;
  e << YAML::Key << "set_slip" << YAML::Value << r.set_slip;
  e << YAML::Key << "normal_load_set_n" << YAML::Value << r.normal_load_set;
  e << YAML::Key << "wheel_radius_m" << YAML::Value << r.wheel_radius;
  e << YAML::Key << "wheel_width_m" << YAML::Value << r.wheel_width;
  e << YAML::Key << "grouser_count" << YAML::Value << r.grouser_count;
  e << YAML::Key << "grouser_height_m" << YAML::Value << r.grouser_height;
  e << YAML::Key << "angular_velocity_rad_s" << YAML::Value << r.angular_velocity;
  e << YAML::Key << "coupling_period_s" << YAML::Value << r.coupling_period;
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
  e << YAML::Key << "wall_seconds" << YAML::Value << r.wall_seconds;
  e << YAML::Key << "simulated_seconds" << YAML::Value << r.simulated_seconds;
  e << YAML::Key << "shares" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "ground_dem"
    << YAML::Value << r.share_dem << YAML::Key << "bullet" << YAML::Value << r.share_bullet << YAML::Key
    << "exchange" << YAML::Value << r.share_exchange << YAML::EndMap;
  e << YAML::EndMap;
  std::ofstream(out + "/" + tag + ".yaml") << e.c_str() << "\n";
  std::ofstream rs(out + "/recording_" + tag + ".csv");
  rs << "time_s,sinkage_m,slip,drawbar_pull_n,driving_torque_nm\n";
  rs.precision(10);
  for (const RigSample& x : r.samples)
    if (x.phase == "drive") rs << x.time << ',' << x.sinkage << ',' << x.slip << ',' << x.drawbar_pull << ',' << x.driving_torque << '\n';
}

// A recording set of the steady runs (manifest.yaml); returns how many runs it holds.
int write_manifest(const std::string& out, const std::string& bed_path, const RigSettings& s,
                   const std::vector<SingleWheelRunResult>& results) {
  YAML::Emitter m;
  m.SetDoublePrecision(10);
  m << YAML::BeginMap;
  m << YAML::Key << "material" << YAML::Value << ("DEM bed " + bed_path);
  m << YAML::Key << "source" << YAML::Value << "simulation, regolith_wheel single-wheel rig (Bullet + DEM co-simulation)";
  m << YAML::Key << "recordings" << YAML::Value << YAML::BeginSeq;
  int kept = 0;
  for (const SingleWheelRunResult& r : results) {
    if (!r.ok || !r.steady.ok) continue;
    ++kept;
    const double load = single_wheel_load(s, -s.gravity.z());
    const std::string series = r.tag + ".csv";
    m << YAML::BeginMap;
    m << YAML::Key << "id" << YAML::Value << r.tag;
    m << YAML::Key << "test" << YAML::Value << "single_wheel";
    m << YAML::Key << "conditions" << YAML::Value << YAML::Flow << YAML::BeginMap
      << YAML::Key << "gravity_m_s2" << YAML::Value << -s.gravity.z() << YAML::Key << "normal_load_n" << YAML::Value << load
      << YAML::Key << "slip" << YAML::Value << r.set_slip << YAML::Key << "wheel_radius_m" << YAML::Value << s.geometry.wheel_radius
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
    m << YAML::Key << "series" << YAML::Value << ("recording_" + series);
    m << YAML::EndMap;
  }
  m << YAML::EndSeq << YAML::EndMap;
  if (kept > 0) std::ofstream(out + "/manifest.yaml") << m.c_str() << "\n";
  return kept;
}

// One run from a configuration file: the per-run interface of the campaign.
int run_one(const std::string& config_path, std::string result_file, bool progress_lines, bool quiet) {
  if (!result_file.empty()) result_file = fs::absolute(result_file).string();  // named from where it started
  SingleWheelRunResult r;
  try {
    const SingleWheelRunConfig c = SingleWheelRunConfig::load(config_path);
    if (!c.working_dir.empty()) fs::current_path(c.working_dir);  // throws naming the folder
    double next_print = 0;
    r = run_single_wheel(c, [&](const SingleWheelProgress& p) {
      if (progress_lines) {
        std::cout << format_single_wheel_progress_line(p) << "\n" << std::flush;
        return;
      }
      if (quiet || p.fraction_done < next_print) return;
      std::fprintf(stderr, "  t %.3f s %-5s sinkage %.2f mm  DP %.3f N  load %.3f N  torque %.4f N m  contacts %.0f  (%.0f%%)\n",
                   p.time, p.phase.c_str(), 1e3 * p.sinkage, p.drawbar_pull, p.normal_load, p.driving_torque,
                   p.contacts, 100 * p.fraction_done);
      next_print += 0.05;
    });
  } catch (const std::exception& e) {  // a configuration that cannot be read
    r.ok = false;
    r.error = e.what();
    std::cerr << "regolith_wheel: " << e.what() << "\n";
    if (!result_file.empty()) {
      try {
        write_single_wheel_result_yaml(r, result_file);
      } catch (const std::exception& w) {
        std::cerr << "regolith_wheel: " << w.what() << "\n";
      }
    }
    return 1;
  }
  if (!result_file.empty()) {
    try {
      write_single_wheel_result_yaml(r, result_file);
    } catch (const std::exception& e) {
      std::cerr << "regolith_wheel: " << e.what() << "\n";
      return 1;
    }
  }
  if (!r.ok) std::cerr << "regolith_wheel: " << r.error << "\n";
  if (!quiet) std::cerr << summary_line(r) << "\n";
  return r.ok ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> a;
  std::string run_config, result_file;
  bool progress_lines = false, quiet = false;
  int processes = 1;
  campaign::CampaignOptions camp;  // --backend, --campaign-dir, --resume, --slurm-*
  bool campaign_flags = false;
  try {
    for (int i = 1; i < argc; ++i) {
      std::string k = argv[i];
      if (k == "-h" || k == "--help") {
        std::cout << usage();
        return 0;
      }
      if (campaign::parse_campaign_flag(argc, argv, i, camp)) {
        campaign_flags = true;
        continue;
      }
      if (k == "--progress-lines") {
        progress_lines = true;
        continue;
      }
      if (k == "--quiet") {
        quiet = true;
        continue;
      }
      if (k.rfind("--", 0) != 0) {
        if (!run_config.empty()) throw std::invalid_argument("more than one run configuration: '" + k + "'");
        run_config = k;
        continue;
      }
      k = k.substr(2);
      if (k == "print-rig-urdf") {
        a[k] = "1";
        continue;
      }
      if (i + 1 >= argc) throw std::invalid_argument("--" + k + " needs a value");
      const std::string v = argv[++i];
      if (k == "result-file") result_file = v;
      else if (k == "processes") {
        processes = static_cast<int>(to_number(k, v));
        if (processes < 1 || processes > 1024) throw std::invalid_argument("--processes: must be in [1, 1024]");
      } else a[k] = v;
    }
  } catch (const std::exception& e) {
    std::cerr << "regolith_wheel: " << e.what() << "\n" << usage();
    return 1;
  }
  static const char* known[] = {"bed", "slip", "sweep", "load", "gravity", "omega", "radius", "width", "grousers",
                                "grouser-height", "grouser-thickness", "wheel-mass", "mount-mass", "period",
                                "sink-time", "ramp-time", "drive-time", "steady-fraction", "sample-interval",
                                "vtk-every", "threads", "out", "print-rig-urdf", "wong-reece"};
  for (const auto& kv : a) {
    bool ok = false;
    for (const char* k : known) ok = ok || kv.first == k;
    if (!ok) {
      std::cerr << "regolith_wheel: unknown option --" << kv.first << "\n" << usage();
      return 1;
    }
  }
  if (!run_config.empty()) {
    if (!a.empty() || campaign_flags || processes != 1) {
      std::cerr << "regolith_wheel: a run configuration (" << run_config
                << ") takes only --result-file, --progress-lines and --quiet\n";
      return 1;
    }
    return run_one(run_config, result_file, progress_lines, quiet);
  }
  if (!result_file.empty() || progress_lines) {
    std::cerr << "regolith_wheel: --result-file and --progress-lines go with a run configuration\n" << usage();
    return 1;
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
    const int threads = static_cast<int>(num("threads", 0));
    if (threads < 0 || threads > 256 || (a.count("threads") && threads == 0))
      throw std::invalid_argument("--threads: must be in [1, 256] (absent: the bed's own count)");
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
      if (threads > 0) d.threads = threads;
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
    double dem_dt = 0;
    std::size_t grains = 0;
    {
      auto probe = Bed::load(bed_path);
      const Vec3 g = probe->world().settings().gravity;
      if (saved && a.count("gravity") && std::abs(-g.z() - gravity_of(a["gravity"])) > 1e-9)
        throw std::invalid_argument("--gravity " + a["gravity"] + " differs from the saved bed's " + fmt(-g.z()) +
                                    " m/s^2: prepare a bed at that gravity");
      s.gravity = g;
      dem_dt = probe->world().dt();
      grains = probe->world().particles().size();
      // Fit the drive into the bin: from the start, stop 1.5 reach before the end wall (a
      // recycled bed has no end: its window follows the wheel).
      const double room = probe->description().recycling.enabled
                              ? 1e300
                              : probe->length() - s.start_position() - 1.5 * s.reach();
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
      const double load = single_wheel_load(s, -s.gravity.z());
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

    // One self-contained configuration per slip. Absolute paths: a Slurm task starts in the
    // campaign folder, not here (and works in this folder: the bed file's package material is
    // found from it).
    const std::string bed_abs = fs::absolute(bed_path).lexically_normal().string();
    const std::string out_abs = fs::absolute(out).lexically_normal().string();
    std::vector<SingleWheelRunConfig> configs;
    for (double slip : slips) {
      SingleWheelRunConfig c;
      c.bed = bed_abs;
      c.rig = s;
      c.rig.slip = slip;
      c.threads = threads;
      c.vtk_every = vtk_every;
      c.output_dir = out_abs;
      c.tag = single_wheel_tag(slip);
      c.working_dir = fs::current_path().string();
      configs.push_back(c);
      std::cout << "slip " << fmt(slip) << ": load " << fmt(single_wheel_load(s, -s.gravity.z())) << " N, omega "
                << fmt(s.angular_velocity) << " rad/s, carriage "
                << fmt(carriage_speed_for_slip(slip, s.angular_velocity, s.geometry.wheel_radius)) << " m/s, period "
                << fmt(s.coupling_period) << " s, DEM dt " << fmt(dem_dt) << " s, " << grains << " grains" << std::endl;
    }

    std::vector<SingleWheelRunResult> results;
    const bool in_process = configs.size() == 1 && camp.backend == "local" && camp.dir.empty();
    if (in_process) {
      double next_print = 0;
      const auto t0 = std::chrono::steady_clock::now();
      results.push_back(run_single_wheel(configs[0], [&](const SingleWheelProgress& p) {
        if (quiet || p.fraction_done < next_print) return;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("  t %.3f s %-5s sinkage %.2f mm  DP %.3f N  load %.3f N  torque %.4f N m  contacts %.0f  (%.0f%%, %.1f s)\n",
                    p.time, p.phase.c_str(), 1e3 * p.sinkage, p.drawbar_pull, p.normal_load, p.driving_torque,
                    p.contacts, 100 * p.fraction_done, wall);
        std::fflush(stdout);
        next_print += 0.05;
      }));
    } else {
      std::vector<double> next(configs.size(), 0.0);
      camp.max_processes = processes;
      camp.stop = campaign::stop_on_signals();
      try {
        results = run_single_wheel_batch(
            configs, camp,
            [&](std::size_t i, const SingleWheelProgress& p) {
              if (quiet || p.phase.rfind("slurm_", 0) == 0 || p.fraction_done < next[i]) return;
              std::printf("  slip %s: t %.3f s %-5s sinkage %.2f mm  DP %.3f N  load %.3f N  contacts %.0f  (%.0f%%)\n",
                          fmt(configs[i].rig.slip).c_str(), p.time, p.phase.c_str(), 1e3 * p.sinkage, p.drawbar_pull,
                          p.normal_load, p.contacts, 100 * p.fraction_done);
              std::fflush(stdout);
              next[i] = p.fraction_done + 0.1;
            },
            [&](const campaign::Event& e) {
              if (quiet) return;
              if (e.kind == campaign::Event::Kind::Resumed)
                std::cout << "slip " << fmt(configs[e.run].rig.slip) << ": accepted result kept from the campaign folder"
                          << std::endl;
              else if (e.kind == campaign::Event::Kind::Retry)
                std::cout << "slip " << fmt(configs[e.run].rig.slip) << ": attempt " << e.attempt << " ended (" << e.text
                          << "), run again" << std::endl;
            });
      } catch (const campaign::Stopped& e) {
        std::cerr << "regolith_wheel: " << e.what() << "\n";
        return campaign::kStoppedExitStatus;
      }
    }

    for (std::size_t i = 0; i < results.size(); ++i) {
      SingleWheelRunResult& r = results[i];
      if (r.tag.empty()) {  // no result file came back: name the run by its configuration
        r.tag = configs[i].tag;
        r.set_slip = configs[i].rig.slip;
      }
      if (!r.samples.empty() || r.steady.sinkage.n > 0) write_run_files(out, bed_path, r);
      std::cout << summary_line(r) << std::endl;
    }
    const int kept = write_manifest(out, bed_path, s, results);
    std::cout << "wrote " << out << " (" << kept << " of " << results.size() << " runs steady"
              << (kept > 0 ? "; recording set manifest.yaml" : "") << ")" << std::endl;
    return kept == static_cast<int>(results.size()) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "regolith_wheel: " << e.what() << "\n";
    return 1;
  }
}
