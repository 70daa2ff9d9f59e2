#include "terrain_coupling.hpp"

#include <regolith/BodyLoads.h>

#include <chrono>
#include <stdexcept>

#include "coupling/bullet_cosim.hpp"
#include "coupling/wheel_metrics.hpp"
#include "geometry/wall.hpp"

namespace regolith::ros_interface {
namespace {

bool same_shape(const WheelShape& a, const WheelShape& b) {
  return a.link == b.link && a.kind == b.kind && a.radius == b.radius && a.width == b.width &&
         a.grousers.count == b.grousers.count && a.grousers.height == b.grousers.height &&
         a.grousers.thickness == b.grousers.thickness && a.mesh_path == b.mesh_path && a.mesh_scale == b.mesh_scale;
}

}  // namespace

TerrainCoupling::TerrainCoupling(TerrainContext& ctx) : ctx_(ctx) {
  ctx_.before_replace.push_back([this] { drop_bodies(); });
  if (!ctx_.settings.coupling) return;
  attach_srv_ = ctx_.pnh.advertiseService("attach_bodies", &TerrainCoupling::on_attach, this);
  loads_pub_ = ctx_.nh.advertise<regolith::BodyLoads>("body_loads", 10);
  states_sub_ = ctx_.nh.subscribe("body_states", 10, &TerrainCoupling::on_states, this,
                                  ros::TransportHints().tcpNoDelay());
}

void TerrainCoupling::drop_bodies() {
  bodies_.reset();
  world_ = nullptr;
  shapes_.clear();
  names_.clear();
  index_.clear();
  ctx_.focus.clear();
}

std::vector<std::string> TerrainCoupling::body_names() const { return names_; }

TerrainCoupling::Attached TerrainCoupling::attach(const std::vector<WheelShape>& shapes,
                                                  const std::vector<BodyState>& initial) {
  if (initial.size() != shapes.size())
    throw std::invalid_argument("initial_poses: " + std::to_string(initial.size()) + " for " +
                                std::to_string(shapes.size()) + " bodies");
  if (shapes.empty()) throw std::invalid_argument("bodies: empty");
  std::unique_lock<std::timed_mutex> lock;
  std::string busy;
  if (!ctx_.acquire(lock, "attach_bodies", busy)) throw std::runtime_error(busy);
  if (!ctx_.bed) throw std::invalid_argument("no bed: create or load one first");
  World& world = ctx_.bed->world();
  bool keep = bodies_ && world_ == &world && shapes.size() == shapes_.size();
  for (std::size_t i = 0; keep && i < shapes.size(); ++i) keep = same_shape(shapes[i], shapes_[i]);
  if (!keep) {
    // Walls cannot leave a world: the previous bodies' walls stay, switched off.
    if (bodies_ && world_ == &world)
      for (int b : index_) bodies_->wall(b).enabled = false;
    std::vector<std::unique_ptr<Wall>> walls;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      try {
        walls.push_back(make_wheel_wall(shapes[i], ctx_.bed->wall_material()));
      } catch (const std::exception& e) {
        throw std::invalid_argument("bodies[" + std::to_string(i) + "] (" + shapes[i].link + "): " + e.what());
      }
    }
    if (!bodies_ || world_ != &world) bodies_.reset(new DrivenBodies(world));
    world_ = &world;
    index_.clear();
    names_.clear();
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      index_.push_back(bodies_->add(std::move(walls[i]), shapes[i].link, initial[i]));
      names_.push_back(shapes[i].link);
    }
    shapes_ = shapes;
  } else {
    for (std::size_t i = 0; i < shapes.size(); ++i) bodies_->set_state(index_[i], initial[i]);
  }
  const Vec3 g = world.settings().gravity;
  up_ = g.norm() > 0 ? Vec3(-g / g.norm()) : Vec3(Vec3::UnitZ());
  update_focus();
  Attached a;
  a.dem_time_step = world.dt();
  a.initial_map = ctx_.bed->initial_height_map();
  a.gravity = g;
  return a;
}

void TerrainCoupling::update_focus() {
  ctx_.focus.clear();
  for (std::size_t i = 0; i < index_.size(); ++i) {
    const BodyState& s = bodies_->state(index_[i]);
    const double r = std::max(shapes_[i].radius + shapes_[i].grousers.height, 0.5 * shapes_[i].width) +
                     ctx_.settings.near_body_margin;
    CloudSelection c;
    c.x_min = s.position.x() - r, c.x_max = s.position.x() + r;
    c.y_min = s.position.y() - r, c.y_max = s.position.y() + r;
    c.z_min = s.position.z() - r, c.z_max = s.position.z() + r;
    ctx_.focus.push_back(c);
  }
}

GroundStep TerrainCoupling::exchange(const std::vector<BodyState>& states, double period) {
  GroundStep g;
  g.ok = false;
  std::unique_lock<std::timed_mutex> lock;
  if (!ctx_.acquire(lock, "coupling step", g.message)) return g;
  if (!bodies_ || !ctx_.bed || world_ != &ctx_.bed->world()) {
    g.message = "no bodies attached to the current bed: call ~attach_bodies first";
    return g;
  }
  if (states.size() != index_.size()) {
    g.message = "poses: " + std::to_string(states.size()) + " bodies for " + std::to_string(index_.size()) +
                " attached";
    return g;
  }
  const World& world = ctx_.bed->world();
  try {
    for (std::size_t i = 0; i < states.size(); ++i) bodies_->set_state(index_[i], states[i]);
    const auto t0 = std::chrono::steady_clock::now();
    g.substeps = bodies_->advance(period);
    g.dem_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<Vec3> points;
    std::vector<std::size_t> grain;
    for (std::size_t i = 0; i < index_.size(); ++i) {
      g.loads.push_back(bodies_->load(index_[i]));
      const BodyState& s = bodies_->state(index_[i]);
      const Vec3 axle = s.orientation * Vec3::UnitY();
      Vec3 forward = axle.cross(up_);
      forward = forward.norm() > 0 ? Vec3(forward.normalized()) : Vec3(Vec3::UnitX());
      points.clear();
      grain.clear();
      wall_contacts(world, bodies_->wall(index_[i]), points, grain);
      g.patches.push_back(contact_patch(points, grain, s.position, forward, up_));
    }
    g.duration = g.loads.empty() ? 0 : g.loads.front().duration;
    g.ok = true;
  } catch (const std::exception& e) {
    g.loads.assign(index_.size(), BodyLoad{});
    g.patches.assign(index_.size(), ContactPatch{});
    g.message = std::string("DEM step failed: ") + e.what();
  }
  g.dem_time = world.time();
  update_focus();
  if (clock_) clock_();
  return g;
}

bool TerrainCoupling::on_attach(regolith::AttachBodies::Request& req, regolith::AttachBodies::Response& res) {
  res.success = false;
  try {
    std::vector<WheelShape> shapes;
    for (std::size_t i = 0; i < req.bodies.size(); ++i)
      shapes.push_back(wheel_shape_from_msg(req.bodies[i], "bodies[" + std::to_string(i) + "]"));
    if (req.initial_poses.size() != shapes.size())
      throw std::invalid_argument("initial_poses: " + std::to_string(req.initial_poses.size()) + " for " +
                                  std::to_string(shapes.size()) + " bodies");
    std::vector<BodyState> initial(shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i)
      from_pose(req.initial_poses[i], initial[i].position, initial[i].orientation);
    const Attached a = attach(shapes, initial);
    res.dem_time_step_s = a.dem_time_step;
    res.initial_height_map = to_msg(a.initial_map, ctx_.settings.frame_id, ros::Time::now());
    res.gravity_m_s2 = to_vector3(a.gravity);
    res.success = true;
    res.message = "attached " + std::to_string(shapes.size()) + " bodies";
  } catch (const std::exception& e) {
    res.message = e.what();
  }
  return true;
}

void TerrainCoupling::on_states(const regolith::BodyStates::ConstPtr& m) {
  GroundStep g;
  try {
    const std::vector<BodyState> states = body_states_from_msg(*m);
    if (m->names != names_) throw std::invalid_argument("names: not the attached bodies, in attach order");
    g = exchange(states, m->period_s);
  } catch (const std::exception& e) {
    g.ok = false;
    g.message = e.what();
  }
  loads_pub_.publish(to_msg(g, names_, m->step));
}

}  // namespace regolith::ros_interface
