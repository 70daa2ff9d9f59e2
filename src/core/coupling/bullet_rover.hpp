#pragma once
// A robot from its URDF as Bullet rigid bodies: one body per link (mass and inertia from
// <inertial>, the tensor turned to its principal axes as Bullet needs), one Bullet constraint per
// joint (revolute and continuous: hinge with a velocity motor limited by the URDF effort;
// prismatic: slider with a velocity motor and the URDF limits; fixed: fixed constraint), the
// links' box / cylinder / sphere collisions as Bullet shapes. Links named as wheels keep no Bullet
// collision: their <collision> geometry becomes the wheel's DEM boundary (WheelShape), and the
// ground's force reaches them as an external wrench (set_wheel_wrench).
//
// Frames: the world frame is the bed frame (z up, SI). The URDF root link's frame is placed at
// RoverOptions::base_position / base_orientation. Link poses are of the URDF link frames; a
// wheel's pose is of its wheel frame: origin at the centre of its collision geometry, axis along
// the frame's y (for a URDF cylinder, whose axis is its collision frame's z, the wheel frame is the
// collision frame turned +90 deg about x; for a mesh it is the collision frame itself).
//
// Bullet has no ROS dependency here; the header includes no Bullet header, so its users need
// neither Bullet's include path nor its precision setting.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/types.hpp"
#include "coupling/driven_bodies.hpp"  // BodyState, BodyLoad

namespace regolith {

// Grousers: `count` plates across the tread, evenly spaced, each `height` high above the rim and
// `thickness` thick along the tread. count = 0: a smooth rim.
struct GrouserParams {
  int count = 0;
  double height = 0;     // m
  double thickness = 0;  // m
};

// A wheel's DEM boundary, in its wheel frame (see above).
struct WheelShape {
  enum class Kind { kCylinder, kMesh };
  std::string link;        // URDF link name
  Kind kind = Kind::kCylinder;
  double radius = 0;       // m: the rim (cylinder), or the largest distance from the axis (mesh)
  double width = 0;        // m: along the axis
  GrouserParams grousers;  // cylinders only
  std::string mesh_path;   // kMesh: the file, resolved (package://, file://, relative to the URDF)
  Vec3 mesh_scale{1, 1, 1};
};

struct RoverOptions {
  // Wheels: the links named here; when empty, every link whose name matches wheel_pattern
  // (a glob with * and ?). Matching no link is an error.
  std::vector<std::string> wheel_links;
  std::string wheel_pattern = "*wheel*";
  GrouserParams grousers;                 // given to every cylinder wheel
  Vec3 gravity{0, 0, -kStandardGravity};  // m/s^2
  Vec3 base_position = Vec3::Zero();      // the root link's frame in the world
  Quat base_orientation = Quat::Identity();
  // true: the root link is fixed to the world (a rig's frame); it then needs no <inertial>.
  bool fixed_base = false;
  // Directory that package://<anything>/ resolves to, for mesh files (the package root);
  // empty: the URDF file's directory's parent.
  std::string package_root;
  // Bullet's own step: step(period) takes ceil(period / max_internal_step) equal steps.
  double max_internal_step = 1e-3;  // s
  int solver_iterations = 100;
};

enum class JointKind { kRevolute, kContinuous, kPrismatic, kFixed, kFloating };

struct JointInfo {
  std::string name, parent, child;
  int parent_link = -1, child_link = -1;
  JointKind kind = JointKind::kFixed;
  Vec3 axis = Vec3::UnitX();  // unit, in the child link frame (= the joint frame)
  double lower = 0, upper = 0;  // rad or m; lower > upper: no limits
  double max_effort = 0;        // N m or N, from <limit effort>; 0 there: unlimited
  double damping = 0;           // N s/m or N m s/rad, from <dynamics damping>: a viscous force
                                // -damping x joint velocity between child and parent
};

class BulletRover {
 public:
  // Throws std::invalid_argument naming the file and the link / joint at fault: a missing or
  // malformed URDF, a wheel link that is not there or has no <collision>, an unsupported wheel
  // geometry (box, sphere), an unsupported joint (planar), a link without <inertial> (other than
  // a fixed root), a non-positive mass or an inertia tensor that is not positive definite.
  static std::unique_ptr<BulletRover> from_file(const std::string& path,
                                                const RoverOptions& options = {});
  // `source` names the text in error messages.
  static std::unique_ptr<BulletRover> from_string(const std::string& urdf_xml,
                                                  const RoverOptions& options = {},
                                                  const std::string& source = "<urdf string>");
  ~BulletRover();
  BulletRover(const BulletRover&) = delete;
  BulletRover& operator=(const BulletRover&) = delete;

  const std::string& robot_name() const;

  // Links, in the URDF's order of a depth-first walk from the root (the root is link 0).
  std::size_t link_count() const;
  const std::string& link_name(int link) const;
  int link_index(const std::string& name) const;  // -1 when there is none
  BodyState link_state(int link) const;           // the link frame's pose and twist in the world
  double link_mass(int link) const;               // kg (0 for a fixed root)
  double total_mass() const;                      // kg, of the moving links
  // An extra force on a link, at its centre of mass, world frame, held until changed (a rig's
  // dead load). Zero by default.
  void set_link_force(int link, const Vec3& force);

  // Joints, in the URDF's order of the walk (each joint is the one whose child is link k+1).
  std::size_t joint_count() const;
  const JointInfo& joint(int j) const;
  int joint_index(const std::string& name) const;  // -1 when there is none
  double joint_position(int j) const;  // rad (unwrapped for continuous joints) or m
  double joint_velocity(int j) const;  // rad/s or m/s, child relative to parent about / along the axis
  // Mean force (N) or torque (N m) that the joint's motor and limits exerted on the child along
  // or about the axis during the last step() (0 for a joint with no motor and no limit engaged).
  double joint_effort(int j) const;
  // Velocity motor on a revolute, continuous or prismatic joint: target velocity (rad/s or m/s),
  // the force or torque limited by max_effort (set_joint_max_effort, default the URDF's effort;
  // an unlimited joint gets 1e9). Throws std::invalid_argument for a fixed joint or a non-finite
  // target.
  void set_joint_velocity(int j, double target);
  void set_joint_max_effort(int j, double effort);
  void release_joint(int j);  // motor off: the joint moves freely (limits stay)

  // Wheels, in the order of RoverOptions::wheel_links (or link order for a pattern).
  std::size_t wheel_count() const;
  const WheelShape& wheel_shape(int k) const;
  int wheel_link(int k) const;
  int wheel_joint(int k) const;        // the joint whose child is the wheel link, -1 if none
  BodyState wheel_state(int k) const;  // the wheel frame's pose, its origin's velocity, world frame
  // The ground's wrench on wheel k (world frame, torque about the wheel frame's origin), applied
  // at every Bullet step until changed.
  void set_wheel_wrench(int k, const Vec3& force, const Vec3& torque);

  void set_gravity(const Vec3& g);
  Vec3 gravity() const;
  // Advances Bullet by `period` s in equal internal steps of at most max_internal_step.
  void step(double period);
  double time() const;
  std::uint64_t internal_steps() const;

 private:
  BulletRover();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Glob match with * (any run) and ? (one character), whole string.
bool glob_match(const std::string& pattern, const std::string& text);

// Skid steering from a body-frame command (v forward along the root link's x, omega about its
// z): each wheel's joint is driven at (v - omega y_k) / r_k, y_k the wheel centre's lateral
// offset in the root link's frame (left > 0) and r_k its radius, signed by the joint axis so
// that positive v rolls forward. Throws std::invalid_argument for a non-finite command or a
// wheel without a revolute / continuous joint. Returns the joint speeds set (rad/s).
std::vector<double> drive_skid_steer(BulletRover& rover, double v, double omega);

}  // namespace regolith
