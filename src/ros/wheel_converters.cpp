#include "wheel_converters.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "terrain_converters.hpp"

namespace regolith::ros_interface {
namespace {

geometry_msgs::Point point(const Vec3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

double nan_to_zero(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

WheelReading read_wheel(const WheelShape& shape, const BodyState& state, const BodyLoad& load,
                        const ContactPatch& patch, const HeightMap& initial, const Vec3& up) {
  WheelReading r;
  r.wheel = shape.link;
  r.centre = state.position;
  r.axle = state.orientation * Vec3::UnitY();
  Vec3 forward = r.axle.cross(up);
  forward = forward.norm() > 0 ? Vec3(forward.normalized()) : Vec3(Vec3::UnitX());
  r.angular_velocity = state.angular_velocity.dot(r.axle);
  r.forward_velocity = state.velocity.dot(forward);
  r.slip = nan_to_zero(wheel_slip(r.forward_velocity, r.angular_velocity, shape.radius));
  const double surface = surface_under_wheel(initial, r.centre, r.axle, shape.width);
  r.sinkage = std::isfinite(surface) ? wheel_sinkage(r.centre.dot(up), shape.radius, surface) : 0.0;
  const WheelForces f = wheel_forces(load.force, load.torque, forward, up);
  r.drawbar_pull = f.drawbar_pull;
  r.normal_load = f.normal_load;
  r.driving_torque = f.driving_torque;
  r.force = load.force;
  r.torque = load.torque;
  r.patch = patch;
  return r;
}

regolith::WheelTerrain to_msg(const WheelReading& r, const std::string& frame_id, const ros::Time& stamp) {
  regolith::WheelTerrain m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.wheel = r.wheel;
  m.sinkage_m = r.sinkage;
  m.slip = r.slip;
  m.drawbar_pull_n = r.drawbar_pull;
  m.driving_torque_nm = r.driving_torque;
  m.normal_load_n = r.normal_load;
  m.contact_length_m = r.patch.length;
  m.contact_width_m = r.patch.width;
  m.entry_angle_rad = r.patch.entry_angle;
  m.exit_angle_rad = r.patch.exit_angle;
  m.grains_in_contact = uint32_t(r.patch.grains);
  m.force_n = to_vector3(r.force);
  m.torque_nm = to_vector3(r.torque);
  m.angular_velocity_rad_s = r.angular_velocity;
  m.forward_velocity_m_s = r.forward_velocity;
  return m;
}

regolith::WheelTerrain to_msg(const RigSample& s, const std::string& wheel, const ContactPatch& patch,
                              const std::string& frame_id, const ros::Time& stamp) {
  regolith::WheelTerrain m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.wheel = wheel;
  m.sinkage_m = s.sinkage;
  m.slip = nan_to_zero(s.slip);
  m.drawbar_pull_n = s.drawbar_pull;
  m.driving_torque_nm = s.driving_torque;
  m.normal_load_n = s.normal_load;
  m.contact_length_m = patch.length;
  m.contact_width_m = patch.width;
  m.entry_angle_rad = patch.entry_angle;
  m.exit_angle_rad = patch.exit_angle;
  m.grains_in_contact = uint32_t(patch.grains);
  m.force_n.x = s.ground_fx;
  m.force_n.z = s.normal_load;
  m.torque_nm.y = -s.ground_torque;
  m.angular_velocity_rad_s = s.omega;
  m.forward_velocity_m_s = s.carriage_speed;
  return m;
}

void to_msgs(const RigSteady& s, const std::string& wheel, regolith::WheelTerrain& mean, regolith::WheelTerrain& sd) {
  mean = regolith::WheelTerrain();
  sd = regolith::WheelTerrain();
  mean.wheel = sd.wheel = wheel;
  mean.sinkage_m = s.sinkage.mean, sd.sinkage_m = s.sinkage.std;
  mean.slip = s.slip.mean, sd.slip = s.slip.std;
  mean.drawbar_pull_n = s.drawbar_pull.mean, sd.drawbar_pull_n = s.drawbar_pull.std;
  mean.driving_torque_nm = s.driving_torque.mean, sd.driving_torque_nm = s.driving_torque.std;
  mean.normal_load_n = s.normal_load.mean, sd.normal_load_n = s.normal_load.std;
  mean.contact_length_m = s.patch_length.mean, sd.contact_length_m = s.patch_length.std;
  mean.entry_angle_rad = s.entry_angle.mean, sd.entry_angle_rad = s.entry_angle.std;
  mean.exit_angle_rad = s.exit_angle.mean, sd.exit_angle_rad = s.exit_angle.std;
  mean.grains_in_contact = uint32_t(std::lround(std::max(0.0, s.contacts.mean)));
  sd.grains_in_contact = uint32_t(std::lround(std::max(0.0, s.contacts.std)));
  mean.force_n.x = s.ground_fx.mean, sd.force_n.x = s.ground_fx.std;
  mean.force_n.z = s.normal_load.mean, sd.force_n.z = s.normal_load.std;
}

sensor_msgs::JointState joint_states(const BulletRover& rover, const ros::Time& stamp) {
  sensor_msgs::JointState m;
  m.header.stamp = stamp;
  for (std::size_t j = 0; j < rover.joint_count(); ++j) {
    const JointInfo& info = rover.joint(int(j));
    if (info.kind == JointKind::kFixed || info.kind == JointKind::kFloating) continue;
    m.name.push_back(info.name);
    m.position.push_back(rover.joint_position(int(j)));
    m.velocity.push_back(rover.joint_velocity(int(j)));
    m.effort.push_back(rover.joint_effort(int(j)));
  }
  return m;
}

std::vector<geometry_msgs::TransformStamped> link_transforms(const BulletRover& rover, const std::string& frame_id,
                                                             const ros::Time& stamp, bool root_only) {
  std::vector<geometry_msgs::TransformStamped> out;
  const std::size_t n = root_only ? std::min<std::size_t>(1, rover.link_count()) : rover.link_count();
  for (std::size_t k = 0; k < n; ++k) {
    const BodyState s = rover.link_state(int(k));
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = frame_id;
    t.child_frame_id = rover.link_name(int(k));
    t.transform.translation = to_vector3(s.position);
    const Quat q = s.orientation.normalized();
    t.transform.rotation.x = q.x();
    t.transform.rotation.y = q.y();
    t.transform.rotation.z = q.z();
    t.transform.rotation.w = q.w();
    out.push_back(t);
  }
  return out;
}

visualization_msgs::MarkerArray wheel_markers(const std::vector<WheelShape>& shapes,
                                              const std::vector<WheelReading>& readings, double arrow_scale,
                                              const std::string& frame_id, const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  for (std::size_t k = 0; k < shapes.size() && k < readings.size(); ++k) {
    const WheelShape& w = shapes[k];
    const WheelReading& r = readings[k];
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id;
    m.header.stamp = stamp;
    m.id = int(k);
    m.action = visualization_msgs::Marker::ADD;
    // the wheel: a cylinder's axis is its marker z; turn z onto the axle
    m.ns = "wheel";
    const Quat turn = Quat::FromTwoVectors(Vec3::UnitZ(), r.axle);
    m.pose.position = point(r.centre);
    m.pose.orientation.x = turn.x(), m.pose.orientation.y = turn.y(), m.pose.orientation.z = turn.z(),
    m.pose.orientation.w = turn.w();
    if (w.kind == WheelShape::Kind::kMesh) {
      m.type = visualization_msgs::Marker::MESH_RESOURCE;
      m.mesh_resource = "file://" + w.mesh_path;
      m.scale = to_vector3(w.mesh_scale);
    } else {
      m.type = visualization_msgs::Marker::CYLINDER;
      m.scale.x = m.scale.y = 2 * (w.radius + w.grousers.height);
      m.scale.z = w.width;
    }
    m.color.r = 0.75f, m.color.g = 0.75f, m.color.b = 0.8f, m.color.a = 0.6f;
    out.markers.push_back(m);
    // the DEM's force on the wheel, from its centre
    visualization_msgs::Marker a;
    a.header = m.header;
    a.ns = "contact_force";
    a.id = int(k);
    a.type = visualization_msgs::Marker::ARROW;
    a.pose.orientation.w = 1;
    a.points.push_back(point(r.centre));
    a.points.push_back(point(r.centre + arrow_scale * r.force));
    a.scale.x = 0.1 * w.radius;  // shaft diameter
    a.scale.y = 0.2 * w.radius;  // head diameter
    a.color.r = 1.0f, a.color.g = 0.3f, a.color.b = 0.1f, a.color.a = 1.0f;
    out.markers.push_back(a);
    // sinkage and slip as text over the wheel
    visualization_msgs::Marker t;
    t.header = m.header;
    t.ns = "sinkage";
    t.id = int(k);
    t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    t.pose.position = point(r.centre + Vec3(0, 0, 1.6 * (w.radius + w.grousers.height)));
    t.pose.orientation.w = 1;
    t.scale.z = 0.4 * w.radius;
    t.color.r = t.color.g = t.color.b = t.color.a = 1.0f;
    char text[160];
    std::snprintf(text, sizeof text, "%s: sinkage %.1f mm, slip %.2f, DP %.2f N", w.link.c_str(), 1e3 * r.sinkage,
                  r.slip, r.drawbar_pull);
    t.text = text;
    out.markers.push_back(t);
  }
  return out;
}

}  // namespace regolith::ros_interface
