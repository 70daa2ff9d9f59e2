#include "wheel_ground.hpp"

#include <regolith/AttachBodies.h>
#include <regolith/BodyStates.h>
#include <regolith/ResetBed.h>
#include <regolith/SurfaceHeightMap.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "terrain_context.hpp"
#include "terrain_coupling.hpp"

namespace regolith::ros_interface {
namespace {

// The attach poses carry no twist on either path (AttachBodies has poses only), so the first
// set_state of a step is what moves the bodies, the same bits both ways.
std::vector<BodyState> poses_only(const std::vector<BodyState>& s) {
  std::vector<BodyState> out(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    out[i].position = s[i].position;
    out[i].orientation = s[i].orientation;
  }
  return out;
}

HeightMap from_msg(const regolith::SurfaceHeightMap& h) {
  HeightMap m;
  m.resolution = h.resolution_m;
  m.x0 = h.origin_x_m;
  m.y0 = h.origin_y_m;
  m.nx = int(h.nx);
  m.ny = int(h.ny);
  m.z = h.heights_m;
  return m;
}

}  // namespace

// ------------------------------------------------------------------ TerrainGround

int TerrainGround::add_wheel(const WheelShape& shape, const BodyState& initial) {
  if (attached_) throw std::logic_error("add_wheel after the wheels were attached to the bed");
  shapes_.push_back(shape);
  states_.push_back(initial);
  return int(shapes_.size()) - 1;
}

void TerrainGround::set_state(int wheel, const BodyState& s) { states_.at(std::size_t(wheel)) = s; }

double TerrainGround::advance(double period) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!attached_) {
    const AttachResult a = attach(shapes_, poses_only(states_));
    initial_map_ = a.initial_map;
    gravity_ = a.gravity;
    up_ = gravity_.norm() > 0 ? Vec3(-gravity_.normalized()) : Vec3(Vec3::UnitZ());
    attached_ = true;
  }
  GroundStep g = exchange(states_, period, step_);
  if (!g.ok) throw std::runtime_error("ground step " + std::to_string(step_) + ": " + g.message);
  if (g.loads.size() != shapes_.size() || g.patches.size() != shapes_.size())
    throw std::runtime_error("ground step " + std::to_string(step_) + ": " + std::to_string(g.loads.size()) +
                             " loads for " + std::to_string(shapes_.size()) + " wheels");
  last_ = std::move(g);
  ++step_;
  advance_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  dem_wall_s_ += last_.dem_wall_s;
  return last_.duration;
}

// ------------------------------------------------------------------ LocalTerrainGround

TerrainGround::AttachResult LocalTerrainGround::attach(const std::vector<WheelShape>& shapes,
                                                       const std::vector<BodyState>& initial) {
  const TerrainCoupling::Attached a = terrain_.attach(shapes, initial);
  AttachResult r;
  r.initial_map = a.initial_map;
  r.gravity = a.gravity;
  return r;
}

HeightMap LocalTerrainGround::undisturbed_surface() {
  std::lock_guard<std::timed_mutex> lock(ctx_.work);
  if (!ctx_.bed) throw std::runtime_error("the terrain node has no bed");
  return ctx_.bed->initial_height_map();
}

bool LocalTerrainGround::reset_bed(std::string& message) {
  std::unique_lock<std::timed_mutex> lock;
  if (!ctx_.acquire(lock, "reset_bed", message)) return false;
  if (!ctx_.bed) {
    message = "no bed";
    return false;
  }
  ctx_.bed->reset();
  ctx_.changed();
  return true;
}

GroundStep LocalTerrainGround::exchange(const std::vector<BodyState>& states, double period, std::uint64_t) {
  return terrain_.exchange(states, period);
}

// ------------------------------------------------------------------ MessageTerrainGround

MessageTerrainGround::MessageTerrainGround(ros::NodeHandle nh, const std::string& terrain_node, double timeout)
    : nh_(nh), terrain_node_(terrain_node), timeout_(timeout) {
  states_pub_ = nh_.advertise<regolith::BodyStates>("body_states", 10);
  loads_sub_ = nh_.subscribe("body_loads", 10, &MessageTerrainGround::on_loads, this, ros::TransportHints().tcpNoDelay());
}

std::string MessageTerrainGround::terrain_name(const std::string& leaf) const {
  return ros::names::resolve(nh_.getNamespace(), terrain_node_) + "/" + leaf;
}

HeightMap MessageTerrainGround::undisturbed_surface() {
  // A wall-clock wait: under use_sim_time, ROS time stands still until this node's first /clock.
  const std::string topic = terrain_name("initial_height_map");
  std::mutex m;
  regolith::SurfaceHeightMap::ConstPtr got;
  ros::Subscriber sub = nh_.subscribe<regolith::SurfaceHeightMap>(
      topic, 1, [&](const regolith::SurfaceHeightMap::ConstPtr& h) {
        std::lock_guard<std::mutex> g(m);
        got = h;
      });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
  while (ros::ok() && std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> g(m);
      if (got) return from_msg(*got);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw std::runtime_error("no " + topic + " within " + std::to_string(timeout_) + " s (no bed?)");
}

bool MessageTerrainGround::reset_bed(std::string& message) {
  regolith::ResetBed srv;
  if (!ros::service::call(terrain_name("reset_bed"), srv)) {
    message = terrain_name("reset_bed") + ": the call failed";
    return false;
  }
  message = srv.response.message;
  return srv.response.success;
}

void MessageTerrainGround::on_loads(const regolith::BodyLoads::ConstPtr& m) {
  std::lock_guard<std::mutex> g(m_);
  answer_ = m;
  cv_.notify_all();
}

TerrainGround::AttachResult MessageTerrainGround::attach(const std::vector<WheelShape>& shapes,
                                                         const std::vector<BodyState>& initial) {
  const std::string service = terrain_name("attach_bodies");
  if (!ros::service::waitForService(service, int(1000 * timeout_)))
    throw std::runtime_error("the terrain node's " + service + " did not appear within " + std::to_string(timeout_) +
                             " s");
  regolith::AttachBodies srv;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    srv.request.bodies.push_back(to_msg(shapes[i]));
    srv.request.initial_poses.push_back(to_pose(initial[i].position, initial[i].orientation));
  }
  if (!ros::service::call(service, srv)) throw std::runtime_error(service + ": the call failed");
  if (!srv.response.success) throw std::runtime_error(service + ": " + srv.response.message);
  // The publisher must be connected before the first BodyStates, or it is lost.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
  while ((states_pub_.getNumSubscribers() == 0 || loads_sub_.getNumPublishers() == 0) && ros::ok()) {
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error("no terrain node subscribed to " + states_pub_.getTopic() + " / publishing " +
                               loads_sub_.getTopic());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  names_.clear();
  for (const WheelShape& s : shapes) names_.push_back(s.link);
  AttachResult r;
  r.initial_map = from_msg(srv.response.initial_height_map);
  r.gravity = from_vector3(srv.response.gravity_m_s2);
  return r;
}

GroundStep MessageTerrainGround::exchange(const std::vector<BodyState>& states, double period, std::uint64_t step) {
  {
    std::lock_guard<std::mutex> g(m_);
    answer_.reset();
  }
  states_pub_.publish(to_msg(states, names_, step, period));
  std::unique_lock<std::mutex> lock(m_);
  const bool got = cv_.wait_for(lock, std::chrono::duration<double>(timeout_),
                                [&] { return (answer_ && answer_->step == step) || !ros::ok(); });
  GroundStep g;
  if (!got || !answer_) {
    g.ok = false;
    g.message = "no body_loads for step " + std::to_string(step) + " within " + std::to_string(timeout_) + " s";
    return g;
  }
  try {
    g = ground_step_from_msg(*answer_);
  } catch (const std::exception& e) {
    g = GroundStep{};
    g.ok = false;
    g.message = std::string("body_loads: ") + e.what();
  }
  return g;
}

}  // namespace regolith::ros_interface
