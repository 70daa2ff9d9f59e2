#pragma once
// terrain_node's outputs that show the bed (all in the node's private namespace, frame ~frame_id):
//   bed_stats           regolith/BedStatistics          latched, whenever the bed changes
//   height_map          regolith/SurfaceHeightMap       latched, the surface now
//   initial_height_map  regolith/SurfaceHeightMap       latched, the undisturbed surface
//   surface             visualization_msgs/Marker       latched, the surface coloured by height
//   rut                 visualization_msgs/Marker       latched, the surface coloured by depth below
//                                                       the initial one (0 .. 3 d50)
//   walls               visualization_msgs/MarkerArray  latched, the bin's floor and sides
//   grains              sensor_msgs/PointCloud2         latched, decimated: x y z radius depth speed
//   grains_near_bodies  sensor_msgs/PointCloud2         latched, every grain in the driven bodies' boxes
//   /clock              rosgraph_msgs/Clock             the bed world's time (~publish_clock)
//   tf                  ~map_frame -> ~frame_id         static (~publish_tf)
// Publication runs on a wall timer (~display/period) that never waits for the work lock: while a
// bed is being prepared nothing is shown; while the coupling steps the bed, each tick takes the
// lock between two steps.
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cstdint>

#include "terrain_context.hpp"

namespace regolith::ros_interface {

class TerrainDisplay {
 public:
  explicit TerrainDisplay(TerrainContext& ctx);
  // Publishes everything now (work held by the caller).
  void publish_locked(bool latched_too);
  // /clock from the bed's time (work held); no-op without ~publish_clock.
  void publish_clock_locked();

 private:
  void on_timer(const ros::WallTimerEvent&);
  double map_resolution() const;  // work held

  TerrainContext& ctx_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Publisher stats_pub_, height_pub_, initial_pub_, surface_pub_, rut_pub_, walls_pub_, grains_pub_,
      near_pub_, clock_pub_;
  ros::WallTimer timer_;
  std::uint64_t shown_generation_ = ~std::uint64_t(0);
  std::uint64_t shown_steps_ = ~std::uint64_t(0);
};

}  // namespace regolith::ros_interface
