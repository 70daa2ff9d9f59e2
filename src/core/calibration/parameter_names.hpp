#pragma once
// Checks of the parameter names a calibration or a service request gives against the names a
// protocol's configuration accepts (AorConfig / TriaxialConfig::parameter_names()), with the
// messages the services and the command-line tools share.
#include <string>
#include <vector>

namespace regolith::calibration {

bool is_known_name(const std::vector<std::string>& known, const std::string& name);
std::string joined_names(const std::vector<std::string>& known);  // "a, b, c"

// Throws std::invalid_argument naming field[i] for an empty, unknown or repeated name.
void check_parameter_names(const std::vector<std::string>& names, const std::vector<std::string>& known,
                           const std::string& field = "parameter_names");

}  // namespace regolith::calibration
