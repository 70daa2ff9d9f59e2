#pragma once
// The calibration node: the angle-of-repose test and its calibration as ROS services.
//
//   services  run_aor    (regolith/RunAor)     one AoR test
//             calibrate  (regolith/Calibrate)  design -> runs -> model -> inverse -> confirm -> YAML
//   topics    aor/result            regolith/AngleOfReposeResult  (latched; every finished run)
//             calibration/result    regolith/CalibrationResult    (latched)
//             calibration/progress  regolith/Progress             (while anything runs)
//             aor/particles         sensor_msgs/PointCloud2       (frames of the running test)
//             aor/apparatus         visualization_msgs/MarkerArray (funnel / cylinder and plate)
//
// Names are relative to the node's namespace (global /run_aor, /calibrate, ... in aor.launch).
// Requests are checked before anything runs and answered at once with success: false and a
// message naming the field. Long work runs on the service thread of an AsyncSpinner, one task
// at a time (a second waits up to ~queue_timeout, then gets "busy"); the other spinner threads
// keep answering. While a test runs, a watcher thread publishes the VTK frames it writes.
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>

#include <regolith/Calibrate.h>
#include <regolith/RunAor.h>

#include "calibration_params.hpp"

namespace regolith::ros_interface {

class CalibrationNode {
 public:
  // Reads the settings (throws std::invalid_argument naming a bad ~parameter), advertises.
  CalibrationNode(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~CalibrationNode();
  CalibrationNode(const CalibrationNode&) = delete;
  CalibrationNode& operator=(const CalibrationNode&) = delete;

  // Starts the frame watcher and, with ~run_at_start, the start-up task on its own thread.
  void start();
  // Makes running work stop at its next progress report and joins the node's threads.
  void shutdown();
  int spinner_threads() const { return 4; }

  bool on_run_aor(regolith::RunAor::Request& req, regolith::RunAor::Response& res);
  bool on_calibrate(regolith::Calibrate::Request& req, regolith::Calibrate::Response& res);

  const CalibrationNodeSettings& settings() const { return settings_; }

 private:
  bool acquire(std::unique_lock<std::timed_mutex>& lock, const std::string& task, std::string& busy_message);
  // The bodies, with the work lock held.
  void run_aor_locked(AorConfig config, const std::vector<std::string>& names, const std::vector<double>& values,
                      regolith::RunAor::Response& res);
  void calibrate_locked(calibration::AorCalibrationOptions options, regolith::Calibrate::Response& res);
  void startup_task();

  std::string stamp();  // unique folder name: YYYYmmdd_HHMMSS_N
  void check_cancel() const;
  void watch(const std::string& root, const AorConfig* apparatus);
  void unwatch();  // publishes the last frames once more, then stops watching
  void publish_frames(bool force);
  void watcher_loop();

  ros::NodeHandle nh_, pnh_;
  CalibrationNodeSettings settings_;
  ros::ServiceServer run_aor_srv_, calibrate_srv_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Publisher aor_result_pub_, calibration_result_pub_, progress_pub_, cloud_pub_, markers_pub_;

  std::timed_mutex work_;
  std::mutex task_mutex_;
  std::string current_task_;

  std::atomic<bool> stopping_{false};
  std::thread startup_thread_, watcher_thread_;
  std::mutex watch_mutex_;
  std::string watch_root_, last_particles_, last_walls_;
  std::atomic<unsigned> counter_{0};
};

}  // namespace regolith::ros_interface
