#pragma once
// Parameters of terrain_node (config/ros/terrain.yaml documents every key with its default), read
// once at start-up from the node's private namespace by load_terrain_settings.
#include <ros/node_handle.h>

#include <string>
#include <vector>

namespace regolith::ros_interface {

struct TerrainNodeSettings {
  // ---- frames and time
  std::string frame_id = "bed";   // the bed frame: floor z = 0, x along the bin, y across it
  std::string map_frame = "map";  // REP 105 fixed frame; map -> bed is broadcast as a static transform
  std::vector<double> map_to_bed = {0, 0, 0, 0};  // x, y, z (m), yaw (rad) of the bed in map
  bool publish_tf = true;
  bool publish_clock = false;     // /clock from the bed world's time (when no other node owns time)
  // ---- the bed at start-up
  std::string startup = "create";  // create (bed/description) | load (bed/file) | none
  std::string bed_description;     // bed description YAML (config/beds/*.yaml)
  std::string bed_file;            // a saved bed (startup: load)
  std::string bed_material;        // "" = the description's material file
  int bed_seed = 0;                // 0 = the description's
  std::string bed_gravity;         // "" = the description's; earth | moon | mars
  bool bed_force = false;          // build outside the description's particle-scale tolerance
  // ---- services
  std::string output_root;         // "" = $ROS_HOME/regolith; ~save_bed's default folder is beds/ below it
  double queue_timeout = 5;        // s a request waits for running work, then answers "busy"
  double progress_period = 0.2;    // s of wall time between two progress messages of one phase
  // ---- display
  double display_period = 0.5;     // s of wall time between two publications of the grains and maps
  int display_max_points = 20000;  // grains in ~grains (every k-th of the store's order)
  double height_map_resolution = 0;  // m; 0 = the bed's (its description's, else d50)
  double wall_resolution = 0.005;    // m, tessellation of curved walls in ~walls
  double near_body_margin = 0.02;    // m around each driven body for ~grains_near_bodies
  // ---- coupling
  bool coupling = true;              // serve ~attach_bodies and the body_states -> body_loads pair
};

// Reads every key (throws std::invalid_argument naming it: "~display/max_points: expected an
// integer", "~startup: 'maybe' is not create, load or none", "~foo: unknown parameter").
TerrainNodeSettings load_terrain_settings(const ros::NodeHandle& private_nh);

// $ROS_HOME/regolith, else $HOME/.ros/regolith, else /tmp/regolith.
std::string terrain_output_root(const TerrainNodeSettings& s);

}  // namespace regolith::ros_interface
