#include "calibration/parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace regolith::calibration {

const char* coding_name(Coding c) {
  switch (c) {
    case Coding::Symmetric: return "coded [-1,1]";
    case Coding::Unit: return "coded [0,1]";
    case Coding::Physical: return "physical";
  }
  return "?";
}

namespace {

std::string entry(std::size_t i, const std::string& name) {
  std::ostringstream s;
  s << "ParameterRange[" << i << "]";
  if (!name.empty()) s << " '" << name << "'";
  return s.str();
}

// Symmetric coded value s = (physical - centre) / half_width; Unit is (s + 1) / 2.
struct Affine {
  double centre, half_width;
};

Affine affine(const ParameterRange& r) { return {0.5 * (r.lo + r.hi), 0.5 * (r.hi - r.lo)}; }

}  // namespace

void validate_ranges(const std::vector<ParameterRange>& ranges) {
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const ParameterRange& r = ranges[i];
    if (r.name.empty()) throw std::invalid_argument(entry(i, "") + ": field 'name' is empty");
    for (std::size_t j = 0; j < i; ++j)
      if (ranges[j].name == r.name)
        throw std::invalid_argument(entry(i, r.name) + ": field 'name' duplicates ParameterRange[" +
                                    std::to_string(j) + "]");
    if (!std::isfinite(r.lo))
      throw std::invalid_argument(entry(i, r.name) + ": field 'lo' is not finite (" + std::to_string(r.lo) +
                                  ")");
    if (!std::isfinite(r.hi))
      throw std::invalid_argument(entry(i, r.name) + ": field 'hi' is not finite (" + std::to_string(r.hi) +
                                  ")");
    if (r.lo > r.hi) {
      std::ostringstream s;
      s << entry(i, r.name) << ": field 'lo' (" << r.lo << ") is greater than field 'hi' (" << r.hi << ")";
      throw std::invalid_argument(s.str());
    }
  }
}

ParameterSpace::ParameterSpace(std::vector<ParameterRange> ranges) : ranges_(std::move(ranges)) {
  validate_ranges(ranges_);
}

std::vector<std::string> ParameterSpace::names() const {
  std::vector<std::string> n;
  for (const auto& r : ranges_) n.push_back(r.name);
  return n;
}

std::size_t ParameterSpace::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < ranges_.size(); ++i)
    if (ranges_[i].name == name) return i;
  throw std::invalid_argument("ParameterSpace: no parameter named '" + name + "'");
}

Eigen::VectorXd ParameterSpace::lower() const {
  Eigen::VectorXd v(size());
  for (std::size_t i = 0; i < size(); ++i) v[i] = ranges_[i].lo;
  return v;
}

Eigen::VectorXd ParameterSpace::upper() const {
  Eigen::VectorXd v(size());
  for (std::size_t i = 0; i < size(); ++i) v[i] = ranges_[i].hi;
  return v;
}

Eigen::VectorXd ParameterSpace::centre() const { return 0.5 * (lower() + upper()); }

void ParameterSpace::check_size(Eigen::Index n, const char* what) const {
  if (n != static_cast<Eigen::Index>(size()))
    throw std::invalid_argument(std::string("ParameterSpace: ") + what + " has " + std::to_string(n) +
                                " entries but the space has " + std::to_string(size()) + " parameters");
}

Eigen::VectorXd ParameterSpace::to_coded(const Eigen::VectorXd& physical, Coding coding) const {
  check_size(physical.size(), "physical point");
  if (coding == Coding::Physical) return physical;
  Eigen::VectorXd c(size());
  for (std::size_t i = 0; i < size(); ++i) {
    const Affine a = affine(ranges_[i]);
    const double s = a.half_width > 0.0 ? (physical[i] - a.centre) / a.half_width : 0.0;
    c[i] = coding == Coding::Symmetric ? s : 0.5 * (s + 1.0);
  }
  return c;
}

Eigen::VectorXd ParameterSpace::to_physical(const Eigen::VectorXd& coded, Coding coding) const {
  check_size(coded.size(), "coded point");
  if (coding == Coding::Physical) return coded;
  Eigen::VectorXd p(size());
  for (std::size_t i = 0; i < size(); ++i) {
    const Affine a = affine(ranges_[i]);
    const double s = coding == Coding::Symmetric ? coded[i] : 2.0 * coded[i] - 1.0;
    p[i] = a.centre + a.half_width * s;
  }
  return p;
}

Eigen::MatrixXd ParameterSpace::to_coded_rows(const Eigen::MatrixXd& physical, Coding coding) const {
  check_size(physical.cols(), "each physical row");
  Eigen::MatrixXd c(physical.rows(), physical.cols());
  for (Eigen::Index r = 0; r < physical.rows(); ++r) c.row(r) = to_coded(physical.row(r).transpose(), coding);
  return c;
}

Eigen::MatrixXd ParameterSpace::to_physical_rows(const Eigen::MatrixXd& coded, Coding coding) const {
  check_size(coded.cols(), "each coded row");
  Eigen::MatrixXd p(coded.rows(), coded.cols());
  for (Eigen::Index r = 0; r < coded.rows(); ++r) p.row(r) = to_physical(coded.row(r).transpose(), coding);
  return p;
}

Eigen::VectorXd ParameterSpace::coded_per_physical(Coding coding) const {
  Eigen::VectorXd d(size());
  for (std::size_t i = 0; i < size(); ++i) {
    const double w = ranges_[i].hi - ranges_[i].lo;
    if (coding == Coding::Physical)
      d[i] = 1.0;
    else if (w <= 0.0)
      d[i] = 0.0;
    else
      d[i] = (coding == Coding::Symmetric ? 2.0 : 1.0) / w;
  }
  return d;
}

bool ParameterSpace::contains(const Eigen::VectorXd& physical, double tolerance) const {
  check_size(physical.size(), "physical point");
  for (std::size_t i = 0; i < size(); ++i) {
    const double w = ranges_[i].hi - ranges_[i].lo;
    const double t = tolerance * (w > 0.0 ? w : 1.0);
    if (!(physical[i] >= ranges_[i].lo - t && physical[i] <= ranges_[i].hi + t)) return false;
  }
  return true;
}

Eigen::VectorXd ParameterSpace::clamp(const Eigen::VectorXd& physical) const {
  check_size(physical.size(), "physical point");
  Eigen::VectorXd p = physical;
  for (std::size_t i = 0; i < size(); ++i) p[i] = std::min(std::max(p[i], ranges_[i].lo), ranges_[i].hi);
  return p;
}

bool ParameterSpace::operator==(const ParameterSpace& other) const {
  if (size() != other.size()) return false;
  for (std::size_t i = 0; i < size(); ++i)
    if (ranges_[i].name != other.ranges_[i].name || ranges_[i].lo != other.ranges_[i].lo ||
        ranges_[i].hi != other.ranges_[i].hi)
      return false;
  return true;
}

}  // namespace regolith::calibration
