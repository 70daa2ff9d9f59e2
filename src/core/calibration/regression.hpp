#pragma once
// Polynomial terms and ordinary least squares.
//
// Terms are monomials of degree <= 2 in the (coded) parameters, named as in the papers: "x1" is
// the first parameter, "x1*x5" an interaction, "x1^2" a square, "1" the intercept. That covers
// seed 000 eq. 2 (intercept + linear, physical units) and seed 001 eq. 25 (linear, quadratic and
// two-way interaction candidates in coded units).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace regolith::calibration {

struct Term {
  std::vector<int> factors;  // 0-based parameter indices, ascending; {} = intercept, {i,i} = square

  static Term intercept() { return Term{}; }
  static Term linear(int i) { return Term{{i}}; }
  static Term square(int i) { return Term{{i, i}}; }
  static Term interaction(int i, int j);  // i != j, stored ascending
  static Term parse(const std::string& name);  // inverse of name(); throws std::invalid_argument

  int degree() const { return static_cast<int>(factors.size()); }
  bool is_intercept() const { return factors.empty(); }
  bool contains(int factor) const;
  std::string name() const;
  double evaluate(const Eigen::VectorXd& x) const;
  // d term / d x_i for every parameter i (size of x).
  Eigen::VectorXd gradient(const Eigen::VectorXd& x) const;

  bool operator==(const Term& o) const { return factors == o.factors; }
  bool operator!=(const Term& o) const { return factors != o.factors; }
  bool operator<(const Term& o) const;  // by degree, then indices: the order models print in
};

// Candidate set over k parameters in print order: linear x1..xk, then squares, then interactions.
// The intercept is not a candidate; models always carry it separately.
std::vector<Term> candidate_terms(int k, bool linear, bool quadratic, bool interactions);

// Columns = terms evaluated at each row of x.
Eigen::MatrixXd design_matrix(const std::vector<Term>& terms, const Eigen::MatrixXd& x);

struct OlsFit {
  Eigen::VectorXd coefficients;
  Eigen::VectorXd standard_errors;  // sqrt(diag(s^2 (X'X)^-1))
  Eigen::VectorXd t_values;         // coefficient / standard error (inf when the error is 0)
  Eigen::VectorXd p_values;         // two-sided, Student t with dof degrees of freedom
  Eigen::VectorXd fitted;
  Eigen::VectorXd residuals;
  double rss = 0.0;           // residual sum of squares
  double tss = 0.0;           // total sum of squares (about the mean if there is an intercept)
  double r2 = 0.0;            // 1 - rss/tss
  double adjusted_r2 = 0.0;   // 1 - (1-r2)(n-c)/(n-p), c = 1 with an intercept, 0 without
  double residual_std = 0.0;  // sqrt(rss / dof)
  int runs = 0;               // n
  int parameters = 0;         // p (columns of X)
  int dof = 0;                // n - p
};

// Ordinary least squares y ~ X b by column-pivoted QR on unit-norm columns (so the rank test does
// not depend on the physical units of a column). has_intercept selects centred or raw tss.
// Throws std::invalid_argument when there are not more runs than columns ("runs"), when sizes
// disagree, when a value is not finite, or when columns are collinear (naming them from
// column_names if given).
OlsFit ordinary_least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, bool has_intercept = true,
                              const std::vector<std::string>& column_names = {});

}  // namespace regolith::calibration
