#pragma once
// Stepwise selection of response-surface terms (seed 001 section 3.5, eq. 25).
//
// Procedure (the one MATLAB's stepwiselm and Minitab use, which is what such papers usually ran):
// start from the intercept; repeatedly add the best eligible candidate while it passes the entry
// test; when none does, remove the worst removable term if it fails the stay test and go back to
// adding; stop when neither happens.
//
// Criterion::PValue (default): entry when the partial F test of adding the term has p < p_enter;
//   removal when the t test of a term in the model has p > p_remove (p_enter <= p_remove, so an
//   added term is not removed straight away and the procedure cannot cycle).
// Criterion::AIC / BIC: add or remove whichever term lowers n ln(RSS/n) + c p the most
//   (c = 2 or ln n), while it lowers it.
//
// hierarchical (default true): x_i^2 and x_i*x_j may enter only when x_i (and x_j) are in the
// model, and x_i cannot leave while a term containing it is in. Without it, on seed 001's data in
// [0,1] coding a lone x1*x5 (which is near zero on most of the box) beats x1 and x5 and the
// selected model no longer resembles eq. 25; with it, the procedure reproduces eq. 25's terms.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibration/parameter_space.hpp"
#include "calibration/regression.hpp"
#include "calibration/response_model.hpp"

namespace regolith::calibration {

enum class SelectionCriterion { PValue, AIC, BIC };

struct StepwiseOptions {
  SelectionCriterion criterion = SelectionCriterion::PValue;
  double p_enter = 0.05;
  double p_remove = 0.10;
  bool linear = true;        // candidate families
  bool quadratic = true;
  bool interactions = true;
  bool hierarchical = true;
  Coding coding = Coding::Symmetric;  // seed 001 eq. 25 is in Coding::Unit
  int max_steps = 200;
  std::string response_name = "y";
};

struct StepwiseStep {
  bool added = true;  // false: removed
  Term term;
  double score = 0.0;  // p-value (PValue) or change of the information criterion (AIC/BIC)
  double r2 = 0.0;     // of the model after the step
};

struct StepwiseResult {
  ResponseModel model;  // intercept first, then the selected terms in print order
  std::vector<StepwiseStep> history;
  std::vector<std::string> selected_terms() const;  // without the intercept
  std::string log() const;                          // one line per step
};

// Throws std::invalid_argument for fewer than 3 runs ("runs"), sizes that disagree, non-finite
// responses, no candidate family, or thresholds outside 0 < p_enter <= p_remove < 1.
StepwiseResult stepwise_regression(const ParameterSpace& space, const Eigen::MatrixXd& physical_points,
                                   const Eigen::VectorXd& y, const StepwiseOptions& options = {});

}  // namespace regolith::calibration
