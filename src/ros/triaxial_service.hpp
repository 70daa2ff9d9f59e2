#pragma once
// /run_triaxial (regolith/RunTriaxial): triaxial tests, one per confining stress, in parallel
// processes (or in the node's process with ~in_process), and the Mohr-Coulomb fit of their peaks;
// results on triaxial/result (latched), progress on triaxial/progress. A bad request is answered
// at once with success: false and the field named.
#include <ros/ros.h>

#include <regolith/RunTriaxial.h>

#include <string>
#include <vector>

#include "calibration_params.hpp"
#include "service_context.hpp"
#include "triaxial_converters.hpp"

namespace regolith::ros_interface {

class TriaxialService {
 public:
  TriaxialService(ServiceContext& context, const CalibrationNodeSettings& settings);

  bool on_run_triaxial(regolith::RunTriaxial::Request& req, regolith::RunTriaxial::Response& res);
  // The tests of a checked plan, with the work lock held.
  void run_locked(const TriaxialPlan& plan, const std::vector<std::string>& names, const std::vector<double>& values,
                  regolith::RunTriaxial::Response& res);
  std::string result_topic() const { return result_pub_.getTopic(); }
  std::string service_name() const { return server_.getService(); }

 private:
  ServiceContext& ctx_;
  const CalibrationNodeSettings& settings_;
  ros::Publisher result_pub_, progress_pub_;
  ros::ServiceServer server_;
};

}  // namespace regolith::ros_interface
