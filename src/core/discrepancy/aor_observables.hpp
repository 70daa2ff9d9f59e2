#pragma once
// What the mismatch analysis compares for an angle-of-repose set: the angle of the pile (the one
// observable the recordings carry and that a few-hundred-grain pile gives robustly; the pile's
// height or the scatter between its flanks depend on the grain count and the section sampling
// more than on the physics), read the same way from a recording and from a simulated AorResult,
// and the recordings' conditions turned into AoR protocol configurations.
#include <map>
#include <string>
#include <vector>

#include "discrepancy/observables.hpp"
#include "io/recordings.hpp"
#include "protocols/angle_of_repose.hpp"

namespace regolith::discrepancy {

// angle_of_repose_deg (slope of the pile; compared in degrees).
const std::vector<ObservableInfo>& aor_observables();

// Of a simulated pile: the angle (the measurement's mean over the fitted flanks).
std::map<std::string, double> simulated_aor_observables(const AorResult& r);

// One angle_of_repose recording as the analysis sees it.
struct AorRecordingTarget {
  std::string id;
  int line = 0;                                    // manifest line
  std::map<std::string, double> conditions;       // gravity_m_s2, particle_diameter_m, ... as recorded
  std::map<std::string, double> measured;         // angle_of_repose_deg (the scalar, else from the series)
  std::map<std::string, double> measured_std;     // one sigma, degrees
  std::map<std::string, std::string> std_source;  // "recording", "series" or "assumed ..."
  std::vector<double> profile_radius, profile_height;  // the measured surface points (empty without)
  AorConfig config;                               // the baseline at this recording's conditions
  std::vector<std::string> approximations;        // what the protocol could not reproduce exactly
};

// Every angle_of_repose recording of the set at its conditions on a copy of base: gravity, method,
// grain size and the funnel's geometry through calibration::resolve_aor_target (the AoR
// calibration's own reading of a recording), plus cylinder_diameter_m and lift_speed_m_s. Throws
// RecordingError (file, line, key) for a recording whose conditions the protocol rejects or that
// has nothing to compare, and for a set without an angle_of_repose recording.
std::vector<AorRecordingTarget> resolve_aor_recordings(const RecordingSet& set, const AorConfig& base,
                                                       double assumed_angle_std_deg,
                                                       std::vector<std::string>* notes = nullptr);

}  // namespace regolith::discrepancy
