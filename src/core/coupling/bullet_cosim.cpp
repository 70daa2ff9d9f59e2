// The staggered Bullet - DEM co-simulation (coupling/bullet_cosim.hpp).
#include "coupling/bullet_cosim.hpp"

#include <cmath>
#include <stdexcept>

#include "coupling/bullet_wheel_wall.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/mesh_wall.hpp"
#include "world/world.hpp"

namespace regolith {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

std::unique_ptr<Wall> make_wheel_wall(const WheelShape& shape, int material) {
  std::unique_ptr<Wall> w;
  if (shape.kind == WheelShape::Kind::kCylinder) {
    w = make_cylinder_wheel_wall(shape.radius, shape.width, shape.grousers.count,
                                 shape.grousers.height, shape.grousers.thickness);
  } else {
    SurfaceMesh m = load_mesh(shape.mesh_path);
    for (Vec3& v : m.vertices) v = v.cwiseProduct(shape.mesh_scale);
    w = std::make_unique<MeshWall>(std::move(m));
  }
  w->name = shape.link;
  w->material = material;
  return w;
}

DrivenBodiesGround::DrivenBodiesGround(DrivenBodies& bodies, int wheel_material)
    : bodies_(bodies), material_(wheel_material) {}

int DrivenBodiesGround::add_wheel(const WheelShape& shape, const BodyState& initial) {
  body_.push_back(bodies_.add(make_wheel_wall(shape, material_), shape.link, initial));
  return static_cast<int>(body_.size()) - 1;
}

void DrivenBodiesGround::set_state(int wheel, const BodyState& s) { bodies_.set_state(body_.at(wheel), s); }

double DrivenBodiesGround::advance(double period) {
  bodies_.advance(period);
  return body_.empty() ? period : bodies_.load(body_[0]).duration;
}

BodyLoad DrivenBodiesGround::load(int wheel) const { return bodies_.load(body_.at(wheel)); }

CoSimulation::CoSimulation(BulletRover& rover, WheelGround& ground, double period)
    : rover_(rover), ground_(ground), period_(0) {
  set_period(period);
  for (std::size_t k = 0; k < rover_.wheel_count(); ++k) {
    const int kk = static_cast<int>(k);
    ground_ids_.push_back(ground_.add_wheel(rover_.wheel_shape(kk), rover_.wheel_state(kk)));
    loads_.emplace_back();
  }
}

void CoSimulation::set_period(double period) {
  if (!(period > 0) || !std::isfinite(period))
    throw std::invalid_argument("co-simulation: the coupling period must be finite and > 0 s");
  period_ = period;
}

void CoSimulation::step() {
  const std::size_t n = loads_.size();
  // 1. Bullet's wheel states to the ground.
  auto t0 = Clock::now();
  for (std::size_t k = 0; k < n; ++k) ground_.set_state(ground_ids_[k], rover_.wheel_state(int(k)));
  timing_.exchange_s += seconds_since(t0);
  // 2. The DEM over the period, the wheels moving rigidly with those twists.
  t0 = Clock::now();
  const double advanced = ground_.advance(period_);
  timing_.ground_s += seconds_since(t0);
  // 3. The mean wrenches to Bullet.
  t0 = Clock::now();
  for (std::size_t k = 0; k < n; ++k) {
    loads_[k] = ground_.load(ground_ids_[k]);
    rover_.set_wheel_wrench(int(k), loads_[k].force, loads_[k].torque);
  }
  timing_.exchange_s += seconds_since(t0);
  // 4. Bullet over the time the DEM took (whole substeps: the period rounded to its time step),
  // so that both clocks stay together.
  t0 = Clock::now();
  const double dt = advanced > 0 ? advanced : period_;
  rover_.step(dt);
  timing_.bullet_s += seconds_since(t0);
  time_ += dt;
  ++periods_;
  ++timing_.periods;
}

void CoSimulation::run(double duration) {
  const double end = time_ + duration;
  while (time_ < end - 1e-12 * std::max(1.0, std::abs(end))) step();
}

}  // namespace regolith
