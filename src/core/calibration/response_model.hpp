#pragma once
// A fitted (or transcribed) polynomial response surface y = sum_t b_t * term_t(x), x in the
// model's coding. It is what calibration hands to the inverse solver and what a report prints.
#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

#include "calibration/parameter_space.hpp"
#include "calibration/regression.hpp"

namespace regolith::calibration {

// Fit quality, present only for fitted models (runs == 0 for a transcribed equation).
struct FitStatistics {
  double r2 = 0.0;
  double adjusted_r2 = 0.0;
  double residual_std = 0.0;
  int runs = 0;
  int dof = 0;
};

class ResponseModel {
 public:
  ResponseModel() = default;
  // Throws std::invalid_argument if terms and coefficients differ in length, a term refers to a
  // parameter outside the space, a term repeats, or a coefficient is not finite.
  ResponseModel(ParameterSpace space, Coding coding, std::vector<Term> terms, Eigen::VectorXd coefficients,
                std::string response_name = "y");

  double predict(const Eigen::VectorXd& physical) const;
  Eigen::VectorXd predict_rows(const Eigen::MatrixXd& physical_rows) const;
  double predict_coded(const Eigen::VectorXd& coded) const;  // x already in coding()
  Eigen::VectorXd gradient(const Eigen::VectorXd& physical) const;  // d y / d physical

  const ParameterSpace& space() const { return space_; }
  Coding coding() const { return coding_; }
  const std::vector<Term>& terms() const { return terms_; }
  const Eigen::VectorXd& coefficients() const { return coefficients_; }
  const std::string& response_name() const { return response_name_; }
  std::vector<std::string> term_names() const;
  bool has_term(const std::string& name) const;        // name as Term::name(), e.g. "x1*x5"
  double coefficient(const std::string& name) const;   // throws std::invalid_argument if absent

  // Filled in by fit_response_model / stepwise_regression.
  FitStatistics statistics;
  Eigen::VectorXd standard_errors;  // per term, empty for a transcribed equation

  // "AoR = 27.74 + 24.22*x1 - 18.34*x1^2" (terms in the stored order, intercept first if present).
  std::string equation(int significant_digits = 4) const;
  // The equation, the meaning of each x (name, coding and range) and the fit statistics.
  std::string describe(int significant_digits = 4) const;

 private:
  ParameterSpace space_;
  Coding coding_ = Coding::Symmetric;
  std::vector<Term> terms_;
  Eigen::VectorXd coefficients_;
  std::string response_name_ = "y";
};

std::ostream& operator<<(std::ostream& os, const ResponseModel& m);  // describe()

// OLS of y on the given terms of the coded points (include Term::intercept() for a constant).
// Throws what ordinary_least_squares throws, with the term names in the message.
ResponseModel fit_response_model(const ParameterSpace& space, const Eigen::MatrixXd& physical_points,
                                 const Eigen::VectorXd& y, const std::vector<Term>& terms, Coding coding,
                                 const std::string& response_name = "y");

}  // namespace regolith::calibration
