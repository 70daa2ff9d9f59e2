// The terrain node and the wheel-contact node in one process: both node classes composed, the
// wheel's co-simulation calling the terrain's coupling directly (LocalTerrainGround), so nothing
// is copied. Parameters and topics are those of the two processes: the terrain part lives under
// <namespace>/terrain_node, the wheel part under this node's own name.
#include <ros/ros.h>

#include <memory>

#include "../ros/terrain_node.hpp"
#include "../ros/wheel_ground.hpp"
#include "../ros/wheel_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "wheel_contact_node");
  ros::NodeHandle nh, pnh("~");
  try {
    regolith::ros_interface::TerrainNode terrain(nh, ros::NodeHandle(nh, "terrain_node"));
    auto ground = std::make_unique<regolith::ros_interface::LocalTerrainGround>(terrain.context(), terrain.coupling());
    regolith::ros_interface::WheelContactNode wheel(nh, pnh, std::move(ground));
    ros::AsyncSpinner spinner(terrain.spinner_threads() + wheel.spinner_threads());
    spinner.start();
    terrain.start();
    if (!terrain.wait_for_startup()) throw std::runtime_error("the terrain part has no bed (see above)");
    wheel.start();
    ros::waitForShutdown();
    wheel.shutdown();
    terrain.shutdown();
    spinner.stop();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("wheel_terrain_in_process_node: " << e.what());
    return 1;
  }
  return 0;
}
