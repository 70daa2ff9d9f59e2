#pragma once
// Core <-> message converters of the wheel-contact node: a wheel's metrics (coupling/wheel_metrics)
// as regolith/WheelTerrain, the rig's steady means, joint states, link transforms and the rviz
// markers (wheel, contact force arrow, sinkage text).
#include <geometry_msgs/TransformStamped.h>
#include <regolith/WheelTerrain.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "coupling/bullet_rover.hpp"
#include "coupling/bullet_single_wheel_rig.hpp"
#include "coupling/wheel_metrics.hpp"
#include "terrain/bed.hpp"

namespace regolith::ros_interface {

// Everything WheelTerrain says about one wheel at one instant, from its state, the ground's mean
// wrench of the last coupling period, its contact patch and the undisturbed surface.
struct WheelReading {
  std::string wheel;
  double sinkage = 0, slip = 0, drawbar_pull = 0, driving_torque = 0, normal_load = 0;
  double angular_velocity = 0, forward_velocity = 0;
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero(), centre = Vec3::Zero(), axle = Vec3::UnitY();
  ContactPatch patch;
};
// forward = axle x up (the direction the wheel rolls for a positive spin about the axle).
WheelReading read_wheel(const WheelShape& shape, const BodyState& state, const BodyLoad& load,
                        const ContactPatch& patch, const HeightMap& initial, const Vec3& up);

regolith::WheelTerrain to_msg(const WheelReading& r, const std::string& frame_id, const ros::Time& stamp);
// A rig sample (its own sinkage, slip and carriage-side drawbar pull) as WheelTerrain.
regolith::WheelTerrain to_msg(const RigSample& s, const std::string& wheel, const ContactPatch& patch,
                              const std::string& frame_id, const ros::Time& stamp);
// The rig's steady window: means and standard deviations as two WheelTerrain messages.
void to_msgs(const RigSteady& s, const std::string& wheel, regolith::WheelTerrain& mean, regolith::WheelTerrain& std);

// Every joint that moves (revolute, continuous, prismatic): position, velocity and motor effort.
sensor_msgs::JointState joint_states(const BulletRover& rover, const ros::Time& stamp);
// frame_id -> link for every link (root_only: the root link only).
std::vector<geometry_msgs::TransformStamped> link_transforms(const BulletRover& rover, const std::string& frame_id,
                                                             const ros::Time& stamp, bool root_only);

// Per wheel: the wheel (a CYLINDER about its axle, or its MESH_RESOURCE), the DEM force as an
// ARROW from the centre (arrow_scale m per N) and a TEXT_VIEW_FACING with sinkage and slip.
visualization_msgs::MarkerArray wheel_markers(const std::vector<WheelShape>& shapes,
                                              const std::vector<WheelReading>& readings, double arrow_scale,
                                              const std::string& frame_id, const ros::Time& stamp);

}  // namespace regolith::ros_interface
