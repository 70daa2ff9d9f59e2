#include "calibration/response_model.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace regolith::calibration {

ResponseModel::ResponseModel(ParameterSpace space, Coding coding, std::vector<Term> terms,
                             Eigen::VectorXd coefficients, std::string response_name)
    : space_(std::move(space)),
      coding_(coding),
      terms_(std::move(terms)),
      coefficients_(std::move(coefficients)),
      response_name_(std::move(response_name)) {
  if (static_cast<Eigen::Index>(terms_.size()) != coefficients_.size())
    throw std::invalid_argument("ResponseModel: " + std::to_string(terms_.size()) + " terms but " +
                                std::to_string(coefficients_.size()) + " coefficients");
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    for (int i : terms_[t].factors)
      if (i < 0 || i >= static_cast<int>(space_.size()))
        throw std::invalid_argument("ResponseModel: term '" + terms_[t].name() +
                                    "' refers to a parameter outside the " + std::to_string(space_.size()) +
                                    "-parameter space");
    for (std::size_t u = 0; u < t; ++u)
      if (terms_[u] == terms_[t]) throw std::invalid_argument("ResponseModel: term '" + terms_[t].name() + "' repeats");
    if (!std::isfinite(coefficients_[t]))
      throw std::invalid_argument("ResponseModel: coefficient of '" + terms_[t].name() + "' is not finite");
  }
}

double ResponseModel::predict_coded(const Eigen::VectorXd& coded) const {
  double y = 0.0;
  for (std::size_t t = 0; t < terms_.size(); ++t) y += coefficients_[t] * terms_[t].evaluate(coded);
  return y;
}

double ResponseModel::predict(const Eigen::VectorXd& physical) const {
  return predict_coded(space_.to_coded(physical, coding_));
}

Eigen::VectorXd ResponseModel::predict_rows(const Eigen::MatrixXd& physical_rows) const {
  Eigen::VectorXd y(physical_rows.rows());
  for (Eigen::Index r = 0; r < physical_rows.rows(); ++r) y[r] = predict(physical_rows.row(r).transpose());
  return y;
}

Eigen::VectorXd ResponseModel::gradient(const Eigen::VectorXd& physical) const {
  const Eigen::VectorXd x = space_.to_coded(physical, coding_);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(x.size());
  for (std::size_t t = 0; t < terms_.size(); ++t) g += coefficients_[t] * terms_[t].gradient(x);
  return g.cwiseProduct(space_.coded_per_physical(coding_));
}

std::vector<std::string> ResponseModel::term_names() const {
  std::vector<std::string> n;
  for (const Term& t : terms_) n.push_back(t.name());
  return n;
}

bool ResponseModel::has_term(const std::string& name) const {
  const Term wanted = Term::parse(name);
  return std::find(terms_.begin(), terms_.end(), wanted) != terms_.end();
}

double ResponseModel::coefficient(const std::string& name) const {
  const Term wanted = Term::parse(name);
  for (std::size_t t = 0; t < terms_.size(); ++t)
    if (terms_[t] == wanted) return coefficients_[t];
  throw std::invalid_argument("ResponseModel: no term '" + name + "' in " + equation());
}

std::string ResponseModel::equation(int significant_digits) const {
  std::ostringstream s;
  s.precision(significant_digits);
  s << response_name_ << " =";
  bool first = true;
  // Intercept first, as the papers write it, then the stored order.
  std::vector<std::size_t> order;
  for (std::size_t t = 0; t < terms_.size(); ++t)
    if (terms_[t].is_intercept()) order.push_back(t);
  for (std::size_t t = 0; t < terms_.size(); ++t)
    if (!terms_[t].is_intercept()) order.push_back(t);
  for (std::size_t t : order) {
    const double c = coefficients_[t];
    if (first)
      s << (c < 0 ? " -" : " ");
    else
      s << (c < 0 ? " - " : " + ");
    s << std::abs(c);
    if (!terms_[t].is_intercept()) s << "*" << terms_[t].name();
    first = false;
  }
  if (first) s << " 0";
  return s.str();
}

std::string ResponseModel::describe(int significant_digits) const {
  std::ostringstream s;
  s << equation(significant_digits) << "\n";
  for (std::size_t i = 0; i < space_.size(); ++i)
    s << "  x" << i + 1 << " = " << space_[i].name << " (" << coding_name(coding_) << ", range [" << space_[i].lo
      << ", " << space_[i].hi << "])\n";
  if (statistics.runs > 0) {
    s.precision(4);
    s << "  R^2 = " << statistics.r2 << ", adjusted R^2 = " << statistics.adjusted_r2
      << ", residual std = " << statistics.residual_std << " (" << statistics.runs << " runs, " << statistics.dof
      << " dof)\n";
  }
  return s.str();
}

std::ostream& operator<<(std::ostream& os, const ResponseModel& m) { return os << m.describe(); }

ResponseModel fit_response_model(const ParameterSpace& space, const Eigen::MatrixXd& physical_points,
                                 const Eigen::VectorXd& y, const std::vector<Term>& terms, Coding coding,
                                 const std::string& response_name) {
  if (terms.empty()) throw std::invalid_argument("fit_response_model: no terms");
  const Eigen::MatrixXd coded = space.to_coded_rows(physical_points, coding);
  std::vector<std::string> names;
  bool has_intercept = false;
  for (const Term& t : terms) {
    names.push_back(t.name());
    has_intercept = has_intercept || t.is_intercept();
  }
  const OlsFit fit = ordinary_least_squares(design_matrix(terms, coded), y, has_intercept, names);
  ResponseModel m(space, coding, terms, fit.coefficients, response_name);
  m.statistics = {fit.r2, fit.adjusted_r2, fit.residual_std, fit.runs, fit.dof};
  m.standard_errors = fit.standard_errors;
  return m;
}

}  // namespace regolith::calibration
