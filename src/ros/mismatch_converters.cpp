#include "mismatch_converters.hpp"

#include <ros/time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "calibration/parameter_names.hpp"
#include "discrepancy/aor_observables.hpp"
#include "discrepancy/candidates.hpp"
#include "discrepancy/observables.hpp"
#include "io/recordings.hpp"
#include "request_text.hpp"

namespace regolith::ros_interface {
namespace {
namespace fs = std::filesystem;

std::string fmt(double x, int digits = 6) { return request_number(x, digits); }
std::string idx(const char* field, std::size_t i) { return request_field(field, i); }

bool is_condition(const std::string& name) { return name == "confining_stress" || name == "gravity"; }

// A count of the request: >= 0, 0 = the analysis' default.
int count_field(const char* field, std::int32_t v, int default_value) {
  if (v < 0)
    throw std::invalid_argument(std::string(field) + ": " + std::to_string(v) + " (must be >= 0; 0 = " +
                                std::to_string(default_value) + ")");
  return v == 0 ? default_value : int(v);
}

double scale_field(const char* field, double v) {
  if (!std::isfinite(v) || v < 0)
    throw std::invalid_argument(std::string(field) + ": " + fmt(v) + " (must be a finite value >= 0; 0 = 1)");
  return v == 0 ? 1.0 : v;
}

// The baseline material applied to the protocol as the analysis applies it (discrepancy/analysis.cpp).
void apply_material(TriaxialConfig& c, const calibration::MaterialFile& mf) {
  c.material = mf.material;
  c.contact = mf.contact;
  c.particle_particle = mf.particle_particle;
  c.platen = mf.particle_wall;
  c.membrane = mf.particle_wall;
}

regolith::MismatchResidual to_msg(const discrepancy::ResidualRow& r) {
  regolith::MismatchResidual m;
  m.recording = r.recording;
  m.observable = r.observable;
  m.part = r.part;
  m.confining_stress_pa = r.condition;
  m.measured = r.measured;
  m.simulated = r.simulated;
  m.sigma = r.sigma;
  m.z = r.z;
  return m;
}

}  // namespace

std::size_t MismatchPlan::expected_runs() const {
  const discrepancy::AnalysisOptions& o = options;
  const std::size_t k = std::max<std::size_t>(1, o.free.size());
  const std::size_t levels = k == 1 ? std::size_t(o.baseline_levels) : 2 * (1 + 2 * k + k * (k - 1) / 2);
  const std::size_t sd = std::size_t(o.design_seeds), all = sd + std::size_t(o.noise_seeds);
  const std::size_t fits = std::min<std::size_t>(std::size_t(o.max_fits), screened);
  // a pair: the free parameters' points (3 for one, else 2 k + 2) x 2 x 2 strengths
  const std::size_t pair = o.fit_pairs && screened >= 2 ? 4 * (k == 1 ? 3 : 2 * k + 2) : 0;
  return recordings * (levels * sd + all + screened * sd + 6 * fits * sd + pair * sd + all);
}

namespace {

// What differs between the two protocols the analysis simulates; the checks of
// mismatch_plan_from_request are the same for both.
void apply_baseline(TriaxialConfig& c, const calibration::MaterialFile& mf) { apply_material(c, mf); }
void apply_baseline(AorConfig& c, const calibration::MaterialFile& mf) { mf.apply_to(c); }
// The protocol's base (the request's file or the node's default, with the request's parameters
// set) into the options, which are then checked (unknown or repeated candidates name candidates[i]).
void set_base(discrepancy::AnalysisOptions& o, const TriaxialConfig& base) {
  o.base = base;
  o.validate();
}
void set_base(discrepancy::AnalysisOptions& o, const AorConfig& base) {
  o.aor_base = base;
  o.validate_aor();
}
const char* protocol_name(const TriaxialConfig&) { return "triaxial"; }
const char* protocol_name(const AorConfig&) { return "angle-of-repose"; }
// The recordings at their conditions (what the protocol cannot simulate throws) and how many of
// the candidates named can be switched on.
std::size_t resolve(const RecordingSet& set, const TriaxialConfig& model, const discrepancy::AnalysisOptions& o,
                    const std::vector<std::string>& names, std::size_t& screened) {
  const std::vector<discrepancy::TriaxialTarget> targets = discrepancy::resolve_targets(set, model, o.targets);
  for (const std::string& n : names)
    if (!targets.empty() && discrepancy::find_candidate(n)->unavailable(targets.front().config).empty()) ++screened;
  return targets.size();
}
std::size_t resolve(const RecordingSet& set, const AorConfig& model, const discrepancy::AnalysisOptions& o,
                    const std::vector<std::string>& names, std::size_t& screened) {
  const std::vector<discrepancy::AorRecordingTarget> targets =
      discrepancy::resolve_aor_recordings(set, model, o.assumed_angle_std_deg);
  if (targets.size() < 2)
    throw std::invalid_argument("one angle_of_repose recording; the mismatch analysis needs at least 2 conditions");
  for (const std::string& n : names) {
    const discrepancy::Candidate* c = discrepancy::find_candidate(n);
    if (c->apply_aor && c->aor_unavailable && c->aor_unavailable(targets.front().config).empty()) ++screened;
  }
  return targets.size();
}

// The request checked against one protocol (Config: TriaxialConfig or AorConfig), base its
// node default.
template <class Config>
void plan_protocol(const regolith::ExplainMismatch::Request& req, const RecordingSet& set, Config base, MismatchPlan& plan) {
  discrepancy::AnalysisOptions& o = plan.options;
  std::error_code ec;
  // ---- the protocol
  if (!req.config_yaml.empty()) {
    if (!fs::is_regular_file(req.config_yaml, ec))
      throw std::invalid_argument("config_yaml: '" + req.config_yaml + "' not found");
    try {
      base = Config::load(req.config_yaml);
    } catch (const std::exception& e) {
      throw std::invalid_argument("config_yaml: " + std::string(e.what()));
    }
  }
  // ---- protocol parameters (regolith_explain --set name=value): on the protocol and, as
  // overrides, over the baseline material
  if (req.parameter_values.size() != req.parameter_names.size())
    throw std::invalid_argument("parameter_values: " + std::to_string(req.parameter_values.size()) + " values for " +
                                std::to_string(req.parameter_names.size()) + " parameter_names");
  calibration::check_parameter_names(req.parameter_names, Config::parameter_names());
  for (std::size_t i = 0; i < req.parameter_names.size(); ++i) {
    const std::string& n = req.parameter_names[i];
    const double v = req.parameter_values[i];
    if (is_condition(n))
      throw std::invalid_argument(idx("parameter_names", i) + ": " + n +
                                  " is a condition of the recordings (each recording sets it)");
    if (!std::isfinite(v)) throw std::invalid_argument(idx("parameter_values", i) + " (" + n + "): not finite (" + fmt(v) + ")");
    try {
      base.set_parameter(n, v);
      base.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(idx("parameter_values", i) + " (" + n + ") = " + fmt(v) + ": " + e.what());
    }
    o.overrides.emplace_back(n, v);
  }
  // ---- baseline material
  if (req.baseline.empty())
    throw std::invalid_argument("baseline: empty; give the material file of the model under test");
  if (!fs::is_regular_file(req.baseline, ec)) throw std::invalid_argument("baseline: '" + req.baseline + "' not found");
  Config model = base;
  try {
    apply_baseline(model, calibration::read_material_yaml(req.baseline));
  } catch (const std::exception& e) {
    throw std::invalid_argument("baseline: " + std::string(e.what()));
  }
  try {
    for (const auto& [n, v] : o.overrides) model.set_parameter(n, v);
    model.validate();
  } catch (const std::exception& e) {
    throw std::invalid_argument("baseline: '" + req.baseline + "': the " + protocol_name(model) +
                                " protocol rejects it: " + e.what());
  }
  o.baseline_material = req.baseline;
  // ---- free parameters
  if (req.free_lower.size() != req.free_parameter_names.size())
    throw std::invalid_argument("free_lower: " + std::to_string(req.free_lower.size()) + " values for " +
                                std::to_string(req.free_parameter_names.size()) + " free_parameter_names");
  if (req.free_upper.size() != req.free_parameter_names.size())
    throw std::invalid_argument("free_upper: " + std::to_string(req.free_upper.size()) + " values for " +
                                std::to_string(req.free_parameter_names.size()) + " free_parameter_names");
  calibration::check_parameter_names(req.free_parameter_names, Config::parameter_names(), "free_parameter_names");
  for (std::size_t i = 0; i < req.free_parameter_names.size(); ++i) {
    const std::string& n = req.free_parameter_names[i];
    if (is_condition(n))
      throw std::invalid_argument(idx("free_parameter_names", i) + ": " + n +
                                  " is a condition of the recordings, not a parameter to calibrate");
    const double lo = req.free_lower[i], hi = req.free_upper[i];
    if (!std::isfinite(lo)) throw std::invalid_argument(idx("free_lower", i) + " (" + n + "): not finite (" + fmt(lo) + ")");
    if (!std::isfinite(hi)) throw std::invalid_argument(idx("free_upper", i) + " (" + n + "): not finite (" + fmt(hi) + ")");
    if (lo >= hi)
      throw std::invalid_argument(idx("free_lower", i) + " (" + n + ") = " + fmt(lo) + " must be below " +
                                  idx("free_upper", i) + " = " + fmt(hi));
    for (double v : {lo, hi}) {
      Config probe = model;
      try {
        probe.set_parameter(n, v);
        probe.validate();
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(idx(v == lo ? "free_lower" : "free_upper", i) + " (" + n + ") = " + fmt(v) + ": " +
                                    e.what());
      }
    }
    o.free.push_back({n, lo, hi});
  }
  // ---- counts and scales
  o.design_seeds = count_field("design_seeds", req.design_seeds, o.design_seeds);
  o.noise_seeds = count_field("noise_seeds", req.noise_seeds, o.noise_seeds);
  o.max_fits = count_field("fits", req.fits, o.max_fits);
  o.seed = std::uint64_t(count_field("seed", req.seed, int(o.seed)));
  o.targets.sample_scale = scale_field("sample_scale", req.sample_scale);
  o.targets.particle_scale = scale_field("particle_scale", req.particle_scale);
  if (!std::isfinite(req.alpha) || req.alpha < 0 || req.alpha >= 1)
    throw std::invalid_argument("alpha: " + fmt(req.alpha) + " (must lie in [0, 1); 0 = 0.01)");
  if (req.alpha > 0) o.alpha = req.alpha;
  // ---- candidates (unknown or repeated names: AnalysisOptions::validate names candidates[i])
  o.candidates = req.candidates;
  set_base(o, base);
  std::vector<std::string> names = o.candidates;
  if (names.empty())
    for (const discrepancy::Candidate& c : discrepancy::candidate_library()) names.push_back(c.name);
  // ---- the recordings at their conditions: what the protocol cannot simulate is refused now
  try {
    plan.recordings = resolve(set, model, o, names, plan.screened);
  } catch (const std::exception& e) {
    throw std::invalid_argument("recordings: " + std::string(e.what()));
  }
}

}  // namespace

MismatchPlan mismatch_plan_from_request(const regolith::ExplainMismatch::Request& req, const CalibrationNodeSettings& s) {
  MismatchPlan plan;
  discrepancy::AnalysisOptions& o = plan.options;
  std::error_code ec;
  // ---- recordings
  if (req.recordings.empty())
    throw std::invalid_argument("recordings: empty; give a recording-set folder or its manifest.yaml");
  if (!fs::exists(req.recordings, ec)) throw std::invalid_argument("recordings: '" + req.recordings + "' not found");
  if (fs::is_directory(req.recordings, ec) && !fs::is_regular_file(fs::path(req.recordings) / "manifest.yaml", ec))
    throw std::invalid_argument("recordings: '" + req.recordings + "' holds no manifest.yaml");
  RecordingSet set;
  try {
    set = load_recording_set(req.recordings);
    // triaxial or angle_of_repose: a set of one of them (a mixed set, or a test the analysis does
    // not simulate, is refused naming the recording's line)
    plan.protocol = discrepancy::analysis_protocol_of(set);
  } catch (const std::exception& e) {
    throw std::invalid_argument("recordings: " + std::string(e.what()));
  }
  o.recording_set = req.recordings;
  if (plan.protocol == "angle_of_repose") plan_protocol(req, set, s.calibration.base, plan);
  else plan_protocol(req, set, s.triaxial.base, plan);
  // ---- report folder
  if (!req.out_dir.empty() && fs::exists(req.out_dir, ec) && !fs::is_directory(req.out_dir, ec))
    throw std::invalid_argument("out_dir: '" + req.out_dir + "' is a file, not a folder");
  plan.out_dir = req.out_dir;
  o.max_processes = s.max_processes;
  return plan;
}

regolith::ExplainMismatch::Request mismatch_request_from_settings(const MismatchNodeSettings& m) {
  regolith::ExplainMismatch::Request r;
  r.recordings = m.recordings;
  r.baseline = m.baseline;
  r.candidates = m.candidates;
  r.config_yaml = m.config_yaml;
  for (const auto& [n, v] : m.parameters) {
    r.parameter_names.push_back(n);
    r.parameter_values.push_back(v);
  }
  r.sample_scale = m.sample_scale;
  r.particle_scale = m.particle_scale;
  r.design_seeds = std::int32_t(m.design_seeds);
  r.noise_seeds = std::int32_t(m.noise_seeds);
  r.fits = std::int32_t(m.fits);
  r.seed = std::int32_t(m.seed);
  r.alpha = m.alpha;
  r.out_dir = m.out_dir;
  return r;
}

regolith::MismatchResult to_msg(const discrepancy::AnalysisResult& r, const std::string& run_id,
                                const std::string& report_dir, const std::string& frame_id) {
  regolith::MismatchResult m;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = frame_id;
  m.run_id = run_id;
  m.ok = r.ok;
  m.message = r.message;
  m.verdict = r.verdict;
  m.sentence = r.sentence;
  m.conclusion = r.conclusion;
  m.winner = r.winner;
  if (!r.winner.empty() && r.winner_members.size() == r.winner_strengths.size()) {
    for (std::size_t i = 0; i < r.winner_members.size(); ++i)
      if (const discrepancy::Candidate* c = discrepancy::find_candidate(r.winner_members[i])) {
        m.winner_parameter += (i ? ", " : "") + c->parameter;
        m.winner_description += (i ? " and " : "") + c->describe(r.winner_strengths[i]);
      }
    m.winner_value = r.strength;
    m.winner_values = r.winner_strengths;
    m.winner_free_values = r.winner_free_values;
    m.improved_chi2 = r.after_chi2;
    m.improved_heldout_rms = r.after_heldout_rms;
    m.material_yaml = (fs::path(report_dir) / "material.yaml").string();
  }
  m.recording_set = r.manifest;
  m.baseline_material = r.material;
  m.free_parameter_names = r.free_names;
  m.baseline_free_values = r.free_values;
  m.baseline_free_lower = r.free_lo;
  m.baseline_free_upper = r.free_hi;
  m.baseline_chi2 = r.baseline_chi2;
  m.dof = r.dof;
  m.baseline_p_value = r.baseline_p;
  m.baseline_aic = r.baseline_aic;
  m.baseline_heldout_chi2 = r.baseline_heldout_chi2;
  m.baseline_heldout_rms = r.baseline_heldout_rms;
  for (const discrepancy::CandidateOutcome& c : r.candidates) {
    regolith::MismatchCandidate mc;
    mc.name = c.name;
    mc.status = c.status;
    mc.why = c.why;
    if (const discrepancy::Candidate* lib = discrepancy::find_candidate(c.name)) mc.parameter = lib->parameter;
    for (std::size_t i = 0; i < c.members.size(); ++i)
      if (const discrepancy::Candidate* lib = discrepancy::find_candidate(c.members[i]))
        mc.parameter += (i ? ", " : "") + lib->parameter;
    mc.strengths = c.strengths;
    mc.off_value = c.off_value;
    mc.screening_value = c.screening_value;
    mc.screening_gain = c.screening_gain;
    mc.screening_cosine = c.screening_cosine;
    mc.screening_amplitude = c.screening_amplitude;
    mc.fitted = c.fitted;
    mc.strength = c.strength;
    mc.strength_lower = c.strength_lo;
    mc.strength_upper = c.strength_hi;
    mc.free_values = c.free_values;
    mc.chi2 = c.chi2;
    mc.aic = c.aic;
    mc.heldout_chi2 = c.heldout_chi2;
    mc.heldout_rms = c.heldout_rms;
    mc.runs = std::uint32_t(c.runs);
    m.candidates.push_back(mc);
  }
  for (const discrepancy::ResidualRow& row : r.before) m.before.push_back(to_msg(row));
  for (const discrepancy::ResidualRow& row : r.after) m.after.push_back(to_msg(row));
  m.report_dir = report_dir;
  m.approximations = r.approximations;
  m.notes = r.notes;
  m.runs = std::uint32_t(r.runs);
  m.failed_runs = std::uint32_t(r.failed_runs);
  m.seconds = r.seconds;
  return m;
}

}  // namespace regolith::ros_interface
