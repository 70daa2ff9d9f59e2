// BulletRover: URDF (urdfdom) -> Bullet rigid bodies and constraints. See bullet_rover.hpp.
#include "coupling/bullet_rover.hpp"

#include <btBulletDynamicsCommon.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "geometry/mesh_io.hpp"

namespace regolith {

namespace {

using Iso = Eigen::Isometry3d;

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 eig(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }
btTransform bt(const Iso& t) {
  const Quat q(t.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(Vec3(t.translation())));
}
Iso eig(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Iso out = Iso::Identity();
  out.linear() = Quat(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = eig(t.getOrigin());
  return out;
}
Iso iso(const urdf::Pose& p) {
  Iso out = Iso::Identity();
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  out.linear() = Quat(w, x, y, z).normalized().toRotationMatrix();
  out.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return out;
}
Iso iso(const Vec3& p, const Quat& q) {
  Iso out = Iso::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = p;
  return out;
}

std::string geometry_name(int type) {
  switch (type) {
    case urdf::Geometry::SPHERE: return "sphere";
    case urdf::Geometry::BOX: return "box";
    case urdf::Geometry::CYLINDER: return "cylinder";
    case urdf::Geometry::MESH: return "mesh";
  }
  return "unknown";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("URDF file '" + path + "' cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string parent_dir(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// Rotation carrying `from` onto the unit vector `to`.
Quat rotation_onto(const Vec3& from, const Vec3& to) { return Quat::FromTwoVectors(from, to).normalized(); }

// The angle of q about the unit axis a (swing-twist decomposition), in (-pi, pi].
double twist_angle(const Quat& q, const Vec3& a) {
  const double s = q.vec().dot(a);
  double angle = 2.0 * std::atan2(s, q.w());
  if (angle > kPi) angle -= 2 * kPi;
  if (angle <= -kPi) angle += 2 * kPi;
  return angle;
}

}  // namespace

bool glob_match(const std::string& pattern, const std::string& text) {
  // Iterative matcher with one backtrack point per '*'.
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

struct BulletRover::Impl {
  struct Link {
    std::string name;
    double mass = 0;
    Iso link_to_com = Iso::Identity();  // the principal-axes centre-of-mass frame in the link frame
    std::unique_ptr<btCollisionShape> shape;
    std::vector<std::unique_ptr<btCollisionShape>> children;
    std::unique_ptr<btRigidBody> body;
    Vec3 extra_force = Vec3::Zero();
    int wheel = -1;
  };
  struct Joint {
    JointInfo info;
    Iso frame_a = Iso::Identity();  // joint frame (constraint axis convention) in parent's COM frame
    Iso frame_b = Iso::Identity();  // same frame in the child's COM frame
    Vec3 axis_in_frame = Vec3::UnitZ();  // the constraint's own axis (hinge z, slider x)
    std::unique_ptr<btTypedConstraint> constraint;
    std::unique_ptr<btJointFeedback> feedback = std::make_unique<btJointFeedback>();  // stable address
    double max_effort = 1e9;
    bool motor = false;
    double target = 0;
    double position = 0;     // unwrapped
    double effort_sum = 0;   // effort x time over the current step()
    double effort_mean = 0;
  };
  struct Wheel {
    WheelShape shape;
    int link = -1, joint = -1;
    Iso link_to_wheel = Iso::Identity();
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  };

  std::string source, name;
  RoverOptions options;
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<btEmptyShape> empty_shape;
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<Wheel> wheels;
  std::map<std::string, int> link_ids, joint_ids;
  double time = 0;
  std::uint64_t internal_steps = 0;

  ~Impl() {
    if (world) {
      for (auto& j : joints)
        if (j.constraint) world->removeConstraint(j.constraint.get());
      for (auto& l : links)
        if (l.body) world->removeRigidBody(l.body.get());
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(source + ": " + what);
  }

  Iso com_pose(int link) const { return eig(links[link].body->getWorldTransform()); }
  Iso link_pose(int link) const { return com_pose(link) * links[link].link_to_com.inverse(); }
  Vec3 velocity_at(int link, const Vec3& p) const {
    const btRigidBody& b = *links[link].body;
    return eig(b.getLinearVelocity()) +
           eig(b.getAngularVelocity()).cross(p - eig(b.getCenterOfMassPosition()));
  }
  Iso joint_frame_world_a(const Joint& j) const { return com_pose(j.info.parent_link) * j.frame_a; }
  Iso joint_frame_world_b(const Joint& j) const { return com_pose(j.info.child_link) * j.frame_b; }
  Vec3 joint_axis_world(const Joint& j) const {
    return joint_frame_world_a(j).linear() * j.axis_in_frame;
  }

  void build(const urdf::ModelInterface& model, const std::string& package_root);
  void add_link(const urdf::Link& l, const Iso& world_pose, const std::string& package_root);
  void add_joint(const urdf::Joint& uj);
  void apply_motor(Joint& j, double dt);
  double effort_now(const Joint& j) const;
  double measured_angle(const Joint& j) const;
};

void BulletRover::Impl::build(const urdf::ModelInterface& model, const std::string& package_root) {
  name = model.getName();
  config = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                    solver.get(), config.get());
  world->setGravity(bt(options.gravity));
  world->getSolverInfo().m_numIterations = options.solver_iterations;
  empty_shape = std::make_unique<btEmptyShape>();

  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) fail("the URDF has no root link");

  // Which links are wheels.
  std::vector<std::string> wheel_names = options.wheel_links;
  if (wheel_names.empty()) {
    std::vector<urdf::LinkSharedPtr> all;
    model.getLinks(all);
    std::vector<std::string> names;
    for (const auto& l : all) names.push_back(l->name);
    std::sort(names.begin(), names.end());
    for (const auto& n : names)
      if (glob_match(options.wheel_pattern, n)) wheel_names.push_back(n);
    if (wheel_names.empty())
      fail("no link matches the wheel pattern '" + options.wheel_pattern + "'");
  }
  std::map<std::string, int> wheel_of;
  for (const auto& wn : wheel_names) {
    const urdf::LinkConstSharedPtr l = model.getLink(wn);
    if (!l) {
      std::vector<urdf::LinkSharedPtr> all;
      model.getLinks(all);
      std::string list;
      for (const auto& a : all) list += (list.empty() ? "" : ", ") + a->name;
      fail("wheel link '" + wn + "' is not in the URDF (links: " + list + ")");
    }
    if (wheel_of.count(wn)) fail("wheel link '" + wn + "' is listed twice");
    if (!l->collision || !l->collision->geometry)
      fail("wheel link '" + wn + "' has no <collision> geometry");
    Wheel w;
    w.shape.link = wn;
    const urdf::Geometry& g = *l->collision->geometry;
    const Iso coll = iso(l->collision->origin);
    if (g.type == urdf::Geometry::CYLINDER) {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      if (!(c.radius > 0) || !(c.length > 0))
        fail("wheel link '" + wn + "': the collision cylinder needs radius > 0 and length > 0");
      w.shape.kind = WheelShape::Kind::kCylinder;
      w.shape.radius = c.radius;
      w.shape.width = c.length;
      w.shape.grousers = options.grousers;
      // URDF cylinder axis: collision frame z; wheel frame axis: y. Rx(+90 deg) takes y to z.
      w.link_to_wheel = coll * Iso(Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitX()));
    } else if (g.type == urdf::Geometry::MESH) {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      std::string f = m.filename;
      if (f.rfind("package://", 0) == 0) {
        const auto slash = f.find('/', 10);
        f = package_root + "/" + (slash == std::string::npos ? std::string() : f.substr(slash + 1));
      } else if (f.rfind("file://", 0) == 0) {
        f = f.substr(7);
      } else if (!f.empty() && f[0] != '/') {
        f = parent_dir(source) + "/" + f;
      }
      w.shape.kind = WheelShape::Kind::kMesh;
      w.shape.mesh_path = f;
      w.shape.mesh_scale = Vec3(m.scale.x, m.scale.y, m.scale.z);
      SurfaceMesh mesh;
      try {
        mesh = load_mesh(f);
      } catch (const std::exception& e) {
        fail("wheel link '" + wn + "': mesh '" + m.filename + "': " + e.what());
      }
      double r = 0, ylo = 1e300, yhi = -1e300;
      for (const Vec3& v0 : mesh.vertices) {
        const Vec3 v = v0.cwiseProduct(w.shape.mesh_scale);
        r = std::max(r, std::hypot(v.x(), v.z()));
        ylo = std::min(ylo, v.y());
        yhi = std::max(yhi, v.y());
      }
      if (!(r > 0) || !(yhi > ylo)) fail("wheel link '" + wn + "': the mesh has no extent");
      w.shape.radius = r;
      w.shape.width = yhi - ylo;
      w.link_to_wheel = coll;
    } else {
      fail("wheel link '" + wn + "': collision geometry '" + geometry_name(g.type) +
           "' is not supported for a wheel (cylinder or mesh)");
    }
    const GrouserParams& gp = w.shape.grousers;
    if (gp.count < 0 || !(gp.height >= 0) || !(gp.thickness >= 0) ||
        (gp.count > 0 && (!(gp.height > 0) || !(gp.thickness > 0))))
      fail("wheel link '" + wn + "': grousers need count >= 0 and, when count > 0, height > 0 and thickness > 0");
    wheel_of[wn] = static_cast<int>(wheels.size());
    wheels.push_back(std::move(w));
  }

  // Depth-first walk from the root: links get poses at zero joint positions.
  struct Item {
    urdf::LinkConstSharedPtr link;
    Iso pose;
  };
  std::vector<Item> stack{{root, iso(options.base_position, options.base_orientation)}};
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    add_link(*it.link, it.pose, package_root);
    const int id = static_cast<int>(links.size()) - 1;
    auto wf = wheel_of.find(it.link->name);
    if (wf != wheel_of.end()) {
      links[id].wheel = wf->second;
      wheels[wf->second].link = id;
    }
    if (it.link->parent_joint) add_joint(*it.link->parent_joint);
    // Reverse so that the first child is walked first.
    for (auto c = it.link->child_links.rbegin(); c != it.link->child_links.rend(); ++c) {
      const urdf::JointConstSharedPtr j = (*c)->parent_joint;
      stack.push_back({*c, it.pose * iso(j->parent_to_joint_origin_transform)});
    }
  }
  for (auto& w : wheels)
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (joints[j].info.child_link == w.link) w.joint = static_cast<int>(j);
}

void BulletRover::Impl::add_link(const urdf::Link& l, const Iso& world_pose,
                                 const std::string& package_root) {
  Link link;
  link.name = l.name;
  const bool is_root = links.empty();
  const bool fixed = is_root && options.fixed_base;
  const bool is_wheel = std::any_of(wheels.begin(), wheels.end(),
                                    [&](const Wheel& w) { return w.shape.link == l.name; });
  Vec3 principal = Vec3::Zero();
  if (!l.inertial) {
    if (!fixed)
      fail("link '" + l.name + "' has no <inertial> (Bullet needs its mass and inertia" +
           std::string(is_root ? "; a rig's fixed root may go without: RoverOptions::fixed_base)" : ")"));
  } else if (!fixed) {
    const urdf::Inertial& in = *l.inertial;
    if (!(in.mass > 0) || !std::isfinite(in.mass))
      fail("link '" + l.name + "': <inertial> mass must be > 0 (is " + std::to_string(in.mass) + ")");
    Mat3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) fail("link '" + l.name + "': <inertia> is not finite");
    Eigen::SelfAdjointEigenSolver<Mat3> es(I);
    principal = es.eigenvalues();
    if (!(principal.minCoeff() > 0))
      fail("link '" + l.name + "': <inertia> is not positive definite (principal moments " +
           std::to_string(principal[0]) + ", " + std::to_string(principal[1]) + ", " +
           std::to_string(principal[2]) + ")");
    Mat3 V = es.eigenvectors();
    if (V.determinant() < 0) V.col(2) = -V.col(2);
    Iso rot = Iso::Identity();
    rot.linear() = V;
    link.link_to_com = iso(in.origin) * rot;
    link.mass = in.mass;
  }
  // Collision shapes (not for wheels: their ground is the DEM).
  btCollisionShape* shape = empty_shape.get();
  if (!is_wheel && !l.collision_array.empty()) {
    auto compound = std::make_unique<btCompoundShape>();
    for (const auto& c : l.collision_array) {
      if (!c || !c->geometry) continue;
      const urdf::Geometry& g = *c->geometry;
      std::unique_ptr<btCollisionShape> s;
      if (g.type == urdf::Geometry::BOX) {
        const auto& b = static_cast<const urdf::Box&>(g);
        s = std::make_unique<btBoxShape>(btVector3(0.5 * b.dim.x, 0.5 * b.dim.y, 0.5 * b.dim.z));
      } else if (g.type == urdf::Geometry::CYLINDER) {
        const auto& cy = static_cast<const urdf::Cylinder&>(g);
        s = std::make_unique<btCylinderShapeZ>(btVector3(cy.radius, cy.radius, 0.5 * cy.length));
      } else if (g.type == urdf::Geometry::SPHERE) {
        s = std::make_unique<btSphereShape>(static_cast<const urdf::Sphere&>(g).radius);
      } else if (g.type == urdf::Geometry::MESH) {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        std::string f = m.filename;
        if (f.rfind("package://", 0) == 0) {
          const auto slash = f.find('/', 10);
          f = package_root + "/" + (slash == std::string::npos ? std::string() : f.substr(slash + 1));
        } else if (f.rfind("file://", 0) == 0) {
          f = f.substr(7);
        } else if (!f.empty() && f[0] != '/') {
          f = parent_dir(source) + "/" + f;
        }
        SurfaceMesh mesh;
        try {
          mesh = load_mesh(f);
        } catch (const std::exception& e) {
          fail("link '" + l.name + "': collision mesh '" + m.filename + "': " + e.what());
        }
        auto hull = std::make_unique<btConvexHullShape>();
        for (const Vec3& v : mesh.vertices)
          hull->addPoint(bt(Vec3(v.cwiseProduct(Vec3(m.scale.x, m.scale.y, m.scale.z)))), false);
        hull->recalcLocalAabb();
        s = std::move(hull);
      } else {
        fail("link '" + l.name + "': collision geometry '" + geometry_name(g.type) + "' is not supported");
      }
      compound->addChildShape(bt(Iso(link.link_to_com.inverse() * iso(c->origin))), s.get());
      link.children.push_back(std::move(s));
    }
    if (compound->getNumChildShapes() > 0) {
      shape = compound.get();
      link.shape = std::move(compound);
    }
  }
  btRigidBody::btRigidBodyConstructionInfo ci(link.mass, nullptr, shape, bt(principal));
  ci.m_startWorldTransform = bt(Iso(world_pose * link.link_to_com));
  ci.m_friction = 0.5;
  link.body = std::make_unique<btRigidBody>(ci);
  link.body->setActivationState(DISABLE_DEACTIVATION);
  if (is_wheel || shape == empty_shape.get()) {
    link.body->setCollisionFlags(link.body->getCollisionFlags() |
                                 btCollisionObject::CF_NO_CONTACT_RESPONSE);
    world->addRigidBody(link.body.get(), 2, 0);  // collides with nothing in Bullet
  } else {
    world->addRigidBody(link.body.get(), 1, 1);  // chassis parts with each other
  }
  link_ids[l.name] = static_cast<int>(links.size());
  links.push_back(std::move(link));
}

void BulletRover::Impl::add_joint(const urdf::Joint& uj) {
  Joint j;
  j.info.name = uj.name;
  j.info.parent = uj.parent_link_name;
  j.info.child = uj.child_link_name;
  j.info.parent_link = link_ids.at(uj.parent_link_name);
  j.info.child_link = link_ids.at(uj.child_link_name);
  Vec3 axis(uj.axis.x, uj.axis.y, uj.axis.z);
  if (uj.type == urdf::Joint::REVOLUTE || uj.type == urdf::Joint::CONTINUOUS ||
      uj.type == urdf::Joint::PRISMATIC) {
    if (!(axis.norm() > 0) || !axis.allFinite()) fail("joint '" + uj.name + "': <axis> is zero");
    axis.normalize();
  }
  j.info.axis = axis;
  j.info.lower = 1;
  j.info.upper = -1;
  if (uj.limits) {
    j.info.max_effort = uj.limits->effort;
    if (uj.type != urdf::Joint::CONTINUOUS) {
      j.info.lower = uj.limits->lower;
      j.info.upper = uj.limits->upper;
    }
  }
  j.max_effort = j.info.max_effort > 0 ? j.info.max_effort : 1e9;
  if (uj.dynamics) {
    if (!(uj.dynamics->damping >= 0) || !std::isfinite(uj.dynamics->damping))
      fail("joint '" + uj.name + "': <dynamics damping> must be >= 0");
    j.info.damping = uj.dynamics->damping;
  }
  btRigidBody& a = *links[j.info.parent_link].body;
  btRigidBody& b = *links[j.info.child_link].body;
  const Iso origin = iso(uj.parent_to_joint_origin_transform);
  const Iso inv_a = links[j.info.parent_link].link_to_com.inverse();
  const Iso inv_b = links[j.info.child_link].link_to_com.inverse();
  switch (uj.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: {
      j.info.kind = uj.type == urdf::Joint::REVOLUTE ? JointKind::kRevolute : JointKind::kContinuous;
      const Iso r(rotation_onto(Vec3::UnitZ(), axis));  // hinge axis is its frame's z
      j.frame_a = inv_a * origin * r;
      j.frame_b = inv_b * r;
      j.axis_in_frame = Vec3::UnitZ();
      auto h = std::make_unique<btHingeConstraint>(a, b, bt(j.frame_a), bt(j.frame_b), false);
      if (j.info.kind == JointKind::kRevolute && j.info.lower <= j.info.upper)
        h->setLimit(j.info.lower, j.info.upper);
      j.constraint = std::move(h);
      break;
    }
    case urdf::Joint::PRISMATIC: {
      j.info.kind = JointKind::kPrismatic;
      const Iso r(rotation_onto(Vec3::UnitX(), axis));  // slider axis is its frame's x
      j.frame_a = inv_a * origin * r;
      j.frame_b = inv_b * r;
      j.axis_in_frame = Vec3::UnitX();
      auto s = std::make_unique<btSliderConstraint>(a, b, bt(j.frame_a), bt(j.frame_b), true);
      s->setLowerLinLimit(j.info.lower);
      s->setUpperLinLimit(j.info.upper);
      s->setLowerAngLimit(0);
      s->setUpperAngLimit(0);
      j.constraint = std::move(s);
      break;
    }
    case urdf::Joint::FIXED: {
      j.info.kind = JointKind::kFixed;
      j.frame_a = inv_a * origin;
      j.frame_b = inv_b;
      j.constraint = std::make_unique<btFixedConstraint>(a, b, bt(j.frame_a), bt(j.frame_b));
      break;
    }
    case urdf::Joint::FLOATING:
      j.info.kind = JointKind::kFloating;  // a free body: no constraint
      break;
    default:
      fail("joint '" + uj.name + "': type " + (uj.type == urdf::Joint::PLANAR ? "planar" : "unknown") +
           " is not supported (revolute, continuous, prismatic, fixed, floating)");
  }
  joint_ids[uj.name] = static_cast<int>(joints.size());
  joints.push_back(std::move(j));
  Joint& jj = joints.back();
  if (jj.constraint) {
    jj.constraint->setJointFeedback(jj.feedback.get());
    jj.constraint->enableFeedback(true);
    world->addConstraint(jj.constraint.get(), true);
  }
}

double BulletRover::Impl::measured_angle(const Joint& j) const {
  const Quat qa(joint_frame_world_a(j).linear());
  const Quat qb(joint_frame_world_b(j).linear());
  return twist_angle(qa.conjugate() * qb, j.axis_in_frame);
}

void BulletRover::Impl::apply_motor(Joint& j, double dt) {
  if (j.info.kind == JointKind::kRevolute || j.info.kind == JointKind::kContinuous) {
    auto* h = static_cast<btHingeConstraint*>(j.constraint.get());
    // Bullet's hinge motor drives parent relative to child, and its limit is an impulse.
    h->enableAngularMotor(j.motor, -j.target, j.max_effort * dt);
  } else if (j.info.kind == JointKind::kPrismatic) {
    auto* s = static_cast<btSliderConstraint*>(j.constraint.get());
    s->setPoweredLinMotor(j.motor);
    s->setTargetLinMotorVelocity(j.target);
    s->setMaxLinMotorForce(j.max_effort);
  }
}

double BulletRover::Impl::effort_now(const Joint& j) const {
  if (!j.constraint || j.info.kind == JointKind::kFixed) return 0;
  const Vec3 a = joint_axis_world(j);
  const Vec3 f = eig(j.feedback->m_appliedForceBodyB);
  if (j.info.kind == JointKind::kPrismatic) return f.dot(a);
  // Torque about the joint's pivot: the pivot rows' forces act at the pivot and carry no torque
  // about it, so what is left about the axis is the motor's and the limit's.
  const Vec3 pivot = joint_frame_world_b(j).translation();
  const Vec3 com = eig(links[j.info.child_link].body->getCenterOfMassPosition());
  const Vec3 t = eig(j.feedback->m_appliedTorqueBodyB) - (pivot - com).cross(f);
  return t.dot(a);
}

BulletRover::BulletRover() : impl_(std::make_unique<Impl>()) {}
BulletRover::~BulletRover() = default;

std::unique_ptr<BulletRover> BulletRover::from_file(const std::string& path, const RoverOptions& options) {
  const std::string xml = read_text(path);
  RoverOptions o = options;
  if (o.package_root.empty()) o.package_root = parent_dir(parent_dir(path));
  return from_string(xml, o, path);
}

std::unique_ptr<BulletRover> BulletRover::from_string(const std::string& xml, const RoverOptions& options,
                                                      const std::string& source) {
  std::unique_ptr<BulletRover> r(new BulletRover());
  Impl& m = *r->impl_;
  m.source = source;
  m.options = options;
  if (!(options.max_internal_step > 0)) m.fail("max_internal_step must be > 0");
  if (options.solver_iterations < 1) m.fail("solver_iterations must be >= 1");
  if (!options.gravity.allFinite()) m.fail("gravity must be finite");
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) m.fail("the URDF is empty");
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    m.fail(std::string("not a valid URDF: ") + e.what());
  }
  if (!model) m.fail("not a valid URDF (urdfdom could not parse it; its message is on stderr)");
  m.build(*model, options.package_root.empty() ? std::string(".") : options.package_root);
  return r;
}

const std::string& BulletRover::robot_name() const { return impl_->name; }
std::size_t BulletRover::link_count() const { return impl_->links.size(); }
const std::string& BulletRover::link_name(int link) const { return impl_->links.at(link).name; }
int BulletRover::link_index(const std::string& name) const {
  auto it = impl_->link_ids.find(name);
  return it == impl_->link_ids.end() ? -1 : it->second;
}

BodyState BulletRover::link_state(int link) const {
  const Impl& m = *impl_;
  const Iso p = m.link_pose(link);
  BodyState s;
  s.position = p.translation();
  s.orientation = Quat(p.linear()).normalized();
  s.velocity = m.velocity_at(link, s.position);
  s.angular_velocity = eig(m.links.at(link).body->getAngularVelocity());
  return s;
}

double BulletRover::link_mass(int link) const { return impl_->links.at(link).mass; }
double BulletRover::total_mass() const {
  double s = 0;
  for (const auto& l : impl_->links) s += l.mass;
  return s;
}
void BulletRover::set_link_force(int link, const Vec3& force) {
  if (!force.allFinite()) throw std::invalid_argument("set_link_force: the force is not finite");
  impl_->links.at(link).extra_force = force;
}

std::size_t BulletRover::joint_count() const { return impl_->joints.size(); }
const JointInfo& BulletRover::joint(int j) const { return impl_->joints.at(j).info; }
int BulletRover::joint_index(const std::string& name) const {
  auto it = impl_->joint_ids.find(name);
  return it == impl_->joint_ids.end() ? -1 : it->second;
}

double BulletRover::joint_position(int j) const {
  const Impl& m = *impl_;
  const Impl::Joint& jj = m.joints.at(j);
  if (jj.info.kind == JointKind::kPrismatic) {
    const Iso a = m.joint_frame_world_a(jj), b = m.joint_frame_world_b(jj);
    return (b.translation() - a.translation()).dot(a.linear() * jj.axis_in_frame);
  }
  if (jj.info.kind == JointKind::kRevolute || jj.info.kind == JointKind::kContinuous) return jj.position;
  return 0;
}

double BulletRover::joint_velocity(int j) const {
  const Impl& m = *impl_;
  const Impl::Joint& jj = m.joints.at(j);
  if (!jj.constraint || jj.info.kind == JointKind::kFixed) return 0;
  const Vec3 a = m.joint_axis_world(jj);
  const btRigidBody& pa = *m.links[jj.info.parent_link].body;
  const btRigidBody& ch = *m.links[jj.info.child_link].body;
  if (jj.info.kind == JointKind::kPrismatic) {
    const Vec3 p = m.joint_frame_world_b(jj).translation();
    return (m.velocity_at(jj.info.child_link, p) - m.velocity_at(jj.info.parent_link, p)).dot(a);
  }
  return (eig(ch.getAngularVelocity()) - eig(pa.getAngularVelocity())).dot(a);
}

double BulletRover::joint_effort(int j) const { return impl_->joints.at(j).effort_mean; }

void BulletRover::set_joint_velocity(int j, double target) {
  Impl::Joint& jj = impl_->joints.at(j);
  if (!std::isfinite(target))
    throw std::invalid_argument("joint '" + jj.info.name + "': velocity target is not finite");
  if (jj.info.kind == JointKind::kFixed || jj.info.kind == JointKind::kFloating)
    throw std::invalid_argument("joint '" + jj.info.name + "' is not a revolute, continuous or prismatic joint");
  jj.motor = true;
  jj.target = target;
}

void BulletRover::set_joint_max_effort(int j, double effort) {
  Impl::Joint& jj = impl_->joints.at(j);
  if (!(effort > 0) || !std::isfinite(effort))
    throw std::invalid_argument("joint '" + jj.info.name + "': max effort must be finite and > 0");
  jj.max_effort = effort;
}

void BulletRover::release_joint(int j) { impl_->joints.at(j).motor = false; }

std::size_t BulletRover::wheel_count() const { return impl_->wheels.size(); }
const WheelShape& BulletRover::wheel_shape(int k) const { return impl_->wheels.at(k).shape; }
int BulletRover::wheel_link(int k) const { return impl_->wheels.at(k).link; }
int BulletRover::wheel_joint(int k) const { return impl_->wheels.at(k).joint; }

BodyState BulletRover::wheel_state(int k) const {
  const Impl& m = *impl_;
  const Impl::Wheel& w = m.wheels.at(k);
  const Iso p = m.link_pose(w.link) * w.link_to_wheel;
  BodyState s;
  s.position = p.translation();
  s.orientation = Quat(p.linear()).normalized();
  s.velocity = m.velocity_at(w.link, s.position);
  s.angular_velocity = eig(m.links[w.link].body->getAngularVelocity());
  return s;
}

void BulletRover::set_wheel_wrench(int k, const Vec3& force, const Vec3& torque) {
  if (!force.allFinite() || !torque.allFinite())
    throw std::invalid_argument("set_wheel_wrench: wheel '" + impl_->wheels.at(k).shape.link +
                                "': the wrench is not finite");
  impl_->wheels.at(k).force = force;
  impl_->wheels.at(k).torque = torque;
}

void BulletRover::set_gravity(const Vec3& g) {
  if (!g.allFinite()) throw std::invalid_argument("set_gravity: not finite");
  impl_->options.gravity = g;
  impl_->world->setGravity(bt(g));
}
Vec3 BulletRover::gravity() const { return impl_->options.gravity; }
double BulletRover::time() const { return impl_->time; }
std::uint64_t BulletRover::internal_steps() const { return impl_->internal_steps; }

void BulletRover::step(double period) {
  Impl& m = *impl_;
  if (!(period > 0) || !std::isfinite(period))
    throw std::invalid_argument("BulletRover::step: period must be finite and > 0");
  const long n = std::max(1L, static_cast<long>(std::ceil(period / m.options.max_internal_step - 1e-9)));
  const double dt = period / static_cast<double>(n);
  for (auto& j : m.joints) {
    j.effort_sum = 0;
    if (j.constraint) m.apply_motor(j, dt);
  }
  for (long s = 0; s < n; ++s) {
    for (auto& l : m.links)
      if (l.mass > 0 && l.extra_force != Vec3::Zero()) l.body->applyCentralForce(bt(l.extra_force));
    for (std::size_t jj = 0; jj < m.joints.size(); ++jj) {
      const Impl::Joint& j = m.joints[jj];
      if (!(j.info.damping > 0) || !j.constraint) continue;
      const double v = joint_velocity(static_cast<int>(jj));
      const Vec3 a = m.joint_axis_world(j);
      btRigidBody& child = *m.links[j.info.child_link].body;
      btRigidBody& parent = *m.links[j.info.parent_link].body;
      if (j.info.kind == JointKind::kPrismatic) {
        const Vec3 f = -j.info.damping * v * a;
        const Vec3 p = m.joint_frame_world_b(j).translation();
        child.applyForce(bt(f), bt(Vec3(p - eig(child.getCenterOfMassPosition()))));
        if (parent.getInvMass() > 0) parent.applyForce(bt(Vec3(-f)), bt(Vec3(p - eig(parent.getCenterOfMassPosition()))));
      } else {
        const Vec3 t = -j.info.damping * v * a;
        child.applyTorque(bt(t));
        if (parent.getInvMass() > 0) parent.applyTorque(bt(Vec3(-t)));
      }
    }
    for (auto& w : m.wheels) {
      btRigidBody& b = *m.links[w.link].body;
      const Vec3 centre = (m.link_pose(w.link) * w.link_to_wheel).translation();
      const Vec3 lever = centre - eig(b.getCenterOfMassPosition());
      b.applyCentralForce(bt(w.force));
      b.applyTorque(bt(Vec3(w.torque + lever.cross(w.force))));
    }
    m.world->stepSimulation(dt, 0, dt);
    ++m.internal_steps;
    for (auto& j : m.joints) {
      if (!j.constraint) continue;
      j.effort_sum += m.effort_now(j) * dt;
      if (j.info.kind == JointKind::kRevolute || j.info.kind == JointKind::kContinuous) {
        double d = m.measured_angle(j) - std::remainder(j.position, 2 * kPi);
        d = std::remainder(d, 2 * kPi);
        j.position += d;
      }
    }
  }
  for (auto& j : m.joints) j.effort_mean = j.effort_sum / period;
  m.time += period;
}

std::vector<double> drive_skid_steer(BulletRover& rover, double v, double omega) {
  if (!std::isfinite(v) || !std::isfinite(omega))
    throw std::invalid_argument("skid steer: the command (v, omega) must be finite");
  const BodyState root = rover.link_state(0);
  const Quat to_root = root.orientation.conjugate();
  std::vector<double> out;
  for (std::size_t k = 0; k < rover.wheel_count(); ++k) {
    const int wk = static_cast<int>(k);
    const int j = rover.wheel_joint(wk);
    if (j < 0 || (rover.joint(j).kind != JointKind::kRevolute && rover.joint(j).kind != JointKind::kContinuous))
      throw std::invalid_argument("skid steer: wheel '" + rover.wheel_shape(wk).link +
                                  "' has no revolute or continuous joint");
    const BodyState w = rover.wheel_state(wk);
    const Vec3 local = to_root * (w.position - root.position);
    // The joint axis in the root frame: a forward roll (along +x, z up) spins about +y.
    const Vec3 axis_root = to_root * (rover.link_state(rover.wheel_link(wk)).orientation * rover.joint(j).axis);
    const double sign = axis_root.y() >= 0 ? 1.0 : -1.0;
    const double speed = sign * (v - omega * local.y()) / rover.wheel_shape(wk).radius;
    rover.set_joint_velocity(j, speed);
    out.push_back(speed);
  }
  return out;
}

}  // namespace regolith
