#include "calibration/design.hpp"

#include <stdexcept>
#include <string>

#include "calibration/random.hpp"

namespace regolith::calibration {

Design full_factorial(const ParameterSpace& space, const std::vector<int>& levels) {
  if (space.size() == 0) throw std::invalid_argument("full_factorial: the parameter space is empty");
  if (levels.size() != space.size())
    throw std::invalid_argument("full_factorial: levels has " + std::to_string(levels.size()) +
                                " entries but the space has " + std::to_string(space.size()) + " parameters");
  Eigen::Index runs = 1;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (levels[i] < 1)
      throw std::invalid_argument("full_factorial: levels[" + std::to_string(i) + "] ('" + space[i].name +
                                  "') must be at least 1, got " + std::to_string(levels[i]));
    runs *= levels[i];
    if (runs > 100000000) throw std::invalid_argument("full_factorial: levels give more than 1e8 runs");
  }
  const Eigen::Index k = static_cast<Eigen::Index>(space.size());
  Design d{space, Eigen::MatrixXd(runs, k)};
  std::vector<int> index(space.size(), 0);  // odometer, last digit fastest
  for (Eigen::Index r = 0; r < runs; ++r) {
    for (Eigen::Index i = 0; i < k; ++i) {
      const ParameterRange& p = space[i];
      const int n = levels[i];
      // Computed from lo and the fraction, not by accumulating a step, so hi is hit exactly.
      d.points(r, i) = n == 1 ? 0.5 * (p.lo + p.hi) : p.lo + (p.hi - p.lo) * index[i] / (n - 1);
      if (index[i] == n - 1 && n > 1) d.points(r, i) = p.hi;
    }
    for (Eigen::Index i = k - 1; i >= 0; --i) {
      if (++index[i] < levels[i]) break;
      index[i] = 0;
    }
  }
  return d;
}

Design full_factorial(const ParameterSpace& space, int levels) {
  return full_factorial(space, std::vector<int>(space.size(), levels));
}

Design latin_hypercube(const ParameterSpace& space, int n, std::uint64_t seed, bool centred) {
  if (space.size() == 0) throw std::invalid_argument("latin_hypercube: the parameter space is empty");
  if (n < 1) throw std::invalid_argument("latin_hypercube: n (number of points) must be at least 1");
  const Eigen::Index k = static_cast<Eigen::Index>(space.size());
  Rng rng(seed);
  Eigen::MatrixXd unit(n, k);
  std::vector<int> strata(n);
  for (Eigen::Index i = 0; i < k; ++i) {
    for (int j = 0; j < n; ++j) strata[j] = j;
    rng.shuffle(strata);
    for (int j = 0; j < n; ++j) {
      const double offset = centred ? 0.5 : rng.uniform01();
      unit(j, i) = (strata[j] + offset) / n;
    }
  }
  return Design{space, space.to_physical_rows(unit, Coding::Unit)};
}

}  // namespace regolith::calibration
