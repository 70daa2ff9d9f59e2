#pragma once
// terrain_node: the DEM soil bin as a ROS node. One class owns the node handles and composes one
// small class per service group, sharing a TerrainContext (the bed, the work lock, ~progress):
//   TerrainBedService    ~create_bed ~load_bed ~save_bed ~reset_bed      (terrain_bed_service.hpp)
//   TerrainTestsService  ~run_plate_sinkage ~run_shear                  (terrain_tests_service.hpp)
//   TerrainCoupling      ~attach_bodies, body_states -> body_loads       (terrain_coupling.hpp)
//   TerrainDisplay       grains, height maps, surface, walls, stats, tf, /clock (terrain_display.hpp)
//   ~progress            regolith/Progress while a bed is prepared
// doc/ros.md lists every topic, service field and parameter (config/ros/terrain.yaml).
#include <ros/ros.h>

#include <memory>
#include <thread>

#include "terrain_bed_service.hpp"
#include "terrain_context.hpp"
#include "terrain_coupling.hpp"
#include "terrain_display.hpp"
#include "terrain_tests_service.hpp"

namespace regolith::ros_interface {

class TerrainNode {
 public:
  // Reads the parameters (throws std::invalid_argument naming a bad one) and advertises.
  TerrainNode(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~TerrainNode();
  TerrainNode(const TerrainNode&) = delete;
  TerrainNode& operator=(const TerrainNode&) = delete;

  // Prepares or loads the start-up bed (~startup) on its own thread; services answer meanwhile.
  void start();
  // Stops a running preparation at its next progress report and joins the start-up thread.
  void shutdown();
  int spinner_threads() const { return 4; }
  // Waits until the start-up bed is ready (or failed); true when a bed is there.
  bool wait_for_startup();

  TerrainContext& context() { return ctx_; }
  TerrainCoupling& coupling() { return coupling_; }

 private:
  TerrainContext ctx_;
  TerrainDisplay display_;
  TerrainBedService beds_;
  TerrainTestsService tests_;
  TerrainCoupling coupling_;
  std::thread startup_;
};

}  // namespace regolith::ros_interface
