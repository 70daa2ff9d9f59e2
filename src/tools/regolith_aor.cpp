// regolith_aor: one angle-of-repose test from the command line (ROS-free).
//
//   regolith_aor [CONFIG.yaml] [--set name=value ...] [--out DIR] [--threads T]
//                [--progress-lines] [--result-file FILE] [--quiet] [--print-config]
//
// CONFIG defaults to <source>/config/protocols/aor.yaml (built-in defaults when absent).
// --set name=value: a named physical parameter (friction, wall_friction, rolling_friction, d50,
//   particles, ... see AorConfig::parameter_names) or any config key by its YAML path
//   (method=cylinder_lift, run.max_time=5, geometry.plate_diameter=0.2).
// --out DIR: write config.yaml, result.yaml, profile.csv, section.csv, section.png and vtk/ there.
// --progress-lines: machine-readable progress on stdout, one "PROGRESS key=value ..." line per
//   progress callback (the format run_angle_of_repose_batch parses); otherwise a human-readable
//   progress line every couple of seconds and at each phase change.
// --result-file FILE: the result as YAML (written even when the run fails).
// --grid name=v1,v2,... (repeatable): a full-factorial batch over named parameters (the first
//   grid varies slowest), run as separate regolith_aor processes by run_angle_of_repose_batch,
//   at most --processes P at once (default: the number of CPUs); prints one table row per run
//   (and writes it as CSV with --table-file FILE); with --out DIR run k writes to DIR/run_k.
// --calibrate name=lo:hi (repeatable): an AoR calibration campaign (calibration/aor_calibration.hpp)
//   over these parameters: --design factorial|morris|lhs (default factorial), --levels L, --runs R,
//   --model auto|linear|quadratic|stepwise, a target from --recordings SET (a recording set, e.g.
//   data/recordings/fjs1-aor; its gravity and method are applied) or --target-angle A
//   [--target-std S], --keep-method (the config's method wins over the recording's, e.g. seed
//   000's lifted funnel for a recording that says "funnel"), --confirm-runs K (re-runs at the answer, default 1; 0 = none), --processes P;
//   writes runs.csv, material.yaml, calibrated_aor.yaml and the runs under --out DIR.
// --backend local|slurm, --campaign-dir DIR, --resume, --max-attempts N, --slurm-*: where and how
//   the runs of --grid / --calibrate go (campaign/campaign_cli.hpp, doc/campaigns.md); SIGINT or
//   SIGTERM stops such a campaign (exit 4), --resume with the same --campaign-dir goes on with it.
// Exit status: 0 ok, 2 the run failed (result file says why), 1 bad command line or config;
// a calibration exits 3 when its confirmed angle is not within the target's standard deviation.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "calibration/aor_calibration.hpp"
#include "campaign/campaign_cli.hpp"
#include "io/yaml_section.hpp"
#include "protocols/angle_of_repose.hpp"

using namespace regolith;

namespace {

void usage(std::ostream& o) {
  o << "usage: regolith_aor [CONFIG.yaml] [--set name=value ...] [--out DIR] [--threads T]\n"
       "                    [--progress-lines] [--result-file FILE] [--quiet] [--print-config]\n"
       "       regolith_aor [CONFIG.yaml] [--set ...] --grid name=v1,v2,... [--grid ...] [--processes P]\n"
       "                    [--table-file FILE] [--out DIR]\n"
       "       regolith_aor [CONFIG.yaml] [--set ...] --calibrate name=lo:hi [--calibrate ...] [--design D]\n"
       "                    [--levels L] [--runs R] [--model M] (--recordings SET | --target-angle A [--target-std S])\n"
       "                    [--keep-method] [--confirm-runs K] [--processes P] --out DIR\n"
       "--grid and --calibrate runs are a campaign (doc/campaigns.md):\n"
    << campaign::campaign_flags_usage() << "named parameters for --set:";
  for (const auto& n : AorConfig::parameter_names()) o << ' ' << n;
  o << "\nany other --set name is a config key by its YAML path (method=cylinder_lift, run.max_time=5)\n";
}

struct Args {
  std::string config;
  std::vector<std::pair<std::string, std::string>> sets;
  std::string out, result_file;
  int threads = 0;
  bool progress_lines = false, quiet = false, print_config = false;
  std::vector<std::pair<std::string, std::vector<double>>> grids;
  int processes = 0;
  std::string table_file;
  // --calibrate
  std::vector<calibration::ParameterRange> calibrate;
  std::string design = "factorial", model = "auto", recordings;
  int levels = 0, runs = 0, confirm_runs = 1;
  bool keep_method = false;
  campaign::CampaignOptions campaign;  // --backend, --campaign-dir, --resume, --slurm-*
  double target_angle = std::numeric_limits<double>::quiet_NaN(), target_std = std::numeric_limits<double>::quiet_NaN();
};

std::vector<double> parse_list(const std::string& what, const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end) throw std::invalid_argument(what + ": '" + item + "' is not a number");
    v.push_back(x);
  }
  if (v.empty()) throw std::invalid_argument(what + ": needs at least one value");
  return v;
}

double parse_number(const std::string& what, const std::string& s) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || *end || !std::isfinite(x)) throw std::invalid_argument(what + ": '" + s + "' is not a finite number");
  return x;
}

long parse_count(const std::string& what, const std::string& s, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end || v < lo || v > hi)
    throw std::invalid_argument(what + " " + s + ": expected " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

bool is_param(const std::string& n) {
  for (const auto& p : AorConfig::parameter_names())
    if (p == n) return true;
  return false;
}

std::string human(const AorProgress& p) {
  char b[256];
  std::snprintf(b, sizeof b, "[%3.0f%%] %-9s t = %7.4f s  KE/particle = %9.3e J  particles = %zu  at rest = %zu",
                100 * p.fraction_done, p.phase.c_str(), p.simulated_time,
                p.particles ? p.kinetic_energy / double(p.particles) : 0.0, p.particles, p.settled);
  return b;
}

int run_grid(const Args& a, const AorConfig& base) {
  std::vector<AorConfig> cfgs;
  std::vector<std::vector<double>> points;
  std::vector<double> point(a.grids.size());
  try {
    std::function<void(std::size_t)> rec = [&](std::size_t g) {
      if (g == a.grids.size()) {
        AorConfig c = base;
        for (std::size_t k = 0; k < a.grids.size(); ++k) c.set_parameter(a.grids[k].first, point[k]);
        if (!a.out.empty()) c.output_dir = a.out + "/run_" + std::to_string(cfgs.size());
        cfgs.push_back(c);
        points.push_back(point);
        return;
      }
      for (double v : a.grids[g].second) {
        point[g] = v;
        rec(g + 1);
      }
    };
    rec(0);
  } catch (const std::exception& e) {
    std::cerr << "regolith_aor: error: " << e.what() << "\n";
    return 1;
  }
  int procs = a.processes;
  if (procs < 1) procs = int(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
  if (!a.quiet)
    std::cout << "regolith_aor: " << cfgs.size() << " runs (" << base.method << ", " << base.particles
              << " particles), at most " << procs << " processes at once" << std::endl;
  std::vector<std::string> phase(cfgs.size());
  const auto t0 = std::chrono::steady_clock::now();
  campaign::CampaignOptions where = a.campaign;
  where.max_processes = procs;
  where.stop = campaign::stop_on_signals();
  std::vector<AorResult> res;
  try {
    res = run_angle_of_repose_batch(cfgs, where, [&](std::size_t i, const AorProgress& p) {
      if (a.quiet || p.phase == phase[i]) return;
      phase[i] = p.phase;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("  [%7.1f s] run %zu: %s (t = %.3f s)\n", s, i, p.phase.c_str(), p.simulated_time);
      std::fflush(stdout);
    });
  } catch (const campaign::Stopped& e) {
    std::cerr << "regolith_aor: " << e.what() << "\n";
    return campaign::kStoppedExitStatus;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string head = "run";
  for (const auto& g : a.grids) head += "," + g.first;
  head += ",angle_deg,angle_std_deg,particles,simulated_time_s,wall_time_s,steps,ok,error";
  std::ostringstream csv;
  csv << head << "\n";
  std::printf("%4s", "run");
  for (const auto& g : a.grids) std::printf(" %16s", g.first.c_str());
  std::printf(" %9s %7s %9s %8s %8s  %s\n", "angle", "std", "particles", "sim_s", "wall_s", "status");
  int failed = 0;
  for (std::size_t i = 0; i < res.size(); ++i) {
    const AorResult& r = res[i];
    std::printf("%4zu", i);
    csv << i;
    for (double v : points[i]) {
      std::printf(" %16.6g", v);
      csv << "," << v;
    }
    std::string err = r.error;
    for (auto& ch : err)
      if (ch == '\n' || ch == ',') ch = ' ';
    std::printf(" %9.3f %7.3f %9zu %8.3f %8.1f  %s\n", r.angle_deg, r.angle_std_deg, r.particles, r.simulated_time,
                r.wall_time, r.ok ? "ok" : err.c_str());
    csv.precision(10);
    csv << "," << r.angle_deg << "," << r.angle_std_deg << "," << r.particles << "," << r.simulated_time << ","
        << r.wall_time << "," << r.steps << "," << (r.ok ? 1 : 0) << "," << err << "\n";
    failed += r.ok ? 0 : 1;
  }
  std::printf("batch_wall_time_s %.2f\n", wall);
  if (!a.table_file.empty()) {
    std::ofstream f(a.table_file);
    f << csv.str();
    if (!f) {
      std::cerr << "regolith_aor: cannot write " << a.table_file << "\n";
      return 2;
    }
  }
  return failed ? 2 : 0;
}

// A calibration campaign from the command line: the same pipeline as the ROS /calibrate service.
int run_calibration(const Args& a, const AorConfig& base) {
  if (a.out.empty()) {
    std::cerr << "regolith_aor: error: --calibrate needs --out DIR (the runs and the material file go there)\n";
    return 1;
  }
  calibration::AorCalibrationOptions o;
  o.design = a.design;
  o.parameters = a.calibrate;
  o.levels = a.levels;
  o.runs = a.runs;
  o.model = a.model;
  o.recording_set = a.recordings;
  o.keep_base_method = a.keep_method;
  o.target_angle_deg = a.target_angle;
  o.target_std_deg = a.target_std;
  o.base = base;
  o.base.output_dir.clear();
  o.confirm = a.confirm_runs > 0;
  o.confirmation_runs = std::max(1, a.confirm_runs);
  o.output_dir = a.out;
  o.material_yaml = a.out + "/material.yaml";
  int procs = a.processes;
  if (procs < 1) procs = int(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN)));
  o.campaign = a.campaign;
  o.campaign.max_processes = procs;
  o.campaign.stop = campaign::stop_on_signals();
  calibration::AorCalibrationCallbacks cb;  // runner: the campaign of o.campaign
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::map<std::string, std::string> last;  // run id -> its last printed phase
  cb.progress = [&](const calibration::CalibrationProgress& p) {
    if (a.quiet) return;
    const std::string key = p.phase + "/" + p.aor.phase;
    std::string& seen = last[p.run_id];
    if (key == seen) return;  // one line per phase change of a run
    seen = key;
    std::printf("[%7.1f s %3.0f%%] %-8s %s%s%s\n", elapsed(), 100 * p.fraction_done, p.phase.c_str(), p.run_id.c_str(),
                p.run_id.empty() ? "" : " ", p.run_id.empty() ? p.message.c_str() : p.aor.phase.c_str());
    std::fflush(stdout);
  };
  cb.on_run = [&](const std::string& run, const std::vector<double>& values, const AorConfig&, const AorResult& r) {
    if (a.quiet) return;
    std::printf("[%7.1f s] %s", elapsed(), run.c_str());
    for (std::size_t k = 0; k < values.size() && k < o.parameters.size(); ++k)
      std::printf(" %s=%.4g", o.parameters[k].name.c_str(), values[k]);
    if (r.ok) std::printf(" -> %.2f +- %.2f deg (%zu particles, %.0f s)\n", r.angle_deg, r.angle_std_deg, r.particles, r.wall_time);
    else std::printf(" -> failed: %s\n", r.error.c_str());
    std::fflush(stdout);
  };
  try {
    const calibration::AorCalibrationResult r = calibration::run_aor_calibration(o, cb);
    for (const auto& w : r.warnings) std::cerr << "regolith_aor: warning: " << w << "\n";
    std::printf("%s\n", r.summary().c_str());
    for (std::size_t i = 0; i < r.space.size(); ++i)
      std::printf("calibrated_%s %.6g\n", r.space[i].name.c_str(), r.inverse.point[Eigen::Index(i)]);
    std::printf("r_squared %.4f\nconfirmed_angle_deg %.3f\ntarget_angle_deg %.3f\ntarget_std_deg %.3f\n"
                "within_target_std %d\ncampaign_wall_time_s %.1f\n",
                r.r_squared, r.confirmed_angle_deg, r.target.value, r.target.std, r.within_target_std ? 1 : 0, elapsed());
    return r.within_target_std ? 0 : 3;
  } catch (const campaign::Stopped& e) {
    std::cerr << "regolith_aor: calibration stopped: " << e.what() << "\n";
    return campaign::kStoppedExitStatus;
  } catch (const std::exception& e) {
    std::cerr << "regolith_aor: calibration failed: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string s = argv[i];
      auto need = [&](const char* what) -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(s + ": needs " + what);
        return argv[++i];
      };
      if (s == "--help" || s == "-h") {
        usage(std::cout);
        return 0;
      } else if (s == "--set") {
        const std::string kv = need("name=value");
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + kv + ": expected name=value");
        a.sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
      } else if (s == "--grid") {
        const std::string kv = need("name=v1,v2,...");
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--grid " + kv + ": expected name=v1,v2,...");
        const std::string name = kv.substr(0, eq);
        if (!is_param(name))
          throw std::invalid_argument("--grid " + name + ": not a named parameter (see --help)");
        a.grids.emplace_back(name, parse_list("--grid " + name, kv.substr(eq + 1)));
      } else if (s == "--processes") {
        const std::string v = need("a process count");
        char* end = nullptr;
        const long t = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end || t < 1 || t > 1024) throw std::invalid_argument("--processes " + v + ": expected 1..1024");
        a.processes = int(t);
      } else if (s == "--calibrate") {
        const std::string kv = need("name=lo:hi");
        const auto eq = kv.find('='), colon = kv.find(':', eq == std::string::npos ? 0 : eq);
        if (eq == std::string::npos || eq == 0 || colon == std::string::npos)
          throw std::invalid_argument("--calibrate " + kv + ": expected name=lo:hi");
        const std::string name = kv.substr(0, eq);
        if (!is_param(name)) throw std::invalid_argument("--calibrate " + name + ": not a named parameter (see --help)");
        const double lo = parse_number("--calibrate " + name + " lo", kv.substr(eq + 1, colon - eq - 1));
        const double hi = parse_number("--calibrate " + name + " hi", kv.substr(colon + 1));
        a.calibrate.push_back({name, lo, hi});
      } else if (s == "--keep-method") {
        a.keep_method = true;
      } else if (s == "--design") {
        a.design = need("factorial, morris or lhs");
      } else if (s == "--model") {
        a.model = need("auto, linear, quadratic or stepwise");
      } else if (s == "--recordings") {
        a.recordings = need("a recording set folder");
      } else if (s == "--levels") {
        a.levels = int(parse_count("--levels", need("a level count"), 2, 100));
      } else if (s == "--runs") {
        a.runs = int(parse_count("--runs", need("a run count"), 1, 10000));
      } else if (s == "--confirm-runs") {
        a.confirm_runs = int(parse_count("--confirm-runs", need("a run count"), 0, 100));
      } else if (s == "--target-angle") {
        a.target_angle = parse_number("--target-angle", need("an angle in degrees"));
      } else if (s == "--target-std") {
        a.target_std = parse_number("--target-std", need("an angle in degrees"));
      } else if (s == "--table-file") {
        a.table_file = need("a file");
      } else if (s == "--out") {
        a.out = need("a folder");
      } else if (s == "--threads") {
        const std::string v = need("a thread count");
        char* end = nullptr;
        const long t = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end || t < 1 || t > 1024) throw std::invalid_argument("--threads " + v + ": expected 1..1024");
        a.threads = int(t);
      } else if (s == "--progress-lines") {
        a.progress_lines = true;
      } else if (s == "--result-file") {
        a.result_file = need("a file");
      } else if (s == "--quiet") {
        a.quiet = true;
      } else if (s == "--print-config") {
        a.print_config = true;
      } else if (campaign::parse_campaign_flag(argc, argv, i, a.campaign)) {
      } else if (!s.empty() && s[0] == '-') {
        throw std::invalid_argument("unknown option " + s);
      } else if (a.config.empty()) {
        a.config = s;
      } else {
        throw std::invalid_argument("more than one config file (" + a.config + ", " + s + ")");
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "regolith_aor: " << e.what() << "\n";
    usage(std::cerr);
    return 1;
  }

  AorConfig cfg;
  auto fail_config = [&](const std::string& msg) {
    std::cerr << "regolith_aor: error: " << msg << "\n";
    if (!a.result_file.empty()) {
      AorResult r;
      r.error = msg;
      try {
        write_aor_result_yaml(r, a.result_file);
      } catch (const std::exception& e) {
        std::cerr << "regolith_aor: " << e.what() << "\n";
      }
    }
    return 1;
  };
  try {
    std::string file = a.config;
#ifdef REGOLITH_SOURCE_DIR
    if (file.empty()) {
      const std::string def = std::string(REGOLITH_SOURCE_DIR) + "/config/protocols/aor.yaml";
      if (std::filesystem::exists(def)) file = def;
    }
#endif
    YAML::Node root;
    if (!file.empty()) {
      try {
        root = YAML::LoadFile(file);
      } catch (const YAML::BadFile&) {
        throw std::invalid_argument(file + ": cannot open the file");
      } catch (const YAML::Exception& e) {
        throw std::invalid_argument(file + ": not valid YAML: " + e.what());
      }
    }
    if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    for (const auto& kv : a.sets)
      if (!is_param(kv.first)) set_dotted_path(root, kv.first, kv.second);
    cfg = AorConfig::from_yaml(root, file.empty() ? "(defaults)" : file);
    for (const auto& kv : a.sets) {
      if (!is_param(kv.first)) continue;
      char* end = nullptr;
      const double v = std::strtod(kv.second.c_str(), &end);
      if (kv.second.empty() || *end) throw std::invalid_argument("--set " + kv.first + "=" + kv.second + ": not a number");
      cfg.set_parameter(kv.first, v);
    }
    if (!a.out.empty()) cfg.output_dir = a.out;
    if (a.threads > 0) cfg.threads = a.threads;
    cfg.validate();
  } catch (const std::exception& e) {
    return fail_config(e.what());
  }
  if (a.print_config) {
    std::cout << cfg.to_yaml();
    return 0;
  }
  if (!a.grids.empty()) return run_grid(a, cfg);
  if (!a.calibrate.empty()) return run_calibration(a, cfg);

  if (!a.quiet)
    std::cout << "regolith_aor: method " << cfg.method << ", " << cfg.particles << " particles (d50 "
              << cfg.d50 * 1e3 << " mm), friction " << cfg.particle_particle.friction << ", rolling friction "
              << cfg.particle_particle.rolling_friction << ", " << cfg.threads << " thread(s)" << std::endl;
  using Clock = std::chrono::steady_clock;
  auto last_print = Clock::now() - std::chrono::hours(1);
  std::string last_phase;
  AorProgressFn fn = [&](const AorProgress& p) {
    if (a.progress_lines) {
      std::cout << format_aor_progress_line(p) << "\n" << std::flush;
      return;
    }
    if (a.quiet) return;
    const auto now = Clock::now();
    if (p.phase != last_phase || now - last_print > std::chrono::seconds(2)) {
      std::cout << human(p) << std::endl;
      last_print = now;
      last_phase = p.phase;
    }
  };
  const AorResult r = run_angle_of_repose(cfg, fn);
  if (!a.result_file.empty()) {
    try {
      write_aor_result_yaml(r, a.result_file);
    } catch (const std::exception& e) {
      std::cerr << "regolith_aor: " << e.what() << "\n";
      return 2;
    }
  }
  for (const auto& w : r.warnings) std::cerr << "regolith_aor: warning: " << w << "\n";
  if (!r.ok) {
    std::cerr << "regolith_aor: error: " << r.error << "\n";
    return 2;
  }
  std::printf("angle_of_repose_deg %.3f\nangle_of_repose_std_deg %.3f\nparticles_in_pile %zu\n"
              "simulated_time_s %.4f\nwall_time_s %.2f\nsteps %llu\n",
              r.angle_deg, r.angle_std_deg, r.particles, r.simulated_time, r.wall_time,
              (unsigned long long)r.steps);
  if (!cfg.output_dir.empty()) std::printf("output %s\n", cfg.output_dir.c_str());
  return 0;
}
