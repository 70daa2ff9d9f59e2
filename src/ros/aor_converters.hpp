#pragma once
// Core <-> message converters of the angle-of-repose / calibration interface. The only place
// where core structs meet regolith/* messages; the node class only wires them to topics.
#include <regolith/AngleOfReposeResult.h>
#include <regolith/Calibrate.h>
#include <regolith/CalibrationResult.h>
#include <regolith/Progress.h>
#include <regolith/RunAor.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "calibration/aor_calibration.hpp"
#include "calibration_params.hpp"
#include "protocols/angle_of_repose.hpp"
#include "vtp_frames.hpp"

namespace regolith::ros_interface {

// ---- requests -> core. Both throw std::invalid_argument whose message starts with the request
// field at fault (parameter_names[1], parameter_values, lower[0], target_angle_deg, ...).
AorConfig aor_config_from_request(const regolith::RunAor::Request& req, const AorConfig& defaults);
calibration::AorCalibrationOptions calibration_from_request(const regolith::Calibrate::Request& req,
                                                             const CalibrationNodeSettings& settings);

// ---- core -> messages
// names / values: the parameters this run was given (request or design point).
regolith::AngleOfReposeResult to_msg(const AorResult& r, const AorConfig& c, const std::string& run_id,
                                     const std::vector<std::string>& names, const std::vector<double>& values,
                                     const std::string& frame_id);
regolith::CalibrationResult to_msg(const calibration::AorCalibrationResult& r,
                                   const calibration::AorCalibrationOptions& o, const std::string& frame_id);
regolith::Progress to_msg(const AorProgress& p, const std::string& task, const std::string& run_id,
                          double fraction_done, const std::string& message);
regolith::Progress to_msg(const calibration::CalibrationProgress& p);

// Particles of a frame as x, y, z (float32) and radius (float32) fields.
sensor_msgs::PointCloud2 to_cloud(const PolyFrame& particles, const std::string& frame_id, const ros::Time& stamp);
// The walls of a frame as one TRIANGLE_LIST marker per wall (CellData "wall"), namespace "walls".
visualization_msgs::MarkerArray walls_to_markers(const PolyFrame& walls, const std::string& frame_id,
                                                 const ros::Time& stamp);
// Funnel (cone + cylinder) or lifted cylinder, and the plate, from a config's geometry
// (axis at x = y = 0, plate at z = 0): shown before the first wall frame is written.
visualization_msgs::MarkerArray apparatus_markers(const AorConfig& c, const std::string& frame_id,
                                                  const ros::Time& stamp);

}  // namespace regolith::ros_interface
