// The single-wheel test bed (coupling/bullet_single_wheel_rig.hpp).
#include "coupling/bullet_single_wheel_rig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "world/world.hpp"

namespace regolith {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw std::invalid_argument("single-wheel rig: " + field + ": " + what);
}
bool positive(double v) { return v > 0 && std::isfinite(v); }

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Solid box / cylinder inertia tensors, for the URDF.
std::string box_inertia(double m, double a, double b, double c) {
  return "<inertia ixx=\"" + num(m * (b * b + c * c) / 12) + "\" ixy=\"0\" ixz=\"0\" iyy=\"" +
         num(m * (a * a + c * c) / 12) + "\" iyz=\"0\" izz=\"" + num(m * (a * a + b * b) / 12) + "\"/>";
}

}  // namespace

void RigGeometry::validate() const {
  require(positive(wheel_radius), "wheel_radius", "must be > 0 m");
  require(positive(wheel_width), "wheel_width", "must be > 0 m");
  require(positive(wheel_mass), "wheel_mass", "must be > 0 kg");
  require(positive(mount_mass), "mount_mass", "must be > 0 kg");
  require(positive(carriage_mass), "carriage_mass", "must be > 0 kg");
  require(positive(max_wheel_torque), "max_wheel_torque", "must be > 0 N m");
  require(positive(max_carriage_force), "max_carriage_force", "must be > 0 N");
  require(positive(vertical_travel), "vertical_travel", "must be > 0 m");
  require(vertical_damping >= 0 && std::isfinite(vertical_damping), "vertical_damping", "must be >= 0 N s/m");
}

std::string single_wheel_rig_urdf(const RigGeometry& g) {
  g.validate();
  const double r = g.wheel_radius, w = g.wheel_width, m = g.wheel_mass;
  const std::string cyl = "<origin xyz=\"0 0 0\" rpy=\"-1.5707963267948966 0 0\"/>\n      <geometry><cylinder radius=\"" +
                          num(r) + "\" length=\"" + num(w) + "\"/></geometry>";
  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n"
    << "<!-- The single-wheel test bed: a carriage along the bin (x), a vertical joint carrying the\n"
    << "     normal load, a driven wheel about y. Written by single_wheel_rig_urdf()\n"
    << "     (src/core/coupling/bullet_single_wheel_rig.cpp); the root frame is the wheel centre's start. -->\n"
    << "<robot name=\"single_wheel_rig\">\n"
    << "  <link name=\"rig_base\">\n"
    << "    <visual>\n      <origin xyz=\"0 0 " << num(2.5 * r) << "\"/>\n"
    << "      <geometry><box size=\"" << num(4 * r) << " " << num(0.5 * w) << " " << num(0.2 * r) << "\"/></geometry>\n"
    << "    </visual>\n  </link>\n"
    << "  <joint name=\"carriage_joint\" type=\"prismatic\">\n"
    << "    <parent link=\"rig_base\"/>\n    <child link=\"carriage\"/>\n"
    << "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"1 0 0\"/>\n"
    << "    <limit lower=\"-10\" upper=\"10\" effort=\"" << num(g.max_carriage_force) << "\" velocity=\"1\"/>\n"
    << "  </joint>\n"
    << "  <link name=\"carriage\">\n"
    << "    <inertial>\n      <origin xyz=\"0 0 0\"/>\n      <mass value=\"" << num(g.carriage_mass) << "\"/>\n"
    << "      " << box_inertia(g.carriage_mass, 2 * r, w, 0.4 * r) << "\n    </inertial>\n"
    << "    <visual>\n      <origin xyz=\"0 0 " << num(2 * r) << "\"/>\n"
    << "      <geometry><box size=\"" << num(2 * r) << " " << num(w) << " " << num(0.4 * r) << "\"/></geometry>\n"
    << "    </visual>\n  </link>\n"
    << "  <joint name=\"sinkage_joint\" type=\"prismatic\">\n"
    << "    <parent link=\"carriage\"/>\n    <child link=\"mount\"/>\n"
    << "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 0 1\"/>\n"
    << "    <limit lower=\"" << num(-g.vertical_travel) << "\" upper=\"" << num(g.vertical_travel)
    << "\" effort=\"0\" velocity=\"1\"/>\n"
    << "    <dynamics damping=\"" << num(g.vertical_damping) << "\"/>\n"
    << "  </joint>\n"
    << "  <link name=\"mount\">\n"
    << "    <inertial>\n      <origin xyz=\"0 0 0\"/>\n      <mass value=\"" << num(g.mount_mass) << "\"/>\n"
    << "      " << box_inertia(g.mount_mass, r, w, r) << "\n    </inertial>\n"
    << "    <visual>\n      <origin xyz=\"0 0 " << num(r) << "\"/>\n"
    << "      <geometry><box size=\"" << num(0.3 * r) << " " << num(0.3 * r) << " " << num(2 * r) << "\"/></geometry>\n"
    << "    </visual>\n  </link>\n"
    << "  <joint name=\"wheel_joint\" type=\"continuous\">\n"
    << "    <parent link=\"mount\"/>\n    <child link=\"wheel\"/>\n"
    << "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 1 0\"/>\n"
    << "    <limit effort=\"" << num(g.max_wheel_torque) << "\" velocity=\"50\"/>\n"
    << "  </joint>\n"
    << "  <link name=\"wheel\">\n"
    << "    <inertial>\n      <origin xyz=\"0 0 0\"/>\n      <mass value=\"" << num(m) << "\"/>\n"
    << "      <inertia ixx=\"" << num(m * (3 * r * r + w * w) / 12) << "\" ixy=\"0\" ixz=\"0\" iyy=\""
    << num(0.5 * m * r * r) << "\" iyz=\"0\" izz=\"" << num(m * (3 * r * r + w * w) / 12) << "\"/>\n"
    << "    </inertial>\n"
    << "    <visual>\n      " << cyl << "\n    </visual>\n"
    << "    <collision>\n      " << cyl << "\n    </collision>\n"
    << "  </link>\n"
    << "</robot>\n";
  return u.str();
}

void RigSettings::validate() const {
  geometry.validate();
  require(gravity.allFinite() && gravity.z() < 0, "gravity", "must be finite and point down (gz < 0)");
  require(normal_load >= 0 && std::isfinite(normal_load), "normal_load", "must be >= 0 N (0: the wheel's weight)");
  require(std::isfinite(slip) && slip > -1 && slip < 1, "slip", "must lie in (-1, 1)");
  require(positive(angular_velocity) && angular_velocity < 100, "angular_velocity", "must be in (0, 100) rad/s");
  require(positive(coupling_period) && coupling_period < 0.01, "coupling_period", "must be in (0, 0.01) s");
  require(start_x >= 0 && std::isfinite(start_x), "start_x", "must be >= 0 m");
  require(start_gap >= 0 && std::isfinite(start_gap), "start_gap", "must be >= 0 m");
  require(sink_time >= 0 && std::isfinite(sink_time), "sink_time", "must be >= 0 s");
  require(ramp_time >= 0 && std::isfinite(ramp_time), "ramp_time", "must be >= 0 s");
  require(positive(drive_time), "drive_time", "must be > 0 s");
  require(steady_fraction > 0 && steady_fraction <= 1, "steady_fraction", "must be in (0, 1]");
  require(positive(sample_interval) && sample_interval >= coupling_period, "sample_interval",
          "must be >= the coupling period");
  require(floor_margin >= 0 && std::isfinite(floor_margin), "floor_margin", "must be >= 0 m");
  require(grousers.count >= 0, "grousers.count", "must be >= 0");
}

SingleWheelRig::SingleWheelRig(WheelGround& ground, const RigSettings& s, const HeightMap& initial_surface,
                               double floor_z)
    : s_(s), surface_(initial_surface), floor_z_(floor_z) {
  s_.validate();
  const RigGeometry& g = s_.geometry;
  const double reach = s_.reach();
  const double x0 = s_.start_position();
  const double surface0 = surface_under_wheel(surface_, Vec3(x0, 0, 0), Vec3::UnitY(), g.wheel_width);
  if (std::isnan(surface0))
    throw std::invalid_argument("single-wheel rig: start_x: " + num(x0) + " m is not over the bed's surface");
  // Start clear of every grain: the lowest centre height at which the wheel's outline (radius
  // `reach`) touches no cell of the initial height map under its footprint.
  double centre0 = surface0 + reach;
  for (int j = 0; j < surface_.ny; ++j) {
    const double y = surface_.y0 + (j + 0.5) * surface_.resolution;
    if (std::abs(y) > 0.5 * g.wheel_width + 0.5 * surface_.resolution) continue;
    for (int i = 0; i < surface_.nx; ++i) {
      const double dx = surface_.x0 + (i + 0.5) * surface_.resolution - x0;
      const float h = surface_.at(i, j);
      if (std::isnan(h) || std::abs(dx) >= reach) continue;
      centre0 = std::max(centre0, double(h) + std::sqrt(reach * reach - dx * dx));
    }
  }
  RoverOptions o;
  o.wheel_links = {"wheel"};
  o.grousers = s_.grousers;
  o.gravity = s_.gravity;
  o.fixed_base = true;
  o.base_position = Vec3(x0, 0, centre0 + s_.start_gap);
  o.max_internal_step = s_.coupling_period;
  rover_ = BulletRover::from_string(single_wheel_rig_urdf(g), o, "single_wheel_rig.urdf");
  carriage_ = rover_->joint_index("carriage_joint");
  sinkage_ = rover_->joint_index("sinkage_joint");
  wheel_ = rover_->joint_index("wheel_joint");
  const double g0 = -s_.gravity.z();
  const double weight = (g.mount_mass + g.wheel_mass) * g0;
  const double load = s_.normal_load > 0 ? s_.normal_load : weight;
  dead_load_ = -(load - weight);
  rover_->set_link_force(rover_->link_index("mount"), Vec3(0, 0, dead_load_));
  cosim_ = std::make_unique<CoSimulation>(*rover_, ground, s_.coupling_period);
}

SingleWheelRig::~SingleWheelRig() = default;

void SingleWheelRig::set_contact_source(const World* world, const Wall* wheel_wall) {
  world_ = world;
  wall_ = wheel_wall;
}

void SingleWheelRig::set_slip(double slip) {
  require(std::isfinite(slip) && slip > -1 && slip < 1, "slip", "must lie in (-1, 1)");
  s_.slip = slip;
}

void SingleWheelRig::set_angular_velocity(double omega) {
  require(positive(omega) && omega < 100, "angular_velocity", "must be in (0, 100) rad/s");
  s_.angular_velocity = omega;
}

double SingleWheelRig::total_time() const { return s_.sink_time + s_.ramp_time + s_.drive_time; }

void SingleWheelRig::command(double t) {
  double f = 0;  // fraction of the commanded speeds
  if (t >= s_.sink_time) f = s_.ramp_time > 0 ? std::min(1.0, (t - s_.sink_time) / s_.ramp_time) : 1.0;
  const double omega = f * s_.angular_velocity;
  rover_->set_joint_velocity(wheel_, omega);
  rover_->set_joint_velocity(carriage_, carriage_speed_for_slip(s_.slip, omega, s_.geometry.wheel_radius));
}

bool SingleWheelRig::advance_sample() {
  if (failed()) return false;
  const double t_end = total_time();
  const double t0 = cosim_->time();
  if (t0 >= t_end - 1e-12) return false;
  const double up_to = std::min(t_end, t0 + s_.sample_interval);
  RigSample a;
  double dur = 0;
  try {
    while (cosim_->time() < up_to - 1e-12) {
      command(cosim_->time());
      cosim_->step();
      const double d = cosim_->wheel_load(0).duration > 0 ? cosim_->wheel_load(0).duration : s_.coupling_period;
      const BodyLoad& l = cosim_->wheel_load(0);
      a.drawbar_pull += -rover_->joint_effort(carriage_) * d;
      a.ground_fx += l.force.x() * d;
      a.normal_load += l.force.z() * d;
      a.driving_torque += rover_->joint_effort(wheel_) * d;
      a.ground_torque += -l.torque.y() * d;
      a.contacts += double(l.contacts) * d;
      dur += d;
    }
  } catch (const std::exception& e) {
    failure_ = std::string("the simulation stopped: ") + e.what();
    return false;
  }
  a.drawbar_pull /= dur;
  a.ground_fx /= dur;
  a.normal_load /= dur;
  a.driving_torque /= dur;
  a.ground_torque /= dur;
  a.contacts /= dur;
  a.time = cosim_->time();
  a.phase = a.time <= s_.sink_time + 1e-12 ? "sink" : a.time <= s_.sink_time + s_.ramp_time + 1e-12 ? "ramp" : "drive";
  const BodyState w = rover_->wheel_state(0);
  a.x = w.position.x();
  a.z = w.position.z();
  const double r = s_.geometry.wheel_radius;
  const double surface = surface_under_wheel(surface_, w.position, w.orientation * Vec3::UnitY(), s_.geometry.wheel_width);
  a.sinkage = wheel_sinkage(a.z, r, surface);
  a.omega = rover_->joint_velocity(wheel_);
  a.carriage_speed = rover_->joint_velocity(carriage_);
  a.slip = wheel_slip(a.carriage_speed, a.omega, r);
  if (world_ && wall_) {
    std::vector<Vec3> pts;
    std::vector<std::size_t> grains;
    wall_contacts(*world_, *wall_, pts, grains);
    a.patch = contact_patch(pts, grains, w.position, Vec3::UnitX(), Vec3::UnitZ());
  }
  samples_.push_back(a);
  if (!w.position.allFinite() || !std::isfinite(a.normal_load)) {
    failure_ = "the wheel's state or load is not finite at t = " + num(a.time) + " s";
  } else if (a.z - r < floor_z_ + s_.floor_margin) {
    failure_ = "the wheel reached the bin's floor at t = " + num(a.time) + " s (rim at z = " + num(a.z - r) +
               " m, floor " + num(floor_z_) + " m, sinkage " + num(a.sinkage) + " m): the bed cannot carry this load";
  } else if (std::isnan(surface)) {
    failure_ = "the wheel left the bed at x = " + num(a.x) + " m (t = " + num(a.time) + " s)";
  }
  return !failed();
}

RigSteady SingleWheelRig::run_to_steady_state(const RigProgressFn& progress) {
  while (advance_sample())
    if (progress) progress(samples_.back(), cosim_->time() / total_time());
  return steady();
}

RigSteady SingleWheelRig::steady() const {
  RigSteady r;
  r.failure = failure_;
  const double drive0 = s_.sink_time + s_.ramp_time;
  r.window_start = drive0 + (1 - s_.steady_fraction) * s_.drive_time;
  r.window_end = total_time();
  std::vector<double> sink, slip, dp, fx, fz, tq, gt, nc, ea, xa, pl;
  double x_first = kNaN, x_last = kNaN;
  for (const RigSample& a : samples_) {
    if (a.time > drive0 + 1e-12 && std::isnan(x_first)) x_first = a.x;
    if (a.time > drive0 + 1e-12) x_last = a.x;
    if (a.time <= r.window_start + 1e-12) continue;
    sink.push_back(a.sinkage);
    slip.push_back(a.slip);
    dp.push_back(a.drawbar_pull);
    fx.push_back(a.ground_fx);
    fz.push_back(a.normal_load);
    tq.push_back(a.driving_torque);
    gt.push_back(a.ground_torque);
    nc.push_back(a.contacts);
    ea.push_back(a.patch.entry_angle);
    xa.push_back(a.patch.exit_angle);
    pl.push_back(a.patch.length);
  }
  auto all = [](const std::vector<double>& v) { return window_stats(v, 0, v.size()); };
  r.sinkage = all(sink);
  r.slip = all(slip);
  r.drawbar_pull = all(dp);
  r.ground_fx = all(fx);
  r.normal_load = all(fz);
  r.driving_torque = all(tq);
  r.ground_torque = all(gt);
  r.contacts = all(nc);
  r.entry_angle = all(ea);
  r.exit_angle = all(xa);
  r.patch_length = all(pl);
  r.travel = std::isnan(x_first) ? 0.0 : x_last - x_first;
  const bool complete = !samples_.empty() && samples_.back().time >= total_time() - 1e-9;
  r.ok = failure_.empty() && complete && r.sinkage.n > 0;
  if (failure_.empty() && !r.ok) r.failure = "the run has not reached the end of its steady window";
  return r;
}

}  // namespace regolith
