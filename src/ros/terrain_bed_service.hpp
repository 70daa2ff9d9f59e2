#pragma once
// terrain_node's bed services: ~create_bed, ~load_bed, ~save_bed, ~reset_bed (regolith/CreateBed,
// LoadBed, SaveBed, ResetBed). A request is checked before anything runs and answered with
// success: false and a message naming the field (or the file and key) at fault; a failed create
// or load leaves the current bed in place.
#include <regolith/CreateBed.h>
#include <regolith/LoadBed.h>
#include <regolith/ResetBed.h>
#include <regolith/SaveBed.h>

#include "terrain_context.hpp"

namespace regolith::ros_interface {

class TerrainBedService {
 public:
  explicit TerrainBedService(TerrainContext& ctx);

  bool on_create(regolith::CreateBed::Request& req, regolith::CreateBed::Response& res);
  bool on_load(regolith::LoadBed::Request& req, regolith::LoadBed::Response& res);
  bool on_save(regolith::SaveBed::Request& req, regolith::SaveBed::Response& res);
  bool on_reset(regolith::ResetBed::Request& req, regolith::ResetBed::Response& res);

  // The start-up bed of ~startup (create from ~bed/description or load ~bed/file); logs and
  // publishes the outcome like a service call. Returns success.
  bool startup();

 private:
  regolith::BedStatistics stats_msg();  // work held
  // Progress of a preparation on ~progress, at most one message per phase every progress_period.
  BedProgressFn progress_fn(const std::string& task);

  TerrainContext& ctx_;
  ros::ServiceServer create_srv_, load_srv_, save_srv_, reset_srv_;
};

}  // namespace regolith::ros_interface
