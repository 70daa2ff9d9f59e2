#pragma once
// The DEM ground as the wheel node's co-simulation sees it (coupling/bullet_cosim.hpp WheelGround),
// over the terrain node, in two ways that run the same terrain-side code (TerrainCoupling::attach
// and ::exchange) on the same float64 values, so they give the same bits:
//   LocalTerrainGround    the terrain node in this process: a function call, nothing copied
//   MessageTerrainGround  the terrain node in another process: ~attach_bodies once, then per
//                         coupling step BodyStates out and the BodyLoads of the same step back
// Both also give the contact patch of each wheel (computed where the grains are) and the bed's
// undisturbed surface (for sinkage). The wheels are attached at the first advance(), from the
// states set by then.
#include <regolith/BodyLoads.h>
#include <ros/ros.h>

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "coupling/bullet_cosim.hpp"
#include "coupling/wheel_metrics.hpp"
#include "terrain/bed.hpp"
#include "terrain_converters.hpp"

namespace regolith::ros_interface {

class TerrainCoupling;

class TerrainGround : public WheelGround {
 public:
  int add_wheel(const WheelShape& shape, const BodyState& initial) override;
  void set_state(int wheel, const BodyState& s) override;
  // Throws std::runtime_error with the terrain side's reason when the step failed.
  double advance(double period) override;
  BodyLoad load(int wheel) const override { return last_.loads.at(std::size_t(wheel)); }

  const ContactPatch& patch(int wheel) const { return last_.patches.at(std::size_t(wheel)); }
  const HeightMap& initial_map() const { return initial_map_; }  // after the first advance
  Vec3 up() const { return up_; }            // against the bed's gravity, after the first advance
  Vec3 gravity() const { return gravity_; }  // the bed's
  double dem_time() const { return last_.dem_time; }
  std::size_t substeps() const { return last_.substeps; }
  // Wall time of all advances, and of the DEM's own part of them (the rest is the exchange).
  double advance_wall_s() const { return advance_wall_s_; }
  double dem_wall_s() const { return dem_wall_s_; }
  std::uint64_t steps() const { return step_; }

  // The bed's undisturbed surface before any wheel is attached (to place a wheel on it); throws
  // std::runtime_error when no bed is there within the timeout.
  virtual HeightMap undisturbed_surface() = 0;
  // Puts the bed back as prepared or loaded (~reset_bed); false with the reason.
  virtual bool reset_bed(std::string& message) = 0;
  // Forgets the wheels (a new co-simulation adds them again); they are attached again at the next
  // advance (same shapes: the terrain side keeps its bodies), e.g. after a reset.
  void clear_wheels() {
    shapes_.clear();
    states_.clear();
    attached_ = false;
  }
  const std::vector<WheelShape>& shapes() const { return shapes_; }

 protected:
  struct AttachResult {
    HeightMap initial_map;
    Vec3 gravity = Vec3::Zero();
  };
  // Throws std::runtime_error / std::invalid_argument with the reason.
  virtual AttachResult attach(const std::vector<WheelShape>& shapes, const std::vector<BodyState>& initial) = 0;
  virtual GroundStep exchange(const std::vector<BodyState>& states, double period, std::uint64_t step) = 0;

 private:
  std::vector<WheelShape> shapes_;
  std::vector<BodyState> states_;
  bool attached_ = false;
  GroundStep last_;
  HeightMap initial_map_;
  Vec3 up_ = Vec3::UnitZ(), gravity_ = Vec3::Zero();
  std::uint64_t step_ = 0;
  double advance_wall_s_ = 0, dem_wall_s_ = 0;
};

struct TerrainContext;

class LocalTerrainGround : public TerrainGround {
 public:
  LocalTerrainGround(TerrainContext& ctx, TerrainCoupling& terrain) : ctx_(ctx), terrain_(terrain) {}
  HeightMap undisturbed_surface() override;
  bool reset_bed(std::string& message) override;

 protected:
  AttachResult attach(const std::vector<WheelShape>& shapes, const std::vector<BodyState>& initial) override;
  GroundStep exchange(const std::vector<BodyState>& states, double period, std::uint64_t step) override;

 private:
  TerrainContext& ctx_;
  TerrainCoupling& terrain_;
};

class MessageTerrainGround : public TerrainGround {
 public:
  // terrain_node: the terrain node's name (its ~attach_bodies); body_states / body_loads are
  // resolved in nh's namespace. timeout: s to wait for one answer.
  MessageTerrainGround(ros::NodeHandle nh, const std::string& terrain_node, double timeout);
  HeightMap undisturbed_surface() override;  // the latched <terrain_node>/initial_height_map
  bool reset_bed(std::string& message) override;  // <terrain_node>/reset_bed

 protected:
  AttachResult attach(const std::vector<WheelShape>& shapes, const std::vector<BodyState>& initial) override;
  GroundStep exchange(const std::vector<BodyState>& states, double period, std::uint64_t step) override;

 private:
  void on_loads(const regolith::BodyLoads::ConstPtr& m);
  std::string terrain_name(const std::string& leaf) const;

  ros::NodeHandle nh_;
  std::string terrain_node_;
  double timeout_;
  ros::Publisher states_pub_;
  ros::Subscriber loads_sub_;
  std::vector<std::string> names_;
  std::mutex m_;
  std::condition_variable cv_;
  regolith::BodyLoads::ConstPtr answer_;
};

}  // namespace regolith::ros_interface
