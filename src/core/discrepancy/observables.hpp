#pragma once
// What the mismatch analysis compares: the observables of a triaxial test (scalars and the parts
// of its curve), read the same way from a recording (its scalars, else its series) and from a
// simulated TriaxialResult, and the recordings' conditions turned into protocol configurations.
//
// Observables (FORMAT.md names where FORMAT.md has them), each tied to the part of the curve it
// describes:
//   secant_modulus_pa              initial stiffness: E50 = q / axial strain where q first reaches half its peak
//   axial_strain_at_peak           pre-peak: the strain the peak needs
//   peak_deviatoric_stress_pa      peak
//   residual_deviatoric_stress_pa  softening / residual: q at the end of the test
//   volumetric_strain_end          dilatancy: volumetric strain at the end (contraction positive)
// Stress-like observables (positive) are compared in log units, so a residual is a relative
// error; strains in their own units.
#include <map>
#include <string>
#include <vector>

#include "io/recordings.hpp"
#include "protocols/triaxial.hpp"

namespace regolith::discrepancy {

struct ObservableInfo {
  std::string name;
  std::string part;  // initial stiffness | pre-peak | peak | softening / residual | dilatancy
  bool log_scale = false;
  // The simulation scatter assumed (compared units) until the re-runs measure it; 0: 5 % for
  // log-scale observables, 0.002 otherwise.
  double provisional_sim_std = 0;
};
const std::vector<ObservableInfo>& triaxial_observables();
const ObservableInfo* find_observable(const std::string& name);

// The observables of a curve (axial strain, q, volumetric strain), by the definitions above.
// residual_window: strain over which the residual q and the end volumetric strain are averaged.
std::map<std::string, double> curve_observables(const std::vector<double>& axial_strain,
                                                const std::vector<double>& deviatoric_stress,
                                                const std::vector<double>& volumetric_strain, double residual_window);
// Of a simulated test: its scalars and its curve.
std::map<std::string, double> simulated_observables(const TriaxialResult& r);

// One triaxial recording as the analysis sees it.
struct TriaxialTarget {
  std::string id;
  int line = 0;                                    // manifest line
  std::map<std::string, double> conditions;       // confining_stress_pa, gravity_m_s2, ... as recorded
  std::map<std::string, double> measured;         // observable -> value (scalars first, else from the series)
  std::map<std::string, double> measured_std;     // observable -> one sigma in the observable's units
  std::map<std::string, std::string> std_source;  // observable -> "recording", "series", "assumed ..."
  std::vector<double> curve_strain, curve_q, curve_ev;  // the measured series (empty without)
  TriaxialConfig config;                          // the baseline at this recording's conditions
  std::vector<std::string> approximations;        // what the protocol could not reproduce exactly
};

struct TargetOptions {
  double sample_scale = 1.0;         // recording sample size x this (a cheaper sample of the same H/D); 0 = keep the base's
  double particle_scale = 1.0;       // recording particle_diameter_m x this; 0 = keep the base's sizes
  double assumed_relative_std = 0.05;  // a stress observable without std or series: this x value
  double assumed_strain_std = 0.002;   // a strain observable without std or series: this
  std::string membrane_lateral = "pressure_membrane";  // what a recorded membrane is simulated with
};

// Every triaxial recording of the set at its conditions on a copy of base. Throws RecordingError
// (file, line, key) for a recording whose conditions the protocol rejects or that has nothing to
// compare (no measured scalar and no series), and for a set without a triaxial recording.
std::vector<TriaxialTarget> resolve_targets(const RecordingSet& set, const TriaxialConfig& base, const TargetOptions& options,
                                            std::vector<std::string>* notes = nullptr);

}  // namespace regolith::discrepancy
