#pragma once
// terrain_node's side of the wheel co-simulation: the driven bodies (wheels) in the bed's world.
//   ~attach_bodies  regolith/AttachBodies   the bodies' shapes and initial poses, before stepping
//   body_states     regolith/BodyStates     in, once per coupling step (node namespace)
//   body_loads      regolith/BodyLoads      out, the answer to each body_states (node namespace)
// The same attach() and exchange() serve the message pair (two processes) and a caller in this
// process (the one-process composition, where nothing is copied), so both give the same bits.
#include <regolith/AttachBodies.h>
#include <regolith/BodyStates.h>
#include <ros/ros.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coupling/bullet_rover.hpp"
#include "coupling/driven_bodies.hpp"
#include "terrain_context.hpp"

namespace regolith::ros_interface {

class TerrainCoupling {
 public:
  explicit TerrainCoupling(TerrainContext& ctx);

  // Adds the wheels to the bed (work lock taken here). Throws std::invalid_argument naming the
  // field (shapes[1]: ..., "no bed: ...") or std::runtime_error when the lock cannot be had.
  // Attaching the same names and shapes again keeps the bodies (a restarted wheel node);
  // anything else disables the previous bodies' walls and adds new ones.
  struct Attached {
    double dem_time_step = 0;
    HeightMap initial_map;
    Vec3 gravity = Vec3::Zero();  // the bed's, m/s^2
  };
  Attached attach(const std::vector<WheelShape>& shapes, const std::vector<BodyState>& initial);
  // One coupling step: the bodies take `states`, the bed advances whole substeps covering
  // `period`, the mean wrenches and the contact patches come back. Never throws: a failed DEM
  // step comes back with ok false and the reason.
  GroundStep exchange(const std::vector<BodyState>& states, double period);
  std::vector<std::string> body_names() const;  // work lock not needed: changed only by attach

  // Called after every exchange with the work lock held (the node publishes /clock there).
  void set_clock(std::function<void()> f) { clock_ = std::move(f); }

  bool on_attach(regolith::AttachBodies::Request& req, regolith::AttachBodies::Response& res);
  void on_states(const regolith::BodyStates::ConstPtr& m);

 private:
  void drop_bodies();  // work held: the bed is being replaced
  void update_focus(); // work held

  // DrivenBodies declares no destructor out of line, so its private Body is an incomplete type
  // outside driven_bodies.cpp and nothing here can destroy one: a DrivenBodies (a few hundred
  // bytes; its walls belong to the world) is kept until the process ends, one per bed that had
  // bodies attached. Becomes a plain unique_ptr once the class declares ~DrivenBodies().
  struct KeepAlive {
    void operator()(DrivenBodies*) const noexcept {}
  };
  TerrainContext& ctx_;
  std::unique_ptr<DrivenBodies, KeepAlive> bodies_;
  const World* world_ = nullptr;  // the world bodies_ drives
  std::vector<WheelShape> shapes_;
  std::vector<std::string> names_;
  std::vector<int> index_;        // body index in bodies_ per attached wheel
  Vec3 up_ = Vec3::UnitZ();
  std::function<void()> clock_;
  ros::ServiceServer attach_srv_;
  ros::Subscriber states_sub_;
  ros::Publisher loads_pub_;
};

}  // namespace regolith::ros_interface
