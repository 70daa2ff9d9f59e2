#include "calibration/regression.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "calibration/distributions.hpp"

namespace regolith::calibration {

Term Term::interaction(int i, int j) {
  if (i == j) throw std::invalid_argument("Term::interaction: factors must differ (use Term::square)");
  return Term{{std::min(i, j), std::max(i, j)}};
}

namespace {

// Reads "x<digits>" at position pos; returns the 0-based index.
int parse_variable(const std::string& s, std::size_t& pos, const std::string& whole) {
  if (pos >= s.size() || s[pos] != 'x') throw std::invalid_argument("Term::parse: bad term '" + whole + "'");
  ++pos;
  const std::size_t start = pos;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) ++pos;
  if (pos == start) throw std::invalid_argument("Term::parse: bad term '" + whole + "'");
  const int one_based = std::stoi(s.substr(start, pos - start));
  if (one_based < 1) throw std::invalid_argument("Term::parse: variables are numbered from x1 in '" + whole + "'");
  return one_based - 1;
}

}  // namespace

Term Term::parse(const std::string& name) {
  std::string s;
  for (char c : name)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  if (s == "1") return intercept();
  std::size_t pos = 0;
  const int a = parse_variable(s, pos, name);
  if (pos == s.size()) return linear(a);
  if (s.compare(pos, std::string::npos, "^2") == 0) return square(a);
  if (s[pos] == '*') {
    ++pos;
    const int b = parse_variable(s, pos, name);
    if (pos != s.size()) throw std::invalid_argument("Term::parse: bad term '" + name + "'");
    return a == b ? square(a) : interaction(a, b);
  }
  throw std::invalid_argument("Term::parse: bad term '" + name + "'");
}

bool Term::contains(int factor) const {
  return std::find(factors.begin(), factors.end(), factor) != factors.end();
}

std::string Term::name() const {
  if (factors.empty()) return "1";
  if (factors.size() == 2 && factors[0] == factors[1]) return "x" + std::to_string(factors[0] + 1) + "^2";
  std::string s;
  for (std::size_t i = 0; i < factors.size(); ++i) s += (i ? "*x" : "x") + std::to_string(factors[i] + 1);
  return s;
}

double Term::evaluate(const Eigen::VectorXd& x) const {
  double v = 1.0;
  for (int i : factors) v *= x[i];
  return v;
}

Eigen::VectorXd Term::gradient(const Eigen::VectorXd& x) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(x.size());
  // Product rule: drop one factor at a time.
  for (std::size_t skip = 0; skip < factors.size(); ++skip) {
    double v = 1.0;
    for (std::size_t j = 0; j < factors.size(); ++j)
      if (j != skip) v *= x[factors[j]];
    g[factors[skip]] += v;
  }
  return g;
}

bool Term::operator<(const Term& o) const {
  if (degree() != o.degree()) return degree() < o.degree();
  // Squares print before interactions of the same degree, like candidate_terms.
  const bool sq = degree() == 2 && factors[0] == factors[1];
  const bool osq = o.degree() == 2 && o.factors[0] == o.factors[1];
  if (sq != osq) return sq;
  return factors < o.factors;
}

std::vector<Term> candidate_terms(int k, bool linear, bool quadratic, bool interactions) {
  if (k < 1) throw std::invalid_argument("candidate_terms: k (number of parameters) must be at least 1");
  std::vector<Term> t;
  if (linear)
    for (int i = 0; i < k; ++i) t.push_back(Term::linear(i));
  if (quadratic)
    for (int i = 0; i < k; ++i) t.push_back(Term::square(i));
  if (interactions)
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j) t.push_back(Term::interaction(i, j));
  return t;
}

Eigen::MatrixXd design_matrix(const std::vector<Term>& terms, const Eigen::MatrixXd& x) {
  for (const Term& t : terms)
    for (int i : t.factors)
      if (i < 0 || i >= x.cols())
        throw std::invalid_argument("design_matrix: term '" + t.name() + "' refers to a parameter beyond the " +
                                    std::to_string(x.cols()) + " columns");
  Eigen::MatrixXd m(x.rows(), static_cast<Eigen::Index>(terms.size()));
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const Eigen::VectorXd row = x.row(r).transpose();
    for (std::size_t c = 0; c < terms.size(); ++c) m(r, static_cast<Eigen::Index>(c)) = terms[c].evaluate(row);
  }
  return m;
}

OlsFit ordinary_least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, bool has_intercept,
                              const std::vector<std::string>& column_names) {
  const Eigen::Index n = x.rows(), p = x.cols();
  auto column = [&](Eigen::Index j) {
    return j < static_cast<Eigen::Index>(column_names.size()) ? "'" + column_names[j] + "'"
                                                               : "column " + std::to_string(j);
  };
  if (y.size() != n)
    throw std::invalid_argument("ordinary_least_squares: y has " + std::to_string(y.size()) +
                                " values but X has " + std::to_string(n) + " runs");
  if (p < 1) throw std::invalid_argument("ordinary_least_squares: X has no columns (terms)");
  if (n <= p)
    throw std::invalid_argument("ordinary_least_squares: " + std::to_string(n) + " runs are too few for " +
                                std::to_string(p) + " terms (need more runs than terms to estimate the error)");
  for (Eigen::Index r = 0; r < n; ++r) {
    if (!std::isfinite(y[r]))
      throw std::invalid_argument("ordinary_least_squares: y[" + std::to_string(r) + "] is not finite");
    for (Eigen::Index c = 0; c < p; ++c)
      if (!std::isfinite(x(r, c)))
        throw std::invalid_argument("ordinary_least_squares: X(" + std::to_string(r) + ", " + column(c) +
                                    ") is not finite");
  }

  Eigen::VectorXd norm(p);
  for (Eigen::Index c = 0; c < p; ++c) {
    norm[c] = x.col(c).norm();
    if (norm[c] == 0.0)
      throw std::invalid_argument("ordinary_least_squares: " + column(c) + " is zero at every run (collinear)");
  }
  const Eigen::MatrixXd xs = x * norm.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(xs);
  qr.setThreshold(1e-10);  // relative to the largest pivot; columns are unit-norm
  if (qr.rank() < p) {
    std::string dependent;
    for (Eigen::Index j = qr.rank(); j < p; ++j)
      dependent += (dependent.empty() ? "" : ", ") + column(qr.colsPermutation().indices()[j]);
    throw std::invalid_argument("ordinary_least_squares: columns are collinear (rank " + std::to_string(qr.rank()) +
                                " of " + std::to_string(p) + "); dependent: " + dependent);
  }

  OlsFit f;
  f.runs = static_cast<int>(n);
  f.parameters = static_cast<int>(p);
  f.dof = static_cast<int>(n - p);
  const Eigen::VectorXd bs = qr.solve(y);
  f.coefficients = bs.cwiseQuotient(norm);
  f.fitted = x * f.coefficients;
  f.residuals = y - f.fitted;
  f.rss = f.residuals.squaredNorm();
  f.tss = has_intercept ? (y.array() - y.mean()).matrix().squaredNorm() : y.squaredNorm();
  f.r2 = f.tss > 0.0 ? 1.0 - f.rss / f.tss : 1.0;
  const double c = has_intercept ? 1.0 : 0.0;
  f.adjusted_r2 = 1.0 - (1.0 - f.r2) * (static_cast<double>(n) - c) / static_cast<double>(n - p);
  const double s2 = f.rss / f.dof;
  f.residual_std = std::sqrt(s2);

  // (X'X)^-1 = P R^-1 R^-T P' for X P = Q R, then undo the column scaling.
  const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd r_inv =
      r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd cov_perm = r_inv * r_inv.transpose();
  const auto& perm = qr.colsPermutation().indices();
  f.standard_errors.resize(p);
  f.t_values.resize(p);
  f.p_values.resize(p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const Eigen::Index original = perm[j];
    f.standard_errors[original] = std::sqrt(s2 * cov_perm(j, j)) / norm[original];
  }
  for (Eigen::Index j = 0; j < p; ++j) {
    const double b = f.coefficients[j], se = f.standard_errors[j];
    if (se > 0.0) {
      f.t_values[j] = b / se;
      f.p_values[j] = student_t_two_sided_p(f.t_values[j], f.dof);
    } else {  // exact fit: any non-zero coefficient is infinitely significant
      f.t_values[j] = b == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), b);
      f.p_values[j] = b == 0.0 ? 1.0 : 0.0;
    }
  }
  return f;
}

}  // namespace regolith::calibration
