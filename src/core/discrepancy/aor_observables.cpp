// The angle-of-repose side of the mismatch analysis' observables (see aor_observables.hpp).
#include "discrepancy/aor_observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "calibration/aor_calibration.hpp"
#include "io/yaml_section.hpp"

namespace regolith::discrepancy {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The angle of a measured surface profile: least squares of height on radius over the middle of
// the pile's height (20-80 %: the tip and the foot are the impact zone and the plate's run-out),
// and its standard error. NaN when fewer than 5 points fall in the band.
std::pair<double, double> profile_angle(const std::vector<double>& r, const std::vector<double>& h) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (h.empty()) return {nan, nan};
  const double hmax = *std::max_element(h.begin(), h.end());
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < r.size() && i < h.size(); ++i)
    if (h[i] >= 0.2 * hmax && h[i] <= 0.8 * hmax) pts.emplace_back(std::fabs(r[i]), h[i]);
  const double n = double(pts.size());
  if (pts.size() < 5) return {nan, nan};
  double sx = 0, sy = 0;
  for (auto& [x, y] : pts) {
    sx += x;
    sy += y;
  }
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (auto& [x, y] : pts) {
    sxx += (x - mx) * (x - mx);
    sxy += (x - mx) * (y - my);
  }
  if (!(sxx > 0)) return {nan, nan};
  const double b = sxy / sxx, a = my - b * mx;
  double ss = 0;
  for (auto& [x, y] : pts) ss += (y - a - b * x) * (y - a - b * x);
  const double se_b = std::sqrt(ss / (n - 2) / sxx);
  // d(atan |b|)/db = 1 / (1 + b^2)
  return {std::atan(std::fabs(b)) * 180 / kPi, se_b / (1 + b * b) * 180 / kPi};
}

}  // namespace

const std::vector<ObservableInfo>& aor_observables() {
  static const std::vector<ObservableInfo> v = {{"angle_of_repose_deg", "slope", false, 1.0}};
  return v;
}

std::map<std::string, double> simulated_aor_observables(const AorResult& r) {
  std::map<std::string, double> out;
  if (r.ok && std::isfinite(r.angle_deg)) out["angle_of_repose_deg"] = r.angle_deg;
  return out;
}

std::vector<AorRecordingTarget> resolve_aor_recordings(const RecordingSet& set, const AorConfig& base, double assumed_std,
                                                       std::vector<std::string>* notes) {
  std::vector<AorRecordingTarget> out;
  const std::string file = set.manifest_path;
  for (const Recording* r : set.of_test(RecordingTest::AngleOfRepose)) {
    AorRecordingTarget t;
    t.id = r->id;
    t.line = r->line;
    t.conditions = r->conditions;
    auto fail = [&](const std::string& key, const std::string& why) {
      throw RecordingError(file, r->line, key, "recording '" + r->id + "': " + why);
    };
    // the measured angle: the scalar, else the series' slope
    if (r->series && r->series->has_column("radius_m") && r->series->has_column("height_m")) {
      t.profile_radius = r->series->column("radius_m");
      t.profile_height = r->series->column("height_m");
    }
    if (r->has_measured("angle_of_repose_deg")) {
      t.measured["angle_of_repose_deg"] = r->measured_value("angle_of_repose_deg");
      if (r->has_uncertainty("angle_of_repose_deg") && r->uncertainty_of("angle_of_repose_deg") > 0) {
        t.measured_std["angle_of_repose_deg"] = r->uncertainty_of("angle_of_repose_deg");
        t.std_source["angle_of_repose_deg"] = "recording";
      }
    } else {
      const auto [angle, se] = profile_angle(t.profile_radius, t.profile_height);
      if (!std::isfinite(angle))
        fail("measured", "nothing to compare: no angle_of_repose_deg and no series with 5 surface points in the middle "
                         "of the pile's height");
      t.measured["angle_of_repose_deg"] = angle;
      if (std::isfinite(se) && se > 0) {
        t.measured_std["angle_of_repose_deg"] = se;
        t.std_source["angle_of_repose_deg"] = "series";
      }
      t.approximations.push_back("the angle is the slope of the recorded profile between 20 and 80 % of the pile's "
                                 "height (no angle_of_repose_deg given)");
    }
    if (!t.measured_std.count("angle_of_repose_deg")) {
      t.measured_std["angle_of_repose_deg"] = assumed_std;
      t.std_source["angle_of_repose_deg"] = "assumed " + number_text(assumed_std, 3) + " deg";
    }
    // the conditions, as the AoR calibration applies them
    calibration::AorCalibrationOptions co;
    co.base = base;
    co.recording_set = file;
    co.recording_id = r->id;
    co.target_std_deg = assumed_std;
    calibration::AorTarget at;
    try {
      at = calibration::resolve_aor_target(co);
    } catch (const std::invalid_argument& e) {
      // "recording_set: recording 'id' condition KEY rejected: ..."
      const std::string m = e.what();
      std::string key = "conditions";
      const auto k = m.find(" condition ");
      if (k != std::string::npos) key = m.substr(k + 11, m.find(' ', k + 11) - (k + 11));
      fail(key, "the angle-of-repose protocol cannot simulate it: " + m);
    }
    AorConfig c = at.base;
    for (const std::string& w : at.warnings)
      if (w.rfind("recording set:", 0) != 0 && w.find("has no angle_of_repose_deg_std") == std::string::npos)
        t.approximations.push_back(w);
    auto apply = [&](const std::string& key, auto&& f) {
      if (!r->has_condition(key)) return;
      AorConfig s = c;
      f(s, r->condition(key));
      try {
        s.validate();
      } catch (const std::invalid_argument& e) {
        fail(key, "the angle-of-repose protocol cannot simulate " + key + " = " + number_text(r->condition(key), 6) + ": " +
                      e.what());
      }
      c = s;
    };
    apply("cylinder_diameter_m", [](AorConfig& s, double v) { s.cylinder_diameter = v; });
    apply("lift_speed_m_s", [](AorConfig& s, double v) { s.lift_speed = v; });
    const auto plate = r->text_conditions.find("plate");
    if (plate != r->text_conditions.end())
      t.approximations.push_back("the recorded plate (" + plate->second + ") is simulated with the baseline's particle-wall "
                                 "friction " + number_text(c.particle_wall.friction, 3));
    if (!r->has_condition("particle_diameter_m"))
      t.approximations.push_back("no particle_diameter_m recorded: the protocol's d50 " + number_text(c.d50 * 1e3, 3) +
                                 " mm is used");
    c.output_dir.clear();
    t.config = c;
    out.push_back(std::move(t));
  }
  if (out.empty()) {
    std::string tests;
    for (const Recording& r : set.recordings)
      if (tests.find(r.test_name) == std::string::npos) tests += (tests.empty() ? "" : ", ") + r.test_name;
    throw RecordingError(file, set.recordings.empty() ? 0 : set.recordings.front().line, "test",
                         "no angle_of_repose recording (the set holds: " + (tests.empty() ? std::string("none") : tests) +
                             ")");
  }
  if (notes)
    for (const std::string& w : set.warnings) notes->push_back("recording set: " + w);
  return out;
}

}  // namespace regolith::discrepancy
