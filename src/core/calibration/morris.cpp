#include "calibration/morris.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "calibration/random.hpp"

namespace regolith::calibration {

namespace {

void check_grid_arguments(const char* where, const ParameterSpace& space, int levels) {
  if (space.size() == 0) throw std::invalid_argument(std::string(where) + ": the parameter space is empty");
  if (levels < 2 || levels % 2 != 0)
    throw std::invalid_argument(std::string(where) + ": levels (p) must be even and at least 2, got " +
                                std::to_string(levels) +
                                " (for odd p the step p/(2(p-1)) is not a whole number of grid steps)");
  for (std::size_t i = 0; i < space.size(); ++i)
    if (!(space[i].lo < space[i].hi))
      throw std::invalid_argument(std::string(where) + ": parameter '" + space[i].name +
                                  "' has lo == hi; a fixed parameter cannot be screened");
}

MorrisDesign make_shell(const ParameterSpace& space, int levels) {
  MorrisDesign d;
  d.space = space;
  d.levels = levels;
  d.delta = static_cast<double>(levels / 2) / (levels - 1);
  return d;
}

// Partition of rows into paths: recursive exact cover over the candidate paths.
class ExactCover {
 public:
  ExactCover(int rows, const std::vector<std::vector<int>>& paths) : paths_(paths), by_row_(rows), covered_(rows, 0) {
    for (std::size_t p = 0; p < paths.size(); ++p)
      for (int r : paths[p]) by_row_[r].push_back(static_cast<int>(p));
  }

  bool solve() {
    // The uncovered row with the fewest usable paths first: fails fast and is exact for the
    // common case where the trajectories are disjoint components of the link graph.
    int best_row = -1;
    std::vector<int> best;
    for (std::size_t r = 0; r < by_row_.size(); ++r) {
      if (covered_[r]) continue;
      std::vector<int> usable;
      for (int p : by_row_[r])
        if (usable_path(p)) usable.push_back(p);
      if (best_row < 0 || usable.size() < best.size()) {
        best_row = static_cast<int>(r);
        best = std::move(usable);
        if (best.empty()) return false;
      }
    }
    if (best_row < 0) return true;  // everything covered
    for (int p : best) {
      set(p, 1);
      chosen_.push_back(p);
      if (solve()) return true;
      chosen_.pop_back();
      set(p, 0);
    }
    return false;
  }

  const std::vector<int>& chosen() const { return chosen_; }

 private:
  bool usable_path(int p) const {
    for (int r : paths_[p])
      if (covered_[r]) return false;
    return true;
  }
  void set(int p, char v) {
    for (int r : paths_[p]) covered_[r] = v;
  }
  const std::vector<std::vector<int>>& paths_;
  std::vector<std::vector<int>> by_row_;
  std::vector<char> covered_;
  std::vector<int> chosen_;
};

}  // namespace

MorrisDesign morris_design(const ParameterSpace& space, int levels, int trajectories, std::uint64_t seed) {
  check_grid_arguments("morris_design", space, levels);
  if (trajectories < 1)
    throw std::invalid_argument("morris_design: trajectories (r) must be at least 1, got " +
                                std::to_string(trajectories));
  MorrisDesign d = make_shell(space, levels);
  const int k = static_cast<int>(space.size());
  const int half = levels / 2;  // delta in grid steps
  const int rows = trajectories * (k + 1);
  d.grid.resize(rows, k);
  Rng rng(seed);
  std::vector<int> base(k), current(k), order(k);
  for (int t = 0; t < trajectories; ++t) {
    for (int i = 0; i < k; ++i) {
      // Base in [0, half): both base and base + half are grid levels, and together they cover
      // every level, so the marginal distribution of visited levels is uniform.
      base[i] = static_cast<int>(rng.below(static_cast<std::uint64_t>(half)));
      const bool upward = rng.below(2) == 0;
      current[i] = upward ? base[i] : base[i] + half;
    }
    std::iota(order.begin(), order.end(), 0);
    rng.shuffle(order);
    std::vector<int> rows_of_t;
    const int first = t * (k + 1);
    for (int i = 0; i < k; ++i) d.grid(first, i) = current[i];
    rows_of_t.push_back(first);
    for (int m = 0; m < k; ++m) {
      const int i = order[m];
      current[i] = current[i] == base[i] ? base[i] + half : base[i];
      for (int j = 0; j < k; ++j) d.grid(first + m + 1, j) = current[j];
      rows_of_t.push_back(first + m + 1);
    }
    d.trajectories.push_back(std::move(rows_of_t));
  }
  const Eigen::MatrixXd unit = d.grid.cast<double>() / static_cast<double>(levels - 1);
  d.points = space.to_physical_rows(unit, Coding::Unit);
  return d;
}

MorrisDesign morris_from_table(const ParameterSpace& space, const Eigen::MatrixXd& physical_points, int levels) {
  check_grid_arguments("morris_from_table", space, levels);
  const int k = static_cast<int>(space.size());
  const int rows = static_cast<int>(physical_points.rows());
  if (physical_points.cols() != k)
    throw std::invalid_argument("morris_from_table: the table has " + std::to_string(physical_points.cols()) +
                                " columns but the space has " + std::to_string(k) + " parameters");
  if (rows == 0 || rows % (k + 1) != 0)
    throw std::invalid_argument("morris_from_table: " + std::to_string(rows) +
                                " runs is not a positive multiple of k+1 = " + std::to_string(k + 1));
  MorrisDesign d = make_shell(space, levels);
  d.points = physical_points;
  const int half = levels / 2;
  const Eigen::MatrixXd unit = space.to_coded_rows(physical_points, Coding::Unit);
  d.grid.resize(rows, k);
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < k; ++i) {
      const double g = unit(r, i) * (levels - 1);
      const double nearest = std::round(g);
      // Tables are printed with few digits; 1e-6 of a grid step tolerates that and nothing else.
      if (!(std::abs(g - nearest) <= 1e-6) || nearest < 0 || nearest > levels - 1) {
        std::ostringstream s;
        s << "morris_from_table: row " << r << ", parameter '" << space[i].name << "': value "
          << physical_points(r, i) << " is not on the " << levels << "-level grid of [" << space[i].lo << ", "
          << space[i].hi << "]";
        throw std::invalid_argument(s.str());
      }
      d.grid(r, i) = static_cast<int>(nearest);
    }

  // Links: rows one delta apart in exactly one parameter.
  std::vector<std::vector<std::pair<int, int>>> links(rows);  // (other row, parameter)
  for (int a = 0; a < rows; ++a)
    for (int b = a + 1; b < rows; ++b) {
      int changed = -1, count = 0;
      for (int i = 0; i < k && count < 2; ++i)
        if (d.grid(a, i) != d.grid(b, i)) {
          ++count;
          changed = i;
        }
      if (count == 1 && std::abs(d.grid(a, changed) - d.grid(b, changed)) == half) {
        links[a].push_back({b, changed});
        links[b].push_back({a, changed});
      }
    }

  // Every path of k+1 rows stepping each parameter once is a candidate trajectory; it is stored
  // once, in the direction that starts at the lower row index.
  std::vector<std::vector<int>> paths;
  std::vector<int> path;
  std::vector<char> on_path(rows, 0), stepped(k, 0);
  const std::size_t max_paths = 1000000;
  std::function<void(int)> extend = [&](int row) {
    if (static_cast<int>(path.size()) == k + 1) {
      if (path.front() < path.back()) {
        paths.push_back(path);
        if (paths.size() > max_paths)
          throw std::invalid_argument("morris_from_table: more than 1e6 candidate trajectories; the table is "
                                      "not a recognisable Morris design");
      }
      return;
    }
    for (const auto& [next, i] : links[row]) {
      if (on_path[next] || stepped[i]) continue;
      on_path[next] = 1;
      stepped[i] = 1;
      path.push_back(next);
      extend(next);
      path.pop_back();
      stepped[i] = 0;
      on_path[next] = 0;
    }
  };
  for (int s = 0; s < rows; ++s) {
    path.assign(1, s);
    on_path[s] = 1;
    extend(s);
    on_path[s] = 0;
  }

  ExactCover cover(rows, paths);
  if (!cover.solve())
    throw std::invalid_argument("morris_from_table: the " + std::to_string(rows) + " runs cannot be split into " +
                                std::to_string(rows / (k + 1)) + " one-at-a-time trajectories of " +
                                std::to_string(k + 1) + " runs with steps of delta = " + std::to_string(d.delta));
  std::vector<int> chosen = cover.chosen();
  std::sort(chosen.begin(), chosen.end(), [&](int a, int b) { return paths[a].front() < paths[b].front(); });
  for (int p : chosen) d.trajectories.push_back(paths[p]);
  return d;
}

MorrisResult analyze_morris(const MorrisDesign& design, const Eigen::VectorXd& responses) {
  const Eigen::Index runs = design.runs();
  if (responses.size() != runs)
    throw std::invalid_argument("analyze_morris: responses has " + std::to_string(responses.size()) +
                                " values but the design has " + std::to_string(runs) + " runs");
  for (Eigen::Index r = 0; r < runs; ++r)
    if (!std::isfinite(responses[r]))
      throw std::invalid_argument("analyze_morris: responses[" + std::to_string(r) + "] is not finite");
  const std::size_t k = design.space.size();
  const Eigen::MatrixXd unit = design.coded(Coding::Unit);
  MorrisResult result;
  result.factors.resize(k);
  for (std::size_t i = 0; i < k; ++i) result.factors[i].name = design.space[i].name;

  for (std::size_t t = 0; t < design.trajectories.size(); ++t) {
    const std::vector<int>& rows = design.trajectories[t];
    for (std::size_t m = 1; m < rows.size(); ++m) {
      const int a = rows[m - 1], b = rows[m];
      if (a < 0 || b < 0 || a >= runs || b >= runs)
        throw std::invalid_argument("analyze_morris: trajectory " + std::to_string(t) + " has a row out of range");
      int changed = -1, count = 0;
      for (std::size_t i = 0; i < k; ++i)
        if (std::abs(unit(b, i) - unit(a, i)) > 1e-9) {
          ++count;
          changed = static_cast<int>(i);
        }
      if (count != 1)
        throw std::invalid_argument("analyze_morris: trajectory " + std::to_string(t) + " step " +
                                    std::to_string(m) + " changes " + std::to_string(count) +
                                    " parameters; a Morris step changes exactly one");
      const double du = unit(b, changed) - unit(a, changed);
      result.factors[changed].effects.push_back((responses[b] - responses[a]) / du);
    }
  }

  double max_abs_mu = 0.0, max_mu_star = 0.0, max_sigma = 0.0;
  for (MorrisFactor& f : result.factors) {
    const std::size_t n = f.effects.size();
    if (n == 0) throw std::invalid_argument("analyze_morris: parameter '" + f.name + "' is never stepped");
    double sum = 0.0, sum_abs = 0.0;
    for (double e : f.effects) {
      sum += e;
      sum_abs += std::abs(e);
    }
    f.mu = sum / n;
    f.mu_star = sum_abs / n;
    double ss = 0.0;
    for (double e : f.effects) ss += (e - f.mu) * (e - f.mu);
    f.sigma = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
    max_abs_mu = std::max(max_abs_mu, std::abs(f.mu));
    max_mu_star = std::max(max_mu_star, f.mu_star);
    max_sigma = std::max(max_sigma, f.sigma);
  }
  for (MorrisFactor& f : result.factors) {
    f.mu_normalised = max_abs_mu > 0.0 ? f.mu / max_abs_mu : 0.0;
    f.mu_star_normalised = max_mu_star > 0.0 ? f.mu_star / max_mu_star : 0.0;
    f.sigma_normalised = max_sigma > 0.0 ? f.sigma / max_sigma : 0.0;
  }
  return result;
}

std::vector<std::size_t> MorrisResult::ranking_by_mu_star() const {
  std::vector<std::size_t> order(factors.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return factors[a].mu_star > factors[b].mu_star; });
  return order;
}

const MorrisFactor& MorrisResult::factor(const std::string& name) const {
  for (const MorrisFactor& f : factors)
    if (f.name == name) return f;
  throw std::invalid_argument("MorrisResult: no factor named '" + name + "'");
}

std::string MorrisResult::table() const {
  std::ostringstream s;
  std::size_t width = 6;
  for (const MorrisFactor& f : factors) width = std::max(width, f.name.size());
  char line[256];
  std::snprintf(line, sizeof line, "%-*s %10s %10s %10s %8s %8s\n", static_cast<int>(width), "factor", "mu",
                "mu*", "sigma", "mu*/max", "sig/max");
  s << line;
  for (std::size_t i : ranking_by_mu_star()) {
    const MorrisFactor& f = factors[i];
    std::snprintf(line, sizeof line, "%-*s %10.4g %10.4g %10.4g %8.3f %8.3f\n", static_cast<int>(width),
                  f.name.c_str(), f.mu, f.mu_star, f.sigma, f.mu_star_normalised, f.sigma_normalised);
    s << line;
  }
  return s.str();
}

}  // namespace regolith::calibration
