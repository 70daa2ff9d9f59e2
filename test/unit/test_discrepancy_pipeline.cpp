// The mismatch analysis' selection logic on an analytic protocol (no DEM): the pipeline of
// analysis.cpp run over an adapter whose "simulation" is a closed-form response with a known
// effect for each mechanism, so the right answer is known exactly and each case runs in well under
// a second. It checks what the DEM tests cannot afford to check at many noise draws: a null set gives
// "nothing missing", one concealed mechanism is named with its strength and no pair is preferred
// to it, and two concealed mechanisms at once are named as a pair with both strengths.
//
// The response (two observables per recording, six confining stresses s_j = 5 .. 160 kPa, u_j =
// s_min / s_j, l_j = ln(s_j / s_min)): with friction mu, adhesion gamma (0..1), rolling friction
// rho (0..0.6), a stiffness factor k (0.25..4) and a damping value (no effect):
//   y_peak    = 0.8 mu + 0.6 gamma u_j + 0.5 rho                 + 0.05 ln k
//   y_modulus = 0.2 mu + 0.1 gamma u_j + 1.0 rho (1 + 0.3 l_j)    + 0.40 ln k
// Adhesion acts at low stress, rolling resistance grows with stress, the stiffness moves the
// modulus alike everywhere: three signatures none of which friction can mimic alone. The
// simulation's own scatter (a packing seed) is a deterministic hash of the seed, 0.01; the
// measurement noise is Gaussian with the stated std.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "discrepancy/analysis.hpp"
#include "discrepancy/protocol.hpp"

namespace {

using namespace regolith::discrepancy;

struct Truth {
  double mu = 0.5, gamma = 0, rho = 0, k = 1;
};

const std::vector<ObservableInfo>& test_observables() {
  static const std::vector<ObservableInfo> o = {{"peak", "peak", false, 0.01}, {"modulus", "initial stiffness", false, 0.01}};
  return o;
}

double response(int obs, double s, double smin, const Truth& t) {
  const double u = smin / s, l = std::log(s / smin);
  if (obs == 0) return 0.8 * t.mu + 0.6 * t.gamma * u + 0.5 * t.rho + 0.05 * std::log(t.k);
  return 0.2 * t.mu + 0.1 * t.gamma * u + 1.0 * t.rho * (1 + 0.3 * l) + 0.40 * std::log(t.k);
}

// A packing seed's scatter: a fixed pseudo-random number per (seed, recording, observable).
double packing(std::uint64_t seed, std::size_t j, int obs) {
  std::mt19937_64 g(seed * 1000003ULL + j * 101ULL + std::uint64_t(obs));
  std::normal_distribution<double> n(0.0, 0.01);
  return n(g);
}

class AnalyticAdapter : public ProtocolAdapter {
 public:
  AnalyticAdapter(const Truth& truth, double noise, std::uint64_t noise_seed) {
    std::mt19937_64 g(noise_seed);
    std::normal_distribution<double> n(0.0, noise);
    for (std::size_t j = 0; j < stresses_.size(); ++j) {
      ComparedRecording r;
      r.id = "s" + std::to_string(j);
      r.line = int(j) + 1;
      r.conditions["confining_stress_pa"] = stresses_[j];
      for (int o = 0; o < 2; ++o) {
        const std::string& name = test_observables()[std::size_t(o)].name;
        // the recording is one packing of the truth (seed 7), plus measurement noise
        r.measured[name] = response(o, stresses_[j], stresses_.front(), truth) + packing(7, j, o) + n(g);
        r.measured_std[name] = noise;
      }
      recs_.push_back(r);
    }
  }
  std::string protocol() const override { return "analytic"; }
  const std::vector<ObservableInfo>& observables() const override { return test_observables(); }
  const std::vector<ComparedRecording>& recordings() const override { return recs_; }
  std::string primary_condition() const override { return "confining_stress_pa"; }
  std::vector<std::pair<std::string, bool>> trend_variables() const override { return {{"confining_stress_pa", true}}; }
  std::string condition_text(std::size_t j) const override { return std::to_string(int(stresses_[j] / 1e3)) + " kPa"; }
  bool bound_aware_screening() const override { return false; }
  CandidateContext context() const override { return {}; }
  std::string unavailable(const Candidate& c) const override {
    for (const char* n : {"adhesion", "rolling_resistance", "stiffness", "damping"})
      if (c.name == n) return "";
    return "not in the analytic protocol";
  }
  double off_value(const Candidate& c) const override { return c.name == "stiffness" ? 1.0 : c.name == "damping" ? 0.5 : 0.0; }
  CandidateRange range(const Candidate& c, const CandidateContext&) const override {
    if (c.name == "adhesion") return {0, 1};
    if (c.name == "rolling_resistance") return {0, 0.6};
    if (c.name == "stiffness") return {0.25, 4};
    return {0.1, 0.95};
  }
  std::vector<SimulationOutcome> simulate(const std::vector<SimulationRequest>& batch) override {
    std::vector<SimulationOutcome> out;
    for (const SimulationRequest& q : batch) {
      Truth t;
      for (const auto& [name, v] : q.free)
        if (name == "friction") t.mu = v;
      for (const Mechanism& m : q.on) {
        if (m.cand->name == "adhesion") t.gamma = m.p;
        if (m.cand->name == "rolling_resistance") t.rho = m.p;
        if (m.cand->name == "stiffness") t.k = m.p;
      }
      SimulationOutcome s;
      s.ok = true;
      for (int o = 0; o < 2; ++o)
        s.obs[test_observables()[std::size_t(o)].name] = response(o, stresses_[q.j], stresses_.front(), t) + packing(q.seed, q.j, o);
      out.push_back(s);
      ++simulations;
    }
    return out;
  }
  void record_winner(AnalysisResult& r, const std::vector<std::pair<std::string, double>>&,
                     const std::vector<Mechanism>& winner) const override {
    recorded = winner.size();
    r.notes.push_back("recorded");
  }
  std::size_t simulations = 0;
  mutable std::size_t recorded = 0;

 private:
  std::vector<double> stresses_{5e3, 10e3, 20e3, 40e3, 80e3, 160e3};
  std::vector<ComparedRecording> recs_;
};

AnalysisOptions options() {
  AnalysisOptions o;
  o.candidates = {"adhesion", "rolling_resistance", "stiffness", "damping"};
  o.seed = 301;
  return o;
}

double strength_of(const AnalysisResult& r, const std::string& name) {
  for (std::size_t i = 0; i < r.winner_members.size(); ++i)
    if (r.winner_members[i] == name) return r.winner_strengths[i];
  return std::nan("");
}

// The ranking as a failure message reads it.
std::string ranking(const AnalysisResult& r) {
  std::string s = r.sentence + "\n" + r.conclusion + "\nbaseline friction " + std::to_string(r.free_values[0]) + " chi2 " +
                  std::to_string(r.baseline_chi2) + " heldout rms " + std::to_string(r.baseline_heldout_rms) + "\n";
  for (const CandidateOutcome& c : r.candidates) {
    s += c.name + " " + c.status + " gain " + std::to_string(c.screening_gain) + " strength " + std::to_string(c.strength);
    for (double v : c.strengths) s += " " + std::to_string(v);
    s += " [" + std::to_string(c.strength_lo) + ", " + std::to_string(c.strength_hi) + "] chi2 " + std::to_string(c.chi2) + " aic " +
         std::to_string(c.aic) + " heldout rms " + std::to_string(c.heldout_rms) + " " + c.why + "\n";
  }
  for (const std::string& n : r.notes) s += "note: " + n + "\n";
  return s;
}

const CandidateOutcome* find(const AnalysisResult& r, const std::string& name) {
  for (const CandidateOutcome& c : r.candidates)
    if (c.name == name) return &c;
  return nullptr;
}

TEST(DiscrepancyPipeline, NullSetSaysNothingIsMissing) {
  for (std::uint64_t ns : {11u, 12u, 13u}) {
    AnalyticAdapter a(Truth{}, 0.02, ns);
    const AnalysisResult r = run_analysis(options(), a, AnalysisResult{});
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.verdict, "nothing_missing") << "noise seed " << ns << ": " << r.conclusion;
    EXPECT_TRUE(r.winner.empty());
    EXPECT_NEAR(r.free_values[0], 0.5, 0.05) << "friction recalibrated on the null set";
  }
}

TEST(DiscrepancyPipeline, OneMechanismIsNamedAloneWithItsStrength) {
  for (std::uint64_t ns : {21u, 22u}) {
    Truth t;
    t.gamma = 0.5;
    AnalyticAdapter a(t, 0.02, ns);
    const AnalysisResult r = run_analysis(options(), a, AnalysisResult{});
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.verdict, "adhesion") << "noise seed " << ns << ": " << r.conclusion;
    ASSERT_EQ(r.winner_members.size(), 1u);
    EXPECT_NEAR(strength_of(r, "adhesion"), 0.5, 0.125);
    EXPECT_NEAR(r.winner_free_values[0], 0.5, 0.1);
    // re-simulated, the winner reproduces the set within noise (12 residuals); held out, it
    // predicts better than the baseline (leaving out the 5 kPa recording, where adhesion acts
    // most, is an extrapolation: no 3x here)
    EXPECT_LT(r.after_chi2, 30.0) << ranking(r);
    EXPECT_LT(r.after_heldout_rms, r.baseline_heldout_rms) << ranking(r);
    EXPECT_EQ(a.recorded, 1u);
    // a pair is not fitted when one mechanism brings the set within noise
    for (const CandidateOutcome& c : r.candidates) EXPECT_TRUE(c.members.empty()) << c.name << ": " << c.why;
  }
}

TEST(DiscrepancyPipeline, TwoMechanismsAreNamedAsAPair) {
  for (std::uint64_t ns : {31u, 32u}) {
    Truth t;
    t.gamma = 0.5;
    t.rho = 0.3;
    AnalyticAdapter a(t, 0.02, ns);
    const AnalysisResult r = run_analysis(options(), a, AnalysisResult{});
    ASSERT_TRUE(r.ok);
    ASSERT_EQ(r.winner_members.size(), 2u) << "noise seed " << ns << ": " << ranking(r);
    EXPECT_NEAR(strength_of(r, "adhesion"), 0.5, 0.125) << r.conclusion;
    EXPECT_NEAR(strength_of(r, "rolling_resistance"), 0.3, 0.075) << r.conclusion;
    EXPECT_NE(r.winner.find('+'), std::string::npos);
    EXPECT_EQ(a.recorded, 2u);
    // the pair's first member is the best single candidate, fitted alone and beaten by the pair
    const CandidateOutcome* alone = find(r, r.winner_members[0]);
    ASSERT_NE(alone, nullptr);
    EXPECT_TRUE(alone->fitted);
    EXPECT_GT(alone->aic, r.candidates.front().aic + 6) << ranking(r);
    EXPECT_LT(r.after_chi2, 30.0) << ranking(r);
    EXPECT_LT(r.after_heldout_rms * 2, r.baseline_heldout_rms) << ranking(r);
    EXPECT_NE(r.conclusion.find(" and "), std::string::npos) << r.conclusion;
  }
}

TEST(DiscrepancyPipeline, PairsCanBeSwitchedOff) {
  Truth t;
  t.gamma = 0.5;
  t.rho = 0.3;
  AnalyticAdapter a(t, 0.02, 31);
  AnalysisOptions o = options();
  o.fit_pairs = false;
  const AnalysisResult r = run_analysis(o, a, AnalysisResult{});
  ASSERT_TRUE(r.ok);
  for (const CandidateOutcome& c : r.candidates) EXPECT_TRUE(c.members.empty()) << c.name;
  EXPECT_LE(r.winner_members.size(), 1u);
}

}  // namespace
