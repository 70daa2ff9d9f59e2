#pragma once
// terrain_node's terramechanics tests on the bed: ~run_plate_sinkage (regolith/RunPlateSinkage)
// and ~run_shear (regolith/RunShear), results latched on ~plate_sinkage/result and
// ~shear/result, over protocols/plate_sinkage.hpp and protocols/shear_test.hpp. Request fields are
// checked first (named in the message); the test then runs on the bed under the work lock (driven
// bodies are detached), writes its files below ~output_root, and the bed is reset afterwards.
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
