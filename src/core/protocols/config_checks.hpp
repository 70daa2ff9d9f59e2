#pragma once
// The checks of the protocol configurations' validate(): each failure a std::invalid_argument
// "<field>: <reason>" that names the field at fault.
#include <cmath>
#include <stdexcept>
#include <string>

namespace regolith::config_checks {

[[noreturn]] inline void bad(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}
inline void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) bad(field, what);
}
inline bool finite(double x) { return std::isfinite(x); }
// Runs config.validate(), naming `file` before the field at fault when a file is given.
template <class Config>
void validate_in_file(const Config& config, const std::string& file) {
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument((file.empty() ? "" : file + ": ") + e.what());
  }
}
inline void positive(double v, const std::string& field, const char* unit) {
  require(finite(v) && v > 0, field, std::string("must be a positive finite number (") + unit + ")");
}
inline void non_negative(double v, const std::string& field, const char* unit) {
  require(finite(v) && v >= 0, field, std::string("must be a finite number >= 0 (") + unit + ")");
}

}  // namespace regolith::config_checks
