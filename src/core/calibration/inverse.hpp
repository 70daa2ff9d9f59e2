#pragma once
// Inverse calibration: the parameter point inside the box whose predicted responses reproduce
// measured targets (e.g. seed 000: AoR = 40.9 +- 1.17 deg through eq. 2).
//
// Objective, in unit-coded u in [0,1]^k:
//   J(u) = sum_j ((m_j(u) - t_j) / s_j)^2  +  lambda * sum_i (2 u_i - 1)^2
// The regulariser (lambda = 1e-6 by default, i.e. a millionth of one standard deviation squared
// per unit of coded distance) only matters where the data term is flat: with fewer targets than
// parameters the solutions form a curve or surface, and it picks the one nearest the box centre
// (in symmetric coded units), so the answer is unique and repeatable instead of depending on the
// start point. It shifts a well-determined answer by a negligible amount.
//
// Minimised by projected Levenberg-Marquardt (bounds handled by fixing variables that sit on a
// bound with the gradient pointing out) from the centre and from the best points of a Latin
// hypercube, which also serves the uncertainty estimate.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/response_model.hpp"

namespace regolith::calibration {

struct Target {
  double value = 0.0;
  double std = 0.0;  // > 0: the tolerance that counts as "reproduced"
};

struct InverseOptions {
  double regularisation = 1e-6;  // lambda above; >= 0
  int samples = 20000;           // Latin-hypercube points for starts and the uncertainty set
  int starts = 8;                // LM starts besides the centre: the best samples by J
  int max_iterations = 200;      // per LM start
  std::uint64_t seed = 20240601;
};

struct InverseResult {
  Eigen::VectorXd point;      // physical, inside the box
  Eigen::VectorXd predicted;  // per model at point
  Eigen::VectorXd z;          // (predicted - target) / std
  double misfit = 0.0;        // sum z^2 (without the regulariser)

  // True when every |z| <= 1: the targets are reproduced within their std.
  bool reachable = false;
  // Per target: the model's minimum and maximum over the box, and whether the 1-std interval of
  // the target overlaps it. A target can be within range alone and still be unreachable jointly.
  Eigen::VectorXd model_min, model_max;
  std::vector<bool> in_range;

  // Uncertainty per parameter: the range of that parameter over the sampled box points whose
  // predictions are within 1 std of every target (plus the returned point). It is an inner
  // estimate of the 1-std set's extent (samples cannot reach its very edges); lower == upper ==
  // point when no sample qualifies, and consistent_samples says how many did.
  Eigen::VectorXd lower, upper;
  int consistent_samples = 0;
  int total_samples = 0;

  std::string message;  // one line for logs and reports; says when a target is out of reach
};

// All models must share one ParameterSpace (same names and bounds). Throws std::invalid_argument
// for an empty or mismatched model list, a non-finite target or a std that is not > 0, and bad
// options.
InverseResult solve_inverse(const std::vector<ResponseModel>& models, const std::vector<Target>& targets,
                            const InverseOptions& options = {});
InverseResult solve_inverse(const ResponseModel& model, const Target& target, const InverseOptions& options = {});

}  // namespace regolith::calibration
