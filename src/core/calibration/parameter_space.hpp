#pragma once
// The box of calibrated parameters and the coded variables used by designs and regressions.
//
// Response surfaces of seed 001 (eq. 25) are written in coded variables so that coefficients of
// different parameters can be compared directly; seed 000 (eq. 2) is written in physical units.
// A ParameterSpace converts between the three so every other module can work in whichever one its
// formulae are stated in.
#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace regolith::calibration {

struct ParameterRange {
  std::string name;  // unique within a space; used in messages, tables and model legends
  double lo = 0.0;
  double hi = 0.0;  // lo == hi is allowed: a parameter held fixed
};

// Symmetric: lo -> -1, hi -> +1 (response-surface convention, the default).
// Unit:      lo ->  0, hi ->  1 (seed 001's convention for eq. 25, and the Morris grid).
// Physical:  the parameter itself (seed 000 eq. 2).
enum class Coding { Symmetric, Unit, Physical };
const char* coding_name(Coding c);

// Throws std::invalid_argument naming the entry and the field (name, lo or hi) at fault:
// empty or duplicated names, non-finite bounds, lo > hi.
void validate_ranges(const std::vector<ParameterRange>& ranges);

class ParameterSpace {
 public:
  ParameterSpace() = default;
  explicit ParameterSpace(std::vector<ParameterRange> ranges);  // validates

  std::size_t size() const { return ranges_.size(); }
  const ParameterRange& operator[](std::size_t i) const { return ranges_.at(i); }
  const std::vector<ParameterRange>& ranges() const { return ranges_; }
  std::vector<std::string> names() const;
  std::size_t index_of(const std::string& name) const;  // throws std::invalid_argument if absent

  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
  Eigen::VectorXd centre() const;

  // A fixed parameter (lo == hi) codes to the centre of the coded interval (0 or 0.5) and every
  // coded value maps back to lo: there is no scale to recover.
  Eigen::VectorXd to_coded(const Eigen::VectorXd& physical, Coding coding) const;
  Eigen::VectorXd to_physical(const Eigen::VectorXd& coded, Coding coding) const;
  // Row-wise versions: one run per row, one parameter per column.
  Eigen::MatrixXd to_coded_rows(const Eigen::MatrixXd& physical, Coding coding) const;
  Eigen::MatrixXd to_physical_rows(const Eigen::MatrixXd& coded, Coding coding) const;

  // d(coded)/d(physical) per parameter (0 for a fixed parameter): the chain rule for gradients.
  Eigen::VectorXd coded_per_physical(Coding coding) const;

  // tolerance is a fraction of each range width (absolute for a fixed parameter).
  bool contains(const Eigen::VectorXd& physical, double tolerance = 0.0) const;
  Eigen::VectorXd clamp(const Eigen::VectorXd& physical) const;

  // Same names and bounds in the same order.
  bool operator==(const ParameterSpace& other) const;
  bool operator!=(const ParameterSpace& other) const { return !(*this == other); }

 private:
  void check_size(Eigen::Index n, const char* what) const;
  std::vector<ParameterRange> ranges_;
};

}  // namespace regolith::calibration
