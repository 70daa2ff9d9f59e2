// Observables of triaxial tests and the recordings' conditions (see observables.hpp).
#include "discrepancy/observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/yaml_section.hpp"

namespace regolith::discrepancy {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Point noise of a series: the rms second difference / sqrt(6) (independent noise of one point
// gives Var(x[i+1] - 2 x[i] + x[i-1]) = 6 s^2; a smooth curve adds little).
double point_noise(const std::vector<double>& y) {
  if (y.size() < 5) return kNaN;
  double s = 0;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const double d = y[i + 1] - 2 * y[i] + y[i - 1];
    s += d * d;
  }
  return std::sqrt(s / double(y.size() - 2) / 6.0);
}

std::size_t window_points(const std::vector<double>& eps, double window) {
  std::size_t n = 0;
  const double end = eps.empty() ? 0 : eps.back();
  for (double e : eps)
    if (e >= end - window) ++n;
  return std::max<std::size_t>(n, 1);
}

}  // namespace

const std::vector<ObservableInfo>& triaxial_observables() {
  static const std::vector<ObservableInfo> v = {
      {"secant_modulus_pa", "initial stiffness", true},
      {"axial_strain_at_peak", "pre-peak", false},
      {"peak_deviatoric_stress_pa", "peak", true},
      {"residual_deviatoric_stress_pa", "softening / residual", true},
      {"volumetric_strain_end", "dilatancy", false},
  };
  return v;
}

const ObservableInfo* find_observable(const std::string& name) {
  for (const ObservableInfo& o : triaxial_observables())
    if (o.name == name) return &o;
  return nullptr;
}

std::map<std::string, double> curve_observables(const std::vector<double>& eps, const std::vector<double>& q,
                                                const std::vector<double>& ev, double window) {
  std::map<std::string, double> out;
  if (eps.size() < 3 || q.size() != eps.size()) return out;
  std::size_t ip = 0;
  for (std::size_t i = 1; i < q.size(); ++i)
    if (q[i] > q[ip]) ip = i;
  out["peak_deviatoric_stress_pa"] = q[ip];
  out["axial_strain_at_peak"] = eps[ip];
  const double end = eps.back();
  double sq = 0, sv = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < eps.size(); ++i)
    if (eps[i] >= end - window) {
      sq += q[i];
      if (ev.size() == eps.size()) sv += ev[i];
      ++n;
    }
  if (n) out["residual_deviatoric_stress_pa"] = sq / double(n);
  if (n && ev.size() == eps.size()) out["volumetric_strain_end"] = sv / double(n);
  // E50: first crossing of half the peak, linearly interpolated
  const double half = 0.5 * q[ip];
  for (std::size_t i = 1; i <= ip; ++i)
    if (q[i] >= half && q[i - 1] < half) {
      const double t = (half - q[i - 1]) / (q[i] - q[i - 1]);
      const double e = eps[i - 1] + t * (eps[i] - eps[i - 1]);
      if (e > 0) out["secant_modulus_pa"] = half / e;
      break;
    }
  return out;
}

std::map<std::string, double> simulated_observables(const TriaxialResult& r) {
  std::vector<double> e, q, v;
  e.push_back(0);
  q.push_back(0);
  v.push_back(0);
  for (const TriaxialPoint& p : r.curve) {
    e.push_back(p.axial_strain);
    q.push_back(p.deviatoric_stress);
    v.push_back(p.volumetric_strain);
  }
  // the window the protocol used for its residual (its own definition: 0.02 by default)
  std::map<std::string, double> out = curve_observables(e, q, v, 0.02);
  if (r.ok) {
    out["peak_deviatoric_stress_pa"] = r.peak_deviatoric_stress;
    out["axial_strain_at_peak"] = r.axial_strain_at_peak;
    out["residual_deviatoric_stress_pa"] = r.residual_deviatoric_stress;
  }
  return out;
}

std::vector<TriaxialTarget> resolve_targets(const RecordingSet& set, const TriaxialConfig& base, const TargetOptions& o,
                                            std::vector<std::string>* notes) {
  std::vector<TriaxialTarget> out;
  const std::string file = set.manifest_path;
  for (const Recording* r : set.of_test(RecordingTest::Triaxial)) {
    TriaxialTarget t;
    t.id = r->id;
    t.line = r->line;
    t.conditions = r->conditions;
    TriaxialConfig c = base;
    c.output_dir.clear();
    auto fail = [&](const std::string& key, const std::string& why) {
      throw RecordingError(file, r->line, key, "recording '" + r->id + "': " + why);
    };
    auto set_param = [&](const std::string& key, const std::string& param, double v) {
      try {
        c.set_parameter(param, v);
      } catch (const std::invalid_argument& e) {
        fail(key, "the triaxial protocol cannot simulate " + key + " = " + number_text(v, 6) + ": " + e.what());
      }
    };
    set_param("confining_stress_pa", "confining_stress", r->condition("confining_stress_pa"));
    set_param("gravity_m_s2", "gravity", r->condition("gravity_m_s2"));
    if (r->has_condition("porosity")) set_param("porosity", "porosity", r->condition("porosity"));
    if (r->has_condition("axial_strain_rate_1_s"))
      t.approximations.push_back("the recorded axial strain rate " + number_text(r->condition("axial_strain_rate_1_s"), 3) +
                                 " 1/s is replaced by the protocol's quasi-static rate (inertial number " +
                                 number_text(c.inertial_number, 2) + ")");
    // sample size (x sample_scale) and grain size (x particle_scale), height and diameter together
    if (o.sample_scale > 0 && (r->has_condition("sample_height_m") || r->has_condition("sample_diameter_m"))) {
      TriaxialConfig s = c;
      if (r->has_condition("sample_height_m")) s.height = o.sample_scale * r->condition("sample_height_m");
      if (r->has_condition("sample_diameter_m")) s.diameter = o.sample_scale * r->condition("sample_diameter_m");
      if (o.particle_scale > 0 && r->has_condition("particle_diameter_m")) {
        const double d = o.particle_scale * r->condition("particle_diameter_m");
        const double w = (s.d_max - s.d_min) / (s.d_max + s.d_min);  // keep the relative width
        s.d_min = d * (1 - w);
        s.d_max = d * (1 + w);
      }
      try {
        s.validate();
      } catch (const std::invalid_argument& e) {
        fail("sample_height_m", "the sample (x " + number_text(o.sample_scale, 3) + ") cannot be simulated: " + e.what());
      }
      c = s;
      if (o.sample_scale != 1)
        t.approximations.push_back("sample " + number_text(c.height * 1e3, 4) + " x " + number_text(c.diameter * 1e3, 4) +
                                   " mm (the recording's x " + number_text(o.sample_scale, 3) + ")");
    } else if (o.particle_scale > 0 && r->has_condition("particle_diameter_m")) {
      const double d = o.particle_scale * r->condition("particle_diameter_m");
      const double w = (c.d_max - c.d_min) / (c.d_max + c.d_min);
      TriaxialConfig s = c;
      s.d_min = d * (1 - w);
      s.d_max = d * (1 + w);
      try {
        s.validate();
      } catch (const std::invalid_argument& e) {
        fail("particle_diameter_m", "the grain size cannot be simulated: " + std::string(e.what()));
      }
      c = s;
    }
    if (o.particle_scale != 1 && r->has_condition("particle_diameter_m"))
      t.approximations.push_back("grains of the recording's d50 x " + number_text(o.particle_scale, 3));
    auto text = [&](const std::string& k) {
      auto it = r->text_conditions.find(k);
      return it == r->text_conditions.end() ? std::string() : it->second;
    };
    if (text("sample_shape") == "cuboid")
      t.approximations.push_back("a cuboid sample is simulated as the cylinder of the same height and of diameter = its side "
                                 "(the triaxial protocol has cylindrical cells only)");
    const std::string lateral = text("lateral_boundary");
    if (lateral == "rigid_platens") {
      c.lateral = "servo_cylinder";
      t.approximations.push_back("rigid lateral platens are simulated by the protocol's rigid servo-controlled cylinder");
    } else if (lateral == "membrane") {
      c.lateral = o.membrane_lateral;
    }
    // the measured observables: scalars, then what the series adds
    for (const auto& [k, v] : r->measured)
      if (find_observable(k)) {
        t.measured[k] = v;
        if (r->has_uncertainty(k)) {
          t.measured_std[k] = r->uncertainty_of(k);
          t.std_source[k] = "recording";
        }
      }
    if (r->series) {
      const RecordingSeries& s = *r->series;
      t.curve_strain = s.column("axial_strain");
      t.curve_q = s.column("deviatoric_stress_pa");
      t.curve_ev = s.column("volumetric_strain");
      // the simulation runs as far as the recording went (a little beyond, for the residual window)
      if (!t.curve_strain.empty()) {
        const double emax = *std::max_element(t.curve_strain.begin(), t.curve_strain.end());
        if (emax > 0.005) c.max_axial_strain = emax;
      }
      std::map<std::string, double> f = curve_observables(t.curve_strain, t.curve_q, t.curve_ev, c.residual_strain_window);
      const double sq = point_noise(t.curve_q), sv = point_noise(t.curve_ev);
      const double nwin = double(window_points(t.curve_strain, c.residual_strain_window));
      for (const auto& [k, v] : f) {
        if (!t.measured.count(k)) t.measured[k] = v;
        if (t.measured_std.count(k) || !std::isfinite(sq)) continue;
        double s_k = kNaN;
        if (k == "peak_deviatoric_stress_pa") s_k = sq;
        else if (k == "residual_deviatoric_stress_pa") s_k = sq / std::sqrt(nwin);
        else if (k == "secant_modulus_pa") s_k = v * sq / std::max(1e-300, 0.5 * f["peak_deviatoric_stress_pa"]);
        else if (k == "volumetric_strain_end" && std::isfinite(sv)) s_k = sv / std::sqrt(nwin);
        if (std::isfinite(s_k) && s_k > 0) {
          t.measured_std[k] = s_k;
          t.std_source[k] = "series";
        }
      }
    }
    if (t.measured.empty())
      fail("measured", "nothing to compare: no triaxial observable (" + std::string("peak_deviatoric_stress_pa, ...") +
                           ") and no series");
    for (const auto& [k, v] : t.measured) {
      if (t.measured_std.count(k)) continue;
      const ObservableInfo* info = find_observable(k);
      if (info->log_scale) {
        t.measured_std[k] = o.assumed_relative_std * std::fabs(v);
        t.std_source[k] = "assumed " + number_text(100 * o.assumed_relative_std, 3) + " %";
      } else {
        t.measured_std[k] = o.assumed_strain_std;
        t.std_source[k] = "assumed " + number_text(o.assumed_strain_std, 3);
      }
    }
    t.config = c;
    out.push_back(std::move(t));
  }
  if (out.empty()) {
    std::string tests;
    for (const Recording& r : set.recordings)
      if (tests.find(r.test_name) == std::string::npos) tests += (tests.empty() ? "" : ", ") + r.test_name;
    throw RecordingError(file, set.recordings.empty() ? 0 : set.recordings.front().line, "test",
                         "no triaxial recording (the set holds: " + (tests.empty() ? std::string("none") : tests) +
                             "); the mismatch analysis simulates triaxial recordings only");
  }
  if (notes)
    for (const std::string& w : set.warnings) notes->push_back("recording set: " + w);
  return out;
}

}  // namespace regolith::discrepancy
