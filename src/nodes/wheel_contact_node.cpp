// The wheel-contact node: URDF wheels in Bullet on the DEM bed of a terrain node running as another
// process, coupled through the BodyStates / BodyLoads message pair (src/ros/wheel_node.hpp).
#include <ros/ros.h>

#include <memory>

#include "../ros/wheel_ground.hpp"
#include "../ros/wheel_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "wheel_contact_node");
  ros::NodeHandle nh, pnh("~");
  try {
    std::string terrain = "terrain_node";
    double timeout = 120;
    pnh.param<std::string>("terrain_node", terrain, terrain);
    pnh.param("exchange_timeout", timeout, timeout);
    auto ground = std::make_unique<regolith::ros_interface::MessageTerrainGround>(nh, terrain, timeout);
    regolith::ros_interface::WheelContactNode node(nh, pnh, std::move(ground));
    ros::AsyncSpinner spinner(node.spinner_threads());
    spinner.start();
    node.start();
    ros::waitForShutdown();
    node.shutdown();
    spinner.stop();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("wheel_contact_node: " << e.what());
    return 1;
  }
  return 0;
}
