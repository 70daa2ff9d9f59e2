#include "calibration/parameter_names.hpp"

#include <algorithm>
#include <stdexcept>

namespace regolith::calibration {

bool is_known_name(const std::vector<std::string>& known, const std::string& name) {
  return std::find(known.begin(), known.end(), name) != known.end();
}

std::string joined_names(const std::vector<std::string>& known) {
  std::string s;
  for (const auto& n : known) s += (s.empty() ? "" : ", ") + n;
  return s;
}

void check_parameter_names(const std::vector<std::string>& names, const std::vector<std::string>& known,
                           const std::string& field) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    if (names[i].empty()) throw std::invalid_argument(at + ": empty name");
    if (!is_known_name(known, names[i]))
      throw std::invalid_argument(at + ": unknown parameter '" + names[i] + "'; known: " + joined_names(known));
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == names[i]) throw std::invalid_argument(at + ": '" + names[i] + "' given twice");
  }
}

}  // namespace regolith::calibration
