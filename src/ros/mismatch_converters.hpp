#pragma once
// Core <-> message converters of /explain_mismatch (srv/ExplainMismatch.srv): the only place where
// discrepancy::AnalysisOptions / AnalysisResult meet regolith/* messages.
#include <regolith/ExplainMismatch.h>
#include <regolith/MismatchResult.h>

#include <cstddef>
#include <string>

#include "calibration_params.hpp"
#include "discrepancy/analysis.hpp"

namespace regolith::ros_interface {

// A checked /explain_mismatch request: the analysis' options without runner, progress and
// output_dir (the service sets those), the report folder asked for, and what the set holds.
struct MismatchPlan {
  discrepancy::AnalysisOptions options;
  std::string out_dir;               // "" = the node's <output_root>/mismatch/<run id>
  std::string protocol = "triaxial"; // triaxial | angle_of_repose: what the set holds
  std::size_t recordings = 0;        // recordings the analysis simulates
  std::size_t screened = 0;          // available candidates it screens
  // Simulations the analysis runs at most (baseline design, noise, screening, fits, refit): the
  // denominator of the progress messages' fraction_done.
  std::size_t expected_runs() const;
};

// Throws std::invalid_argument whose message starts with the request field at fault: recordings
// (empty, not found, no manifest.yaml, malformed: file, line and key, a set that mixes triaxial and
// angle_of_repose recordings or holds a test the analysis does not simulate, a recording the
// protocol cannot simulate, one angle_of_repose recording only), baseline (empty, not found, does not load, rejected by
// the protocol), config_yaml, parameter_names[i] / parameter_values[i] (name), free_parameter_names[i],
// free_lower[i] / free_upper[i] (name), candidates[i] (unknown, repeated), design_seeds,
// noise_seeds, fits, seed (negative), sample_scale, particle_scale, alpha, out_dir (a file).
// A set of triaxial recordings is checked against the triaxial protocol (config_yaml a triaxial
// file, the node's ~triaxial base), a set of angle_of_repose recordings against the AoR protocol
// (config_yaml an AoR file, the node's ~aor base). Reads the recording set and the material file;
// runs nothing.
MismatchPlan mismatch_plan_from_request(const regolith::ExplainMismatch::Request& req, const CalibrationNodeSettings& s);

// The request of startup_task explain_mismatch (~mismatch/*).
regolith::ExplainMismatch::Request mismatch_request_from_settings(const MismatchNodeSettings& m);

// The result message; report_dir is where write_report put the files.
regolith::MismatchResult to_msg(const discrepancy::AnalysisResult& r, const std::string& run_id,
                                const std::string& report_dir, const std::string& frame_id);

}  // namespace regolith::ros_interface
