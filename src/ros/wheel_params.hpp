#pragma once
// Parameters of wheel_contact_node (config/ros/wheel.yaml documents every key with its default),
// read once at start-up from the node's private namespace by load_wheel_settings.
#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "coupling/bullet_single_wheel_rig.hpp"

namespace regolith::ros_interface {

struct WheelNodeSettings {
  std::string mode = "rig";            // rig (urdf/single_wheel_rig.urdf) | rover (robot_description)
  std::string frame_id = "bed";        // the terrain node's bed frame: every pose is in it
  std::string terrain_node = "terrain_node";  // its name, relative to this node's namespace
  double exchange_timeout = 120;       // s to wait for the bed, ~attach_bodies or one body_loads
  bool publish_clock = true;           // /clock from the co-simulation's time
  std::string link_tf = "all";         // all: tf of every link from Bullet | root: only the root link's
                                       // (robot_state_publisher adds the rest from joint_states)
  int publish_every = 1;               // rig samples (rover: coupling periods x 10) between publications
  double force_arrow_scale = 0.005;    // m per N of the contact force arrows
  // ---- rig (RigSettings; the rig's URDF is written from its geometry and set as robot_description)
  RigSettings rig;
  std::string gravity = "earth";       // earth | moon | mars: the rig's; must be the bed's
  bool run_at_start = true;            // rig: run sink, ramp and drive once at start-up
  // ---- rover
  std::string robot_description = "robot_description";  // parameter holding the URDF (resolved in
                                                        // this node's namespace, then searched up)
  std::vector<std::string> wheel_links;  // [] = every link matching wheel_pattern
  std::string wheel_pattern = "*wheel*";
  std::vector<double> base_pose = {0.05, 0, 0, 0};  // x, y (m) and yaw (rad) of the root link;
                                                    // z: the rim start_gap above the surface
  double start_gap = 0.002;              // m, rover wheels' rims above the undisturbed surface
  double cmd_timeout = 0.5;              // s of wall time after the last cmd_vel before the wheels stop
  double max_wheel_speed = 10;           // rad/s, |commanded wheel speed| is clipped to it
  double rover_duration = 0;             // s of simulated time to drive, then stop; 0 = until shutdown
};

// Throws std::invalid_argument naming the parameter ("~rig/slip: must be in [-1, 1]",
// "~mode: 'tank' is not rig or rover", "~foo: unknown parameter of wheel_contact_node").
WheelNodeSettings load_wheel_settings(const ros::NodeHandle& private_nh);

// earth | moon | mars -> m/s^2 along -z (the bed description's presets); throws for anything else.
double gravity_preset(const std::string& name, const std::string& field);

}  // namespace regolith::ros_interface
