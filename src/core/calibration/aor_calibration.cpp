#include "calibration/aor_calibration.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "calibration/parameter_names.hpp"
#include "calibration/regression.hpp"
#include "contact/contact_model.hpp"
#include "io/atomic_file.hpp"
#include "io/portable_path.hpp"
#include "io/recordings.hpp"
#include "io/yaml_section.hpp"

namespace regolith::calibration {
namespace fs = std::filesystem;
namespace {

std::string squote(const std::string& s) { return "'" + s + "'"; }

std::string param_label(std::size_t i, const std::string& name) {
  return "parameters[" + std::to_string(i) + "] " + squote(name);
}

const std::vector<std::string>& interaction_fields() {
  static const std::vector<std::string> f{"restitution",      "friction",
                                          "rolling_friction", "tangential_stiffness_ratio",
                                          "hysteretic_lambda", "surface_energy",
                                          "adhesive_distance", "adhesive_force_fraction"};
  return f;
}

// For an interaction parameter: the slots of the chosen contact model that read it. Empty when no
// chosen sub-model reads it; {"-"} for a parameter that is not an interaction field.
std::vector<std::string> readers_of(const std::string& name, const ContactModelSpec& spec) {
  std::string field = name;
  if (field.rfind("wall_", 0) == 0) field = field.substr(5);
  const auto& f = interaction_fields();
  if (std::find(f.begin(), f.end(), field) == f.end()) return {"-"};
  const std::vector<std::pair<Slot, std::string>> chosen{
      {Slot::Normal, spec.normal},         {Slot::Damping, spec.damping},
      {Slot::Tangential, spec.tangential}, {Slot::Rolling, spec.rolling},
      {Slot::Adhesion, spec.adhesion},     {Slot::Bond, spec.bond}};
  std::vector<std::string> out;
  for (const auto& [slot, model] : chosen)
    for (const SubModelInfo& info : sub_model_registry())
      if (info.slot == slot && model == info.name)
        for (const char* p : info.params)
          if (field == p) out.push_back(std::string(slot_name(slot)) + ": " + model);
  return out;
}

std::string slot_hint(const std::string& name, const ContactModelSpec& spec) {
  std::string field = name.rfind("wall_", 0) == 0 ? name.substr(5) : name;
  std::set<std::string> slots, models;
  for (const SubModelInfo& info : sub_model_registry())
    for (const char* p : info.params)
      if (field == p) {
        slots.insert(slot_name(info.slot));
        models.insert(info.name);
      }
  std::string current, choices;
  for (const std::string& s : slots) {
    std::string chosen = s == "normal"       ? spec.normal
                         : s == "damping"    ? spec.damping
                         : s == "tangential" ? spec.tangential
                         : s == "rolling"    ? spec.rolling
                         : s == "adhesion"   ? spec.adhesion
                                             : spec.bond;
    current += (current.empty() ? "" : ", ") + s + ": " + chosen;
  }
  for (const std::string& m : models) choices += (choices.empty() ? "" : ", ") + m;
  return "the contact model does not read it (" + current + "); choose one of " + choices;
}

bool is_known_parameter(const std::string& name) {
  return calibration::is_known_name(AorConfig::parameter_names(), name);
}
std::string known_parameters() { return calibration::joined_names(AorConfig::parameter_names()); }

int default_levels(const AorCalibrationOptions& o) {
  if (o.levels > 0) return o.levels;
  return o.design == "morris" ? 6 : 3;
}

int default_runs(const AorCalibrationOptions& o) {
  if (o.runs > 0) return o.runs;
  return o.design == "morris" ? 7 : 9;
}

std::string model_kind(const AorCalibrationOptions& o) {
  if (o.model != "auto") return o.model;
  return o.design == "factorial" ? "linear" : "stepwise";
}

void apply_point(AorConfig& c, const ParameterSpace& space, const Eigen::VectorXd& x) {
  for (std::size_t i = 0; i < space.size(); ++i) c.set_parameter(space[i].name, x[Eigen::Index(i)]);
}

std::string point_text(const ParameterSpace& space, const Eigen::VectorXd& x) {
  std::string s;
  for (std::size_t i = 0; i < space.size(); ++i)
    s += (i ? ", " : "") + space[i].name + "=" + number_text(x[Eigen::Index(i)], 5);
  return s;
}

std::string run_id(const char* prefix, std::size_t i) {
  char b[32];
  std::snprintf(b, sizeof b, "%s_%03zu", prefix, i);
  return b;
}

const char* coding_key(Coding c) {
  switch (c) {
    case Coding::Symmetric: return "symmetric";
    case Coding::Unit: return "unit";
    case Coding::Physical: return "physical";
  }
  return "physical";
}

void emit_vector(YAML::Emitter& e, const Eigen::VectorXd& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) e << v[i];
  e << YAML::EndSeq;
}

// ---- reading
double read_number(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n || !n.IsScalar()) throw std::invalid_argument(file + ": " + key + ": missing or not a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw std::invalid_argument(file + ": " + key + ": not finite");
    return v;
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(file + ": " + key + ": not a number ('" + n.Scalar() + "')");
  }
}

void read_interaction(const YAML::Node& n, const std::string& file, const std::string& key, Interaction& x) {
  if (!n || !n.IsMap()) throw std::invalid_argument(file + ": " + key + ": missing or not a map");
  auto opt = [&](const char* k, double& out) {
    if (n[k]) out = read_number(n[k], file, key + "." + k);
  };
  opt("restitution", x.restitution);
  opt("friction", x.friction);
  opt("rolling_friction", x.rolling_friction);
  opt("tangential_stiffness_ratio", x.tangential_stiffness_ratio);
  opt("hysteretic_lambda", x.hysteretic_lambda);
  opt("surface_energy", x.surface_energy);
  opt("adhesive_distance", x.adhesive_distance);
  opt("adhesive_force_fraction", x.adhesive_force_fraction);
  x.validate(file + ": " + key);
}

}  // namespace

// ------------------------------------------------------------------ runners

AorBatchRunner process_batch_runner(int max_processes) {
  return [max_processes](const std::vector<AorConfig>& configs, const AorBatchProgressFn& progress) {
    return run_angle_of_repose_batch(configs, max_processes, progress);
  };
}

AorBatchRunner campaign_batch_runner(const campaign::CampaignOptions& campaign) {
  return [campaign](const std::vector<AorConfig>& configs, const AorBatchProgressFn& progress) {
    return run_angle_of_repose_batch(configs, campaign, progress);
  };
}

AorBatchRunner in_process_runner() {
  return [](const std::vector<AorConfig>& configs, const AorBatchProgressFn& progress) {
    std::vector<AorResult> out;
    out.reserve(configs.size());
    for (std::size_t i = 0; i < configs.size(); ++i) {
      AorProgressFn p;
      if (progress) p = [&progress, i](const AorProgress& a) { progress(i, a); };
      try {
        out.push_back(run_angle_of_repose(configs[i], p));
      } catch (const std::exception& e) {
        AorResult r;
        r.ok = false;
        r.error = e.what();
        out.push_back(r);
      }
    }
    return out;
  };
}

// ------------------------------------------------------------------ options

void AorCalibrationOptions::validate() const {
  if (design != "factorial" && design != "morris" && design != "lhs")
    throw std::invalid_argument("design: " + squote(design) + " is not one of factorial, morris, lhs");
  if (parameters.empty())
    throw std::invalid_argument("parameters: empty; name at least one parameter (" + known_parameters() + ")");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const ParameterRange& p = parameters[i];
    const std::string label = param_label(i, p.name);
    if (p.name.empty()) throw std::invalid_argument("parameters[" + std::to_string(i) + "].name: empty");
    if (!is_known_parameter(p.name))
      throw std::invalid_argument(label + ": unknown parameter; known: " + known_parameters());
    if (!seen.insert(p.name).second) throw std::invalid_argument(label + ": given twice");
    if (!std::isfinite(p.lo)) throw std::invalid_argument(label + ".lo: not finite (" + number_text(p.lo, 6) + ")");
    if (!std::isfinite(p.hi)) throw std::invalid_argument(label + ".hi: not finite (" + number_text(p.hi, 6) + ")");
    if (p.lo > p.hi)
      throw std::invalid_argument(label + ": lo (" + number_text(p.lo, 6) + ") > hi (" + number_text(p.hi, 6) + ")");
    if (p.lo == p.hi)
      throw std::invalid_argument(label + ": lo == hi (" + number_text(p.lo, 6) +
                                  "): a fixed value is not calibrated; set it in the base config");
    const std::pair<const char*, double> bounds[2] = {{"lo", p.lo}, {"hi", p.hi}};
    for (const auto& [which, v] : bounds) {
      AorConfig c = base;
      try {
        c.set_parameter(p.name, v);
        c.validate();
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(label + "." + which + " = " + number_text(v, 6) + " rejected: " + e.what());
      }
    }
    const auto readers = readers_of(p.name, base.contact);
    if (readers.empty()) throw std::invalid_argument(label + ": " + slot_hint(p.name, base.contact));
  }
  if (design == "factorial" && levels != 0 && levels < 2)
    throw std::invalid_argument("levels: " + std::to_string(levels) + " (factorial needs >= 2, 0 = 3)");
  if (design == "morris" && levels != 0 && (levels < 2 || levels % 2 != 0))
    throw std::invalid_argument("levels: " + std::to_string(levels) + " (Morris needs an even number >= 2, 0 = 6)");
  if (levels < 0) throw std::invalid_argument("levels: negative");
  if (runs < 0) throw std::invalid_argument("runs: negative");
  if (design == "lhs" && runs != 0 && runs < 3)
    throw std::invalid_argument("runs: " + std::to_string(runs) + " (LHS needs >= 3 points, 0 = 9)");
  if (model != "auto" && model != "linear" && model != "quadratic" && model != "stepwise")
    throw std::invalid_argument("model: " + squote(model) + " is not one of auto, linear, quadratic, stepwise");
  if (recording_set.empty()) {
    if (!std::isfinite(target_angle_deg) || target_angle_deg <= 0 || target_angle_deg >= 90)
      throw std::invalid_argument("target_angle_deg: " + number_text(target_angle_deg, 6) +
                                  " (needs a finite angle in (0, 90) deg, or a recording_set)");
    if (!std::isfinite(target_std_deg) || target_std_deg <= 0)
      throw std::invalid_argument("target_std_deg: " + number_text(target_std_deg, 6) + " (needs a finite value > 0)");
  } else {
    std::error_code ec;
    const fs::path p(recording_set);
    const bool ok = fs::is_directory(p, ec) ? fs::exists(p / "manifest.yaml", ec) : fs::is_regular_file(p, ec);
    if (!ok)
      throw std::invalid_argument("recording_set: " + squote(recording_set) +
                                  (fs::is_directory(p, ec) ? " has no manifest.yaml" : " not found"));
    if (!std::isnan(target_std_deg) && !(target_std_deg > 0))
      throw std::invalid_argument("target_std_deg: " + number_text(target_std_deg, 6) + " (needs a value > 0)");
  }
  if (confirm && confirmation_runs < 1)
    throw std::invalid_argument("confirmation_runs: " + std::to_string(confirmation_runs) + " (needs >= 1)");
  try {
    campaign.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("campaign.") + e.what());
  }
  try {
    base.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("base: ") + e.what());
  }
}

Design make_aor_design(const AorCalibrationOptions& o) {
  o.validate();
  const ParameterSpace space(o.parameters);
  if (o.design == "factorial") return full_factorial(space, default_levels(o));
  if (o.design == "morris") return morris_design(space, default_levels(o), default_runs(o), o.design_seed);
  return latin_hypercube(space, default_runs(o), o.design_seed);
}

AorTarget resolve_aor_target(const AorCalibrationOptions& o) {
  AorTarget t;
  t.base = o.base;
  if (o.recording_set.empty()) {
    t.target = {o.target_angle_deg, o.target_std_deg};
    t.source = "request";
    return t;
  }
  const RecordingSet set = load_recording_set(o.recording_set);
  const std::vector<const Recording*> aor = set.of_test(RecordingTest::AngleOfRepose);
  const Recording* rec = nullptr;
  if (!o.recording_id.empty()) {
    rec = set.find(o.recording_id);
    if (!rec) throw std::invalid_argument("recording_id: " + squote(o.recording_id) + " not in " + set.manifest_path);
    if (rec->test != RecordingTest::AngleOfRepose)
      throw std::invalid_argument("recording_id: " + squote(o.recording_id) + " is a " + rec->test_name +
                                  " recording, not angle_of_repose");
  } else {
    if (aor.empty())
      throw std::invalid_argument("recording_set: " + squote(set.manifest_path) + " has no angle_of_repose recording");
    rec = aor.front();
    if (aor.size() > 1)
      t.warnings.push_back("recording set has " + std::to_string(aor.size()) +
                           " angle_of_repose recordings; calibrating against the first, " + squote(rec->id));
  }
  if (!rec->has_measured("angle_of_repose_deg"))
    throw std::invalid_argument("recording_set: recording " + squote(rec->id) + " of " + set.manifest_path +
                                " has no measured angle_of_repose_deg");
  t.target.value = rec->measured_value("angle_of_repose_deg");
  if (rec->has_uncertainty("angle_of_repose_deg") && rec->uncertainty_of("angle_of_repose_deg") > 0) {
    t.target.std = rec->uncertainty_of("angle_of_repose_deg");
  } else if (std::isfinite(o.target_std_deg)) {
    t.target.std = o.target_std_deg;
    t.warnings.push_back("recording " + squote(rec->id) + " has no angle_of_repose_deg_std; using target_std_deg " +
                         number_text(o.target_std_deg, 6));
  } else {
    throw std::invalid_argument("target_std_deg: recording " + squote(rec->id) +
                                " has no angle_of_repose_deg_std; give target_std_deg");
  }
  t.source = set.manifest_path + "#" + rec->id;
  // Conditions: gravity always (the recording's experiment is the one to reproduce).
  const std::string where = "recording " + squote(rec->id) + " condition ";
  auto set_or_throw = [&](const std::string& cond, auto&& apply) {
    try {
      apply();
      t.base.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("recording_set: " + where + cond + " rejected: " + e.what());
    }
  };
  set_or_throw("gravity_m_s2", [&] { t.base.gravity = rec->condition("gravity_m_s2"); });
  if (o.apply_recording_conditions) {
    const auto m = rec->text_conditions.find("method");
    if (m != rec->text_conditions.end()) {
      if (o.keep_base_method) {
        if (m->second != t.base.method)
          t.warnings.push_back("recording method " + squote(m->second) + " differs from the requested " +
                               squote(t.base.method) + "; keeping " + squote(t.base.method));
      } else {
        set_or_throw("method", [&] { t.base.method = m->second; });
      }
    }
    if (rec->has_condition("particle_diameter_m"))
      set_or_throw("particle_diameter_m", [&] { t.base.set_parameter("d50", rec->condition("particle_diameter_m")); });
    if (rec->has_condition("funnel_outlet_diameter_m"))
      set_or_throw("funnel_outlet_diameter_m",
                   [&] { t.base.funnel_outlet_diameter = rec->condition("funnel_outlet_diameter_m"); });
    if (rec->has_condition("funnel_height_m"))
      set_or_throw("funnel_height_m", [&] { t.base.funnel_height = rec->condition("funnel_height_m"); });
    if (rec->has_condition("plate_diameter_m"))
      set_or_throw("plate_diameter_m", [&] { t.base.plate_diameter = rec->condition("plate_diameter_m"); });
    if (rec->has_condition("mass_kg"))
      t.warnings.push_back("condition mass_kg is not applied; the runs use " + std::to_string(t.base.particles) +
                           " particles");
  }
  for (const std::string& w : set.warnings) t.warnings.push_back("recording set: " + w);
  return t;
}

// ------------------------------------------------------------------ pipeline

std::vector<double> AorCalibrationResult::answer() const {
  return std::vector<double>(inverse.point.data(), inverse.point.data() + inverse.point.size());
}

std::string AorCalibrationResult::summary() const {
  std::ostringstream s;
  s << design << " design, " << runs.size() << " runs (" << failed_runs << " failed); " << model.equation(4)
    << " [" << model_kind << ", R^2 " << number_text(r_squared, 4) << "]; answer";
  for (std::size_t i = 0; i < space.size(); ++i)
    s << (i ? ", " : " ") << space[i].name << " = " << number_text(inverse.point[Eigen::Index(i)], 4) << " ["
      << number_text(inverse.lower[Eigen::Index(i)], 4) << ", " << number_text(inverse.upper[Eigen::Index(i)], 4) << "]";
  s << "; predicted " << number_text(inverse.predicted.size() ? inverse.predicted[0] : NAN, 4) << " deg";
  if (confirmed) s << ", confirmed " << number_text(confirmed_angle_deg, 4) << " +- " << number_text(confirmed_angle_std_deg, 3) << " deg";
  s << "; target " << number_text(target.value, 4) << " +- " << number_text(target.std, 3) << " deg ("
    << (within_target_std ? "within" : "NOT within") << " target std)";
  if (!inverse.reachable) s << "; " << inverse.message;
  if (!material_yaml.empty()) s << "; material " << material_yaml;
  return s.str();
}

AorCalibrationResult run_aor_calibration(const AorCalibrationOptions& o, const AorCalibrationCallbacks& cb) {
  o.validate();
  AorCalibrationResult res;
  std::mutex progress_mutex;
  auto report = [&](CalibrationProgress p) {
    if (!cb.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    cb.progress(p);
  };
  auto phase = [&](const std::string& name, double fraction, const std::string& message) {
    CalibrationProgress p;
    p.phase = name;
    p.fraction_done = fraction;
    p.message = message;
    report(p);
  };
  const AorBatchRunner runner = cb.runner ? cb.runner : campaign_batch_runner(o.campaign);

  // ---- target and design
  const AorTarget target = resolve_aor_target(o);
  res.target = target.target;
  res.target_source = target.source;
  res.gravity = target.base.gravity;
  res.warnings = target.warnings;
  const Design design = make_aor_design(o);
  res.design = o.design;
  res.space = design.space;
  res.points = design.points;
  const std::size_t n = std::size_t(design.runs());
  const std::size_t k = design.space.size();
  phase("design", 0.0,
        o.design + " design: " + std::to_string(n) + " runs over " + std::to_string(k) + " parameters; target " +
            number_text(res.target.value, 4) + " +- " + number_text(res.target.std, 3) + " deg (" + res.target_source + ")");

  std::vector<AorConfig> configs;
  configs.reserve(n);
  for (std::size_t r = 0; r < n; ++r) {
    res.run_ids.push_back(run_id("run", r));
    AorConfig c = target.base;
    const Eigen::VectorXd x = design.points.row(Eigen::Index(r)).transpose();
    try {
      apply_point(c, design.space, x);
      c.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(res.run_ids.back() + " (" + point_text(design.space, x) + "): " + e.what());
    }
    c.output_dir = o.output_dir.empty() ? "" : (fs::path(o.output_dir) / "runs" / res.run_ids.back()).string();
    configs.push_back(std::move(c));
  }

  // ---- runs
  const double run_share = o.confirm ? 0.80 : 0.92;
  std::vector<double> run_fraction(n, 0.0);
  auto batch_progress = [&](const std::string& phase_name, const std::vector<std::string>& ids, double start,
                            double share) {
    return [&, phase_name, ids, start, share](std::size_t i, const AorProgress& a) {
      CalibrationProgress p;
      p.phase = phase_name;
      p.run = i;
      p.runs = ids.size();
      p.run_id = i < ids.size() ? ids[i] : "";
      p.aor = a;
      {
        std::lock_guard<std::mutex> lock(progress_mutex);
        if (p.phase == "run" && i < run_fraction.size()) run_fraction[i] = std::clamp(a.fraction_done, 0.0, 1.0);
        double mean = 0;
        if (p.phase == "run") {
          for (double f : run_fraction) mean += f;
          mean /= double(std::max<std::size_t>(1, n));
        } else {
          mean = std::clamp(a.fraction_done, 0.0, 1.0) / double(std::max<std::size_t>(1, ids.size()));
        }
        p.fraction_done = start + share * mean;
        p.message = p.run_id + " " + a.phase;
        if (cb.progress) cb.progress(p);
      }
    };
  };
  res.runs = runner(configs, batch_progress("run", res.run_ids, 0.02, run_share));
  if (res.runs.size() != n)
    throw std::runtime_error("runner returned " + std::to_string(res.runs.size()) + " results for " +
                             std::to_string(n) + " runs");
  res.angles = Eigen::VectorXd::Constant(Eigen::Index(n), std::numeric_limits<double>::quiet_NaN());
  std::vector<Eigen::Index> good;
  std::string failures;
  for (std::size_t r = 0; r < n; ++r) {
    const AorResult& a = res.runs[r];
    if (cb.on_run) {
      const Eigen::VectorXd x = design.points.row(Eigen::Index(r)).transpose();
      cb.on_run(res.run_ids[r], std::vector<double>(x.data(), x.data() + x.size()), configs[r], a);
    }
    if (a.ok && std::isfinite(a.angle_deg)) {
      res.angles[Eigen::Index(r)] = a.angle_deg;
      good.push_back(Eigen::Index(r));
    } else {
      ++res.failed_runs;
      const std::string why = res.run_ids[r] + " (" + point_text(design.space, design.points.row(Eigen::Index(r)).transpose()) +
                              "): " + (a.error.empty() ? "no angle" : a.error);
      res.warnings.push_back("failed " + why);
      if (res.failed_runs <= 3) failures += (failures.empty() ? "" : "; ") + why;
    }
  }

  // ---- response model
  phase("fit", 0.02 + run_share, "fitting the response model on " + std::to_string(good.size()) + " runs");
  Eigen::MatrixXd xs(Eigen::Index(good.size()), Eigen::Index(k));
  Eigen::VectorXd ys(Eigen::Index(good.size()));
  for (std::size_t j = 0; j < good.size(); ++j) {
    xs.row(Eigen::Index(j)) = design.points.row(good[j]);
    ys[Eigen::Index(j)] = res.angles[good[j]];
  }
  res.model_kind = model_kind(o);
  std::vector<Term> terms{Term::intercept()};
  if (res.model_kind == "linear") {
    for (std::size_t i = 0; i < k; ++i) terms.push_back(Term::linear(int(i)));
  } else if (res.model_kind == "quadratic") {
    for (const Term& t : candidate_terms(int(k), true, true, true)) terms.push_back(t);
  }
  const std::size_t needed = res.model_kind == "stepwise" ? 3 : terms.size() + 1;
  if (good.size() < needed)
    throw std::runtime_error("only " + std::to_string(good.size()) + " of " + std::to_string(n) +
                             " runs gave an angle; the " + res.model_kind + " model needs at least " +
                             std::to_string(needed) + (failures.empty() ? "" : ". Failures: " + failures));
  try {
    if (res.model_kind == "stepwise") {
      StepwiseOptions so = o.stepwise;
      const StepwiseResult sw = stepwise_regression(design.space, xs, ys, so);
      res.model = sw.model;
      res.stepwise_log = sw.log();
      if (sw.selected_terms().empty())
        res.warnings.push_back("stepwise regression selected no term: no parameter changed the angle significantly");
    } else {
      const Coding coding = res.model_kind == "linear" ? Coding::Physical : Coding::Symmetric;
      res.model = fit_response_model(design.space, xs, ys, terms, coding, "AoR");
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("response model: ") + e.what());
  }
  res.r_squared = res.model.statistics.r2;
  res.predicted = res.model.predict_rows(design.points);
  if (o.design == "morris" && res.failed_runs == 0) {
    MorrisDesign md;
    try {
      md = morris_from_table(design.space, design.points, default_levels(o));
      res.morris = analyze_morris(md, res.angles);
      res.has_morris = true;
    } catch (const std::invalid_argument& e) {
      res.warnings.push_back(std::string("Morris analysis: ") + e.what());
    }
  } else if (o.design == "morris") {
    res.warnings.push_back("Morris analysis skipped: " + std::to_string(res.failed_runs) +
                           " runs failed, so some trajectories are broken");
  }

  // ---- inverse
  phase("inverse", 0.03 + run_share, "solving for " + number_text(res.target.value, 4) + " deg");
  res.inverse = solve_inverse(res.model, res.target, o.inverse);
  if (!res.inverse.reachable) res.warnings.push_back(res.inverse.message);
  res.calibrated = target.base;
  apply_point(res.calibrated, design.space, res.inverse.point);
  res.calibrated.output_dir.clear();

  // ---- confirmation
  if (o.confirm) {
    std::vector<AorConfig> cc;
    std::vector<std::string> ids;
    for (int i = 0; i < o.confirmation_runs; ++i) {
      ids.push_back(run_id("confirm", std::size_t(i)));
      AorConfig c = res.calibrated;
      c.seed = target.base.seed + std::uint64_t(i);
      c.output_dir = o.output_dir.empty() ? "" : (fs::path(o.output_dir) / ids.back()).string();
      cc.push_back(std::move(c));
    }
    phase("confirm", 0.05 + run_share, "confirming at " + point_text(design.space, res.inverse.point));
    res.confirmation = runner(cc, batch_progress("confirm", ids, 0.05 + run_share, 0.97 - 0.05 - run_share));
    std::vector<double> angles;
    for (std::size_t i = 0; i < res.confirmation.size() && i < cc.size(); ++i) {
      const AorResult& a = res.confirmation[i];
      if (cb.on_run) cb.on_run(ids[i], res.answer(), cc[i], a);
      if (a.ok && std::isfinite(a.angle_deg)) angles.push_back(a.angle_deg);
      else res.warnings.push_back("confirmation " + ids[i] + " failed: " + (a.error.empty() ? "no angle" : a.error));
    }
    if (!angles.empty()) {
      res.confirmed = true;
      double mean = 0;
      for (double a : angles) mean += a;
      mean /= double(angles.size());
      double sd = 0;
      if (angles.size() > 1) {
        for (double a : angles) sd += (a - mean) * (a - mean);
        sd = std::sqrt(sd / double(angles.size() - 1));
      } else {
        for (const AorResult& a : res.confirmation)
          if (a.ok) sd = a.angle_std_deg;
      }
      res.confirmed_angle_deg = mean;
      res.confirmed_angle_std_deg = sd;
      res.within_target_std = std::abs(mean - res.target.value) <= res.target.std;
      if (!res.within_target_std)
        res.warnings.push_back("confirmation " + number_text(mean, 4) + " deg is outside the target " + number_text(res.target.value, 4) +
                               " +- " + number_text(res.target.std, 3) + " deg (model predicted " +
                               number_text(res.inverse.predicted[0], 4) + ")");
    } else {
      res.within_target_std = false;
    }
  } else {
    res.within_target_std = res.inverse.reachable;
  }

  // ---- files
  phase("write", 0.98, "writing results");
  if (!o.output_dir.empty()) {
    std::error_code ec;
    fs::create_directories(o.output_dir, ec);
    if (ec) throw std::runtime_error("output_dir: cannot create '" + o.output_dir + "': " + ec.message());
    res.runs_csv = (fs::path(o.output_dir) / "runs.csv").string();
    std::ofstream f(res.runs_csv);
    if (!f) throw std::runtime_error("cannot write " + res.runs_csv);
    f << "run";
    for (std::size_t i = 0; i < k; ++i) f << "," << design.space[i].name;
    f << ",angle_deg,angle_std_deg,ok,predicted_deg\n";
    for (std::size_t r = 0; r < n; ++r) {
      f << r;
      for (std::size_t i = 0; i < k; ++i) f << "," << number_text(design.points(Eigen::Index(r), Eigen::Index(i)), 10);
      const AorResult& a = res.runs[r];
      const bool ok = std::isfinite(res.angles[Eigen::Index(r)]);
      f << "," << (ok ? number_text(a.angle_deg, 8) : "nan") << "," << (ok ? number_text(a.angle_std_deg, 6) : "nan") << ","
        << (ok ? 1 : 0) << "," << number_text(res.predicted[Eigen::Index(r)], 8) << "\n";
    }
    if (!f) throw std::runtime_error("cannot write " + res.runs_csv);
    res.aor_config_yaml = (fs::path(o.output_dir) / "calibrated_aor.yaml").string();
    std::ofstream a(res.aor_config_yaml);
    a << "# The AoR test at the calibrated answer (AorConfig::load / RunAor config_yaml).\n" << res.calibrated.to_yaml();
    if (!a) throw std::runtime_error("cannot write " + res.aor_config_yaml);
  }
  if (!o.material_yaml.empty()) {
    write_material_yaml(o.material_yaml, res, o.material_name);
    res.material_yaml = o.material_yaml;
  }
  if (!o.output_dir.empty()) {
    const std::string copy = (fs::path(o.output_dir) / "material.yaml").string();
    std::error_code ec;
    if (res.material_yaml.empty() || !fs::equivalent(res.material_yaml, copy, ec))
      write_material_yaml(copy, res, o.material_name);
    if (res.material_yaml.empty()) res.material_yaml = copy;
  }
  phase("done", 1.0, res.summary());
  return res;
}

// ------------------------------------------------------------------ material files

void write_material_yaml(const std::string& path, const AorCalibrationResult& r, const std::string& material_name) {
  const AorConfig& c = r.calibrated;
  YAML::Emitter e;
  e.SetDoublePrecision(17);  // exact round trip of the answer
  e << YAML::Comment("Calibrated material written by regolith's angle-of-repose calibration (" + r.design +
                     " design). Load it with regolith::calibration::read_material_yaml.");
  e << YAML::BeginMap;
  auto material = [&](const char* key, const Material& m, const std::string& name) {
    e << YAML::Key << key << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value << name;
    e << YAML::Key << "density" << YAML::Value << m.density;
    e << YAML::Key << "youngs_modulus" << YAML::Value << m.youngs_modulus;
    e << YAML::Key << "poisson_ratio" << YAML::Value << m.poisson_ratio;
    e << YAML::EndMap;
  };
  material("material", c.material, material_name.empty() ? c.material.name : material_name);
  material("wall_material", c.wall_material, c.wall_material.name);
  e << YAML::Key << "particles" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "d50" << YAML::Value << c.d50;
  if (!c.size_distribution_yaml.empty())
    e << YAML::Key << "size_distribution" << YAML::Value << YAML::Load(c.size_distribution_yaml);
  // a clump shape file relative to the written file, as its readers resolve it
  const std::string shape = c.shape == "sphere" ? c.shape : path_relative_to_file_of(c.shape_path(), path);
  e << YAML::Key << "shape" << YAML::Value << shape;
  e << YAML::EndMap;
  e << YAML::Key << "contact" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "normal" << YAML::Value << c.contact.normal;
  e << YAML::Key << "damping" << YAML::Value << c.contact.damping;
  e << YAML::Key << "tangential" << YAML::Value << c.contact.tangential;
  e << YAML::Key << "rolling" << YAML::Value << c.contact.rolling;
  e << YAML::Key << "adhesion" << YAML::Value << c.contact.adhesion;
  e << YAML::Key << "bond" << YAML::Value << c.contact.bond;
  e << YAML::EndMap;
  e << YAML::Key << "particle_particle" << YAML::Value;
  emit_interaction(e, c.particle_particle);
  e << YAML::Key << "particle_wall" << YAML::Value;
  emit_interaction(e, c.particle_wall);

  e << YAML::Key << "calibration" << YAML::Value << YAML::BeginMap;
  {
    char stamp[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    e << YAML::Key << "date" << YAML::Value << stamp;
  }
  e << YAML::Key << "design" << YAML::Value << r.design;
  e << YAML::Key << "runs" << YAML::Value << r.runs.size();
  e << YAML::Key << "failed_runs" << YAML::Value << r.failed_runs;
  e << YAML::Key << "method" << YAML::Value << c.method;
  e << YAML::Key << "particles" << YAML::Value << c.particles;
  e << YAML::Key << "gravity_m_s2" << YAML::Value << r.gravity;
  e << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < r.space.size(); ++i) {
    const auto ii = Eigen::Index(i);
    e << YAML::Key << r.space[i].name << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "value" << YAML::Value << (r.inverse.point.size() > ii ? r.inverse.point[ii] : NAN);
    e << YAML::Key << "lower" << YAML::Value << (r.inverse.lower.size() > ii ? r.inverse.lower[ii] : NAN);
    e << YAML::Key << "upper" << YAML::Value << (r.inverse.upper.size() > ii ? r.inverse.upper[ii] : NAN);
    e << YAML::Key << "range" << YAML::Value << YAML::Flow << YAML::BeginSeq << r.space[i].lo << r.space[i].hi
      << YAML::EndSeq;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "target_angle_deg" << YAML::Value << r.target.value;
  e << YAML::Key << "target_std_deg" << YAML::Value << r.target.std;
  e << YAML::Key << "target_source" << YAML::Value << path_relative_to_file_of(r.target_source, path);
  e << YAML::Key << "response_model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "kind" << YAML::Value << r.model_kind;
  e << YAML::Key << "equation" << YAML::Value << r.model.equation(6);
  e << YAML::Key << "coding" << YAML::Value << coding_key(r.model.coding());
  e << YAML::Key << "terms" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& t : r.model.term_names()) e << YAML::DoubleQuoted << t;  // "1" stays a string
  e << YAML::EndSeq;
  e << YAML::Key << "coefficients" << YAML::Value;
  emit_vector(e, r.model.coefficients());
  e << YAML::Key << "r_squared" << YAML::Value << r.r_squared;
  e << YAML::Key << "adjusted_r_squared" << YAML::Value << r.model.statistics.adjusted_r2;
  e << YAML::Key << "residual_std_deg" << YAML::Value << r.model.statistics.residual_std;
  e << YAML::EndMap;
  e << YAML::Key << "predicted_angle_deg" << YAML::Value << (r.inverse.predicted.size() ? r.inverse.predicted[0] : NAN);
  e << YAML::Key << "reachable" << YAML::Value << r.inverse.reachable;
  e << YAML::Key << "consistent_samples" << YAML::Value << r.inverse.consistent_samples;
  e << YAML::Key << "confirmed" << YAML::Value << r.confirmed;
  e << YAML::Key << "confirmed_angle_deg" << YAML::Value << r.confirmed_angle_deg;
  e << YAML::Key << "confirmed_angle_std_deg" << YAML::Value << r.confirmed_angle_std_deg;
  e << YAML::Key << "within_target_std" << YAML::Value << r.within_target_std;
  if (r.has_morris) {
    e << YAML::Key << "morris" << YAML::Value << YAML::BeginMap;
    for (const MorrisFactor& f : r.morris.factors) {
      e << YAML::Key << f.name << YAML::Value << YAML::Flow << YAML::BeginMap;
      e << YAML::Key << "mu" << YAML::Value << f.mu;
      e << YAML::Key << "mu_star" << YAML::Value << f.mu_star;
      e << YAML::Key << "sigma" << YAML::Value << f.sigma;
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  // paths relative to this file's folder (io/portable_path.hpp)
  if (!r.runs_csv.empty()) e << YAML::Key << "runs_csv" << YAML::Value << path_relative_to_file_of(r.runs_csv, path);
  if (!r.aor_config_yaml.empty())
    e << YAML::Key << "aor_config" << YAML::Value << path_relative_to_file_of(r.aor_config_yaml, path);
  if (!r.warnings.empty()) e << YAML::Key << "warnings" << YAML::Value << r.warnings;
  e << YAML::EndMap;
  e << YAML::EndMap;
  if (!e.good()) throw std::runtime_error("material YAML: " + e.GetLastError());
  write_file_atomically(path, e.c_str(), "material YAML");
}

MaterialFile read_material_yaml(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error("material YAML: '" + path + "' not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("material YAML: " + path + ": " + e.what());
  }
  if (!root.IsMap()) throw std::invalid_argument(path + ": not a YAML map");
  MaterialFile m;
  auto material = [&](const char* key, Material& out) {
    const YAML::Node mat = root[key];
    if (!mat || !mat.IsMap()) throw std::invalid_argument(path + ": " + key + ": missing or not a map");
    if (mat["name"]) out.name = mat["name"].as<std::string>();
    out.density = read_number(mat["density"], path, std::string(key) + ".density");
    out.youngs_modulus = read_number(mat["youngs_modulus"], path, std::string(key) + ".youngs_modulus");
    out.poisson_ratio = read_number(mat["poisson_ratio"], path, std::string(key) + ".poisson_ratio");
    out.validate(path + ": " + key);
  };
  material("material", m.material);
  if (root["wall_material"]) {
    material("wall_material", m.wall_material);
    m.has_wall_material = true;
  }
  if (const YAML::Node p = root["particles"]) {
    if (!p.IsMap()) throw std::invalid_argument(path + ": particles: not a map");
    if (p["d50"]) {
      m.d50 = read_number(p["d50"], path, "particles.d50");
      if (!(m.d50 > 0)) throw std::invalid_argument(path + ": particles.d50: must be > 0");
    }
    if (p["size_distribution"]) m.size_distribution_yaml = YAML::Dump(p["size_distribution"]);
    // a clump shape file relative to the material file (as write_material_yaml writes it)
    if (p["shape"]) m.shape = path_from_file_of(p["shape"].as<std::string>(), path);
  }
  if (const YAML::Node c = root["contact"]) {
    if (!c.IsMap()) throw std::invalid_argument(path + ": contact: not a map");
    auto opt = [&](const char* k, std::string& out) {
      if (c[k]) out = c[k].as<std::string>();
    };
    opt("normal", m.contact.normal);
    opt("damping", m.contact.damping);
    opt("tangential", m.contact.tangential);
    opt("rolling", m.contact.rolling);
    opt("adhesion", m.contact.adhesion);
    opt("bond", m.contact.bond);
    try {
      ContactModel check(m.contact);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": contact: " + e.what());
    }
  }
  read_interaction(root["particle_particle"], path, "particle_particle", m.particle_particle);
  if (root["particle_wall"]) read_interaction(root["particle_wall"], path, "particle_wall", m.particle_wall);
  else m.particle_wall = m.particle_particle;
  if (const YAML::Node cal = root["calibration"]) {
    YAML::Emitter e;
    e << cal;
    m.calibration_yaml = e.c_str();
    if (const YAML::Node ps = cal["parameters"]; ps && ps.IsMap())
      for (const auto& kv : ps) {
        const std::string name = kv.first.as<std::string>();
        m.calibrated[name] = read_number(kv.second["value"], path, "calibration.parameters." + name + ".value");
      }
  }
  return m;
}

void MaterialFile::apply_to(AorConfig& c) const {
  c.material = material;
  if (has_wall_material) c.wall_material = wall_material;
  if (d50 > 0) c.d50 = d50;
  if (!size_distribution_yaml.empty()) c.size_distribution_yaml = size_distribution_yaml;
  if (!shape.empty()) c.shape = shape;
  c.contact = contact;
  c.particle_particle = particle_particle;
  c.particle_wall = particle_wall;
}

}  // namespace regolith::calibration
