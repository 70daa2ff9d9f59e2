// regolith_explain: the mismatch analysis from the command line (ROS-free; doc/mismatch.md).
//
//   regolith_explain SET --baseline MATERIAL --out DIR [--candidates a,b,...] [--config TRIAXIAL.yaml]
//                    [--set name=value ...] [--free name=lo:hi ...] [--sample-scale s] [--particle-scale s]
//                    [--design-seeds n] [--noise-seeds n] [--fits n] [--no-pairs] [--seed s] [--alpha a] [--processes n]
//                    [--no-plot] [campaign flags]
//   regolith_explain --generate DIR --mechanism none|NAME|NAME+NAME [--strength p[,p2]] [--confining P1,P2,...]
//                    [--noise r] [--noise-seed s] [--key FILE] [--config ...] [--set ...] [--processes n]
//   regolith_explain --generate DIR --test angle_of_repose --mechanism none|NAME|NAME+NAME [--strength p[,p2]]
//                    [--gravities g1,g2,g3] [--grain-sizes d1,d2] [--angle-noise deg] [--noise-seed s]
//                    [--key FILE] [--config AOR.yaml] [--set ...] [--processes n]
//
// SET: a recording-set folder or manifest (data/recordings/FORMAT.md): a set of triaxial
//   recordings or a set of angle_of_repose recordings (a set that mixes them, or holds another
//   test, is refused naming the recording's line); every recording is simulated at its own
//   conditions. MATERIAL: a material file (read_material_yaml: material, contact,
//   particle_particle, particle_wall); its physics replaces the protocol configuration's.
// --config / --set: the protocol's settings (triaxial: sample, preparation, shear, run control,
//   config/protocols/triaxial.yaml's keys or TriaxialConfig parameter names; angle of repose:
//   config/protocols/aor.yaml's keys or AorConfig parameter names); defaults: built-in.
// --free: the baseline's parameters to calibrate (default friction=0.1:1.0).
// --candidates: library names (default: all): adhesion, rolling_resistance, cementation, clumps,
//   size_distribution, boundary_friction, stiffness_law, stiffness, damping.
// The analysis's simulations run as campaigns (campaign/campaign_cli.hpp, doc/campaigns.md): each
//   batch of triaxial tests is a set of regolith_triaxial runs on local processes (the default,
//   --processes at once) or a Slurm job array (--backend slurm ...); --campaign-dir DIR keeps the
//   batches' folders, and --resume with the same DIR keeps the runs already accepted. SIGINT or
//   SIGTERM stops the campaign (exit 4). --in-process runs the tests in threads of this process.
// Progress on stderr; the report (report.md, result.yaml, CSV tables, material.yaml, plots through
// scripts/plot_mismatch.py) in DIR.
// --generate: a concealed recording set (mechanism at strength p, noise added; a pair a+b at
//   --strength p,p2), its label in --key (default DIR.key.yaml), never in the set.
// Exit status: 0 done, 1 bad command line or input (the message names the file, line and key),
//   4 campaign stopped (resume it with --resume and the same --campaign-dir).
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "calibration/triaxial_calibration.hpp"
#include "campaign/campaign_cli.hpp"
#include "discrepancy/analysis.hpp"
#include "discrepancy/conceal.hpp"
#include "discrepancy/report.hpp"
#include "io/recordings.hpp"
#include "io/yaml_section.hpp"

using namespace regolith;
using namespace regolith::discrepancy;
namespace fs = std::filesystem;

namespace {

void usage(std::ostream& o) {
  o << "usage: regolith_explain SET --baseline MATERIAL --out DIR [--candidates a,b,...] [--config TRIAXIAL.yaml]\n"
       "                        [--set name=value ...] [--free name=lo:hi ...] [--sample-scale s] [--particle-scale s]\n"
       "                        [--design-seeds n] [--noise-seeds n] [--fits n] [--no-pairs] [--seed s] [--alpha a] [--processes n]\n"
       "                        [--no-plot] [--in-process] [campaign flags]\n"
       "       regolith_explain --generate DIR --mechanism none|NAME|NAME+NAME [--strength p[,p2]] [--confining P1,P2,...] [--noise r]\n"
       "                        [--noise-seed s] [--key FILE] [--config ...] [--set ...] [--processes n]\n"
       "       regolith_explain --generate DIR --test angle_of_repose --mechanism none|NAME|NAME+NAME [--strength p[,p2]]\n"
       "                        [--gravities g1,g2,g3] [--grain-sizes d1,d2] [--angle-noise deg] [--noise-seed s]\n"
       "                        [--key FILE] [--config AOR.yaml] [--set ...] [--processes n]\n"
       "campaign flags (the analysis's simulations; doc/campaigns.md):\n"
    << campaign::campaign_flags_usage() << "candidates: " << candidate_names() << "\n";
}

double number(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || !end || *end) throw std::invalid_argument(what + ": '" + s + "' is not a number");
  return x;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ','))
    if (!tok.empty()) out.push_back(tok);
  return out;
}

bool is_param(const std::string& n, bool aor) {
  for (const auto& p : aor ? AorConfig::parameter_names() : TriaxialConfig::parameter_names())
    if (p == n) return true;
  return false;
}

std::string source_dir() {
#ifdef REGOLITH_SOURCE_DIR
  return REGOLITH_SOURCE_DIR;
#else
  return ".";
#endif
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string set, baseline, out, config, generate, key, mechanism = "none", test = "triaxial";
    std::vector<std::pair<std::string, std::string>> sets;
    AnalysisOptions o;
    ConcealOptions g;
    AorConcealOptions ga;
    bool plot = true, in_process = false;
    campaign::CampaignOptions camp;  // --backend, --campaign-dir, --resume, --slurm-*
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + ": missing value");
        return argv[++i];
      };
      if (a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if (a == "--baseline") baseline = value();
      else if (a == "--out") out = value();
      else if (a == "--config") config = value();
      else if (a == "--set") {
        const std::string kv = value();
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + kv + ": expected name=value");
        sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
      } else if (a == "--candidates") o.candidates = split(value());
      else if (a == "--free") {
        const std::string s = value();
        const auto eq = s.find('='), colon = s.find(':', eq == std::string::npos ? 0 : eq);
        if (eq == std::string::npos || colon == std::string::npos) throw std::invalid_argument("--free " + s + ": expected name=lo:hi");
        o.free.push_back({s.substr(0, eq), number(s.substr(eq + 1, colon - eq - 1), "--free " + s),
                          number(s.substr(colon + 1), "--free " + s)});
      } else if (a == "--sample-scale") o.targets.sample_scale = number(value(), a);
      else if (a == "--particle-scale") o.targets.particle_scale = number(value(), a);
      else if (a == "--design-seeds") o.design_seeds = int(number(value(), a));
      else if (a == "--noise-seeds") o.noise_seeds = int(number(value(), a));
      else if (a == "--fits") o.max_fits = int(number(value(), a));
      else if (a == "--no-pairs") o.fit_pairs = false;
      else if (a == "--seed") o.seed = std::uint64_t(number(value(), a));
      else if (a == "--alpha") o.alpha = number(value(), a);
      else if (a == "--processes") o.max_processes = g.max_processes = ga.max_processes = int(number(value(), a));
      else if (a == "--no-plot") plot = false;
      else if (a == "--in-process") in_process = true;
      else if (campaign::parse_campaign_flag(argc, argv, i, camp)) {
      }
      else if (a == "--generate") generate = value();
      else if (a == "--mechanism") mechanism = value();
      else if (a == "--strength") {  // p, or p1,p2 for a pair --mechanism a+b
        const std::vector<std::string> v = split(value());
        if (v.empty() || v.size() > 2) throw std::invalid_argument("--strength: one value, or two for a pair a+b");
        g.strength = ga.strength = number(v[0], a);
        if (v.size() == 2) g.second_strength = ga.second_strength = number(v[1], a);
      }
      else if (a == "--test") test = value();
      else if (a == "--gravities") {
        ga.gravities.clear();
        for (const std::string& s : split(value())) ga.gravities.push_back(number(s, "--gravities"));
      } else if (a == "--grain-sizes") {
        ga.grain_sizes.clear();
        for (const std::string& s : split(value())) ga.grain_sizes.push_back(number(s, "--grain-sizes"));
      } else if (a == "--angle-noise") ga.angle_noise_deg = number(value(), a);
      else if (a == "--confining") {
        g.confining_stresses.clear();
        for (const std::string& s : split(value())) g.confining_stresses.push_back(number(s, "--confining"));
      } else if (a == "--noise") g.relative_noise = number(value(), a);
      else if (a == "--noise-seed") g.noise_seed = ga.noise_seed = std::uint64_t(number(value(), a));
      else if (a == "--key") key = value();
      else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
      else if (set.empty()) set = a;
      else throw std::invalid_argument("a second recording set '" + a + "' (one is analysed at a time)");
    }
    // which protocol: the generator's --test, else the one the set asks for
    if (test != "triaxial" && test != "angle_of_repose")
      throw std::invalid_argument("--test: '" + test + "' (triaxial or angle_of_repose)");
    if (generate.empty() && !set.empty()) test = analysis_protocol_of(load_recording_set(set));
    const bool aor = test == "angle_of_repose";
    // the protocol settings
    YAML::Node root;
    if (!config.empty()) {
      if (!fs::is_regular_file(config)) throw std::invalid_argument("--config: '" + config + "' not found");
      root = YAML::LoadFile(config);
    } else {
      root = YAML::Load(aor ? AorConfig().to_yaml() : TriaxialConfig().to_yaml());
    }
    std::vector<std::pair<std::string, double>> named;
    for (const auto& [k, v] : sets) {
      if (is_param(k, aor)) named.emplace_back(k, number(v, "--set " + k));
      else set_dotted_path(root, k, v);
    }
    TriaxialConfig base;
    AorConfig aor_base;
    if (aor) {
      aor_base = AorConfig::from_yaml(root, config.empty() ? "--set" : config);
      for (const auto& [k, x] : named) aor_base.set_parameter(k, x);
    } else {
      base = TriaxialConfig::from_yaml(root, config.empty() ? "--set" : config);
      for (const auto& [k, x] : named) base.set_parameter(k, x);
    }
    auto progress = [](const std::string& s) { std::cerr << "regolith_explain: " << s << std::endl; };
    if (!generate.empty() && aor) {
      ga.base = aor_base;
      ga.mechanism = mechanism;
      ga.folder = generate;
      ga.key_file = key;
      const AorConcealResult r = generate_concealed_aor(ga);
      progress("wrote " + r.manifest + " (" + std::to_string(r.runs.size()) + " piles of " +
               std::to_string(aor_base.particles) + " grains); label in " + r.key_file);
      return 0;
    }
    if (!generate.empty()) {
      g.base = base;
      g.mechanism = mechanism;
      g.folder = generate;
      g.key_file = key;
      const ConcealResult r = generate_concealed_triaxial(g);
      progress("wrote " + r.manifest + " (" + std::to_string(r.runs.size()) + " recordings, " +
               std::to_string(r.runs.front().particles) + " spheres); label in " + r.key_file);
      return 0;
    }
    if (set.empty()) throw std::invalid_argument("no recording set given (regolith_explain SET --baseline MATERIAL --out DIR)");
    if (baseline.empty()) throw std::invalid_argument("--baseline MATERIAL is required");
    if (out.empty()) throw std::invalid_argument("--out DIR is required");
    o.recording_set = set;
    o.baseline_material = baseline;
    o.base = base;
    o.aor_base = aor_base;
    o.overrides = named;  // material parameters of --set win over the baseline material's
    o.progress = progress;
    if (!in_process) {
      camp.max_processes = o.max_processes;
      camp.stop = campaign::stop_on_signals();
      o.runner = calibration::triaxial_campaign_runner(camp);
      o.aor_runner = calibration::campaign_batch_runner(camp);
    }
    const AnalysisResult r = analyse_recordings(o);
    write_report(r, o, out);
    progress("report in " + out + "/report.md");
    if (plot && r.protocol == "triaxial") {  // scripts/plot_mismatch.py draws triaxial curves
      const std::string script = source_dir() + "/scripts/plot_mismatch.py";
      if (fs::is_regular_file(script)) {
        const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out + "' >/dev/null 2>&1";
        if (std::system(cmd.c_str()) != 0) progress("warning: the plots failed (" + cmd + ")");
      }
    }
    std::cout << r.sentence << "\n\n" << r.conclusion << "\n";
    return 0;
  } catch (const campaign::Stopped& e) {
    std::cerr << "regolith_explain: " << e.what() << "\n";
    return campaign::kStoppedExitStatus;
  } catch (const RecordingError& e) {
    std::cerr << "regolith_explain: recording set: " << e.what() << "\n";
    return 1;
  } catch (const YAML::Exception& e) {
    std::cerr << "regolith_explain: YAML: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "regolith_explain: " << e.what() << "\n";
    return 1;
  }
}
