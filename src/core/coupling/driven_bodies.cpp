#include "coupling/driven_bodies.hpp"

#include <cmath>
#include <stdexcept>

#include "geometry/wall.hpp"
#include "world/world.hpp"

namespace regolith {

struct DrivenBodies::Body {
  std::string name;
  std::size_t wall = 0;  // index in the world's walls
  BodyState state;
  BodyLoad load;
};

namespace {

void check_state(const BodyState& s, const std::string& who) {
  if (!s.position.allFinite()) throw std::invalid_argument(who + ".position: must be finite");
  if (!s.orientation.coeffs().allFinite() || !(s.orientation.norm() > 0))
    throw std::invalid_argument(who + ".orientation: must be a finite non-zero quaternion");
  if (!s.velocity.allFinite()) throw std::invalid_argument(who + ".velocity: must be finite");
  if (!s.angular_velocity.allFinite()) throw std::invalid_argument(who + ".angular_velocity: must be finite");
}

}  // namespace

DrivenBodies::DrivenBodies(World& world) : world_(world) {}
DrivenBodies::~DrivenBodies() = default;

int DrivenBodies::add(std::unique_ptr<Wall> shape, const std::string& name, const BodyState& initial) {
  if (!shape) throw std::invalid_argument("driven body '" + name + "': no shape");
  if (name.empty()) throw std::invalid_argument("driven body: needs a name");
  if (find(name) >= 0) throw std::invalid_argument("driven body '" + name + "': the name is taken");
  if (shape->posed()) throw std::invalid_argument("driven body '" + name + "': the shape is already posed");
  check_state(initial, "driven body '" + name + "' initial state");
  // The shape is given in the body frame, reference point at the origin: that is its frame now.
  shape->origin = Vec3::Zero();
  shape->orientation = Quat::Identity();
  shape->velocity = Vec3::Zero();
  shape->angular_velocity = Vec3::Zero();
  if (shape->name.empty()) shape->name = name;
  auto body = std::make_unique<Body>();
  body->name = name;
  body->wall = world_.walls().size();
  Wall& w = world_.add_wall(std::move(shape));
  body->state = initial;
  body->state.orientation = unit_quaternion(body->state.orientation);
  w.set_pose(body->state.position, body->state.orientation, body->state.velocity, body->state.angular_velocity);
  bodies_.push_back(std::move(body));
  return int(bodies_.size()) - 1;
}

std::size_t DrivenBodies::size() const { return bodies_.size(); }

void DrivenBodies::set_state(int body, const BodyState& s) {
  Body& b = *bodies_.at(std::size_t(body));
  check_state(s, "driven body '" + b.name + "' state");
  b.state = s;
  b.state.orientation = unit_quaternion(b.state.orientation);
  wall(body).set_pose(b.state.position, b.state.orientation, b.state.velocity, b.state.angular_velocity);
}

const BodyState& DrivenBodies::state(int body) const { return bodies_.at(std::size_t(body))->state; }

std::size_t DrivenBodies::substeps(double period) const {
  if (!world_.initialised()) throw std::logic_error("DrivenBodies: the world is not initialised");
  if (!(period >= 0 && std::isfinite(period)))
    throw std::invalid_argument("driven bodies: coupling period must be a finite number >= 0 s");
  const double k = std::round(period / world_.dt());
  if (k > 1e12) throw std::invalid_argument("driven bodies: coupling period spans too many substeps");
  return k < 1 ? 1 : std::size_t(k);
}

std::size_t DrivenBodies::advance(double period) {
  const std::size_t n = substeps(period);
  // Every period starts from the set pose (exact: the walls' geometry is a function of the pose)
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const Body& b = *bodies_[k];
    Wall& w = *world_.walls().at(b.wall);
    w.set_pose(b.state.position, b.state.orientation, b.state.velocity, b.state.angular_velocity);
    w.reset_impulse();
  }
  world_.run(n);
  for (auto& bp : bodies_) {
    Body& b = *bp;
    const Wall& w = *world_.walls().at(b.wall);
    b.load.duration = w.impulse_time;
    b.load.steps = std::size_t(w.impulse_steps);
    b.load.force = w.impulse / w.impulse_time;
    b.load.torque = w.angular_impulse / w.impulse_time;
    b.load.contacts = w.contacts;
    b.state.position = w.origin;
    b.state.orientation = w.orientation;
  }
  return n;
}

const BodyLoad& DrivenBodies::load(int body) const { return bodies_.at(std::size_t(body))->load; }

Wall& DrivenBodies::wall(int body) { return *world_.walls().at(bodies_.at(std::size_t(body))->wall); }
const Wall& DrivenBodies::wall(int body) const {
  const World& w = world_;
  return *w.walls().at(bodies_.at(std::size_t(body))->wall);
}

const std::string& DrivenBodies::name(int body) const { return bodies_.at(std::size_t(body))->name; }

int DrivenBodies::find(const std::string& name) const {
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    if (bodies_[k]->name == name) return int(k);
  return -1;
}

void DrivenBodies::sync_from_walls() {
  for (auto& bp : bodies_) {
    const Wall& w = *world_.walls().at(bp->wall);
    bp->state.position = w.origin;
    bp->state.orientation = w.orientation;
    bp->state.velocity = w.velocity;
    bp->state.angular_velocity = w.angular_velocity;
  }
}

}  // namespace regolith
