#pragma once
// Space-filling and factorial designs: the run plans of a calibration campaign.
// Every design is a table of physical parameter values, one run per row, so it can be handed to
// the simulation driver as-is and its rows line up with the responses that come back.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "calibration/parameter_space.hpp"

namespace regolith::calibration {

struct Design {
  ParameterSpace space;
  Eigen::MatrixXd points;  // physical values; rows = runs, columns = parameters in space order

  Eigen::Index runs() const { return points.rows(); }
  Eigen::MatrixXd coded(Coding coding) const { return space.to_coded_rows(points, coding); }
};

// Full factorial on equally spaced levels from lo to hi (one level = the centre).
// Rows are in lexicographic order with the last parameter varying fastest, i.e. nested loops in
// the order the parameters are listed. Throws std::invalid_argument if a level count is < 1 or
// there is not one count per parameter.
Design full_factorial(const ParameterSpace& space, const std::vector<int>& levels);
Design full_factorial(const ParameterSpace& space, int levels);  // same count for every parameter

// Latin hypercube: each parameter's range is cut into n equal strata and every stratum holds
// exactly one point. Within a stratum the point is uniform, or at the stratum's middle when
// centred is true. Deterministic for a given seed on every standard library (see random.hpp).
Design latin_hypercube(const ParameterSpace& space, int n, std::uint64_t seed, bool centred = false);

}  // namespace regolith::calibration
