#pragma once
// terrain_node's terramechanics tests on the bed: ~run_plate_sinkage (regolith/RunPlateSinkage)
// and ~run_shear (regolith/RunShear), results latched on ~plate_sinkage/result and
// ~shear/result. The protocols (protocols/plate_sinkage.hpp, protocols/shear_test.hpp) are not
// part of this build yet: both services answer success: false, "not available in this build",
// after checking their request fields, so that a client sees the same errors it will see then.
#include <regolith/RunPlateSinkage.h>
#include <regolith/RunShear.h>

#include "terrain_context.hpp"

namespace regolith::ros_interface {

class TerrainTestsService {
 public:
  explicit TerrainTestsService(TerrainContext& ctx);
  bool on_plate_sinkage(regolith::RunPlateSinkage::Request& req, regolith::RunPlateSinkage::Response& res);
  bool on_shear(regolith::RunShear::Request& req, regolith::RunShear::Response& res);

 private:
  TerrainContext& ctx_;
  ros::ServiceServer plate_srv_, shear_srv_;
  ros::Publisher plate_pub_, shear_pub_;
};

}  // namespace regolith::ros_interface
