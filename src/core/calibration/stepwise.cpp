#include "calibration/stepwise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "calibration/distributions.hpp"

namespace regolith::calibration {

namespace {

struct Candidate {
  Term term;
  Eigen::VectorXd column;
};

// Least-squares fit of the model made of the intercept plus the chosen candidates; nullopt when
// the columns are collinear (that candidate simply cannot be added) or leave no error dof.
std::optional<OlsFit> try_fit(const Eigen::VectorXd& y, const std::vector<Candidate>& cands,
                              const std::vector<int>& in_model) {
  const Eigen::Index n = y.size();
  const Eigen::Index p = 1 + static_cast<Eigen::Index>(in_model.size());
  if (n <= p) return std::nullopt;
  Eigen::MatrixXd x(n, p);
  x.col(0).setOnes();
  for (std::size_t j = 0; j < in_model.size(); ++j) x.col(static_cast<Eigen::Index>(j) + 1) = cands[in_model[j]].column;
  try {
    return ordinary_least_squares(x, y, true);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

double information(const OlsFit& f, SelectionCriterion c) {
  const double n = f.runs;
  // A perfect fit would give log(0); flooring RSS keeps the criterion finite and comparable.
  const double rss = std::max(f.rss, 1e-300 + 1e-14 * f.tss);
  const double penalty = c == SelectionCriterion::AIC ? 2.0 : std::log(n);
  return n * std::log(rss / n) + penalty * f.parameters;
}

}  // namespace

std::vector<std::string> StepwiseResult::selected_terms() const {
  std::vector<std::string> n;
  for (const Term& t : model.terms())
    if (!t.is_intercept()) n.push_back(t.name());
  return n;
}

std::string StepwiseResult::log() const {
  std::ostringstream s;
  s.precision(4);
  for (const StepwiseStep& st : history)
    s << (st.added ? "add    " : "remove ") << st.term.name() << "  score " << st.score << "  R^2 " << st.r2 << "\n";
  return s.str();
}

StepwiseResult stepwise_regression(const ParameterSpace& space, const Eigen::MatrixXd& physical_points,
                                   const Eigen::VectorXd& y, const StepwiseOptions& o) {
  const Eigen::Index n = physical_points.rows();
  if (n < 3)
    throw std::invalid_argument("stepwise_regression: " + std::to_string(n) +
                                " runs are too few (need at least 3: intercept, one term, one dof)");
  if (y.size() != n)
    throw std::invalid_argument("stepwise_regression: y has " + std::to_string(y.size()) + " values but there are " +
                                std::to_string(n) + " runs");
  for (Eigen::Index r = 0; r < n; ++r)
    if (!std::isfinite(y[r]))
      throw std::invalid_argument("stepwise_regression: y[" + std::to_string(r) + "] is not finite");
  if (!(o.p_enter > 0.0 && o.p_enter <= o.p_remove && o.p_remove < 1.0))
    throw std::invalid_argument("stepwise_regression: p_enter and p_remove must satisfy 0 < p_enter <= p_remove < 1");
  if (!o.linear && !o.quadratic && !o.interactions)
    throw std::invalid_argument("stepwise_regression: no candidate family (linear, quadratic, interactions) enabled");

  const Eigen::MatrixXd coded = space.to_coded_rows(physical_points, o.coding);
  const int k = static_cast<int>(space.size());
  std::vector<Candidate> cands;
  for (const Term& t : candidate_terms(k, o.linear, o.quadratic, o.interactions))
    cands.push_back({t, design_matrix({t}, coded).col(0)});
  // Without linear candidates the hierarchy could never admit anything: it is then ignored.
  const bool hierarchical = o.hierarchical && o.linear;

  std::vector<int> in_model;
  auto present = [&](int c) { return std::find(in_model.begin(), in_model.end(), c) != in_model.end(); };
  auto linear_present = [&](int factor) {
    for (int c : in_model)
      if (cands[c].term == Term::linear(factor)) return true;
    return false;
  };
  auto eligible = [&](int c) {
    if (present(c)) return false;
    if (!hierarchical || cands[c].term.degree() == 1) return true;
    for (int f : cands[c].term.factors)
      if (!linear_present(f)) return false;
    return true;
  };
  auto removable = [&](int c) {
    if (!hierarchical || cands[c].term.degree() != 1) return true;
    const int f = cands[c].term.factors[0];
    for (int other : in_model)
      if (other != c && cands[other].term.degree() > 1 && cands[other].term.contains(f)) return false;
    return true;
  };

  StepwiseResult result;
  std::optional<OlsFit> current = try_fit(y, cands, in_model);
  if (!current) throw std::invalid_argument("stepwise_regression: the intercept-only model cannot be fitted");
  const bool by_p = o.criterion == SelectionCriterion::PValue;

  for (int step = 0; step < o.max_steps; ++step) {
    // Forward: the candidate with the smallest entry p-value (or largest criterion drop).
    int best = -1;
    double best_score = 0.0;
    std::optional<OlsFit> best_fit;
    for (int c = 0; c < static_cast<int>(cands.size()); ++c) {
      if (!eligible(c)) continue;
      std::vector<int> trial = in_model;
      trial.push_back(c);
      std::optional<OlsFit> f = try_fit(y, cands, trial);
      if (!f) continue;
      double score;
      if (by_p) {
        const double drop = std::max(current->rss - f->rss, 0.0);
        score = f->rss > 0.0 ? f_upper_tail(drop / (f->rss / f->dof), 1.0, f->dof) : (drop > 0.0 ? 0.0 : 1.0);
      } else {
        score = information(*f, o.criterion) - information(*current, o.criterion);
      }
      if (best < 0 || score < best_score) {
        best = c;
        best_score = score;
        best_fit = std::move(f);
      }
    }
    if (best >= 0 && (by_p ? best_score < o.p_enter : best_score < 0.0)) {
      in_model.push_back(best);
      current = std::move(best_fit);
      result.history.push_back({true, cands[best].term, best_score, current->r2});
      continue;
    }

    // Backward: the term with the largest p-value (or whose removal lowers the criterion most).
    int worst = -1;
    double worst_score = 0.0;
    std::optional<OlsFit> worst_fit;
    for (std::size_t j = 0; j < in_model.size(); ++j) {
      const int c = in_model[j];
      if (!removable(c)) continue;
      std::vector<int> trial = in_model;
      trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(j));
      std::optional<OlsFit> f = try_fit(y, cands, trial);
      if (!f) continue;
      // Removal p-value is the term's t-test p in the current fit (column j+1 after the intercept).
      const double score = by_p ? current->p_values[static_cast<Eigen::Index>(j) + 1]
                                : information(*f, o.criterion) - information(*current, o.criterion);
      const bool worse = by_p ? score > worst_score : score < worst_score;
      if (worst < 0 || worse) {
        worst = static_cast<int>(j);
        worst_score = score;
        worst_fit = std::move(f);
      }
    }
    if (worst >= 0 && (by_p ? worst_score > o.p_remove : worst_score < 0.0)) {
      const Term removed = cands[in_model[worst]].term;
      in_model.erase(in_model.begin() + worst);
      current = std::move(worst_fit);
      result.history.push_back({false, removed, worst_score, current->r2});
      continue;
    }
    break;
  }

  std::vector<Term> terms{Term::intercept()};
  std::vector<Term> chosen;
  for (int c : in_model) chosen.push_back(cands[c].term);
  std::sort(chosen.begin(), chosen.end());
  terms.insert(terms.end(), chosen.begin(), chosen.end());
  result.model = fit_response_model(space, physical_points, y, terms, o.coding, o.response_name);
  return result;
}

}  // namespace regolith::calibration
