#include "terrain_converters.hpp"

#include <sensor_msgs/PointField.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace regolith::ros_interface {
namespace {

std::string idx(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

geometry_msgs::Point point(const Vec3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

// Blue (0) -> cyan -> green -> yellow -> red (1): the usual "jet"-like ramp of height displays.
std_msgs::ColorRGBA ramp(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  std_msgs::ColorRGBA c;
  c.r = float(std::clamp(1.5 - std::abs(4 * t - 3), 0.0, 1.0));
  c.g = float(std::clamp(1.5 - std::abs(4 * t - 2), 0.0, 1.0));
  c.b = float(std::clamp(1.5 - std::abs(4 * t - 1), 0.0, 1.0));
  c.a = 1.0f;
  return c;
}

void add_field(sensor_msgs::PointCloud2& m, const std::string& name) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = uint32_t(m.fields.size() * sizeof(float));
  f.datatype = sensor_msgs::PointField::FLOAT32;
  f.count = 1;
  m.fields.push_back(f);
}

}  // namespace

// ------------------------------------------------------------------ geometry

geometry_msgs::Vector3 to_vector3(const Vec3& v) {
  geometry_msgs::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

Vec3 from_vector3(const geometry_msgs::Vector3& v) { return Vec3(v.x, v.y, v.z); }

geometry_msgs::Pose to_pose(const Vec3& position, const Quat& q) {
  geometry_msgs::Pose p;
  p.position = point(position);
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
  p.orientation.w = q.w();
  return p;
}

void from_pose(const geometry_msgs::Pose& p, Vec3& position, Quat& q) {
  position = Vec3(p.position.x, p.position.y, p.position.z);
  q = Quat(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
}

// ------------------------------------------------------------------ bed

regolith::BedStatistics to_msg(const BedStats& s, const BedIdentity& id, const std::string& frame_id,
                          const ros::Time& stamp) {
  regolith::BedStatistics m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.bed_id = id.bed_id;
  m.material_file = id.material_file;
  m.material_hash = id.material_hash;
  m.length_m = id.length;
  m.width_m = id.width;
  m.depth_m = id.depth;
  m.particles = uint32_t(s.particles);
  m.grains = uint32_t(s.grains);
  m.porosity = s.porosity;
  m.bulk_density_kg_m3 = s.bulk_density;
  m.surface_mean_m = s.surface_mean;
  m.surface_std_m = s.surface_std;
  m.preparation_wall_s = s.preparation_seconds;
  m.preparation_simulated_s = s.simulated_seconds;
  m.surface_min_m = s.surface_min;
  m.surface_max_m = s.surface_max;
  m.core_porosity = s.core_porosity;
  m.grain_volume_m3 = s.grain_volume;
  m.time_step_s = s.time_step;
  m.inserted = uint32_t(s.inserted);
  m.warnings = s.warnings;
  m.simulated_time_s = id.simulated_time;
  return m;
}

regolith::SurfaceHeightMap to_msg(const HeightMap& h, const std::string& frame_id, const ros::Time& stamp) {
  regolith::SurfaceHeightMap m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.resolution_m = h.resolution;
  m.origin_x_m = h.x0;
  m.origin_y_m = h.y0;
  m.nx = uint32_t(std::max(h.nx, 0));
  m.ny = uint32_t(std::max(h.ny, 0));
  m.heights_m = h.z;
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (float z : h.z)
    if (std::isfinite(z)) {
      sum += z;
      ++n;
    }
  const double mean = n ? sum / double(n) : std::numeric_limits<double>::quiet_NaN();
  for (float z : h.z)
    if (std::isfinite(z)) sum2 += (z - mean) * (z - mean);
  m.mean_m = mean;
  m.std_m = n ? std::sqrt(sum2 / double(n)) : std::numeric_limits<double>::quiet_NaN();
  return m;
}

regolith::Progress to_msg(const BedProgress& p, const std::string& task, std::size_t particles) {
  regolith::Progress m;
  m.header.stamp = ros::Time::now();
  m.task = task;
  m.phase = p.phase;
  m.fraction_done = p.fraction;
  m.particles = uint32_t(particles);
  m.message = p.message;
  return m;
}

double nearest_height(const HeightMap& h, double x, double y) {
  if (h.resolution <= 0 || h.nx <= 0 || h.ny <= 0) return std::numeric_limits<double>::quiet_NaN();
  const double fi = std::floor((x - h.x0) / h.resolution), fj = std::floor((y - h.y0) / h.resolution);
  if (!(fi >= 0 && fi < h.nx && fj >= 0 && fj < h.ny)) return std::numeric_limits<double>::quiet_NaN();
  return h.at(int(fi), int(fj));
}

std::size_t cloud_stride(std::size_t count, std::size_t max_points) {
  if (max_points == 0 || count <= max_points) return 1;
  return (count + max_points - 1) / max_points;
}

sensor_msgs::PointCloud2 grains_cloud(const Particles& p, const HeightMap& initial, const CloudSelection& sel,
                                      const std::string& frame_id, const ros::Time& stamp) {
  sensor_msgs::PointCloud2 m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  for (const char* name : {"x", "y", "z", "radius", "depth", "speed"}) add_field(m, name);
  const std::size_t floats = m.fields.size();
  m.point_step = uint32_t(floats * sizeof(float));
  m.is_bigendian = false;
  m.is_dense = true;
  const std::size_t stride = std::max<std::size_t>(sel.stride, 1);
  std::vector<float> buf;
  buf.reserve(floats * (p.size() / stride + 1));
  for (std::size_t i = 0; i < p.size(); i += stride) {
    const Vec3& x = p.x[i];
    if (x.x() < sel.x_min || x.x() > sel.x_max || x.y() < sel.y_min || x.y() > sel.y_max || x.z() < sel.z_min ||
        x.z() > sel.z_max)
      continue;
    const double surface = nearest_height(initial, x.x(), x.y());
    const double depth = std::isfinite(surface) ? surface - (x.z() + p.radius[i]) : 0.0;
    buf.push_back(float(x.x()));
    buf.push_back(float(x.y()));
    buf.push_back(float(x.z()));
    buf.push_back(float(p.radius[i]));
    buf.push_back(float(depth));
    buf.push_back(float(p.v[i].norm()));
  }
  m.height = 1;
  m.width = uint32_t(buf.size() / floats);
  m.row_step = m.point_step * m.width;
  m.data.resize(buf.size() * sizeof(float));
  if (!buf.empty()) std::memcpy(m.data.data(), buf.data(), m.data.size());
  return m;
}

visualization_msgs::Marker height_map_marker(const HeightMap& h, const std::string& frame_id, const ros::Time& stamp,
                                             const std::string& ns, int id, double z_low, double z_high) {
  return height_map_marker(h, h.z, frame_id, stamp, ns, id, z_low, z_high);
}

std::vector<float> depth_below(const HeightMap& now, const HeightMap& initial) {
  std::vector<float> d(now.z.size(), std::numeric_limits<float>::quiet_NaN());
  for (int j = 0; j < now.ny; ++j)
    for (int i = 0; i < now.nx; ++i) {
      const double x = now.x0 + (i + 0.5) * now.resolution, y = now.y0 + (j + 0.5) * now.resolution;
      const double z0 = nearest_height(initial, x, y), z = now.at(i, j);
      if (std::isfinite(z0) && std::isfinite(z)) d[std::size_t(j) * now.nx + i] = float(z0 - z);
    }
  return d;
}

visualization_msgs::Marker height_map_marker(const HeightMap& h, const std::vector<float>& colour_by,
                                             const std::string& frame_id, const ros::Time& stamp,
                                             const std::string& ns, int id, double z_low, double z_high) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = visualization_msgs::Marker::TRIANGLE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1;
  m.scale.x = m.scale.y = m.scale.z = 1;
  m.color.a = 1;
  if (!std::isfinite(z_low) || !std::isfinite(z_high)) {
    z_low = std::numeric_limits<double>::infinity();
    z_high = -z_low;
    for (float z : colour_by)
      if (std::isfinite(z)) {
        z_low = std::min(z_low, double(z));
        z_high = std::max(z_high, double(z));
      }
  }
  const double span = (z_high > z_low) ? z_high - z_low : 1.0;
  auto vertex = [&](int i, int j) {
    const std::size_t k = std::size_t(j) * h.nx + i;
    m.points.push_back(point(Vec3(h.x0 + (i + 0.5) * h.resolution, h.y0 + (j + 0.5) * h.resolution, h.z[k])));
    m.colors.push_back(ramp(k < colour_by.size() ? (colour_by[k] - z_low) / span : 0.0));
  };
  for (int j = 0; j + 1 < h.ny; ++j)
    for (int i = 0; i + 1 < h.nx; ++i) {
      const bool a = std::isfinite(h.at(i, j)), b = std::isfinite(h.at(i + 1, j)),
                 c = std::isfinite(h.at(i + 1, j + 1)), d = std::isfinite(h.at(i, j + 1));
      if (a && b && c) {
        vertex(i, j);
        vertex(i + 1, j);
        vertex(i + 1, j + 1);
      }
      if (a && c && d) {
        vertex(i, j);
        vertex(i + 1, j + 1);
        vertex(i, j + 1);
      }
    }
  return m;
}

visualization_msgs::MarkerArray walls_markers(const std::vector<std::unique_ptr<Wall>>& walls, std::size_t count,
                                              double resolution, const std::string& frame_id,
                                              const ros::Time& stamp, const Vec3& clip_min, const Vec3& clip_max) {
  const bool clip = (clip_min.array() < clip_max.array()).all();
  visualization_msgs::MarkerArray out;
  for (std::size_t k = 0; k < std::min(count, walls.size()); ++k) {
    const Wall& w = *walls[k];
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id;
    m.header.stamp = stamp;
    m.ns = "walls";
    m.id = int(k);
    m.type = visualization_msgs::Marker::TRIANGLE_LIST;
    m.pose.orientation.w = 1;
    m.scale.x = m.scale.y = m.scale.z = 1;
    m.color.r = m.color.g = m.color.b = 0.6f;
    m.color.a = 0.35f;  // see-through: the bin's side walls must not hide the grains
    m.action = w.enabled ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
    if (m.action == visualization_msgs::Marker::ADD) {
      const SurfaceMesh s = w.surface(resolution);
      for (const auto& t : s.triangles)
        for (int v : t) {
          const Vec3& x = s.vertices[std::size_t(v)];
          m.points.push_back(point(clip ? Vec3(x.cwiseMax(clip_min).cwiseMin(clip_max)) : x));
        }
      if (m.points.empty()) m.action = visualization_msgs::Marker::DELETE;
    }
    out.markers.push_back(std::move(m));
  }
  return out;
}

// ------------------------------------------------------------------ coupling

std::vector<BodyState> body_states_from_msg(const regolith::BodyStates& m) {
  const std::size_t n = m.names.size();
  if (m.poses.size() != n)
    throw std::invalid_argument("poses: " + std::to_string(m.poses.size()) + " for " + std::to_string(n) + " names");
  if (m.twists.size() != n)
    throw std::invalid_argument("twists: " + std::to_string(m.twists.size()) + " for " + std::to_string(n) + " names");
  if (!std::isfinite(m.period_s) || m.period_s <= 0)
    throw std::invalid_argument("period_s: " + std::to_string(m.period_s) + " (needs a finite value > 0)");
  std::vector<BodyState> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    from_pose(m.poses[i], out[i].position, out[i].orientation);
    out[i].velocity = from_vector3(m.twists[i].linear);
    out[i].angular_velocity = from_vector3(m.twists[i].angular);
    const Quat& q = out[i].orientation;
    if (!finite(out[i].position) || !std::isfinite(q.w()) || !finite(q.vec()))
      throw std::invalid_argument(idx("poses", i) + " (" + m.names[i] + "): not finite");
    if (std::abs(q.norm() - 1.0) > 1e-6)
      throw std::invalid_argument(idx("poses", i) + " (" + m.names[i] + "): orientation is not a unit quaternion");
    if (!finite(out[i].velocity) || !finite(out[i].angular_velocity))
      throw std::invalid_argument(idx("twists", i) + " (" + m.names[i] + "): not finite");
  }
  return out;
}

regolith::BodyStates to_msg(const std::vector<BodyState>& s, const std::vector<std::string>& names,
                            std::uint64_t step, double period) {
  regolith::BodyStates m;
  m.header.stamp = ros::Time::now();
  m.step = step;
  m.period_s = period;
  m.names = names;
  for (const BodyState& b : s) {
    m.poses.push_back(to_pose(b.position, b.orientation));
    geometry_msgs::Twist t;
    t.linear = to_vector3(b.velocity);
    t.angular = to_vector3(b.angular_velocity);
    m.twists.push_back(t);
  }
  return m;
}

regolith::BodyLoads to_msg(const GroundStep& g, const std::vector<std::string>& names, std::uint64_t step) {
  regolith::BodyLoads m;
  m.header.stamp = ros::Time::now();
  m.step = step;
  m.names = names;
  m.duration_s = g.duration;
  m.substeps = uint32_t(g.substeps);
  m.dem_time_s = g.dem_time;
  m.dem_wall_s = g.dem_wall_s;
  m.ok = g.ok;
  m.message = g.message;
  for (const BodyLoad& l : g.loads) {
    geometry_msgs::Wrench w;
    w.force = to_vector3(l.force);
    w.torque = to_vector3(l.torque);
    m.wrenches.push_back(w);
    m.contacts.push_back(uint32_t(l.contacts));
  }
  for (const ContactPatch& p : g.patches) {
    m.patch_grains.push_back(uint32_t(p.grains));
    m.patch_length_m.push_back(p.length);
    m.patch_width_m.push_back(p.width);
    m.entry_angle_rad.push_back(p.entry_angle);
    m.exit_angle_rad.push_back(p.exit_angle);
  }
  return m;
}

GroundStep ground_step_from_msg(const regolith::BodyLoads& m) {
  const std::size_t n = m.wrenches.size();
  auto check = [n](std::size_t k, const char* field) {
    if (k != n)
      throw std::invalid_argument(std::string(field) + ": " + std::to_string(k) + " for " + std::to_string(n) +
                                  " wrenches");
  };
  check(m.contacts.size(), "contacts");
  check(m.patch_grains.size(), "patch_grains");
  check(m.patch_length_m.size(), "patch_length_m");
  check(m.patch_width_m.size(), "patch_width_m");
  check(m.entry_angle_rad.size(), "entry_angle_rad");
  check(m.exit_angle_rad.size(), "exit_angle_rad");
  GroundStep g;
  g.duration = m.duration_s;
  g.substeps = m.substeps;
  g.dem_time = m.dem_time_s;
  g.dem_wall_s = m.dem_wall_s;
  g.ok = m.ok;
  g.message = m.message;
  g.loads.resize(n);
  g.patches.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.loads[i].force = from_vector3(m.wrenches[i].force);
    g.loads[i].torque = from_vector3(m.wrenches[i].torque);
    g.loads[i].duration = m.duration_s;
    g.loads[i].steps = m.substeps;
    g.loads[i].contacts = m.contacts[i];
    g.patches[i].grains = m.patch_grains[i];
    g.patches[i].length = m.patch_length_m[i];
    g.patches[i].width = m.patch_width_m[i];
    g.patches[i].entry_angle = m.entry_angle_rad[i];
    g.patches[i].exit_angle = m.exit_angle_rad[i];
  }
  return g;
}

regolith::DrivenBodyShape to_msg(const WheelShape& w) {
  regolith::DrivenBodyShape m;
  m.name = w.link;
  m.type = w.kind == WheelShape::Kind::kMesh ? "mesh" : "cylinder";
  m.radius_m = w.radius;
  m.width_m = w.width;
  m.grousers = uint32_t(std::max(w.grousers.count, 0));
  m.grouser_height_m = w.grousers.height;
  m.grouser_thickness_m = w.grousers.thickness;
  m.mesh_file = w.mesh_path;
  m.mesh_scale = to_vector3(w.mesh_scale);
  return m;
}

WheelShape wheel_shape_from_msg(const regolith::DrivenBodyShape& m, const std::string& where) {
  WheelShape w;
  w.link = m.name;
  if (m.name.empty()) throw std::invalid_argument(where + ".name: empty");
  if (m.type == "cylinder") w.kind = WheelShape::Kind::kCylinder;
  else if (m.type == "mesh") w.kind = WheelShape::Kind::kMesh;
  else throw std::invalid_argument(where + ".type: '" + m.type + "' is not cylinder or mesh");
  if (!std::isfinite(m.radius_m) || m.radius_m <= 0)
    throw std::invalid_argument(where + ".radius_m: " + std::to_string(m.radius_m) + " (needs > 0)");
  if (!std::isfinite(m.width_m) || m.width_m <= 0)
    throw std::invalid_argument(where + ".width_m: " + std::to_string(m.width_m) + " (needs > 0)");
  if (!std::isfinite(m.grouser_height_m) || m.grouser_height_m < 0)
    throw std::invalid_argument(where + ".grouser_height_m: needs a finite value >= 0");
  if (!std::isfinite(m.grouser_thickness_m) || m.grouser_thickness_m < 0)
    throw std::invalid_argument(where + ".grouser_thickness_m: needs a finite value >= 0");
  w.radius = m.radius_m;
  w.width = m.width_m;
  w.grousers.count = int(m.grousers);
  w.grousers.height = m.grouser_height_m;
  w.grousers.thickness = m.grouser_thickness_m;
  w.mesh_path = m.mesh_file;
  w.mesh_scale = from_vector3(m.mesh_scale);
  if (w.kind == WheelShape::Kind::kMesh) {
    if (m.mesh_file.empty()) throw std::invalid_argument(where + ".mesh_file: empty for a mesh");
    if (!finite(w.mesh_scale) || w.mesh_scale.minCoeff() <= 0)
      throw std::invalid_argument(where + ".mesh_scale: needs three finite values > 0");
  }
  return w;
}

}  // namespace regolith::ros_interface
