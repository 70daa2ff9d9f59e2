#pragma once
// Morris elementary-effects screening (Morris 1991; Saltelli et al. 2004), as used by seed 001
// (6-level grid, 7 trajectories, 49 runs, Table 7).
//
// The grid has p levels {0, 1/(p-1), ..., 1} in unit-coded variables. A trajectory is k+1 runs;
// consecutive runs differ in exactly one parameter, by delta = p / (2 (p - 1)), and every
// parameter is stepped exactly once. Only even p is accepted: for odd p, delta is not a whole
// number of grid steps and a step would leave the grid.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/design.hpp"

namespace regolith::calibration {

struct MorrisDesign : Design {
  int levels = 0;       // p
  double delta = 0.0;   // step in unit-coded variables
  Eigen::MatrixXi grid;  // level index 0..p-1 of every run and parameter
  // Row indices of each trajectory in visiting order (k+1 each). For a generated design they are
  // consecutive blocks; for a design recovered from a table they point into that table.
  std::vector<std::vector<int>> trajectories;
};

// r trajectories of k+1 runs (r (k+1) rows, trajectory t in rows t(k+1) .. t(k+1)+k). Each
// trajectory draws a base level per parameter from the levels that leave room for a +delta step,
// a random direction per parameter and a random order of the parameters (Morris' B* matrix).
// Throws std::invalid_argument for p odd or < 2, r < 1, an empty space or a fixed parameter.
MorrisDesign morris_design(const ParameterSpace& space, int levels, int trajectories, std::uint64_t seed);

// Recovers the trajectories of a Morris design from a table of runs in any row order (seed 001's
// Table 7 is sorted by the response). Rows are snapped to the p-level grid; two rows are linked
// when they differ in exactly one parameter by delta; the rows are then partitioned into paths of
// k+1 rows that step every parameter once (exact cover, first solution in row order). Throws
// std::invalid_argument if a value is off the grid or no such partition exists.
MorrisDesign morris_from_table(const ParameterSpace& space, const Eigen::MatrixXd& physical_points, int levels);

struct MorrisFactor {
  std::string name;
  std::vector<double> effects;  // one per trajectory, per unit-coded change (d response / d unit)
  double mu = 0.0;              // mean effect: sign says the direction of a monotone influence
  double mu_star = 0.0;         // mean |effect|: overall influence (Campolongo et al. 2007)
  double sigma = 0.0;           // sample standard deviation (r-1): nonlinearity and interactions
  // Divided by the largest value over the factors (|mu| for mu), as in seed 001 Figs 5 and 6.
  double mu_normalised = 0.0;
  double mu_star_normalised = 0.0;
  double sigma_normalised = 0.0;
};

struct MorrisResult {
  std::vector<MorrisFactor> factors;  // in parameter order

  // Factor indices, most influential first (by mu_star; ties keep parameter order).
  std::vector<std::size_t> ranking_by_mu_star() const;
  const MorrisFactor& factor(const std::string& name) const;  // throws std::invalid_argument
  std::string table() const;  // human-readable summary
};

// Elementary effect of step a -> b in parameter i: (y_b - y_a) / (u_b - u_a), u unit-coded, so a
// downward step gives the same sign as an upward one. Throws std::invalid_argument if responses
// does not have one finite value per run.
MorrisResult analyze_morris(const MorrisDesign& design, const Eigen::VectorXd& responses);

}  // namespace regolith::calibration
