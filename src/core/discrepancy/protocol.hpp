#pragma once
// What the mismatch analysis' pipeline (analysis.cpp) needs from a test protocol, so that one
// pipeline serves every protocol the analysis simulates (triaxial, angle of repose): the
// recordings at their own conditions, the observables, how a candidate is switched on and its
// range, and a batch of simulations. Internal to src/core/discrepancy (the public entry points are
// analysis.hpp's).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "discrepancy/analysis.hpp"

namespace regolith::discrepancy {

// One recording as the pipeline compares it, whatever its test.
struct ComparedRecording {
  std::string id;
  int line = 0;
  std::map<std::string, double> conditions;    // as recorded (FORMAT.md names)
  std::map<std::string, double> measured;      // observable -> value
  std::map<std::string, double> measured_std;  // observable -> one sigma, observable units
  std::vector<std::string> approximations;
  AnalysisResult::Curve curve;                 // the measured series for the plots (may be empty)
};

// A candidate switched on at strength p.
struct Mechanism {
  const Candidate* cand = nullptr;
  double p = 0;
};

// One simulation the pipeline asks for: recording j's configuration with the free parameters set,
// the mechanisms switched on (none: the baseline; two: a candidate pair), a packing seed.
struct SimulationRequest {
  std::size_t j = 0;
  std::vector<std::pair<std::string, double>> free;
  std::vector<Mechanism> on;
  std::uint64_t seed = 0;
};

struct SimulationOutcome {
  bool ok = false;
  std::string error;
  std::map<std::string, double> obs;
  AnalysisResult::Curve curve;
};

class ProtocolAdapter {
 public:
  virtual ~ProtocolAdapter() = default;
  virtual std::string protocol() const = 0;  // triaxial | angle_of_repose
  virtual const std::vector<ObservableInfo>& observables() const = 0;
  virtual const std::vector<ComparedRecording>& recordings() const = 0;
  // The condition a residual row carries (ResidualRow::condition, residuals.csv's column).
  virtual std::string primary_condition() const = 0;
  // The condition variables the locate step correlates z with (log: correlate with the logarithm).
  virtual std::vector<std::pair<std::string, bool>> trend_variables() const = 0;
  // How a recording's conditions read in the locate sentence, e.g. "5 kPa", "1.62 m/s^2, d50 2 mm".
  virtual std::string condition_text(std::size_t j) const = 0;
  // true: a free parameter at a bound of its range is not projected out of the screening
  // signatures (see analysis_select.inc).
  virtual bool bound_aware_screening() const = 0;
  virtual CandidateContext context() const = 0;
  virtual std::string unavailable(const Candidate& c) const = 0;  // "" = can be switched on
  virtual double off_value(const Candidate& c) const = 0;
  virtual CandidateRange range(const Candidate& c, const CandidateContext& ctx) const = 0;
  // One outcome per request, in order; a request whose configuration the protocol rejects gets
  // ok = false and the reason (it does not throw for one bad run).
  virtual std::vector<SimulationOutcome> simulate(const std::vector<SimulationRequest>& batch) = 0;
  // The winner's configuration (one candidate or a pair) at the first recording's conditions into
  // the result (material.yaml).
  virtual void record_winner(AnalysisResult& r, const std::vector<std::pair<std::string, double>>& free,
                             const std::vector<Mechanism>& winner) const = 0;
};

// The pipeline of analysis.cpp on any adapter (analyse_triaxial and analyse_angle_of_repose call it
// with theirs; the unit tests with an analytic one). res carries what the adapter filled in.
AnalysisResult run_analysis(const AnalysisOptions& o, ProtocolAdapter& a, AnalysisResult res);

// The angle-of-repose adapter (analysis_aor.cpp): loads the set and the baseline material,
// resolves the angle_of_repose recordings (RecordingError, std::invalid_argument as
// analyse_angle_of_repose documents) and fills res's manifest, material, approximations, notes.
std::unique_ptr<ProtocolAdapter> make_aor_adapter(const AnalysisOptions& o, AnalysisResult& res);

}  // namespace regolith::discrepancy
