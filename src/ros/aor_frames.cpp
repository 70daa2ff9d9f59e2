#include "aor_frames.hpp"

#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <filesystem>

#include "aor_converters.hpp"
#include "vtp_frames.hpp"

namespace regolith::ros_interface {

AorFrameStreamer::AorFrameStreamer(ros::NodeHandle nh, const std::string& particles_topic,
                                   const std::string& markers_topic, FrameStreamOptions options)
    : options_(std::move(options)) {
  cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>(particles_topic, 1, true);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>(markers_topic, 1, true);
}

void AorFrameStreamer::start() {
  if (options_.enabled && !thread_.joinable()) thread_ = std::thread([this] { loop(); });
}

void AorFrameStreamer::stop() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

void AorFrameStreamer::publish_apparatus(const AorConfig& c) {
  markers_pub_.publish(apparatus_markers(c, options_.frame_id, ros::Time::now()));
}

void AorFrameStreamer::watch(const std::string& root) {
  std::lock_guard<std::mutex> l(m_);
  root_ = options_.enabled ? root : "";
  last_particles_.clear();
  last_walls_.clear();
}

void AorFrameStreamer::unwatch() {
  publish_frames(true);
  std::lock_guard<std::mutex> l(m_);
  root_.clear();
}

void AorFrameStreamer::publish_frames(bool force) {
  std::string root;
  {
    std::lock_guard<std::mutex> l(m_);
    root = root_;
  }
  if (root.empty()) return;
  const auto pvd = newest_file_named(root, "particles.pvd");
  if (!pvd) return;
  // A frame is published once, when it first appears (and once more, forced, at the end).
  auto fresh = [&](const std::string& frame, std::string& last) {
    std::lock_guard<std::mutex> l(m_);
    if (frame == last) return false;
    last = frame;
    return true;
  };
  if (const auto frame = last_pvd_frame(*pvd); frame && (fresh(*frame, last_particles_) || force)) {
    try {
      cloud_pub_.publish(to_cloud(read_vtp(*frame), options_.frame_id, ros::Time::now()));
    } catch (const std::exception& e) {
      ROS_DEBUG_STREAM("frames: " << *frame << ": " << e.what());
    }
  }
  const auto walls = last_pvd_frame((std::filesystem::path(*pvd).parent_path() / "walls.pvd").string());
  if (walls && fresh(*walls, last_walls_)) {
    try {
      markers_pub_.publish(walls_to_markers(read_vtp(*walls), options_.frame_id, ros::Time::now()));
    } catch (const std::exception& e) {
      ROS_DEBUG_STREAM("frames: " << *walls << ": " << e.what());
    }
  }
}

void AorFrameStreamer::loop() {
  while (!stopping_ && ros::ok()) {
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.poll_period));
    try {
      publish_frames(false);
    } catch (const std::exception& e) {
      ROS_DEBUG_STREAM("frames: " << e.what());
    }
  }
}

}  // namespace regolith::ros_interface
