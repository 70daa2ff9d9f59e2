// Pieces of the mismatch analysis that are not the pipeline itself: the option checks, the
// threaded batch runner and the chi-square tail.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>
#include <thread>

#include "discrepancy/analysis.hpp"
#include "io/yaml_section.hpp"

namespace regolith::discrepancy {
namespace {

// Regularised lower incomplete gamma P(a, x) by its series (x < a + 1) and upper Q by Lentz's
// continued fraction otherwise (Numerical Recipes 6.2).
double gamma_p_series(double a, double x) {
  double sum = 1.0 / a, del = sum, ap = a;
  for (int n = 0; n < 1000; ++n) {
    ap += 1;
    del *= x / ap;
    sum += del;
    if (std::fabs(del) < std::fabs(sum) * 1e-15) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}
double gamma_q_fraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double chi_square_p_value(double x, int dof) {
  if (dof <= 0) return x > 0 ? 0.0 : 1.0;
  if (!(x > 0)) return 1.0;
  const double a = 0.5 * dof, h = 0.5 * x;
  return h < a + 1 ? 1.0 - gamma_p_series(a, h) : gamma_q_fraction(a, h);
}

calibration::TriaxialBatchRunner threaded_triaxial_runner(int threads) {
  return [threads](const std::vector<TriaxialConfig>& configs, const TriaxialBatchProgressFn& progress) {
    std::vector<TriaxialResult> out(configs.size());
    int n = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    n = std::max(1, std::min<int>(n, int(configs.size())));
    std::atomic<std::size_t> next{0};
    auto work = [&]() {
      for (std::size_t i = next++; i < configs.size(); i = next++) {
        TriaxialProgressFn p;
        if (progress) p = [&progress, i](const TriaxialProgress& a) { progress(i, a); };
        try {
          configs[i].validate();
          out[i] = run_triaxial(configs[i], p);  // never throws for a failed run
        } catch (const std::exception& e) {
          out[i].ok = false;
          out[i].error = e.what();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return out;
  };
}

calibration::AorBatchRunner threaded_aor_runner(int threads) {
  return [threads](const std::vector<AorConfig>& configs, const AorBatchProgressFn& progress) {
    std::vector<AorResult> out(configs.size());
    int n = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    n = std::max(1, std::min<int>(n, int(configs.size())));
    std::atomic<std::size_t> next{0};
    auto work = [&]() {
      for (std::size_t i = next++; i < configs.size(); i = next++) {
        AorProgressFn p;
        if (progress) p = [&progress, i](const AorProgress& a) { progress(i, a); };
        try {
          configs[i].validate();
          out[i] = run_angle_of_repose(configs[i], p);  // a failed run comes back with ok = false
        } catch (const std::exception& e) {
          out[i].ok = false;
          out[i].error = e.what();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return out;
  };
}

namespace {

// The options' checks that do not depend on the protocol.
void validate_common(const AnalysisOptions& o) {
  if (o.recording_set.empty()) throw std::invalid_argument("recording_set: empty (a folder or manifest.yaml is needed)");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < o.candidates.size(); ++i) {
    const std::string& c = o.candidates[i];
    if (!find_candidate(c))
      throw std::invalid_argument("candidates[" + std::to_string(i) + "]: unknown mechanism '" + c + "'; known: " +
                                  candidate_names());
    if (!seen.insert(c).second) throw std::invalid_argument("candidates[" + std::to_string(i) + "]: '" + c + "' given twice");
  }
  if (o.baseline_levels < 3) throw std::invalid_argument("baseline_levels: " + std::to_string(o.baseline_levels) + " (needs >= 3)");
  if (o.design_seeds < 1) throw std::invalid_argument("design_seeds: " + std::to_string(o.design_seeds) + " (needs >= 1)");
  if (o.noise_seeds < 1) throw std::invalid_argument("noise_seeds: " + std::to_string(o.noise_seeds) + " (needs >= 1)");
  if (o.max_fits < 0) throw std::invalid_argument("max_fits: negative");
  if (!(o.alpha > 0 && o.alpha < 1)) throw std::invalid_argument("alpha: " + number_text(o.alpha, 6) + " (needs (0, 1))");
  if (!(o.min_aic_gain >= 0)) throw std::invalid_argument("min_aic_gain: must be >= 0");
  if (o.max_processes < 0) throw std::invalid_argument("max_processes: negative");
}

}  // namespace

void AnalysisOptions::validate_aor() const {
  validate_common(*this);
  std::set<std::string> fseen;
  for (std::size_t i = 0; i < free.size(); ++i) {
    const calibration::ParameterRange& p = free[i];
    const std::string label = "free[" + std::to_string(i) + "] '" + p.name + "'";
    const auto names = AorConfig::parameter_names();
    if (std::find(names.begin(), names.end(), p.name) == names.end())
      throw std::invalid_argument(label + ": unknown parameter of the angle-of-repose protocol");
    if (p.name == "gravity" || p.name == "d50" || p.name == "particles")
      throw std::invalid_argument(label + ": a condition of the recordings or of the protocol, not a parameter");
    if (!fseen.insert(p.name).second) throw std::invalid_argument(label + ": given twice");
    if (!(std::isfinite(p.lo) && std::isfinite(p.hi) && p.lo < p.hi))
      throw std::invalid_argument(label + ": needs finite lo < hi (" + number_text(p.lo, 6) + ", " + number_text(p.hi, 6) + ")");
    for (double v : {p.lo, p.hi}) {
      AorConfig c = aor_base;
      try {
        c.set_parameter(p.name, v);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(label + ": " + number_text(v, 6) + " rejected: " + e.what());
      }
    }
  }
  if (!(assumed_angle_std_deg > 0)) throw std::invalid_argument("assumed_angle_std_deg: must be > 0");
  try {
    aor_base.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("aor_base: ") + e.what());
  }
}

void AnalysisOptions::validate() const {
  validate_common(*this);
  std::set<std::string> fseen;
  for (std::size_t i = 0; i < free.size(); ++i) {
    const calibration::ParameterRange& p = free[i];
    const std::string label = "free[" + std::to_string(i) + "] '" + p.name + "'";
    bool known = false;
    for (const std::string& n : TriaxialConfig::parameter_names()) known = known || n == p.name;
    if (!known) throw std::invalid_argument(label + ": unknown parameter");
    if (p.name == "confining_stress" || p.name == "gravity")
      throw std::invalid_argument(label + ": a condition of the recordings, not a parameter");
    if (!fseen.insert(p.name).second) throw std::invalid_argument(label + ": given twice");
    if (!(std::isfinite(p.lo) && std::isfinite(p.hi) && p.lo < p.hi))
      throw std::invalid_argument(label + ": needs finite lo < hi (" + number_text(p.lo, 6) + ", " + number_text(p.hi, 6) + ")");
    for (double v : {p.lo, p.hi}) {
      TriaxialConfig c = base;
      try {
        c.set_parameter(p.name, v);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(label + ": " + number_text(v, 6) + " rejected: " + e.what());
      }
    }
  }
  if (!(targets.sample_scale >= 0 && targets.sample_scale <= 1))
    throw std::invalid_argument("sample_scale: " + number_text(targets.sample_scale, 6) + " (needs [0, 1])");
  if (!(targets.particle_scale >= 0)) throw std::invalid_argument("particle_scale: negative");
  if (!(targets.assumed_relative_std > 0)) throw std::invalid_argument("assumed_relative_std: must be > 0");
  try {
    base.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("base: ") + e.what());
  }
}

}  // namespace regolith::discrepancy
