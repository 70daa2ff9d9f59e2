#pragma once
// The candidate library of the mismatch analysis: one table, one entry per mechanism the engine
// can switch on in a protocol configuration. Adding a mechanism is one entry in candidates.cpp:
// its parameter, the range it is searched over, how it is switched on in a TriaxialConfig, in an
// AorConfig (angle of repose) and in a material file, and why it cannot be used with a given
// baseline (if it cannot).
//
// Each candidate has one continuous parameter p (the "strength"); p = off_value leaves the
// baseline unchanged. One-sided mechanisms (adhesion, rolling resistance, bonds, boundary
// friction, a wider size distribution) add something from zero; two-sided ones (stiffness,
// damping) move a baseline value either way. A discrete candidate (the stiffness law) is a
// switch: p is 0 (the baseline's law) or 1 (the other law).
#include <functional>
#include <string>
#include <vector>

#include "protocols/angle_of_repose.hpp"
#include "protocols/triaxial.hpp"

namespace YAML {
class Node;
}

namespace regolith::discrepancy {

// What a range depends on: the scale of the forces in the recordings' tests.
struct CandidateContext {
  double d50 = 0;                   // m, median grain diameter of the simulated sample (AoR: the smallest of the recordings)
  double min_confining_stress = 0;  // Pa, lowest confining stress of the recordings (0 for AoR)
  double gravity = 9.81;            // m/s^2 (AoR: the lowest of the recordings)
  double density = 2650;            // kg/m^3, grain density
};

struct CandidateRange {
  double lo = 0, hi = 0;            // searched interval of p (contains off_value)
};

struct Candidate {
  std::string name;                 // e.g. rolling_resistance (what --candidates names)
  std::string physics;              // one line: what it models
  std::string parameter;            // what p is, with its unit, e.g. "rolling_friction (-)"
  std::string switch_on;            // how it is switched on in a protocol configuration
  bool one_sided = true;            // p adds from off_value upward only
  bool discrete = false;            // p in {0, 1}: a switch, no strength to fit
  double screening_fraction = 0.5;  // screening run at off + this x (hi - off)
  std::function<CandidateRange(const TriaxialConfig&, const CandidateContext&)> range;
  std::function<double(const TriaxialConfig&)> off_value;
  // "" when the candidate can be switched on over this baseline; else why not.
  std::function<std::string(const TriaxialConfig&)> unavailable;
  // Switches the mechanism on at strength p (p = off_value: the baseline).
  std::function<void(TriaxialConfig&, double p)> apply_triaxial;
  // The same change in a material file (read_material_yaml layout) loaded as a YAML node.
  std::function<void(YAML::Node& material, const TriaxialConfig& fitted, double p)> patch_material;
  // The angle-of-repose side: the same mechanism in an AorConfig. In a pile the force scale is a
  // grain's weight (no confining stress), so the ranges that scale with a force use the weight of
  // a d50 grain at the lowest gravity of the recordings.
  std::function<CandidateRange(const AorConfig&, const CandidateContext&)> aor_range;
  std::function<double(const AorConfig&)> aor_off_value;
  std::function<std::string(const AorConfig&)> aor_unavailable;  // "" = can be switched on
  std::function<void(AorConfig&, double p)> apply_aor;
  // The strength as a person reads it, e.g. "surface energy 2.1 J/m^2".
  std::function<std::string(double p)> describe;
};

// The whole library in its fixed order (adhesion, rolling_resistance, cementation, clumps,
// size_distribution, boundary_friction, stiffness_law, stiffness, damping).
const std::vector<Candidate>& candidate_library();
// nullptr when no entry has that name.
const Candidate* find_candidate(const std::string& name);
// Comma-separated names of the library, for messages.
std::string candidate_names();

}  // namespace regolith::discrepancy
