#include "terrain_node.hpp"

#include <regolith/Progress.h>

namespace regolith::ros_interface {

TerrainNode::TerrainNode(ros::NodeHandle nh, ros::NodeHandle pnh)
    : ctx_(nh, pnh, load_terrain_settings(pnh)),
      display_((ctx_.progress_pub = pnh.advertise<regolith::Progress>("progress", 20), ctx_)),
      beds_(ctx_),
      tests_(ctx_),
      coupling_(ctx_) {
  ctx_.after_change.push_back([this] { display_.publish_locked(true); });
  coupling_.set_clock([this] { display_.publish_clock_locked(); });
}

TerrainNode::~TerrainNode() { shutdown(); }

void TerrainNode::start() {
  startup_ = std::thread([this] { beds_.startup(); });
}

bool TerrainNode::wait_for_startup() {
  if (startup_.joinable()) startup_.join();
  std::lock_guard<std::timed_mutex> lock(ctx_.work);
  return ctx_.bed != nullptr;
}

void TerrainNode::shutdown() {
  ctx_.stopping = true;
  if (startup_.joinable()) startup_.join();
}

}  // namespace regolith::ros_interface
