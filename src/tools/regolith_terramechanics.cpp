// regolith_terramechanics: the terramechanics tests of a soil bin from the command line (ROS-free).
//
//   regolith_terramechanics plate --bed BED --out DIR [--config FILE] [--set key.path=value ...]
//                                 [--gravity earth|moon|mars|G] [--save-bed FILE] [--no-plot] [--quiet]
//   regolith_terramechanics shear --bed BED --out DIR [same options]
//   regolith_terramechanics recordings --recordings SET --out DIR [--no-plot]
//
// plate: plate sinkage (protocols/plate_sinkage.hpp, config default config/protocols/plate_sinkage.yaml);
// shear: direct shear (protocols/shear_test.hpp, config/protocols/shear.yaml). BED is a bed
// description (config/beds/*.yaml: the bed is prepared first) or a saved bed (a file Bed::save
// wrote: loaded). --gravity overrides a description's gravity (m/s^2 magnitude or a preset).
// --set changes one key of the protocol configuration by its YAML path (push.speed=0.005).
// recordings: fits Bekker (plate_sinkage recordings) and Mohr-Coulomb / Janosi (direct_shear
// recordings) to a recording set read through io/recordings.
// Output: CSV curves, a YAML result, command.txt (the command and its UTC date), bed.yaml (the
// bed's statistics), and PNG plots from scripts/plot_terramechanics.py (python3 + matplotlib).
// Exit status: 0 done, 2 the test failed, 1 bad command line, configuration or bed.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/recordings.hpp"
#include "io/yaml_section.hpp"
#include "protocols/bekker_fit.hpp"
#include "protocols/janosi_fit.hpp"
#include "protocols/plate_sinkage.hpp"
#include "protocols/shear_test.hpp"
#include "terrain/bed.hpp"
#include "terrain/bed_description.hpp"
#include "world/world.hpp"

using namespace regolith;
namespace fs = std::filesystem;

namespace {

void usage(std::ostream& o) {
  o << "usage: regolith_terramechanics plate|shear --bed BED --out DIR [--config FILE] [--set key=value ...]\n"
       "                               [--gravity earth|moon|mars|G] [--save-bed FILE] [--no-plot] [--quiet]\n"
       "       regolith_terramechanics recordings --recordings SET --out DIR [--no-plot]\n";
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void write_command(const std::string& dir, int argc, char** argv) {
  std::ofstream f(fs::path(dir) / "command.txt");
  for (int i = 0; i < argc; ++i) f << (i ? " " : "") << argv[i];
  f << "\n# run " << utc_now() << "\n";
}

void plot(const std::string& kind, const std::string& dir, bool enabled) {
  if (!enabled) return;
  const std::string script = std::string(REGOLITH_SOURCE_DIR) + "/scripts/plot_terramechanics.py";
  const std::string cmd = "/usr/bin/python3 '" + script + "' " + kind + " '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) std::cerr << "warning: the plots failed: " << cmd << "\n";
}

double gravity_value(const std::string& s) {
  if (s == "earth") return 9.81;
  if (s == "moon") return 1.62;
  if (s == "mars") return 3.71;
  char* end = nullptr;
  const double g = std::strtod(s.c_str(), &end);
  if (s.empty() || *end || !(g > 0)) throw std::invalid_argument("--gravity: '" + s + "' is not earth, moon, mars or a positive number");
  return g;
}

std::unique_ptr<Bed> open_bed(const std::string& path, const std::string& gravity, bool quiet) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": cannot read: " + e.what());
  }
  if (n.IsMap() && n["checkpoint"]) {
    if (!gravity.empty()) throw std::invalid_argument("--gravity: a saved bed keeps the gravity it was prepared under");
    if (!quiet) std::cout << "loading saved bed " << path << "\n";
    return Bed::load(path);
  }
  BedDescription d = Bed::read_description(path);
  if (!gravity.empty()) {
    d.gravity = Vec3(0, 0, -gravity_value(gravity));
    d.gravity_text = gravity;
  }
  if (!quiet) std::cout << "preparing bed " << path << "\n";
  return Bed::prepare(d, [quiet](const BedProgress& p) {
    if (!quiet) std::cout << "BED phase=" << p.phase << " fraction=" << p.fraction << " " << p.message << std::endl;
  });
}

void write_bed_stats(const Bed& bed, const std::string& path, const std::string& source) {
  const BedStats s = bed.stats();
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "bed" << YAML::Value << source;
  e << YAML::Key << "length_m" << YAML::Value << number_text(bed.length());
  e << YAML::Key << "width_m" << YAML::Value << number_text(bed.width());
  e << YAML::Key << "depth_m" << YAML::Value << number_text(bed.depth());
  e << YAML::Key << "gravity_m_s2" << YAML::Value << number_text(bed.world().settings().gravity.norm());
  e << YAML::Key << "d50_m" << YAML::Value << number_text(bed.d50());
  e << YAML::Key << "particles" << YAML::Value << s.particles;
  e << YAML::Key << "porosity" << YAML::Value << number_text(s.porosity);
  e << YAML::Key << "bulk_density_kg_m3" << YAML::Value << number_text(s.bulk_density);
  e << YAML::Key << "surface_mean_m" << YAML::Value << number_text(s.surface_mean);
  e << YAML::Key << "surface_std_m" << YAML::Value << number_text(s.surface_std);
  e << YAML::Key << "preparation_seconds" << YAML::Value << number_text(s.preparation_seconds);
  e << YAML::Key << "material" << YAML::Value << bed.material_reference();
  e << YAML::EndMap;
  std::ofstream(path) << e.c_str() << "\n";
}

// ----------------------------------------------------------------------------- recordings
int fit_recordings(const std::string& set_path, const std::string& out, bool plots, int argc, char** argv) {
  const RecordingSet set = load_recording_set(set_path);
  for (const auto& w : set.warnings) std::cerr << "warning: " << w << "\n";
  fs::create_directories(out);
  write_command(out, argc, argv);
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "set" << YAML::Value << set.manifest_path;
  e << YAML::Key << "material" << YAML::Value << set.material;
  // --- plate sinkage: a power law per curve; Bekker over the curves of one bed state that
  // have two plate sizes (bed state: relative_density when given, else the soil text)
  std::map<std::string, std::vector<PressureSinkageCurve>> by_state;
  std::ofstream pc(fs::path(out) / "recordings_plate_fits.csv");
  pc << "id,b_m,start_depth_m,k,n,r_squared,points\n";
  e << YAML::Key << "plate_sinkage" << YAML::Value << YAML::BeginSeq;
  for (const Recording* r : set.of_test(RecordingTest::PlateSinkage)) {
    PressureSinkageCurve c = pressure_sinkage_curve_of(*r);
    // A curve whose load falls after a first maximum is fitted up to that maximum.
    if (r->has_measured("sinkage_at_peak_m")) {
      PressureSinkageCurve cut = c;
      cut.sinkage.clear();
      cut.pressure.clear();
      for (std::size_t i = 0; i < c.sinkage.size(); ++i)
        if (c.sinkage[i] <= r->measured_value("sinkage_at_peak_m")) {
          cut.sinkage.push_back(c.sinkage[i]);
          cut.pressure.push_back(c.pressure[i]);
        }
      c = cut;
    }
    const double start = r->has_condition("start_depth_m") ? r->condition("start_depth_m") : 0;
    const BekkerSinglePlate p = fit_power_law(c);
    pc << r->id << ',' << number_text(c.b) << ',' << number_text(start) << ',' << number_text(p.k) << ','
       << number_text(p.n) << ',' << number_text(p.r_squared) << ',' << p.points << '\n';
    e << YAML::BeginMap << YAML::Key << "id" << YAML::Value << r->id;
    e << YAML::Key << "b_m" << YAML::Value << number_text(c.b);
    e << YAML::Key << "start_depth_m" << YAML::Value << number_text(start);
    e << YAML::Key << "power_law_k" << YAML::Value << number_text(p.k);
    e << YAML::Key << "power_law_n" << YAML::Value << number_text(p.n);
    e << YAML::Key << "r_squared" << YAML::Value << number_text(p.r_squared);
    e << YAML::Key << "fitted_to_sinkage_m" << YAML::Value << number_text(c.sinkage.back()) << YAML::EndMap;
    std::string state;
    if (r->has_condition("relative_density")) state = "relative_density " + number_text(r->condition("relative_density"));
    else if (r->text_conditions.count("soil")) state = r->text_conditions.at("soil");
    by_state[state].push_back(c);
  }
  e << YAML::EndSeq;
  e << YAML::Key << "bekker" << YAML::Value << YAML::BeginSeq;
  for (const auto& [state, curves] : by_state) {
    try {
      const BekkerFit f = fit_bekker(curves);
      e << YAML::BeginMap << YAML::Key << "bed_state" << YAML::Value << state;
      e << YAML::Key << "curves" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const auto& c : curves) e << c.label;
      e << YAML::EndSeq;
      e << YAML::Key << "k_c" << YAML::Value << number_text(f.k_c) << YAML::Key << "k_c_std_error" << YAML::Value
        << number_text(f.k_c_std_error);
      e << YAML::Key << "k_phi" << YAML::Value << number_text(f.k_phi) << YAML::Key << "k_phi_std_error"
        << YAML::Value << number_text(f.k_phi_std_error);
      e << YAML::Key << "n" << YAML::Value << number_text(f.n) << YAML::Key << "n_std_error" << YAML::Value
        << number_text(f.n_std_error);
      e << YAML::Key << "r_squared" << YAML::Value << number_text(f.r_squared);
      e << YAML::Key << "rms_pa" << YAML::Value << number_text(f.rms_pa);
      e << YAML::Key << "warnings" << YAML::Value << YAML::Flow << f.warnings << YAML::EndMap;
      std::cout << "Bekker (" << state << "): k_c " << f.k_c << " k_phi " << f.k_phi << " n " << f.n << " R2 "
                << f.r_squared << "\n";
    } catch (const std::invalid_argument& ex) {
      std::cout << "no Bekker fit for " << state << ": " << ex.what() << "\n";
    }
  }
  e << YAML::EndSeq;
  // --- direct shear
  std::vector<double> sig, peak, sig_c, peak_c, resid_c;
  std::vector<ShearCurve> curves;
  for (const Recording* r : set.of_test(RecordingTest::DirectShear)) {
    sig.push_back(r->condition("normal_stress_pa"));
    peak.push_back(r->measured_value("peak_shear_stress_pa"));
    if (!r->series) continue;
    curves.push_back(shear_curve_of(*r));
    sig_c.push_back(sig.back());
    peak_c.push_back(peak.back());
    resid_c.push_back(r->has_measured("residual_shear_stress_pa") ? r->measured_value("residual_shear_stress_pa")
                                                                   : curves.back().shear_stress.back());
  }
  auto env = [&](const char* key, const std::vector<double>& s, const std::vector<double>& t, bool c0) {
    if (s.size() < (c0 ? 1u : 2u)) return;
    const ShearEnvelopeFit f = fit_shear_envelope(s, t, c0);
    e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "c_pa" << YAML::Value << number_text(f.envelope.c_pa) << YAML::Key << "c_std_error_pa"
      << YAML::Value << number_text(f.c_std_error_pa);
    e << YAML::Key << "phi_deg" << YAML::Value << number_text(f.envelope.phi_deg) << YAML::Key
      << "phi_std_error_deg" << YAML::Value << number_text(f.phi_std_error_deg);
    e << YAML::Key << "rms_residual_pa" << YAML::Value << number_text(f.envelope.rms_residual_pa)
      << YAML::Key << "tests" << YAML::Value << s.size() << YAML::EndMap;
    std::cout << key << ": c " << f.envelope.c_pa << " Pa, phi " << f.envelope.phi_deg << " deg, rms "
              << f.envelope.rms_residual_pa << " Pa\n";
  };
  env("mohr_coulomb_all_peaks", sig, peak, false);
  env("mohr_coulomb_all_peaks_cohesionless", sig, peak, true);
  env("mohr_coulomb_curve_peaks", sig_c, peak_c, false);
  env("mohr_coulomb_curve_ends", sig_c, resid_c, false);
  if (!curves.empty()) {
    std::ofstream sc(fs::path(out) / "recordings_shear_fits.csv");
    sc << "id,normal_stress_pa,K_m,tau_max_pa,r_squared\n";
    JanosiFitOptions jo;
    jo.up_to_peak = true;
    for (const auto& c : curves) {
      const JanosiFit j = fit_janosi(c, jo);
      sc << c.label << ',' << number_text(c.normal_stress) << ',' << number_text(j.k) << ','
         << number_text(j.tau_max[0]) << ',' << number_text(j.r_squared) << '\n';
    }
    const JanosiFit s = fit_janosi_shared(curves, jo);
    e << YAML::Key << "janosi_shared" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "K_m" << YAML::Value << number_text(s.k) << YAML::Key << "K_std_error_m" << YAML::Value
      << number_text(s.k_std_error) << YAML::Key << "r_squared" << YAML::Value << number_text(s.r_squared)
      << YAML::Key << "up_to_peak" << YAML::Value << true << YAML::EndMap;
    std::cout << "Janosi shared K " << s.k << " m (R2 " << s.r_squared << ")\n";
  }
  e << YAML::EndMap;
  std::ofstream(fs::path(out) / "recordings_fit.yaml") << e.c_str() << "\n";
  plot("recordings", out, plots);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 1;
  }
  const std::string mode = argv[1];
  std::string bed_path, out, config_path, gravity, save_bed, recordings;
  std::vector<std::string> sets;
  bool plots = true, quiet = false;
  try {
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + ": needs a value");
        return argv[++i];
      };
      if (a == "--bed") bed_path = next();
      else if (a == "--out") out = next();
      else if (a == "--config") config_path = next();
      else if (a == "--set") sets.push_back(next());
      else if (a == "--gravity") gravity = next();
      else if (a == "--save-bed") save_bed = next();
      else if (a == "--recordings") recordings = next();
      else if (a == "--no-plot") plots = false;
      else if (a == "--quiet") quiet = true;
      else if (a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else throw std::invalid_argument("unknown option '" + a + "'");
    }
    if (out.empty()) throw std::invalid_argument("--out DIR is required");
    if (mode == "recordings") {
      if (recordings.empty()) throw std::invalid_argument("recordings: --recordings SET is required");
      return fit_recordings(recordings, out, plots, argc, argv);
    }
    if (mode != "plate" && mode != "shear") throw std::invalid_argument("unknown test '" + mode + "' (plate | shear | recordings)");
    if (bed_path.empty()) throw std::invalid_argument("--bed BED is required");
    if (config_path.empty())
      config_path = std::string(REGOLITH_SOURCE_DIR) + "/config/protocols/" + (mode == "plate" ? "plate_sinkage.yaml" : "shear.yaml");
    YAML::Node cfg = YAML::LoadFile(config_path);
    for (const auto& s : sets) {
      const auto eq = s.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--set '" + s + "': expected key.path=value");
      set_dotted_path(cfg, s.substr(0, eq), s.substr(eq + 1));
      // the value as YAML (a list such as [0.01, 0.014] stays a list)
      YAML::Node node = cfg;
      std::stringstream path(s.substr(0, eq));
      std::string part;
      std::vector<std::string> parts;
      while (std::getline(path, part, '.')) parts.push_back(part);
      for (std::size_t k = 0; k + 1 < parts.size(); ++k) node.reset(node[parts[k]]);
      node[parts.back()] = YAML::Load(s.substr(eq + 1));
    }
    // the configuration is checked before the (slow) bed preparation
    if (mode == "plate") PlateSinkageConfig::from_yaml(cfg, config_path);
    else ShearTestConfig::from_yaml(cfg, config_path);
    fs::create_directories(out);
    write_command(out, argc, argv);
    std::unique_ptr<Bed> bed = open_bed(bed_path, gravity, quiet);
    write_bed_stats(*bed, (fs::path(out) / "bed.yaml").string(), bed_path);
    if (!save_bed.empty()) bed->save(save_bed);
    SoilBin bin = soil_bin_of(*bed);
    if (!quiet) std::cout << bin.description << "\n";
    if (mode == "plate") {
      const PlateSinkageConfig c = PlateSinkageConfig::from_yaml(cfg, config_path);
      const PlateSinkageResult r = run_plate_sinkage(bin, c, [quiet](const PlateSinkageProgress& p) {
        if (!quiet)
          std::cout << "PROGRESS plate=" << p.plate << "/" << p.plates << " z=" << p.sinkage << " p=" << p.pressure
                    << " fraction=" << p.fraction << std::endl;
      });
      if (!r.ok) {
        std::cerr << "plate sinkage failed: " << r.error << "\n";
        return 2;
      }
      write_plate_sinkage_files(r, c, out);
      for (const auto& w : r.warnings) std::cout << "warning: " << w << "\n";
      if (r.fitted)
        std::cout << "Bekker: k_c " << r.bekker.k_c << " +- " << r.bekker.k_c_std_error << ", k_phi " << r.bekker.k_phi
                  << " +- " << r.bekker.k_phi_std_error << ", n " << r.bekker.n << " +- " << r.bekker.n_std_error
                  << ", R2 " << r.bekker.r_squared << "\n";
      plot("plate", out, plots);
    } else {
      const ShearTestConfig c = ShearTestConfig::from_yaml(cfg, config_path);
      const ShearTestResult r = run_shear_test(bin, c, [quiet](const ShearTestProgress& p) {
        if (!quiet)
          std::cout << "PROGRESS run=" << p.run << "/" << p.runs << " phase=" << p.phase << " j=" << p.displacement
                    << " tau=" << p.shear_stress << " sigma=" << p.normal_stress << " fraction=" << p.fraction
                    << std::endl;
      });
      if (!r.ok) {
        std::cerr << "shear test failed: " << r.error << "\n";
        return 2;
      }
      write_shear_test_files(r, c, out);
      for (const auto& w : r.warnings) std::cout << "warning: " << w << "\n";
      if (r.envelope_ok)
        std::cout << "Mohr-Coulomb (peaks): c " << r.peak.envelope.c_pa << " Pa, phi " << r.peak.envelope.phi_deg
                  << " deg; c = 0: phi " << r.peak_cohesionless.envelope.phi_deg << " deg\n";
      if (r.janosi_ok) std::cout << "Janosi K " << r.janosi_shared.k << " m\n";
      plot("shear", out, plots);
    }
  } catch (const std::exception& e) {
    std::cerr << "regolith_terramechanics: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
