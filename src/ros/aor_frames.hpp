#pragma once
// Streams the VTK frames that a running simulation writes (in this process or in a child) as ROS
// messages: particles as sensor_msgs/PointCloud2, walls as visualization_msgs/MarkerArray. A
// service points it at the run's output folder (watch), and stops it when the run is over
// (unwatch, which publishes the last frames once more); a thread polls for new frames.
#include <ros/ros.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "protocols/angle_of_repose.hpp"

namespace regolith::ros_interface {

struct FrameStreamOptions {
  bool enabled = true;          // false: watch / unwatch do nothing, no thread
  std::string frame_id = "world";
  double poll_period = 0.25;    // s of wall time between checks for a new frame
};

class AorFrameStreamer {
 public:
  // Advertises particles_topic (PointCloud2, latched) and markers_topic (MarkerArray, latched).
  AorFrameStreamer(ros::NodeHandle nh, const std::string& particles_topic, const std::string& markers_topic,
                   FrameStreamOptions options);
  ~AorFrameStreamer() { stop(); }
  AorFrameStreamer(const AorFrameStreamer&) = delete;
  AorFrameStreamer& operator=(const AorFrameStreamer&) = delete;

  void start();  // the polling thread
  void stop();   // joins it

  // The apparatus of an angle-of-repose test (funnel or cylinder, plate) as markers.
  void publish_apparatus(const AorConfig& c);
  // Follow the newest particles.pvd below `root` (up to four levels down).
  void watch(const std::string& root);
  void unwatch();
  bool enabled() const { return options_.enabled; }

 private:
  void publish_frames(bool force);
  void loop();

  FrameStreamOptions options_;
  ros::Publisher cloud_pub_, markers_pub_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  std::mutex m_;
  std::string root_, last_particles_, last_walls_;
};

}  // namespace regolith::ros_interface
