// The angle-of-repose protocol adapter of the mismatch analysis (protocol.hpp) and the choice of
// the protocol a recording set asks for. The pipeline itself is analysis.cpp's, shared with the
// triaxial path.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "calibration/aor_calibration.hpp"
#include "discrepancy/analysis.hpp"
#include "discrepancy/aor_observables.hpp"
#include "discrepancy/protocol.hpp"
#include "io/yaml_section.hpp"

namespace regolith::discrepancy {
namespace {

class AorAdapter : public ProtocolAdapter {
 public:
  AorAdapter(const AnalysisOptions& o, AnalysisResult& res) : o_(o) {
    const RecordingSet set = load_recording_set(o_.recording_set);
    res.manifest = set.manifest_path;
    AorConfig base = o_.aor_base;
    if (!o_.baseline_material.empty()) {
      calibration::MaterialFile mf;
      try {
        mf = calibration::read_material_yaml(o_.baseline_material);
      } catch (const std::exception& e) {
        throw std::invalid_argument("baseline material: " + std::string(e.what()));
      }
      mf.apply_to(base);
      try {
        base.validate();
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("baseline material " + o_.baseline_material +
                                    ": the angle-of-repose protocol rejects it: " + e.what());
      }
      res.material = o_.baseline_material;
    }
    for (const auto& [name, value] : o_.overrides) {
      try {
        base.set_parameter(name, value);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("override " + name + " = " + number_text(value, 6) + ": " + e.what());
      }
      res.approximations.push_back("the baseline's " + name + " is set to " + number_text(value, 4) + " for the simulations");
    }
    targets_ = resolve_aor_recordings(set, base, o_.assumed_angle_std_deg, &res.notes);
    // one angle per recording: leave-one-condition-out needs a second condition to fit on
    if (targets_.size() < 2)
      throw RecordingError(set.manifest_path, targets_.front().line, "recordings",
                           "one angle_of_repose recording ('" + targets_.front().id +
                               "'); the mismatch analysis needs at least 2 conditions (it scores a mechanism on "
                               "conditions it was not fitted on); calibrate a single angle with regolith_aor --calibrate");
    for (const AorRecordingTarget& t : targets_) {
      ComparedRecording c;
      c.id = t.id;
      c.line = t.line;
      c.conditions = t.conditions;
      c.measured = t.measured;
      c.measured_std = t.measured_std;
      c.approximations = t.approximations;
      c.curve.strain = t.profile_radius;
      c.curve.q = t.profile_height;
      recs_.push_back(std::move(c));
    }
  }
  std::string protocol() const override { return "angle_of_repose"; }
  const std::vector<ObservableInfo>& observables() const override { return aor_observables(); }
  const std::vector<ComparedRecording>& recordings() const override { return recs_; }
  std::string primary_condition() const override { return "gravity_m_s2"; }
  // Cohesion shows through the granular Bond number F_adh / (rho g d^3), i.e. in ln g and ln d.
  std::vector<std::pair<std::string, bool>> trend_variables() const override {
    return {{"gravity_m_s2", true}, {"particle_diameter_m", true}};
  }
  std::string condition_text(std::size_t j) const override {
    const AorConfig& c = targets_[j].config;
    return number_text(c.gravity, 3) + " m/s^2, d50 " + number_text(c.d50 * 1e3, 3) + " mm";
  }
  bool bound_aware_screening() const override { return true; }
  CandidateContext context() const override {
    CandidateContext ctx;
    ctx.d50 = 1e300;
    ctx.gravity = 1e300;
    for (const AorRecordingTarget& t : targets_) {
      double d = t.config.d50;
      try {
        d = t.config.size_distribution().d50();
      } catch (const std::exception&) {
      }
      ctx.d50 = std::min(ctx.d50, d);
      ctx.gravity = std::min(ctx.gravity, t.config.gravity);
    }
    ctx.min_confining_stress = 0;
    ctx.density = targets_.front().config.material.density;
    return ctx;
  }
  std::string unavailable(const Candidate& c) const override {
    if (!c.apply_aor || !c.aor_unavailable) return "not available in the angle-of-repose protocol";
    return c.aor_unavailable(targets_.front().config);
  }
  double off_value(const Candidate& c) const override { return c.aor_off_value(targets_.front().config); }
  CandidateRange range(const Candidate& c, const CandidateContext& ctx) const override {
    return c.aor_range(targets_.front().config, ctx);
  }
  std::vector<SimulationOutcome> simulate(const std::vector<SimulationRequest>& batch) override {
    std::vector<SimulationOutcome> out(batch.size());
    std::vector<AorConfig> configs;
    std::vector<std::size_t> valid;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const SimulationRequest& r = batch[i];
      AorConfig c = targets_[r.j].config;
      try {
        for (const auto& [name, v] : r.free) c.set_parameter(name, v);
        for (const Mechanism& m : r.on) m.cand->apply_aor(c, m.p);
        c.seed = r.seed;
        c.threads = 1;
        c.output_dir.clear();
        c.validate();
        configs.push_back(c);
        valid.push_back(i);
      } catch (const std::exception& e) {
        out[i].error = e.what();
      }
    }
    const calibration::AorBatchRunner runner = o_.aor_runner ? o_.aor_runner : threaded_aor_runner(o_.max_processes);
    const std::vector<AorResult> res = configs.empty() ? std::vector<AorResult>{} : runner(configs, {});
    for (std::size_t k = 0; k < valid.size() && k < res.size(); ++k) {
      SimulationOutcome& s = out[valid[k]];
      s.ok = res[k].ok;
      s.error = res[k].error;
      if (!s.ok) continue;
      s.obs = simulated_aor_observables(res[k]);
      if (s.obs.empty()) {
        s.ok = false;
        s.error = "the pile's angle could not be measured";
        continue;
      }
      for (const auto& [radius, height] : res[k].measurement.profile) {
        s.curve.strain.push_back(radius);
        s.curve.q.push_back(height);
      }
    }
    return out;
  }
  void record_winner(AnalysisResult& r, const std::vector<std::pair<std::string, double>>& free,
                     const std::vector<Mechanism>& winner) const override {
    AorConfig wc = targets_.front().config;
    for (const auto& [name, v] : free) wc.set_parameter(name, v);
    for (const Mechanism& m : winner) m.cand->apply_aor(wc, m.p);
    r.winner_aor_config = wc;
  }

 private:
  const AnalysisOptions& o_;
  std::vector<AorRecordingTarget> targets_;
  std::vector<ComparedRecording> recs_;
};

bool simulated(RecordingTest t) { return t == RecordingTest::Triaxial || t == RecordingTest::AngleOfRepose; }

}  // namespace

std::unique_ptr<ProtocolAdapter> make_aor_adapter(const AnalysisOptions& o, AnalysisResult& res) {
  return std::make_unique<AorAdapter>(o, res);
}

std::string analysis_protocol_of(const RecordingSet& set) {
  const std::string file = set.manifest_path;
  const Recording* first = nullptr;
  for (const Recording& r : set.recordings) {
    if (!simulated(r.test))
      throw RecordingError(file, r.line, "test",
                           "recording '" + r.id + "' is a " + r.test_name +
                               " recording; the mismatch analysis simulates triaxial and angle_of_repose recordings "
                               "(one of them per set): remove it or analyse it apart");
    if (!first) {
      first = &r;
    } else if (r.test != first->test) {
      throw RecordingError(file, r.line, "test",
                           "recording '" + r.id + "' is " + r.test_name + " but the set's first recording '" + first->id +
                               "' (line " + std::to_string(first->line) + ") is " + first->test_name +
                               "; the mismatch analysis compares one test per set: split the set");
    }
  }
  if (!first) throw RecordingError(file, 0, "recordings", "no recording to analyse");
  return first->test == RecordingTest::Triaxial ? "triaxial" : "angle_of_repose";
}

AnalysisResult analyse_recordings(const AnalysisOptions& options) {
  if (options.recording_set.empty()) throw std::invalid_argument("recording_set: empty (a folder or manifest.yaml is needed)");
  const std::string protocol = analysis_protocol_of(load_recording_set(options.recording_set));
  return protocol == "triaxial" ? analyse_triaxial(options) : analyse_angle_of_repose(options);
}

}  // namespace regolith::discrepancy
