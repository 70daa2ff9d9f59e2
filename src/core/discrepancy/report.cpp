// The report folder of a mismatch analysis (see report.hpp).
#include "discrepancy/report.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/portable_path.hpp"
#include "io/yaml_section.hpp"

namespace regolith::discrepancy {
namespace fs = std::filesystem;
namespace {

std::string t(double v, int d = 4) { return std::isfinite(v) ? number_text(v, d) : std::string("nan"); }
std::string f(double v, int d) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(d);
  s << v;
  return s.str();
}
std::string csv_cell(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A path of an input as this folder's files name it: relative to the folder (io/portable_path.hpp).
std::string from_folder(const std::string& path, const fs::path& dir) { return path_relative_to(path, dir.string()); }

void write(const fs::path& p, const std::string& text) { write_file_atomically(p.string(), text, "mismatch report"); }

// The winner's physics, whichever protocol found it.
struct WinnerPhysics {
  Material material;
  ContactModelSpec contact;
  Interaction particle_particle, particle_wall;
  std::string bond_yaml;          // "" = none (the AoR protocol has no bonds)
  std::string size_distribution;  // AoR: a size distribution the winner switched on ("" = none)
  std::string shape;              // AoR: a clump template the winner switched on ("" = spheres)
};
WinnerPhysics winner_physics(const AnalysisResult& r) {
  WinnerPhysics w;
  if (r.protocol == "angle_of_repose") {
    const AorConfig& c = r.winner_aor_config;
    w.material = c.material;
    w.contact = c.contact;
    w.particle_particle = c.particle_particle;
    w.particle_wall = c.particle_wall;
    w.size_distribution = c.size_distribution_yaml;
    if (c.shape != "sphere") w.shape = c.shape;
  } else {
    const TriaxialConfig& c = r.winner_config;
    w.material = c.material;
    w.contact = c.contact;
    w.particle_particle = c.particle_particle;
    w.particle_wall = c.platen;
    w.bond_yaml = c.bond.to_yaml();
  }
  return w;
}
const std::vector<ObservableInfo>& observables_of(const AnalysisResult& r) {
  return r.observables.empty() ? triaxial_observables() : r.observables;
}

std::string material_yaml(const AnalysisResult& r, const AnalysisOptions& o, const fs::path& dir) {
  const WinnerPhysics c = winner_physics(r);
  YAML::Emitter e;
  e << YAML::Comment("Material with the mechanism the mismatch analysis found switched on and refitted "
                     "(regolith_explain). Load it with regolith::calibration::read_material_yaml.");
  e << YAML::BeginMap;
  e << YAML::Key << "material" << YAML::Value;
  emit_material(e, c.material);
  YAML::Node base;
  if (!o.baseline_material.empty()) base = YAML::LoadFile(o.baseline_material);
  YAML::Node particles = base && base["particles"] ? YAML::Clone(base["particles"]) : YAML::Node();
  if (!c.size_distribution.empty()) particles["size_distribution"] = YAML::Load(c.size_distribution);
  if (!c.shape.empty()) particles["shape"] = c.shape;
  // (only a map: an empty node would emit no value and shift every key after it)
  if (particles.IsMap()) e << YAML::Key << "particles" << YAML::Value << particles;
  e << YAML::Key << "contact" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "normal" << YAML::Value
    << c.contact.normal << YAML::Key << "damping" << YAML::Value << c.contact.damping << YAML::Key << "tangential"
    << YAML::Value << c.contact.tangential << YAML::Key << "rolling" << YAML::Value << c.contact.rolling << YAML::Key
    << "adhesion" << YAML::Value << c.contact.adhesion << YAML::Key << "bond" << YAML::Value << c.contact.bond << YAML::EndMap;
  e << YAML::Key << "particle_particle" << YAML::Value;
  emit_interaction(e, c.particle_particle);
  e << YAML::Key << "particle_wall" << YAML::Value;
  emit_interaction(e, c.particle_wall);
  if (!c.bond_yaml.empty()) e << YAML::Key << "bond" << YAML::Value << YAML::Load(c.bond_yaml);
  e << YAML::Key << "mismatch" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "baseline" << YAML::Value
    << (o.baseline_material.empty() ? std::string("(base configuration)") : from_folder(o.baseline_material, dir));
  e << YAML::Key << "recording_set" << YAML::Value << from_folder(r.manifest, dir);
  e << YAML::Key << "mechanism" << YAML::Value << r.winner;
  e << YAML::Key << "strength" << YAML::Value << r.strength;
  if (r.winner_members.size() > 1) {
    e << YAML::Key << "strengths" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < r.winner_members.size() && i < r.winner_strengths.size(); ++i)
      e << YAML::Key << r.winner_members[i] << YAML::Value << r.winner_strengths[i];
    e << YAML::EndMap;
  }
  e << YAML::Key << "refitted" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < r.free_names.size() && i < r.winner_free_values.size(); ++i)
    e << YAML::Key << r.free_names[i] << YAML::Value << r.winner_free_values[i];
  e << YAML::EndMap << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace

void write_report(const AnalysisResult& r, const AnalysisOptions& o, const std::string& folder) {
  const fs::path dir(folder);
  fs::create_directories(dir);
  // ---- residuals.csv
  {
    std::ostringstream s;
    s << "recording,observable,part," << r.condition_name << ",measured,simulated_before,sigma_before,z_before,"
         "simulated_after,sigma_after,z_after,heldout_z_before,heldout_z_after\n";
    const CandidateOutcome* w = r.candidates.empty() || r.candidates.front().status != "winner" ? nullptr : &r.candidates.front();
    for (std::size_t i = 0; i < r.before.size(); ++i) {
      const ResidualRow& b = r.before[i];
      const ResidualRow* a = i < r.after.size() ? &r.after[i] : nullptr;
      s << b.recording << "," << b.observable << "," << csv_cell(b.part) << "," << t(b.condition) << "," << t(b.measured, 6) << ","
        << t(b.simulated, 6) << "," << t(b.sigma) << "," << t(b.z) << "," << (a ? t(a->simulated, 6) : "") << ","
        << (a ? t(a->sigma) : "") << "," << (a ? t(a->z) : "") << ","
        << (i < r.baseline_heldout_z.size() ? t(r.baseline_heldout_z[i]) : "") << ","
        << (w && i < w->heldout_z.size() ? t(w->heldout_z[i]) : "") << "\n";
    }
    write(dir / "residuals.csv", s.str());
  }
  // ---- candidates.csv and signatures.csv
  {
    std::ostringstream s;
    s << "rank,candidate,status,screening_value,screening_gain,screening_cosine,screening_amplitude,strength,strength_lo,"
         "strength_hi,chi2,aic,heldout_chi2,heldout_rms,runs,why\n";
    int rank = 1;
    for (const CandidateOutcome& c : r.candidates)
      s << rank++ << "," << c.name << "," << c.status << "," << t(c.screening_value) << "," << t(c.screening_gain) << ","
        << t(c.screening_cosine) << "," << t(c.screening_amplitude) << "," << (c.fitted ? t(c.strength) : "") << ","
        << (c.fitted ? t(c.strength_lo) : "") << "," << (c.fitted ? t(c.strength_hi) : "") << "," << (c.fitted ? t(c.chi2) : "")
        << "," << (c.fitted ? t(c.aic) : "") << "," << (c.fitted ? t(c.heldout_chi2) : "") << ","
        << (c.fitted ? t(c.heldout_rms) : "") << "," << c.runs << "," << csv_cell(c.why) << "\n";
    write(dir / "candidates.csv", s.str());
    std::ostringstream g;
    g << "recording,observable,baseline_z";
    for (const CandidateOutcome& c : r.candidates)
      if (!c.signature.empty()) g << "," << c.name;
    g << "\n";
    for (std::size_t i = 0; i < r.item_recording.size(); ++i) {
      g << r.item_recording[i] << "," << r.item_observable[i] << "," << (i < r.before.size() ? t(r.before[i].z) : "");
      for (const CandidateOutcome& c : r.candidates)
        if (!c.signature.empty()) g << "," << (i < c.signature.size() ? t(c.signature[i]) : "");
      g << "\n";
    }
    write(dir / "signatures.csv", g.str());
  }
  // ---- curves.csv
  {
    std::ostringstream s;
    if (r.protocol == "angle_of_repose") s << "recording," << r.condition_name << ",which,radius_m,height_m\n";
    else s << "recording," << r.condition_name << ",which,axial_strain,deviatoric_stress_pa,volumetric_strain\n";
    auto put = [&](std::size_t j, const char* which, const AnalysisResult::Curve& c) {
      for (std::size_t i = 0; i < c.strain.size(); ++i)
        s << r.recording_ids[j] << "," << t(r.confining_stresses[j]) << "," << which << "," << t(c.strain[i], 6) << ","
          << t(c.q[i], 6) << (r.protocol == "angle_of_repose" ? std::string() : "," + (i < c.ev.size() ? t(c.ev[i], 6) : std::string()))
          << "\n";
    };
    for (std::size_t j = 0; j < r.recording_ids.size(); ++j) {
      if (j < r.measured_curves.size()) put(j, "measured", r.measured_curves[j]);
      if (j < r.before_curves.size()) put(j, "before", r.before_curves[j]);
      if (j < r.after_curves.size()) put(j, "after", r.after_curves[j]);
    }
    write(dir / "curves.csv", s.str());
  }
  if (!r.winner.empty()) write(dir / "material.yaml", material_yaml(r, o, dir));
  // ---- result.yaml
  {
    YAML::Emitter e;
    e << YAML::BeginMap;
    e << YAML::Key << "recording_set" << YAML::Value << from_folder(r.manifest, dir);
    e << YAML::Key << "protocol" << YAML::Value << r.protocol;
    e << YAML::Key << "baseline_material" << YAML::Value << from_folder(r.material, dir);
    e << YAML::Key << "verdict" << YAML::Value << r.verdict;
    e << YAML::Key << "winner" << YAML::Value << r.winner;
    e << YAML::Key << "strength" << YAML::Value << r.strength;
    if (r.winner_members.size() > 1) {
      e << YAML::Key << "strengths" << YAML::Value << YAML::BeginMap;
      for (std::size_t i = 0; i < r.winner_members.size() && i < r.winner_strengths.size(); ++i)
        e << YAML::Key << r.winner_members[i] << YAML::Value << r.winner_strengths[i];
      e << YAML::EndMap;
    }
    e << YAML::Key << "sentence" << YAML::Value << r.sentence;
    e << YAML::Key << "conclusion" << YAML::Value << r.conclusion;
    e << YAML::Key << "baseline" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < r.free_names.size(); ++i)
      e << YAML::Key << r.free_names[i] << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "value" << YAML::Value
        << r.free_values[i] << YAML::Key << "lower" << YAML::Value << r.free_lo[i] << YAML::Key << "upper" << YAML::Value
        << r.free_hi[i] << YAML::EndMap;
    e << YAML::Key << "chi2" << YAML::Value << r.baseline_chi2 << YAML::Key << "dof" << YAML::Value << r.dof;
    e << YAML::Key << "p_value" << YAML::Value << r.baseline_p << YAML::Key << "aic" << YAML::Value << r.baseline_aic;
    e << YAML::Key << "heldout_rms_z" << YAML::Value << r.baseline_heldout_rms << YAML::EndMap;
    e << YAML::Key << "after" << YAML::Value << YAML::BeginMap << YAML::Key << "chi2" << YAML::Value << r.after_chi2
      << YAML::Key << "heldout_rms_z" << YAML::Value << r.after_heldout_rms << YAML::EndMap;
    e << YAML::Key << "simulation_scatter" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < observables_of(r).size() && i < r.sim_scatter.size(); ++i)
      if (std::isfinite(r.sim_scatter[i])) e << YAML::Key << observables_of(r)[i].name << YAML::Value << r.sim_scatter[i];
    e << YAML::EndMap;
    e << YAML::Key << "candidates" << YAML::Value << YAML::BeginSeq;
    for (const CandidateOutcome& c : r.candidates) {
      e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << c.name << YAML::Key << "status" << YAML::Value << c.status;
      if (c.status != "unavailable" && c.members.empty())
        e << YAML::Key << "screening_gain" << YAML::Value << c.screening_gain << YAML::Key << "screening_cosine" << YAML::Value
          << c.screening_cosine;
      if (c.fitted && !c.members.empty()) {
        e << YAML::Key << "strengths" << YAML::Value << YAML::BeginMap;
        for (std::size_t i = 0; i < c.members.size() && i < c.strengths.size(); ++i)
          e << YAML::Key << c.members[i] << YAML::Value << c.strengths[i];
        e << YAML::EndMap;
      }
      if (c.fitted)
        e << YAML::Key << "strength" << YAML::Value << c.strength << YAML::Key << "aic" << YAML::Value << c.aic << YAML::Key
          << "heldout_rms_z" << YAML::Value << c.heldout_rms;
      e << YAML::Key << "why" << YAML::Value << c.why << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::Key << "approximations" << YAML::Value << YAML::BeginSeq;
    for (const std::string& a : r.approximations) e << a;
    e << YAML::EndSeq;
    e << YAML::Key << "timings" << YAML::Value << YAML::BeginSeq;
    for (const PhaseTime& p : r.timings)
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "phase" << YAML::Value << p.phase << YAML::Key << "seconds" << YAML::Value
        << p.seconds << YAML::Key << "runs" << YAML::Value << p.runs << YAML::EndMap;
    e << YAML::EndSeq;
    e << YAML::Key << "runs" << YAML::Value << r.runs << YAML::Key << "failed_runs" << YAML::Value << r.failed_runs;
    e << YAML::Key << "seconds" << YAML::Value << r.seconds;
    e << YAML::EndMap;
    write(dir / "result.yaml", std::string(e.c_str()) + "\n");
  }
  // ---- report.md
  {
    std::ostringstream m;
    m << "# Mismatch analysis\n\n"
      << "Recording set: `" << from_folder(r.manifest, dir) << "`  \nBaseline: `"
      << (r.material.empty() ? "(base configuration)" : from_folder(r.material, dir))
      << "`, free parameters calibrated on all recordings: ";
    for (std::size_t i = 0; i < r.free_names.size(); ++i)
      m << (i ? ", " : "") << r.free_names[i] << " = " << t(r.free_values[i], 3) << " [" << t(r.free_lo[i], 3) << ", "
        << t(r.free_hi[i], 3) << "]";
    m << "\n\n## Answer\n\n" << r.conclusion << "\n\n## Where the simulation and the recordings differ\n\n" << r.sentence << "\n\n";
    m << "Trend of each observable's residual with the condition variable it follows most closely:\n\n"
      << "| observable | variable | correlation | slope of z |\n|---|---|---|---|\n";
    for (const Trend& tr : r.trends)
      m << "| " << tr.observable << " | " << (tr.log_variable ? "ln " : "") << tr.variable << " | " << f(tr.correlation, 2) << " | "
        << f(tr.slope, 2) << " |\n";
    m << "\n## Candidates (ranked)\n\n"
      << "| rank | candidate | status | screening gain | cosine | strength | AIC | held-out rms z | why not |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
    m << "| - | (baseline) | - | - | - | - | " << f(r.baseline_aic, 1) << " | " << f(r.baseline_heldout_rms, 2) << " | |\n";
    int rank = 1;
    for (const CandidateOutcome& c : r.candidates) {
      const bool screened_alone = c.status != "unavailable" && c.members.empty();
      std::string strength = "-";
      if (c.fitted && c.members.empty()) strength = t(c.strength, 3);
      else if (c.fitted)
        for (std::size_t i = 0; i < c.strengths.size(); ++i) strength = (i ? strength + ", " : "") + t(c.strengths[i], 3);
      m << "| " << rank++ << " | " << c.name << " | " << c.status << " | " << (screened_alone ? f(c.screening_gain, 1) : "-")
        << " | " << (screened_alone ? f(c.screening_cosine, 2) : "-") << " | " << strength << " | "
        << (c.fitted ? f(c.aic, 1) : "-") << " | " << (c.fitted ? f(c.heldout_rms, 2) : "-") << " | " << c.why << " |\n";
    }
    m << "\n## Before / after (re-simulated at every recording, " << "all packing seeds)\n\n"
      << "| recording | observable | measured | baseline | z | with the winner | z |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.before.size(); ++i) {
      const ResidualRow& b = r.before[i];
      const ResidualRow* a = i < r.after.size() ? &r.after[i] : nullptr;
      m << "| " << b.recording << " | " << b.observable << " | " << t(b.measured, 4) << " | " << t(b.simulated, 4) << " | "
        << f(b.z, 1) << " | " << (a ? t(a->simulated, 4) : "-") << " | " << (a ? f(a->z, 1) : "-") << " |\n";
    }
    m << "\nBaseline chi-square " << f(r.baseline_chi2, 1) << " (surrogate), p = " << t(r.baseline_p, 2)
      << " (re-simulated); held-out rms z " << f(r.baseline_heldout_rms, 2);
    if (!r.winner.empty()) m << " -> " << f(r.after_heldout_rms, 2) << " with " << r.winner << "; the improved material is `material.yaml`";
    if (r.protocol == "angle_of_repose")
      m << ".\n\n## Noise model\n\nMeasured std: the recording's `angle_of_repose_deg_std`, else the standard error of the "
           "slope of its profile series, else assumed. Simulation scatter (pooled std over recordings of re-runs at other "
           "packing seeds, degrees):\n\n";
    else
      m << ".\n\n## Noise model\n\nMeasured std: the recording's `*_std`, else estimated from its series (rms second "
           "difference / sqrt 6), else assumed. Simulation scatter (pooled std over recordings of re-runs at other packing seeds; "
           "log units for stresses):\n\n";
    for (std::size_t i = 0; i < observables_of(r).size() && i < r.sim_scatter.size(); ++i)
      if (std::isfinite(r.sim_scatter[i])) m << "- " << observables_of(r)[i].name << ": " << t(r.sim_scatter[i], 3) << "\n";
    m << "\nThe fits use quadratic response surfaces over the free parameters and each candidate's strength (a low-order "
         "surrogate of the simulation, so that a few tens of runs serve the whole analysis).\n\n## Approximations\n\n";
    if (r.approximations.empty()) m << "None: every recording's conditions were applied as recorded.\n";
    for (const std::string& a : r.approximations) m << "- " << a << "\n";
    if (!r.notes.empty()) {
      m << "\n## Notes\n\n";
      for (const std::string& n : r.notes) m << "- " << n << "\n";
    }
    m << "\n## Time\n\n| phase | runs | seconds |\n|---|---|---|\n";
    for (const PhaseTime& p : r.timings) m << "| " << p.phase << " | " << p.runs << " | " << f(p.seconds, 1) << " |\n";
    m << "| total | " << r.runs << " (" << r.failed_runs << " failed) | " << f(r.seconds, 1) << " |\n\n"
      << "Plots: `python3 scripts/plot_mismatch.py " << folder << "` (curves.png, residuals.png, signatures.png).\n";
    write(dir / "report.md", m.str());
  }
}

}  // namespace regolith::discrepancy
