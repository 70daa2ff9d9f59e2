#pragma once
// /run_aor (regolith/RunAor): one angle-of-repose test; publishes every result on aor/result
// (latched), progress on the context's progress topic and the forming pile through the frame
// streamer. A bad request is answered at once with success: false and the field named.
#include <ros/ros.h>

#include <regolith/AngleOfReposeResult.h>
#include <regolith/RunAor.h>

#include <string>
#include <vector>

#include "aor_frames.hpp"
#include "calibration_params.hpp"
#include "service_context.hpp"

namespace regolith::ros_interface {

class AorService {
 public:
  // `base` is the configuration a request modifies (the node's ~aor/*); it must outlive the service.
  AorService(ServiceContext& context, AorFrameStreamer& frames, const CalibrationNodeSettings& settings);

  bool on_run_aor(regolith::RunAor::Request& req, regolith::RunAor::Response& res);
  // The run itself, with the work lock held: `names` / `values` are the parameters it was given.
  void run_locked(AorConfig config, const std::vector<std::string>& names, const std::vector<double>& values,
                  regolith::RunAor::Response& res);
  // Every finished run (a request's, or one of a calibration's) goes out on aor/result.
  void publish_result(const regolith::AngleOfReposeResult& m) { result_pub_.publish(m); }
  std::string result_topic() const { return result_pub_.getTopic(); }
  std::string service_name() const { return server_.getService(); }

 private:
  ServiceContext& ctx_;
  AorFrameStreamer& frames_;
  const CalibrationNodeSettings& settings_;
  ros::Publisher result_pub_;
  ros::ServiceServer server_;
};

}  // namespace regolith::ros_interface
