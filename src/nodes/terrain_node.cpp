// The terrain node: a DEM soil bin served over ROS (see src/ros/terrain_node.hpp for its interface).
#include <ros/ros.h>

#include "../ros/terrain_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "terrain_node");
  ros::NodeHandle nh, pnh("~");
  try {
    regolith::ros_interface::TerrainNode node(nh, pnh);
    ros::AsyncSpinner spinner(node.spinner_threads());
    spinner.start();
    node.start();
    ros::waitForShutdown();
    node.shutdown();
    spinner.stop();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("terrain_node: " << e.what());
    return 1;
  }
  return 0;
}
