// The angle-of-repose calibration node (see src/ros/calibration_node.hpp for its interface).
#include <ros/ros.h>

#include "../ros/calibration_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "calibration_node");
  ros::NodeHandle nh, pnh("~");
  try {
    regolith::ros_interface::CalibrationNode node(nh, pnh);
    ros::AsyncSpinner spinner(node.spinner_threads());
    spinner.start();
    node.start();
    ros::waitForShutdown();
    node.shutdown();
    spinner.stop();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("calibration_node: " << e.what());
    return 1;
  }
  return 0;
}
