#pragma once
// The report folder of a mismatch analysis:
//   report.md        the locate sentence, the conclusion, the ranked candidates, the before/after
//                    table, the noise model, the approximations, where the time went
//   result.yaml      the same, machine-readable
//   residuals.csv    recording, observable, part, condition, measured, simulated before/after, z before/after
//   candidates.csv   one row per candidate: status, screening gain/cosine, fit, held-out, why
//   signatures.csv   per residual item: the baseline residual z and each screened signature
//   curves.csv       measured and simulated (before / after) curves per recording
//   material.yaml    the improved material (the baseline file with the winner switched on and the
//                    refitted values), when there is a winner
// The plots are scripts/plot_mismatch.py's (PNG from these CSV files).
#include <string>

#include "discrepancy/analysis.hpp"

namespace regolith::discrepancy {

// Throws std::runtime_error naming a file that cannot be written.
void write_report(const AnalysisResult& result, const AnalysisOptions& options, const std::string& folder);

}  // namespace regolith::discrepancy
