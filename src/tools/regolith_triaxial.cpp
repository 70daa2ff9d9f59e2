// regolith_triaxial: triaxial compression tests from the command line (ROS-free).
//
//   regolith_triaxial [CONFIG.yaml] [--set name=value ...] [--confining P1,P2,...]
//                     [--sweep name=v1,v2,...] [--recordings SET] [--out DIR] [--threads T]
//                     [--processes N] [--single] [--result-file FILE] [--progress-lines] [--quiet]
//                     [--print-config] [--no-plot]
//   regolith_triaxial [CONFIG.yaml] [--set ...] --calibrate --recordings SET --param name=lo:hi ...
//                     [--design factorial|lhs] [--levels L] [--runs N] [--design-seed S]
//                     [--sample-scale s] [--tolerance t] [--model auto|linear|quadratic]
//                     [--no-confirm] [--material FILE] [--out DIR] [--processes N] [--threads T]
//
// CONFIG defaults to <source>/config/protocols/triaxial.yaml (built-in defaults when absent).
// --set name=value: a named parameter (friction, rolling_friction, porosity, bond_normal_strength,
//   ... see TriaxialConfig::parameter_names) or any config key by its YAML path
//   (confinement.lateral=pressure_membrane, shear.max_axial_strain=0.05).
// --confining: confining stresses in Pa, one test each (default: the recording set's, with
//   --recordings, else the config's). --sweep: one more parameter, every value at every stress.
// --recordings SET: a recording-set folder or manifest (data/recordings/FORMAT.md); its triaxial
//   recordings give the confining stresses and the measured values of comparison.csv.
// --out DIR: per test a folder (config.yaml, curve.csv, particles.csv, result.yaml), and
//   summary.csv, mohr.csv, comparison.csv and the plots (scripts/plot_triaxial.py) at the top.
// Several tests run as separate processes (--processes, default 1), each with --threads threads.
// --calibrate: calibration::calibrate_triaxial over the --param boxes against the triaxial
//   recordings of --recordings (their confining stress, gravity, porosity and sample size x
//   --sample-scale applied; default scale 1): design -> runs (--processes at once) -> response
//   models of ln(peak q) -> inverse over all recordings -> confirmation at the answer. Writes
//   --material (and DIR/material.yaml, runs.csv, calibrated_triaxial.yaml, the confirmation runs
//   with summary.csv / mohr.csv / comparison.csv and plots) and prints the comparison. Exit 0 when
//   it ran (the printout says whether the peaks are within --tolerance, default 0.1), 2 when not.
// --backend local|slurm, --campaign-dir DIR, --resume, --max-attempts N, --slurm-*: where and how
//   the runs of a batch or calibration go (campaign/campaign_cli.hpp, doc/campaigns.md); SIGINT or
//   SIGTERM stops such a campaign (exit 4), --resume with the same --campaign-dir goes on with it.
// Exit status: 0 all tests ok, 2 a test failed, 1 bad command line or config, 4 campaign stopped.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "calibration/triaxial_calibration.hpp"
#include "campaign/campaign_cli.hpp"
#include "io/recordings.hpp"
#include "io/yaml_section.hpp"
#include "protocols/mohr_coulomb.hpp"
#include "protocols/process_batch.hpp"
#include "protocols/triaxial.hpp"

using namespace regolith;
namespace fs = std::filesystem;

namespace {

void usage(std::ostream& o) {
  o << "usage: regolith_triaxial [CONFIG.yaml] [--set name=value ...] [--confining P1,P2,...]\n"
       "                         [--sweep name=v1,v2,...] [--recordings SET] [--out DIR] [--threads T]\n"
       "                         [--processes N] [--single] [--result-file FILE] [--progress-lines]\n"
       "                         [--quiet] [--print-config] [--no-plot]\n"
       "       regolith_triaxial [CONFIG.yaml] [--set ...] --calibrate --recordings SET --param name=lo:hi ...\n"
       "                         [--design factorial|lhs] [--levels L] [--runs N] [--design-seed S]\n"
       "                         [--sample-scale s] [--tolerance t] [--model auto|linear|quadratic]\n"
       "                         [--no-confirm] [--material FILE] [--out DIR] [--processes N]\n"
       "batches and calibrations run as a campaign (doc/campaigns.md):\n"
    << campaign::campaign_flags_usage() << "named parameters:";
  for (const auto& n : TriaxialConfig::parameter_names()) o << ' ' << n;
  o << "\n";
}

std::vector<double> parse_list(const std::string& s, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (tok.empty() || !end || *end) throw std::invalid_argument(what + ": '" + tok + "' is not a number");
    v.push_back(x);
  }
  if (v.empty()) throw std::invalid_argument(what + ": empty list");
  return v;
}

bool is_param(const std::string& n) {
  for (const auto& p : TriaxialConfig::parameter_names())
    if (p == n) return true;
  return false;
}

std::string label_of(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

calibration::ParameterRange parse_range(const std::string& s) {
  const auto eq = s.find('='), colon = s.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || eq == 0 || colon == std::string::npos)
    throw std::invalid_argument("--param " + s + ": expected name=lo:hi");
  calibration::ParameterRange r;
  r.name = s.substr(0, eq);
  const std::string lo = s.substr(eq + 1, colon - eq - 1), hi = s.substr(colon + 1);
  char* end = nullptr;
  r.lo = std::strtod(lo.c_str(), &end);
  if (lo.empty() || *end) throw std::invalid_argument("--param " + s + ": '" + lo + "' is not a number");
  r.hi = std::strtod(hi.c_str(), &end);
  if (hi.empty() || *end) throw std::invalid_argument("--param " + s + ": '" + hi + "' is not a number");
  return r;
}

// The calibration's confirmation runs as a regolith_triaxial --out folder (summary.csv, mohr.csv,
// comparison.csv beside confirm_<id>/), so that plot_triaxial.py draws them with the measured peaks.
void write_calibration_tables(const std::string& out, const calibration::TriaxialCalibrationResult& r) {
  std::ofstream s(out + "/summary.csv");
  s << "run,label,confining_stress_pa,peak_deviatoric_stress_pa,axial_strain_at_peak,"
       "residual_deviatoric_stress_pa,porosity,inertial_number,axial_strain_rate_1_s,servo_error_mean,"
       "servo_error_max,particles,bonds_created,bonds_broken,wall_time_s,ok,dir\n";
  for (std::size_t j = 0; j < r.confirmation.size(); ++j) {
    const TriaxialResult& x = r.confirmation[j];
    s << j << ",calibrated," << r.confining_stresses[j] << "," << x.peak_deviatoric_stress << ","
      << x.axial_strain_at_peak << "," << x.residual_deviatoric_stress << "," << x.porosity_consolidated << ","
      << x.inertial_number << "," << x.axial_strain_rate << "," << x.servo_error_mean << "," << x.servo_error_max
      << "," << x.particles << "," << x.bonds_created << "," << x.bonds_broken << "," << x.wall_time << ","
      << (x.ok ? 1 : 0) << ",confirm_" << r.recording_ids[j] << "\n";
  }
  std::ofstream m(out + "/mohr.csv");
  m << "group,c_pa,phi_deg,r_squared,points\n";
  if (r.has_mohr_coulomb) {
    m << "simulated," << r.simulated_c_pa << "," << r.simulated_phi_deg << ",nan," << r.simulated_peaks.size() << "\n";
    m << "measured," << r.measured_c_pa << "," << r.measured_phi_deg << ",nan," << r.measured_peaks.size() << "\n";
  }
  std::ofstream c(out + "/comparison.csv");
  c << "id,confining_stress_pa,label,measured_peak_pa,simulated_peak_pa,peak_error,measured_strain_at_peak,"
       "simulated_strain_at_peak,measured_residual_pa,simulated_residual_pa\n";
  for (std::size_t j = 0; j < r.recording_ids.size(); ++j) {
    c << r.recording_ids[j] << "," << r.confining_stresses[j] << ",calibrated," << r.measured_peaks[j] << ","
      << r.simulated_peaks[j] << "," << r.peak_errors[j] << "," << r.measured_strains_at_peak[j] << ","
      << r.simulated_strains_at_peak[j] << "," << r.measured_residuals[j] << "," << r.simulated_residuals[j] << "\n";
  }
}

struct Run {
  TriaxialConfig config;
  std::string label;       // sweep value ("" without a sweep)
  double sweep_value = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string config_path, out, result_file, confining, sweep, recordings;
  std::vector<std::pair<std::string, std::string>> sets;
  int threads = 0, processes = 1;
  bool calibrate = false;
  calibration::TriaxialCalibrationOptions cal;
  cal.max_processes = 1;
  campaign::CampaignOptions camp;  // --backend, --campaign-dir, --resume, --slurm-*
  bool single = false, progress_lines = false, quiet = false, print_config = false, plot = true;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + ": needs a value");
        return argv[++i];
      };
      if (a == "--set") {
        const std::string kv = value();
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + kv + ": expected name=value");
        sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
      } else if (a == "--out") out = value();
      else if (a == "--result-file") result_file = value();
      else if (a == "--confining") confining = value();
      else if (a == "--sweep") sweep = value();
      else if (a == "--recordings") recordings = value();
      else if (a == "--threads") threads = std::stoi(value());
      else if (a == "--processes") processes = std::stoi(value());
      else if (a == "--single") single = true;
      else if (a == "--progress-lines") progress_lines = true;
      else if (a == "--quiet") quiet = true;
      else if (a == "--print-config") print_config = true;
      else if (a == "--no-plot") plot = false;
      else if (a == "--calibrate") calibrate = true;
      else if (a == "--param") cal.parameters.push_back(parse_range(value()));
      else if (a == "--design") cal.design = value();
      else if (a == "--levels") cal.levels = int(parse_list(value(), a).at(0));
      else if (a == "--runs") cal.runs = int(parse_list(value(), a).at(0));
      else if (a == "--design-seed") cal.design_seed = std::uint64_t(parse_list(value(), a).at(0));
      else if (a == "--sample-scale") cal.sample_scale = parse_list(value(), a).at(0);
      else if (a == "--tolerance") cal.peak_tolerance = parse_list(value(), a).at(0);
      else if (a == "--model") cal.model = value();
      else if (a == "--no-confirm") cal.confirm = false;
      else if (a == "--material") cal.material_yaml = value();
      else if (campaign::parse_campaign_flag(argc, argv, i, camp)) {
      }
      else if (a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
      else if (config_path.empty()) config_path = a;
      else throw std::invalid_argument("more than one config file: " + a);
    }
  } catch (const std::exception& e) {
    std::cerr << "regolith_triaxial: " << e.what() << "\n";
    usage(std::cerr);
    return 1;
  }

  TriaxialConfig base;
  std::vector<Run> runs;
  RecordingSet rec;
  bool have_rec = false;
  try {
    if (config_path.empty()) {
      const std::string def = std::string(REGOLITH_SOURCE_DIR) + "/config/protocols/triaxial.yaml";
      if (fs::exists(def)) config_path = def;
    }
    YAML::Node root = config_path.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::LoadFile(config_path);
    std::vector<std::pair<std::string, double>> named;
    for (const auto& [k, v] : sets) {
      if (is_param(k)) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (v.empty() || !end || *end) throw std::invalid_argument("--set " + k + ": '" + v + "' is not a number");
        named.emplace_back(k, x);
      } else {
        set_dotted_path(root, k, v);
      }
    }
    base = TriaxialConfig::from_yaml(root, config_path);
    for (const auto& [k, x] : named) base.set_parameter(k, x);
    if (threads > 0) base.threads = threads;
    if (print_config) {
      std::cout << base.to_yaml();
      return 0;
    }
    if (calibrate) {
      if (recordings.empty()) throw std::invalid_argument("--calibrate needs --recordings SET");
      cal.base = base;
      cal.recording_set = recordings;
      cal.max_processes = processes;
      cal.output_dir = out;
      cal.campaign = camp;
      cal.validate();
    }
    std::vector<double> stresses;
    if (!recordings.empty()) {
      rec = load_recording_set(recordings);
      have_rec = true;
      for (const Recording* r : rec.of_test(RecordingTest::Triaxial)) stresses.push_back(r->condition("confining_stress_pa"));
    }
    if (!confining.empty()) stresses = parse_list(confining, "--confining");
    if (stresses.empty() || single) stresses = {base.confining_stress};
    std::string sweep_name;
    std::vector<double> sweep_values = {0};
    if (!sweep.empty() && !single) {
      const auto eq = sweep.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--sweep: expected name=v1,v2,...");
      sweep_name = sweep.substr(0, eq);
      sweep_values = parse_list(sweep.substr(eq + 1), "--sweep " + sweep_name);
    }
    int k = 0;
    for (double sv : sweep_values)
      for (double s : stresses) {
        Run r;
        r.config = base;
        if (!sweep_name.empty()) {
          r.config.set_parameter(sweep_name, sv);
          r.label = sweep_name + "=" + label_of(sv);
          r.sweep_value = sv;
        }
        r.config.set_parameter("confining_stress", s);
        if (!out.empty() && !single) {
          std::string dir = out + "/run_" + std::to_string(k) + "_s3_" + label_of(s);
          if (!sweep_name.empty()) dir += "_" + sweep_name + "_" + label_of(sv);
          r.config.output_dir = dir;
        } else if (!out.empty()) {
          r.config.output_dir = out;
        }
        runs.push_back(r);
        ++k;
      }
  } catch (const std::exception& e) {
    std::cerr << "regolith_triaxial: " << e.what() << "\n";
    return 1;
  }

  if (calibrate) {
    try {
      double last = -1;
      const auto t0 = std::chrono::steady_clock::now();
      auto prog = [&](const calibration::TriaxialCalibrationProgress& p) {
        if (quiet) return;
        const bool phase_change = p.phase != "run" && p.phase != "confirm";
        if (!phase_change && p.fraction_done - last < 0.01) return;
        last = p.fraction_done;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "[%3.0f%%] %6.0f s %-8s %s\n", 100 * p.fraction_done, el, p.phase.c_str(), p.message.c_str());
      };
      cal.campaign.stop = campaign::stop_on_signals();
      const calibration::TriaxialCalibrationResult r = calibration::calibrate_triaxial(cal, prog);
      std::cout << r.summary() << "\n";
      for (const auto& w : r.warnings) std::cerr << "  warning: " << w << "\n";
      if (!out.empty() && !r.confirmation.empty()) {
        write_calibration_tables(out, r);
        if (plot) {
          ProcessJob j;
          j.argv = {"/usr/bin/python3", std::string(REGOLITH_SOURCE_DIR) + "/scripts/plot_triaxial.py", out};
          const ProcessOutcome o = run_process(j, 300);
          if (!o.success())
            std::cerr << "regolith_triaxial: plot_triaxial.py " << o.describe() << ": " << o.stderr_tail << "\n";
        }
      }
      if (!r.material_yaml_path.empty()) std::cout << "material: " << r.material_yaml_path << "\n";
      return r.ok ? 0 : 2;
    } catch (const campaign::Stopped& e) {
      std::cerr << "regolith_triaxial --calibrate: " << e.what() << "\n";
      return campaign::kStoppedExitStatus;
    } catch (const std::exception& e) {
      std::cerr << "regolith_triaxial --calibrate: " << e.what() << "\n";
      return 1;
    }
  }

  std::vector<TriaxialResult> results;
  if (runs.size() == 1) {
    double last_print = -1;
    auto prog = [&](const TriaxialProgress& p) {
      if (progress_lines) {
        std::cout << format_triaxial_progress_line(p) << "\n" << std::flush;
        return;
      }
      if (quiet || p.simulated_time - last_print < 0.05) return;
      last_print = p.simulated_time;
      std::fprintf(stderr, "[%3.0f%%] %-11s t = %7.4f s  eps_a = %6.4f  q = %9.1f Pa  eps_v = %7.4f  n = %.4f\n",
                   100 * p.fraction_done, p.phase.c_str(), p.simulated_time, p.axial_strain, p.deviatoric_stress,
                   p.volumetric_strain, p.porosity);
    };
    results.push_back(run_triaxial(runs[0].config, prog));
  } else {
    std::vector<TriaxialConfig> cfgs;
    for (const auto& r : runs) cfgs.push_back(r.config);
    std::vector<double> last(runs.size(), -1);
    auto prog = [&](std::size_t i, const TriaxialProgress& p) {
      if (quiet || p.simulated_time - last[i] < 0.1) return;
      last[i] = p.simulated_time;
      std::fprintf(stderr, "run %zu [%3.0f%%] %-11s eps_a = %6.4f  q = %9.1f Pa\n", i, 100 * p.fraction_done,
                   p.phase.c_str(), p.axial_strain, p.deviatoric_stress);
    };
    camp.max_processes = processes;
    camp.stop = campaign::stop_on_signals();
    try {
      results = run_triaxial_batch(cfgs, camp, prog);
    } catch (const campaign::Stopped& e) {
      std::cerr << "regolith_triaxial: " << e.what() << "\n";
      return campaign::kStoppedExitStatus;
    }
  }
  if (!result_file.empty()) {
    try {
      write_triaxial_result_yaml(results[0], result_file);
    } catch (const std::exception& e) {
      std::cerr << "regolith_triaxial: " << e.what() << "\n";
    }
  }
  if (single) return results[0].ok ? 0 : 2;

  bool all_ok = true;
  std::ostringstream summary;
  summary << "run,label,confining_stress_pa,peak_deviatoric_stress_pa,axial_strain_at_peak,"
             "residual_deviatoric_stress_pa,porosity,inertial_number,axial_strain_rate_1_s,servo_error_mean,"
             "servo_error_max,particles,bonds_created,bonds_broken,wall_time_s,ok,dir\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const TriaxialResult& r = results[i];
    all_ok = all_ok && r.ok;
    summary << i << "," << runs[i].label << "," << runs[i].config.confining_stress << "," << r.peak_deviatoric_stress
            << "," << r.axial_strain_at_peak << "," << r.residual_deviatoric_stress << "," << r.porosity_consolidated
            << "," << r.inertial_number << "," << r.axial_strain_rate << "," << r.servo_error_mean << ","
            << r.servo_error_max << "," << r.particles << "," << r.bonds_created << "," << r.bonds_broken << ","
            << r.wall_time << "," << (r.ok ? 1 : 0) << "," << fs::path(runs[i].config.output_dir).filename().string()
            << "\n";
    if (!quiet || !r.ok) {
      std::fprintf(stderr, "run %zu %s s3 = %.0f Pa: %s  peak q = %.1f Pa at eps_a = %.4f, residual q = %.1f Pa, "
                   "n = %.4f, I = %.2e, servo |err| max %.2f %%%s\n",
                   i, runs[i].label.c_str(), runs[i].config.confining_stress, r.ok ? "ok" : "FAILED",
                   r.peak_deviatoric_stress, r.axial_strain_at_peak, r.residual_deviatoric_stress,
                   r.porosity_consolidated, r.inertial_number, 100 * r.servo_error_max,
                   r.ok ? "" : (" (" + r.error + ")").c_str());
      for (const auto& w : r.warnings) std::fprintf(stderr, "  warning: %s\n", w.c_str());
    }
  }
  // Mohr-Coulomb per sweep value (the confining stresses of one group)
  std::ostringstream mohr;
  mohr << "group,c_pa,phi_deg,r_squared,points\n";
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> groups;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (results[i].ok) {
      groups[runs[i].label].first.push_back(runs[i].config.confining_stress);
      groups[runs[i].label].second.push_back(results[i].peak_deviatoric_stress);
    }
  for (const auto& [g, v] : groups) {
    try {
      const MohrCoulombFit f = fit_mohr_coulomb(v.first, v.second);
      mohr << (g.empty() ? "simulated" : g) << "," << f.c_pa << "," << f.phi_deg << "," << f.r_squared << ","
           << v.first.size() << "\n";
      std::fprintf(stderr, "Mohr-Coulomb %s: c = %.2f kPa, phi = %.2f deg (R^2 %.3f)\n",
                   g.empty() ? "simulated" : g.c_str(), f.c_pa / 1e3, f.phi_deg, f.r_squared);
    } catch (const std::exception&) {
    }
  }
  std::ostringstream comp;
  if (have_rec) {
    comp << "id,confining_stress_pa,label,measured_peak_pa,simulated_peak_pa,peak_error,measured_strain_at_peak,"
            "simulated_strain_at_peak,measured_residual_pa,simulated_residual_pa\n";
    std::vector<double> ms, mq;
    for (const Recording* rc : rec.of_test(RecordingTest::Triaxial)) {
      const double s3 = rc->condition("confining_stress_pa");
      if (rc->has_measured("peak_deviatoric_stress_pa")) {
        ms.push_back(s3);
        mq.push_back(rc->measured_value("peak_deviatoric_stress_pa"));
      }
      for (std::size_t i = 0; i < runs.size(); ++i) {
        if (std::fabs(runs[i].config.confining_stress - s3) > 1e-6 * s3 || !results[i].ok) continue;
        const TriaxialResult& r = results[i];
        auto m = [&](const char* k) { return rc->has_measured(k) ? rc->measured_value(k) : NAN; };
        const double mp = m("peak_deviatoric_stress_pa");
        comp << rc->id << "," << s3 << "," << runs[i].label << "," << mp << "," << r.peak_deviatoric_stress << ","
             << (r.peak_deviatoric_stress - mp) / mp << "," << m("axial_strain_at_peak") << "," << r.axial_strain_at_peak
             << "," << m("residual_deviatoric_stress_pa") << "," << r.residual_deviatoric_stress << "\n";
        std::fprintf(stderr, "%s (%s): peak q measured %.1f kPa, simulated %.1f kPa (%+.1f %%)\n", rc->id.c_str(),
                     runs[i].label.c_str(), mp / 1e3, r.peak_deviatoric_stress / 1e3,
                     100 * (r.peak_deviatoric_stress - mp) / mp);
      }
    }
    if (ms.size() >= 2) {
      try {
        const MohrCoulombFit f = fit_mohr_coulomb(ms, mq);
        mohr << "measured," << f.c_pa << "," << f.phi_deg << "," << f.r_squared << "," << ms.size() << "\n";
        std::fprintf(stderr, "Mohr-Coulomb measured: c = %.2f kPa, phi = %.2f deg\n", f.c_pa / 1e3, f.phi_deg);
      } catch (const std::exception&) {
      }
    }
  }
  if (!out.empty()) {
    try {
      fs::create_directories(out);
      std::ofstream(out + "/summary.csv") << summary.str();
      std::ofstream(out + "/mohr.csv") << mohr.str();
      if (have_rec) std::ofstream(out + "/comparison.csv") << comp.str();
      if (runs.size() == 1 && results[0].ok) {
        // single test: its files are in out itself
      }
    } catch (const std::exception& e) {
      std::cerr << "regolith_triaxial: " << e.what() << "\n";
    }
    if (plot) {
      const std::string script = std::string(REGOLITH_SOURCE_DIR) + "/scripts/plot_triaxial.py";
      ProcessJob j;
      j.argv = {"/usr/bin/python3", script, out};
      const ProcessOutcome o = run_process(j, 300);
      if (!o.success())
        std::cerr << "regolith_triaxial: plot_triaxial.py " << o.describe() << ": " << o.stderr_tail << "\n";
    }
  }
  return all_ok ? 0 : 2;
}
