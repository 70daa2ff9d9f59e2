#pragma once
// /calibrate (regolith/Calibrate): design -> runs -> response model -> inverse problem ->
// confirmation -> material YAML, against a target angle or the recordings of a recording set.
// A set with triaxial recordings runs the triaxial campaign (after the angle-of-repose one when
// the set holds both). Results on calibration/result (latched), progress on the context's topic,
// every angle-of-repose run on the AoR service's aor/result.
#include <ros/ros.h>

#include <regolith/Calibrate.h>
#include <regolith/CalibrationResult.h>

#include <string>

#include "aor_frames.hpp"
#include "aor_service.hpp"
#include "calibration_params.hpp"
#include "service_context.hpp"

namespace regolith::ros_interface {

class CalibrationService {
 public:
  CalibrationService(ServiceContext& context, AorService& aor, AorFrameStreamer& frames,
                     const CalibrationNodeSettings& settings);

  bool on_calibrate(regolith::Calibrate::Request& req, regolith::Calibrate::Response& res);
  // An angle-of-repose campaign, with the work lock held. publish: false when a triaxial campaign
  // follows and publishes the combined result.
  void calibrate_aor_locked(calibration::AorCalibrationOptions options, regolith::Calibrate::Response& res,
                            bool publish = true);
  std::string service_name() const { return server_.getService(); }

 private:
  // /calibrate for a recording set with triaxial recordings (with_aor: it has AoR ones too).
  bool on_calibrate_triaxial(const regolith::Calibrate::Request& req, regolith::Calibrate::Response& res,
                             bool with_aor);

  ServiceContext& ctx_;
  AorService& aor_;
  AorFrameStreamer& frames_;
  const CalibrationNodeSettings& settings_;
  ros::Publisher result_pub_;
  ros::ServiceServer server_;
};

}  // namespace regolith::ros_interface
