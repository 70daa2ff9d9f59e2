// The mismatch analysis pipeline (see analysis.hpp and doc/mismatch.md) and its triaxial protocol
// adapter; the angle-of-repose adapter is analysis_aor.cpp's.
#include "discrepancy/analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "calibration/aor_calibration.hpp"
#include "calibration/design.hpp"
#include "calibration/regression.hpp"
#include "calibration/response_model.hpp"
#include "discrepancy/protocol.hpp"
#include "io/yaml_section.hpp"

namespace regolith::discrepancy {
namespace {

using calibration::ParameterRange;
using calibration::ParameterSpace;
using calibration::ResponseModel;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Clock = std::chrono::steady_clock;

struct Item {          // one compared number: recording j, observable o
  std::size_t j = 0;
  const ObservableInfo* o = nullptr;
  double meas = 0;     // compared units (log for stresses)
  double s_meas = 0;   // compared units
  double sigma = 0;    // combined
};

struct Run {
  std::size_t j = 0;
  Eigen::VectorXd x;   // free parameters
  std::vector<Mechanism> on;  // none: the baseline
  std::uint64_t seed = 0;
  bool ok = false;
  std::string error;
  std::map<std::string, double> obs;
  AnalysisResult::Curve curve;
};

double compared(const ObservableInfo& o, double v) {
  if (!std::isfinite(v)) return kNaN;
  if (o.log_scale) return v > 0 ? std::log(v) : kNaN;
  return v;
}
double observable_units(const ObservableInfo& o, double v) { return o.log_scale ? std::exp(v) : v; }

// ---- the triaxial protocol (resolve_targets, TriaxialConfig, the triaxial batch runner)
class TriaxialAdapter : public ProtocolAdapter {
 public:
  TriaxialAdapter(const AnalysisOptions& o, AnalysisResult& res) : o_(o) {
    const RecordingSet set = load_recording_set(o_.recording_set);
    res.manifest = set.manifest_path;
    TriaxialConfig base = o_.base;
    if (!o_.baseline_material.empty()) {
      calibration::MaterialFile mf;
      try {
        mf = calibration::read_material_yaml(o_.baseline_material);
      } catch (const std::exception& e) {
        throw std::invalid_argument("baseline material: " + std::string(e.what()));
      }
      base.material = mf.material;
      base.contact = mf.contact;
      base.particle_particle = mf.particle_particle;
      base.platen = mf.particle_wall;
      base.membrane = mf.particle_wall;
      try {
        base.validate();
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("baseline material " + o_.baseline_material + ": the triaxial protocol rejects it: " + e.what());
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
    targets_ = resolve_targets(set, base, o_.targets, &res.notes);
    for (const TriaxialTarget& t : targets_) {
      ComparedRecording c;
      c.id = t.id;
      c.line = t.line;
      c.conditions = t.conditions;
      c.measured = t.measured;
      c.measured_std = t.measured_std;
      c.approximations = t.approximations;
      c.curve = {t.curve_strain, t.curve_q, t.curve_ev};
      recs_.push_back(std::move(c));
    }
  }
  std::string protocol() const override { return "triaxial"; }
  const std::vector<ObservableInfo>& observables() const override { return triaxial_observables(); }
  const std::vector<ComparedRecording>& recordings() const override { return recs_; }
  std::string primary_condition() const override { return "confining_stress_pa"; }
  std::vector<std::pair<std::string, bool>> trend_variables() const override {
    return {{"confining_stress_pa", true}, {"gravity_m_s2", false}, {"particle_diameter_m", true}, {"porosity", false}};
  }
  std::string condition_text(std::size_t j) const override {
    return number_text(targets_[j].config.confining_stress / 1e3, 3) + " kPa";
  }
  bool bound_aware_screening() const override { return false; }
  CandidateContext context() const override {
    CandidateContext ctx;
    const TriaxialConfig& c0 = targets_.front().config;
    try {
      ctx.d50 = c0.size_distribution().d50();
    } catch (const std::exception&) {
      ctx.d50 = 0.5 * (c0.d_min + c0.d_max);
    }
    ctx.min_confining_stress = 1e300;
    for (const TriaxialTarget& t : targets_) ctx.min_confining_stress = std::min(ctx.min_confining_stress, t.config.confining_stress);
    ctx.gravity = c0.gravity;
    ctx.density = c0.material.density;
    return ctx;
  }
  std::string unavailable(const Candidate& c) const override { return c.unavailable(targets_.front().config); }
  double off_value(const Candidate& c) const override { return c.off_value(targets_.front().config); }
  CandidateRange range(const Candidate& c, const CandidateContext& ctx) const override {
    return c.range(targets_.front().config, ctx);
  }
  std::vector<SimulationOutcome> simulate(const std::vector<SimulationRequest>& batch) override {
    std::vector<SimulationOutcome> out(batch.size());
    std::vector<TriaxialConfig> configs;
    std::vector<std::size_t> valid;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const SimulationRequest& r = batch[i];
      TriaxialConfig c = targets_[r.j].config;
      try {
        for (const auto& [name, v] : r.free) c.set_parameter(name, v);
        for (const Mechanism& m : r.on) m.cand->apply_triaxial(c, m.p);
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
    const calibration::TriaxialBatchRunner runner = o_.runner ? o_.runner : threaded_triaxial_runner(o_.max_processes);
    const std::vector<TriaxialResult> res = configs.empty() ? std::vector<TriaxialResult>{} : runner(configs, {});
    for (std::size_t k = 0; k < valid.size() && k < res.size(); ++k) {
      SimulationOutcome& s = out[valid[k]];
      s.ok = res[k].ok;
      s.error = res[k].error;
      if (!s.ok) continue;
      s.obs = simulated_observables(res[k]);
      for (const TriaxialPoint& p : res[k].curve) {
        s.curve.strain.push_back(p.axial_strain);
        s.curve.q.push_back(p.deviatoric_stress);
        s.curve.ev.push_back(p.volumetric_strain);
      }
    }
    return out;
  }
  void record_winner(AnalysisResult& r, const std::vector<std::pair<std::string, double>>& free,
                     const std::vector<Mechanism>& winner) const override {
    TriaxialConfig wc = targets_.front().config;
    for (const auto& [name, v] : free) wc.set_parameter(name, v);
    for (const Mechanism& m : winner) m.cand->apply_triaxial(wc, m.p);
    r.winner_config = wc;
  }

 private:
  const AnalysisOptions& o_;
  std::vector<TriaxialTarget> targets_;
  std::vector<ComparedRecording> recs_;
};

class Pipeline {
 public:
  Pipeline(const AnalysisOptions& o, ProtocolAdapter& a) : o_(o), a_(a) {}
  AnalysisResult run(AnalysisResult res);

 private:
  void say(const std::string& s) const {
    if (o_.progress) o_.progress(s);
  }
  void load();
  std::vector<std::size_t> execute(std::vector<Run> batch, const std::string& phase);
  // models per item over space from the runs in `use`; x of a run = the free parameters, then the
  // strength of each mechanism of `dims` (its p where the run switches it on, else its off value)
  std::vector<ResponseModel> fit_models(const std::vector<std::size_t>& use, const ParameterSpace& space,
                                        const std::vector<Mechanism>& dims, std::vector<bool>& have) const;
  struct Fit {
    Eigen::VectorXd point;
    double chi2 = 0;
    std::vector<double> z;          // (meas - pred) / sigma per item (NaN: no model)
    Eigen::VectorXd lo, hi;
  };
  Fit solve(const std::vector<ResponseModel>& models, const std::vector<bool>& have, std::size_t leave_out_j,
            bool leave_out) const;
  // Shifts each item's model by a constant so that at `x` (free parameters, then the strengths of
  // the model's mechanisms) it predicts `mean`, the mean of re-runs there over all packing seeds.
  // Why: a fitted point is where that model's noisy surrogate predicts the measurements best, so
  // there the surrogate leans toward them (an optimiser's curse; on angle-of-repose piles, whose
  // angle hardly moves with friction, by about a degree, half the residual), and a chi-square or
  // AIC taken from it understates the misfit that simulations at that point show. The baseline and
  // every fitted candidate are anchored at their own answer by their own re-runs, so they are
  // compared on what the simulations do there, not on how much each surrogate flatters itself.
  void anchor(std::vector<ResponseModel>& models, const std::vector<bool>& have, const Eigen::VectorXd& x,
              const std::vector<double>& mean) const;
  // per item, the mean of `runs` (compared units; NaN: none) and, where asked, how many it averages
  std::vector<double> mean_of(const std::vector<std::size_t>& runs, std::vector<int>* counts = nullptr) const;
  // Every recording run at x (the free parameters, then any further coordinates, which are not
  // read) with `on` switched on, at every packing seed: the runs' indices.
  std::vector<std::size_t> rerun_at(const Eigen::VectorXd& x, const std::vector<Mechanism>& on, const std::string& phase);
  // z and chi-square of the models at a given point (solve() without the search)
  Fit evaluate(const std::vector<ResponseModel>& models, const std::vector<bool>& have, const Fit& at) const;
  // LOCO: per item its held-out z
  std::vector<double> heldout(const std::vector<ResponseModel>& models, const std::vector<bool>& have) const;
  std::vector<ResidualRow> residual_rows(const std::vector<std::size_t>& runs) const;
  // Re-runs against the recordings: the chi-square of their rows' z, the residuals it counts and
  // its p-value with n - (free parameters) - `added` degrees of freedom (the mechanisms' strengths).
  struct RerunChi2 {
    double chi2 = 0, p = 1;
    int n = 0;
  };
  RerunChi2 rerun_chi2(const std::vector<ResidualRow>& rows, int added) const;
  // The p-value of a chi-square over n residuals, less the free parameters and `added`.
  double chi2_p(double chi2, int n, int added) const {
    return chi_square_p_value(chi2, std::max(1, n - int(free_.size()) - added));
  }
  std::size_t index_of(const std::string& id) const {
    for (std::size_t j = 0; j < recs().size(); ++j)
      if (recs()[j].id == id) return j;
    return 0;
  }
  const std::vector<ComparedRecording>& recs() const { return a_.recordings(); }
  void locate();
  void screen_and_select();

  const AnalysisOptions& o_;
  ProtocolAdapter& a_;
  AnalysisResult res_;
  std::vector<Item> items_;
  std::vector<ParameterRange> free_;
  std::vector<Run> runs_;
  std::vector<std::uint64_t> design_seeds_, all_seeds_;
  std::map<std::string, double> scatter_;  // observable -> sim std (compared units)
  Eigen::VectorXd theta0_;                 // baseline answer
  std::vector<ResponseModel> base_models_;
  std::vector<bool> base_have_;
  std::vector<std::size_t> base_runs_, resim_runs_;
  std::vector<double> r0_;                 // residuals at theta0 (z) of the anchored surrogate
  std::vector<double> r_fit_;              // ... and of the surrogate before it was anchored
  int inverse_dof_ = 0;
};

void Pipeline::load() {
  res_.protocol = a_.protocol();
  res_.condition_name = a_.primary_condition();
  res_.observables = a_.observables();
  for (const ComparedRecording& t : recs()) {
    res_.recording_ids.push_back(t.id);
    auto c = t.conditions.find(a_.primary_condition());
    res_.confining_stresses.push_back(c == t.conditions.end() ? kNaN : c->second);
    for (const std::string& a : t.approximations) res_.approximations.push_back(t.id + ": " + a);
    res_.measured_curves.push_back(t.curve);
  }
  free_ = o_.free.empty() ? std::vector<ParameterRange>{{"friction", 0.1, 1.0}} : o_.free;
  for (const ParameterRange& p : free_) res_.free_names.push_back(p.name);
  for (std::size_t j = 0; j < recs().size(); ++j)
    for (const ObservableInfo& info : a_.observables()) {
      auto it = recs()[j].measured.find(info.name);
      if (it == recs()[j].measured.end()) continue;
      Item item;
      item.j = j;
      item.o = &info;
      item.meas = compared(info, it->second);
      if (!std::isfinite(item.meas)) continue;
      const double s = recs()[j].measured_std.at(info.name);
      item.s_meas = info.log_scale ? s / std::fabs(it->second) : s;
      // provisional simulation scatter until the re-runs say (5 % / 0.002 unless the observable names one)
      const double prov = info.provisional_sim_std > 0 ? info.provisional_sim_std : info.log_scale ? 0.05 : 0.002;
      item.sigma = std::sqrt(item.s_meas * item.s_meas + prov * prov);
      items_.push_back(item);
      res_.item_recording.push_back(recs()[j].id);
      res_.item_observable.push_back(info.name);
    }
  for (int s = 0; s < o_.design_seeds; ++s) design_seeds_.push_back(o_.seed + std::uint64_t(s));
  all_seeds_ = design_seeds_;
  for (int s = 0; s < o_.noise_seeds; ++s) all_seeds_.push_back(o_.seed + std::uint64_t(o_.design_seeds + s));
}

std::vector<std::size_t> Pipeline::execute(std::vector<Run> batch, const std::string& phase) {
  const auto t0 = Clock::now();
  std::vector<SimulationRequest> reqs;
  std::vector<std::size_t> idx;
  for (Run& r : batch) {
    SimulationRequest q;
    q.j = r.j;
    for (std::size_t i = 0; i < free_.size(); ++i) q.free.emplace_back(free_[i].name, r.x[Eigen::Index(i)]);
    q.on = r.on;
    q.seed = r.seed;
    reqs.push_back(q);
    idx.push_back(runs_.size());
    runs_.push_back(std::move(r));
  }
  say(phase + ": " + std::to_string(reqs.size()) + " simulations");
  std::vector<SimulationOutcome> out = reqs.empty() ? std::vector<SimulationOutcome>{} : a_.simulate(reqs);
  for (std::size_t k = 0; k < idx.size() && k < out.size(); ++k) {
    Run& r = runs_[idx[k]];
    r.ok = out[k].ok;
    r.error = out[k].error;
    r.obs = std::move(out[k].obs);
    r.curve = std::move(out[k].curve);
  }
  std::size_t failed = 0;
  for (std::size_t i : idx)
    if (!runs_[i].ok) {
      ++failed;
      if (failed <= 3) res_.notes.push_back(phase + ": a run failed: " + runs_[i].error.substr(0, 300));
    }
  res_.failed_runs += failed;
  res_.runs += idx.size();
  res_.timings.push_back({phase, std::chrono::duration<double>(Clock::now() - t0).count(), idx.size()});
  return idx;
}

std::vector<ResponseModel> Pipeline::fit_models(const std::vector<std::size_t>& use, const ParameterSpace& space,
                                                const std::vector<Mechanism>& dims, std::vector<bool>& have) const {
  const std::size_t k = space.size();
  std::vector<ResponseModel> models(items_.size());
  have.assign(items_.size(), false);
  for (std::size_t it = 0; it < items_.size(); ++it) {
    std::vector<Eigen::VectorXd> xs;
    std::vector<double> ys;
    for (std::size_t r : use) {
      const Run& run = runs_[r];
      if (!run.ok || run.j != items_[it].j) continue;
      auto f = run.obs.find(items_[it].o->name);
      if (f == run.obs.end()) continue;
      const double y = compared(*items_[it].o, f->second);
      if (!std::isfinite(y)) continue;
      Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k));
      for (std::size_t i = 0; i < free_.size(); ++i) x[Eigen::Index(i)] = run.x[Eigen::Index(i)];
      for (std::size_t d = 0; d < dims.size(); ++d) {
        double p = dims[d].p;  // off
        for (const Mechanism& m : run.on)
          if (m.cand == dims[d].cand) p = m.p;
        x[Eigen::Index(free_.size() + d)] = p;
      }
      xs.push_back(x);
      ys.push_back(y);
    }
    const std::size_t n = xs.size();
    std::vector<calibration::Term> terms{calibration::Term::intercept()};
    const std::size_t quad = 1 + 2 * k + k * (k - 1) / 2;
    if (n > quad) {
      for (const auto& t : calibration::candidate_terms(int(k), true, true, true)) terms.push_back(t);
    } else if (n > k + 1) {
      for (std::size_t i = 0; i < k; ++i) terms.push_back(calibration::Term::linear(int(i)));
    } else {
      continue;
    }
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
    Eigen::VectorXd Y = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (std::size_t r = 0; r < n; ++r) {
      X.row(Eigen::Index(r)) = xs[r].transpose();
      Y[Eigen::Index(r)] = ys[r];
    }
    try {
      models[it] = calibration::fit_response_model(space, X, Y, terms, calibration::Coding::Symmetric, items_[it].o->name);
      have[it] = true;
    } catch (const std::invalid_argument&) {
      // collinear (e.g. a level that failed everywhere): try the linear model
      try {
        std::vector<calibration::Term> lin{calibration::Term::intercept()};
        for (std::size_t i = 0; i < k; ++i) lin.push_back(calibration::Term::linear(int(i)));
        if (n > k + 1) {
          models[it] = calibration::fit_response_model(space, X, Y, lin, calibration::Coding::Symmetric, items_[it].o->name);
          have[it] = true;
        }
      } catch (const std::invalid_argument&) {
      }
    }
  }
  return models;
}

Pipeline::Fit Pipeline::solve(const std::vector<ResponseModel>& models, const std::vector<bool>& have, std::size_t leave_j,
                              bool leave_out) const {
  std::vector<ResponseModel> ms;
  std::vector<calibration::Target> ts;
  for (std::size_t it = 0; it < items_.size(); ++it) {
    if (!have[it] || (leave_out && items_[it].j == leave_j)) continue;
    ms.push_back(models[it]);
    ts.push_back({items_[it].meas, items_[it].sigma});
  }
  Fit f;
  f.z.assign(items_.size(), kNaN);
  if (ms.empty()) throw std::runtime_error("no response model could be fitted (too many failed runs)");
  const calibration::InverseResult inv = calibration::solve_inverse(ms, ts, o_.inverse);
  f.point = inv.point;
  f.lo = inv.lower;
  f.hi = inv.upper;
  f.chi2 = 0;
  for (std::size_t it = 0; it < items_.size(); ++it) {
    if (!have[it]) continue;
    f.z[it] = (items_[it].meas - models[it].predict(f.point)) / items_[it].sigma;
    if (!(leave_out && items_[it].j == leave_j)) f.chi2 += f.z[it] * f.z[it];
  }
  return f;
}

void Pipeline::anchor(std::vector<ResponseModel>& models, const std::vector<bool>& have, const Eigen::VectorXd& x,
                      const std::vector<double>& mean) const {
  for (std::size_t it = 0; it < items_.size() && it < mean.size(); ++it) {
    if (!have[it] || !std::isfinite(mean[it])) continue;
    const ResponseModel& m = models[it];
    const double shift = mean[it] - m.predict(x);
    if (!std::isfinite(shift)) continue;
    Eigen::VectorXd c = m.coefficients();
    bool done = false;
    for (std::size_t t = 0; t < m.terms().size(); ++t)
      if (m.terms()[t].is_intercept()) {
        c[Eigen::Index(t)] += shift;
        done = true;
      }
    if (done) models[it] = ResponseModel(m.space(), m.coding(), m.terms(), c, m.response_name());
  }
}

std::vector<double> Pipeline::mean_of(const std::vector<std::size_t>& runs, std::vector<int>* counts) const {
  std::vector<double> mean(items_.size(), kNaN);
  if (counts) counts->assign(items_.size(), 0);
  for (std::size_t it = 0; it < items_.size(); ++it) {
    double sum = 0;
    int n = 0;
    for (std::size_t r : runs) {
      const Run& run = runs_[r];
      if (!run.ok || run.j != items_[it].j) continue;
      const auto f = run.obs.find(items_[it].o->name);
      if (f == run.obs.end()) continue;
      const double y = compared(*items_[it].o, f->second);
      if (!std::isfinite(y)) continue;
      sum += y;
      ++n;
    }
    if (n) mean[it] = sum / n;
    if (counts) (*counts)[it] = n;
  }
  return mean;
}

std::vector<std::size_t> Pipeline::rerun_at(const Eigen::VectorXd& x, const std::vector<Mechanism>& on,
                                            const std::string& phase) {
  std::vector<Run> batch;
  for (std::size_t j = 0; j < recs().size(); ++j)
    for (std::uint64_t seed : all_seeds_) {
      Run run;
      run.j = j;
      run.x = x.head(Eigen::Index(free_.size()));
      run.on = on;
      run.seed = seed;
      batch.push_back(run);
    }
  return execute(batch, phase);
}

Pipeline::Fit Pipeline::evaluate(const std::vector<ResponseModel>& models, const std::vector<bool>& have,
                                 const Fit& at) const {
  Fit f = at;
  f.z.assign(items_.size(), kNaN);
  f.chi2 = 0;
  for (std::size_t it = 0; it < items_.size(); ++it) {
    if (!have[it]) continue;
    f.z[it] = (items_[it].meas - models[it].predict(f.point)) / items_[it].sigma;
    f.chi2 += f.z[it] * f.z[it];
  }
  return f;
}

std::vector<double> Pipeline::heldout(const std::vector<ResponseModel>& models, const std::vector<bool>& have) const {
  std::vector<double> z(items_.size(), kNaN);
  for (std::size_t j = 0; j < recs().size(); ++j) {
    const Fit f = solve(models, have, j, true);
    for (std::size_t it = 0; it < items_.size(); ++it)
      if (items_[it].j == j) z[it] = f.z[it];
  }
  return z;
}

double rms(const std::vector<double>& z) {
  double s = 0;
  int n = 0;
  for (double v : z)
    if (std::isfinite(v)) {
      s += v * v;
      ++n;
    }
  return n ? std::sqrt(s / n) : kNaN;
}
double sum_sq(const std::vector<double>& z) {
  double s = 0;
  for (double v : z)
    if (std::isfinite(v)) s += v * v;
  return s;
}

Pipeline::RerunChi2 Pipeline::rerun_chi2(const std::vector<ResidualRow>& rows, int added) const {
  RerunChi2 c;
  for (const ResidualRow& row : rows)
    if (std::isfinite(row.z)) c.chi2 += row.z * row.z, ++c.n;
  c.p = chi2_p(c.chi2, c.n, added);
  return c;
}

std::vector<ResidualRow> Pipeline::residual_rows(const std::vector<std::size_t>& runs) const {
  std::vector<ResidualRow> rows;
  std::vector<int> counts;
  const std::vector<double> means = mean_of(runs, &counts);
  for (std::size_t it = 0; it < items_.size(); ++it) {
    const Item& item = items_[it];
    const int n = counts[it];
    ResidualRow row;
    row.recording = recs()[item.j].id;
    row.observable = item.o->name;
    row.part = item.o->part;
    const auto cond = recs()[item.j].conditions.find(a_.primary_condition());
    row.condition = cond == recs()[item.j].conditions.end() ? kNaN : cond->second;
    row.measured = observable_units(*item.o, item.meas);
    if (!n) {
      row.simulated = row.z = row.sigma = kNaN;
    } else {
      const double mean = means[it];
      const double ss = scatter_.count(item.o->name) ? scatter_.at(item.o->name) : 0.0;
      row.sigma = std::sqrt(item.s_meas * item.s_meas + ss * ss * (1 + 1.0 / n));
      row.simulated = observable_units(*item.o, mean);
      row.z = (item.meas - mean) / row.sigma;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

// The rest of the pipeline (locate, screen, select, refit) is in analysis_select.cpp; both files
// share the Pipeline class through this translation unit's include of it.
}  // namespace regolith::discrepancy

#include "discrepancy/analysis_select.inc"
