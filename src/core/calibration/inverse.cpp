#include "calibration/inverse.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "calibration/design.hpp"

namespace regolith::calibration {

namespace {

// Weighted residuals r(u) = [(m_j - t_j)/s_j ; sqrt(lambda) (2u - 1)] over unit-coded u.
class LeastSquaresProblem {
 public:
  LeastSquaresProblem(const std::vector<const ResponseModel*>& models, std::vector<double> targets,
                      std::vector<double> stds, double lambda)
      : models_(models), t_(std::move(targets)), s_(std::move(stds)), sqrt_lambda_(std::sqrt(lambda)) {
    const ParameterSpace& space = models_.front()->space();
    width_ = space.upper() - space.lower();
  }

  const ParameterSpace& space() const { return models_.front()->space(); }
  Eigen::Index k() const { return width_.size(); }
  const Eigen::VectorXd& width() const { return width_; }

  double evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& r, Eigen::MatrixXd* jac) const {
    const std::size_t m = models_.size();
    const Eigen::Index kk = k();
    r.resize(static_cast<Eigen::Index>(m) + kk);
    if (jac) jac->setZero(r.size(), kk);
    const Eigen::VectorXd x = space().to_physical(u, Coding::Unit);
    for (std::size_t j = 0; j < m; ++j) {
      const Eigen::Index row = static_cast<Eigen::Index>(j);
      r[row] = (models_[j]->predict(x) - t_[j]) / s_[j];
      if (jac) jac->row(row) = (models_[j]->gradient(x).cwiseProduct(width_) / s_[j]).transpose();
    }
    for (Eigen::Index i = 0; i < kk; ++i) {
      r[static_cast<Eigen::Index>(m) + i] = sqrt_lambda_ * (2.0 * u[i] - 1.0);
      if (jac) (*jac)(static_cast<Eigen::Index>(m) + i, i) = 2.0 * sqrt_lambda_;
    }
    return r.squaredNorm();
  }

 private:
  std::vector<const ResponseModel*> models_;
  std::vector<double> t_, s_;
  double sqrt_lambda_;
  Eigen::VectorXd width_;
};

// Projected Levenberg-Marquardt on [0,1]^k. A variable on a bound whose gradient points out of
// the box is held there for the step; the others take a damped Gauss-Newton step, clipped to the
// box. Damping adapts on success/failure, so a clipped step that does not descend gets shorter.
Eigen::VectorXd minimise(const LeastSquaresProblem& p, Eigen::VectorXd u, int max_iterations) {
  const Eigen::Index k = p.k();
  Eigen::VectorXd r, r_new;
  Eigen::MatrixXd jac, jac_new;
  double f = p.evaluate(u, r, &jac);
  Eigen::MatrixXd a = jac.transpose() * jac;
  double mu = 1e-3 * std::max(a.diagonal().maxCoeff(), 1e-12);
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd g = jac.transpose() * r;
    std::vector<Eigen::Index> free_vars;
    for (Eigen::Index i = 0; i < k; ++i) {
      if (p.width()[i] <= 0.0) continue;  // fixed parameter
      if ((u[i] <= 0.0 && g[i] > 0.0) || (u[i] >= 1.0 && g[i] < 0.0)) continue;
      free_vars.push_back(i);
    }
    if (free_vars.empty()) break;
    const Eigen::Index nf = static_cast<Eigen::Index>(free_vars.size());
    Eigen::MatrixXd af(nf, nf);
    Eigen::VectorXd gf(nf);
    for (Eigen::Index i = 0; i < nf; ++i) {
      gf[i] = g[free_vars[i]];
      for (Eigen::Index j = 0; j < nf; ++j) af(i, j) = a(free_vars[i], free_vars[j]);
    }
    if (gf.norm() <= 1e-15 * (1.0 + f)) break;  // stationary on the free set

    bool accepted = false;
    while (!accepted && mu < 1e20) {
      Eigen::MatrixXd damped = af;
      damped.diagonal().array() += mu;
      const Eigen::VectorXd step = damped.ldlt().solve(-gf);
      Eigen::VectorXd u_new = u;
      for (Eigen::Index i = 0; i < nf; ++i)
        u_new[free_vars[i]] = std::clamp(u[free_vars[i]] + step[i], 0.0, 1.0);
      const double moved = (u_new - u).norm();
      const double f_new = p.evaluate(u_new, r_new, &jac_new);
      if (f_new < f) {
        const double gain = f - f_new;
        u = u_new;
        r = r_new;
        jac = jac_new;
        a = jac.transpose() * jac;
        f = f_new;
        mu = std::max(mu / 3.0, 1e-15);
        accepted = true;
        if (gain <= 1e-15 * f || moved <= 1e-14) return u;
      } else {
        if (moved <= 1e-14) return u;  // the step no longer moves u: converged on the bounds
        mu *= 4.0;
      }
    }
    if (!accepted) break;
  }
  return u;
}

std::string format_target(const std::string& name, const Target& t) {
  std::ostringstream s;
  s.precision(4);
  s << name << " = " << t.value << " +- " << t.std;
  return s.str();
}

}  // namespace

InverseResult solve_inverse(const std::vector<ResponseModel>& models, const std::vector<Target>& targets,
                            const InverseOptions& o) {
  if (models.empty()) throw std::invalid_argument("solve_inverse: no models");
  if (targets.size() != models.size())
    throw std::invalid_argument("solve_inverse: " + std::to_string(targets.size()) + " targets for " +
                                std::to_string(models.size()) + " models");
  const ParameterSpace& space = models.front().space();
  if (space.size() == 0) throw std::invalid_argument("solve_inverse: the models' parameter space is empty");
  for (std::size_t j = 0; j < models.size(); ++j) {
    if (models[j].space() != space)
      throw std::invalid_argument("solve_inverse: models[" + std::to_string(j) +
                                  "] has a different parameter space from models[0]");
    if (!std::isfinite(targets[j].value))
      throw std::invalid_argument("solve_inverse: targets[" + std::to_string(j) + "].value is not finite");
    if (!(targets[j].std > 0.0) || !std::isfinite(targets[j].std))
      throw std::invalid_argument("solve_inverse: targets[" + std::to_string(j) + "].std must be finite and > 0");
  }
  if (!(o.regularisation >= 0.0) || !std::isfinite(o.regularisation))
    throw std::invalid_argument("solve_inverse: options.regularisation must be finite and >= 0");
  if (o.samples < 0) throw std::invalid_argument("solve_inverse: options.samples must be >= 0");
  if (o.starts < 0) throw std::invalid_argument("solve_inverse: options.starts must be >= 0");
  if (o.max_iterations < 1) throw std::invalid_argument("solve_inverse: options.max_iterations must be >= 1");

  const std::size_t m = models.size();
  const Eigen::Index k = static_cast<Eigen::Index>(space.size());
  std::vector<const ResponseModel*> all;
  for (const ResponseModel& model : models) all.push_back(&model);
  std::vector<double> t, s;
  for (const Target& target : targets) {
    t.push_back(target.value);
    s.push_back(target.std);
  }
  const LeastSquaresProblem problem(all, t, s, o.regularisation);

  // Samples: starting points, the models' ranges, and the 1-std consistent set.
  Eigen::MatrixXd unit(0, k);
  if (o.samples > 0) unit = latin_hypercube(space, o.samples, o.seed).coded(Coding::Unit);
  const Eigen::Index ns = unit.rows();
  Eigen::MatrixXd pred(ns, static_cast<Eigen::Index>(m));
  Eigen::VectorXd objective(ns);
  const Eigen::MatrixXd sample_points = space.to_physical_rows(unit, Coding::Unit);
  for (std::size_t j = 0; j < m; ++j) pred.col(static_cast<Eigen::Index>(j)) = models[j].predict_rows(sample_points);
  Eigen::VectorXd r;
  for (Eigen::Index i = 0; i < ns; ++i) objective[i] = problem.evaluate(unit.row(i).transpose(), r, nullptr);
  auto best_samples = [&](const Eigen::VectorXd& score, int count) {
    std::vector<Eigen::Index> idx(static_cast<std::size_t>(ns));
    std::iota(idx.begin(), idx.end(), 0);
    const std::size_t c = std::min<std::size_t>(static_cast<std::size_t>(count), idx.size());
    std::partial_sort(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(c), idx.end(),
                      [&](Eigen::Index a, Eigen::Index b) { return score[a] < score[b]; });
    idx.resize(c);
    return idx;
  };
  const Eigen::VectorXd centre = Eigen::VectorXd::Constant(k, 0.5);

  InverseResult res;
  res.total_samples = static_cast<int>(ns);

  // Range of each model over the box: least squares towards a target far beyond the sampled
  // extreme is minimised exactly where the model is extreme, so the same solver finds it.
  res.model_min.resize(static_cast<Eigen::Index>(m));
  res.model_max.resize(static_cast<Eigen::Index>(m));
  for (std::size_t j = 0; j < m; ++j) {
    const Eigen::Index jj = static_cast<Eigen::Index>(j);
    const double c0 = models[j].predict(space.centre());
    double lo = c0, hi = c0;
    if (ns > 0) {
      lo = std::min(lo, pred.col(jj).minCoeff());
      hi = std::max(hi, pred.col(jj).maxCoeff());
    }
    const double far = 1e3 * (hi - lo + std::abs(c0) + 1.0);
    for (int side = 0; side < 2; ++side) {
      const double goal = side == 0 ? lo - far : hi + far;
      const LeastSquaresProblem extreme({all[j]}, {goal}, {1.0}, 0.0);
      std::vector<Eigen::VectorXd> starts{centre};
      if (ns > 0) {
        const Eigen::VectorXd score = side == 0 ? Eigen::VectorXd(pred.col(jj)) : Eigen::VectorXd(-pred.col(jj));
        for (Eigen::Index i : best_samples(score, 3)) starts.push_back(unit.row(i).transpose());
      }
      for (const Eigen::VectorXd& u0 : starts) {
        const double v = models[j].predict(space.to_physical(minimise(extreme, u0, o.max_iterations), Coding::Unit));
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    res.model_min[jj] = lo;
    res.model_max[jj] = hi;
    res.in_range.push_back(t[j] + s[j] >= lo && t[j] - s[j] <= hi);
  }

  // The calibrated point: best of LM from the centre and from the best samples.
  std::vector<Eigen::VectorXd> starts{centre};
  if (ns > 0)
    for (Eigen::Index i : best_samples(objective, o.starts)) starts.push_back(unit.row(i).transpose());
  Eigen::VectorXd best_u = centre;
  double best_f = std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& u0 : starts) {
    const Eigen::VectorXd u = minimise(problem, u0, o.max_iterations);
    const double f = problem.evaluate(u, r, nullptr);
    if (f < best_f) {
      best_f = f;
      best_u = u;
    }
  }
  res.point = space.to_physical(best_u, Coding::Unit);
  res.point = space.clamp(res.point);  // round-off of the affine map must not leave the box
  res.predicted.resize(static_cast<Eigen::Index>(m));
  res.z.resize(static_cast<Eigen::Index>(m));
  for (std::size_t j = 0; j < m; ++j) {
    const Eigen::Index jj = static_cast<Eigen::Index>(j);
    res.predicted[jj] = models[j].predict(res.point);
    res.z[jj] = (res.predicted[jj] - t[j]) / s[j];
  }
  res.misfit = res.z.squaredNorm();
  res.reachable = res.z.cwiseAbs().maxCoeff() <= 1.0 + 1e-9;

  // Uncertainty: extent of the sampled 1-std consistent set.
  res.lower = res.point;
  res.upper = res.point;
  for (Eigen::Index i = 0; i < ns; ++i) {
    bool ok = true;
    for (std::size_t j = 0; j < m && ok; ++j) ok = std::abs(pred(i, static_cast<Eigen::Index>(j)) - t[j]) <= s[j];
    if (!ok) continue;
    ++res.consistent_samples;
    res.lower = res.lower.cwiseMin(sample_points.row(i).transpose());
    res.upper = res.upper.cwiseMax(sample_points.row(i).transpose());
  }

  std::ostringstream msg;
  msg.precision(4);
  if (res.reachable) {
    msg << "all " << m << " target(s) reproduced within 1 std (max |z| = " << res.z.cwiseAbs().maxCoeff() << "); "
        << res.consistent_samples << " of " << ns << " samples are consistent";
  } else {
    bool any_out = false;
    for (std::size_t j = 0; j < m; ++j) {
      if (res.in_range[j]) continue;
      any_out = true;
      msg << "target " << j << " (" << format_target(models[j].response_name(), targets[j])
          << ") is outside the model's reachable range [" << res.model_min[static_cast<Eigen::Index>(j)] << ", "
          << res.model_max[static_cast<Eigen::Index>(j)] << "] over the box; ";
    }
    if (!any_out)
      msg << "every target is within its model's range but they cannot all be met within 1 std; ";
    msg << "returning the closest point (max |z| = " << res.z.cwiseAbs().maxCoeff() << ")";
  }
  res.message = msg.str();
  return res;
}

InverseResult solve_inverse(const ResponseModel& model, const Target& target, const InverseOptions& options) {
  return solve_inverse(std::vector<ResponseModel>{model}, std::vector<Target>{target}, options);
}

}  // namespace regolith::calibration
