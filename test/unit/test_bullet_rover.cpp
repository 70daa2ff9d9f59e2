// BulletRover: URDF parsing and its errors, and the Bullet side's dynamics checked against
// hand-computed motion (free fall, motors, the rig's force read-out). The ground here is a
// stand-in written in this test (a linear spring), never the delivered physics: the DEM ground is
// tested in test_bullet_cosim.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "coupling/bullet_cosim.hpp"
#include "coupling/bullet_rover.hpp"
#include "coupling/bullet_single_wheel_rig.hpp"

using namespace regolith;

namespace {

std::string link(const std::string& name, const std::string& body) {
  return "<link name=\"" + name + "\">" + body + "</link>\n";
}
std::string inertial(double m, const std::string& inertia = "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"") {
  return "<inertial><mass value=\"" + std::to_string(m) + "\"/><inertia " + inertia + "/></inertial>";
}
std::string robot(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"t\">\n" + body + "</robot>\n"; }
const std::string kWheelCollision =
    "<collision><origin rpy=\"-1.5707963267948966 0 0\"/><geometry><cylinder radius=\"0.05\" length=\"0.04\"/></geometry></collision>";

std::string one_wheel(const std::string& wheel_body) {
  return robot(link("base", inertial(2.0) + "<collision><geometry><box size=\"0.2 0.1 0.05\"/></geometry></collision>") +
               link("wheel", wheel_body) +
               "<joint name=\"wheel_joint\" type=\"continuous\"><parent link=\"base\"/><child link=\"wheel\"/>"
               "<origin xyz=\"0.1 0.08 0\"/><axis xyz=\"0 1 0\"/><limit effort=\"5\" velocity=\"10\"/></joint>\n");
}

std::string error_of(const std::string& xml, const RoverOptions& o = {}) {
  try {
    BulletRover::from_string(xml, o, "test.urdf");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BulletRoverUrdf, ParsesTheRig) {
  const RigGeometry g;
  RoverOptions o;
  o.fixed_base = true;
  auto r = BulletRover::from_string(single_wheel_rig_urdf(g), o);
  EXPECT_EQ(r->robot_name(), "single_wheel_rig");
  ASSERT_EQ(r->link_count(), 4u);
  EXPECT_EQ(r->link_name(0), "rig_base");
  ASSERT_EQ(r->joint_count(), 3u);
  EXPECT_EQ(r->joint(r->joint_index("carriage_joint")).kind, JointKind::kPrismatic);
  EXPECT_EQ(r->joint(r->joint_index("wheel_joint")).kind, JointKind::kContinuous);
  ASSERT_EQ(r->wheel_count(), 1u);  // the *wheel* pattern picks the one wheel link
  EXPECT_EQ(r->wheel_shape(0).link, "wheel");
  EXPECT_DOUBLE_EQ(r->wheel_shape(0).radius, g.wheel_radius);
  EXPECT_DOUBLE_EQ(r->wheel_shape(0).width, g.wheel_width);
  EXPECT_NEAR(r->total_mass(), g.carriage_mass + g.mount_mass + g.wheel_mass, 1e-12);
  // The wheel frame's y is the cylinder's axis, here the world's y.
  const BodyState w = r->wheel_state(0);
  EXPECT_NEAR((w.orientation * Vec3::UnitY() - Vec3::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_EQ(r->joint_index("nope"), -1);
  EXPECT_EQ(r->link_index("carriage"), 1);
}

TEST(BulletRoverUrdf, ShippedFilesParse) {
  // urdf/single_wheel_rig.urdf is single_wheel_rig_urdf() of the default geometry.
  std::ifstream f("urdf/single_wheel_rig.urdf");
  ASSERT_TRUE(f.good()) << "run from the package root";
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, single_wheel_rig_urdf(RigGeometry{}));
  RoverOptions o;
  auto rover = BulletRover::from_file("urdf/rover.urdf", o);
  EXPECT_EQ(rover->wheel_count(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(rover->wheel_shape(int(k)).kind, WheelShape::Kind::kCylinder);
    EXPECT_GE(rover->wheel_joint(int(k)), 0);
  }
}

TEST(BulletRoverUrdf, WheelsByNameAndGlob) {
  EXPECT_TRUE(glob_match("*wheel*", "front_left_wheel"));
  EXPECT_TRUE(glob_match("*wheel", "wheel"));
  EXPECT_FALSE(glob_match("*wheel", "wheel_mount"));
  EXPECT_TRUE(glob_match("w?eel_*", "wheel_3"));
  EXPECT_FALSE(glob_match("w?eel_*", "wheel"));
  RoverOptions o;
  o.wheel_links = {"wheel"};
  o.grousers = {12, 0.005, 0.002};
  auto r = BulletRover::from_string(one_wheel(inertial(0.5) + kWheelCollision), o);
  ASSERT_EQ(r->wheel_count(), 1u);
  EXPECT_EQ(r->wheel_shape(0).grousers.count, 12);
  EXPECT_EQ(r->wheel_joint(0), 0);
}

TEST(BulletRoverUrdf, ErrorsNameWhatIsWrong) {
  const std::string good = one_wheel(inertial(0.5) + kWheelCollision);
  EXPECT_EQ(error_of(good), "");
  auto has = [](const std::string& e, const std::string& what) {
    return e.find(what) != std::string::npos;
  };
  try {
    BulletRover::from_file("/nonexistent/dir/robot.urdf");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(has(e.what(), "/nonexistent/dir/robot.urdf")) << e.what();
    EXPECT_TRUE(has(e.what(), "cannot be read")) << e.what();
  }
  EXPECT_TRUE(has(error_of("<robot name='x'><link name='a'>"), "not a valid URDF"));
  EXPECT_TRUE(has(error_of(""), "empty"));
  RoverOptions named;
  named.wheel_links = {"left_wheel"};
  EXPECT_TRUE(has(error_of(good, named), "wheel link 'left_wheel' is not in the URDF")) << error_of(good, named);
  EXPECT_TRUE(has(error_of(one_wheel(inertial(0.5))), "wheel link 'wheel' has no <collision>"));
  EXPECT_TRUE(has(error_of(one_wheel(inertial(0.5) + "<collision><geometry><box size=\"0.1 0.1 0.1\"/></geometry></collision>")),
                  "collision geometry 'box' is not supported for a wheel"));
  EXPECT_TRUE(has(error_of(one_wheel(kWheelCollision)), "link 'wheel' has no <inertial>"));
  EXPECT_TRUE(has(error_of(one_wheel(inertial(0.5, "ixx=\"1\" ixy=\"2\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"") + kWheelCollision)),
                  "not positive definite"));
  RoverOptions pattern;
  pattern.wheel_pattern = "*track*";
  EXPECT_TRUE(has(error_of(good, pattern), "no link matches the wheel pattern '*track*'"));
  const std::string mesh_wheel = one_wheel(inertial(0.5) + "<collision><geometry><mesh filename=\"missing_wheel.stl\"/></geometry></collision>");
  EXPECT_TRUE(has(error_of(mesh_wheel), "mesh 'missing_wheel.stl'")) << error_of(mesh_wheel);
  RoverOptions grousers;
  grousers.grousers = {8, 0.0, 0.001};
  EXPECT_TRUE(has(error_of(good, grousers), "grousers"));
  // Every message names its source.
  EXPECT_TRUE(has(error_of(one_wheel(kWheelCollision)), "test.urdf"));
}

TEST(BulletRoverUrdf, MeshWheel) {
  // A wheel mesh (a 12-sided prism, radius 4 cm, width 3 cm about y) next to the URDF.
  const std::string dir = testing::TempDir();
  const std::string stl = dir + "/wheel_prism.obj";
  {
    std::ofstream f(stl);
    const int n = 12;
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < n; ++k)
        f << "v " << 0.04 * std::cos(2 * kPi * k / n) << " " << (s ? 0.015 : -0.015) << " "
          << 0.04 * std::sin(2 * kPi * k / n) << "\n";
    for (int k = 0; k < n; ++k) {
      const int a = k + 1, b = (k + 1) % n + 1;
      f << "f " << a << " " << b << " " << b + n << "\nf " << a << " " << b + n << " " << a + n << "\n";
    }
  }
  std::ofstream(dir + "/mesh_wheel.urdf")
      << one_wheel(inertial(0.5) + "<collision><geometry><mesh filename=\"wheel_prism.obj\"/></geometry></collision>");
  auto r = BulletRover::from_file(dir + "/mesh_wheel.urdf");
  ASSERT_EQ(r->wheel_count(), 1u);
  EXPECT_EQ(r->wheel_shape(0).kind, WheelShape::Kind::kMesh);
  EXPECT_NEAR(r->wheel_shape(0).radius, 0.04, 1e-12);
  EXPECT_NEAR(r->wheel_shape(0).width, 0.03, 1e-12);
  EXPECT_EQ(make_wheel_wall(r->wheel_shape(0), 0)->kind(), "mesh");
}

TEST(BulletRoverDynamics, FreeFallAndRotatedInertia) {
  // A free body (floating root) with an inertia tensor that is not diagonal: Bullet needs its
  // principal axes. In zero gravity, a torque tau for one short step gives omega = dt I^-1 tau.
  const std::string inertia = "ixx=\"0.02\" ixy=\"0.004\" ixz=\"-0.003\" iyy=\"0.03\" iyz=\"0.002\" izz=\"0.025\"";
  const std::string xml = one_wheel(inertial(0.5, inertia) + kWheelCollision);
  RoverOptions o;
  o.gravity = Vec3::Zero();
  o.max_internal_step = 1e-4;
  auto r = BulletRover::from_string(xml, o);
  const int wl = r->wheel_link(0);
  r->release_joint(0);
  // The wheel link is joined to the base; torque the base-free system? Use a lone body instead:
  auto lone = BulletRover::from_string(
      robot(link("wheel", inertial(0.5, inertia) + kWheelCollision)), o);
  Mat3 I;
  I << 0.02, 0.004, -0.003, 0.004, 0.03, 0.002, -0.003, 0.002, 0.025;
  const Vec3 tau(0.001, -0.002, 0.0015);
  lone->set_wheel_wrench(0, Vec3::Zero(), tau);
  lone->step(1e-4);
  const Vec3 expected = 1e-4 * I.inverse() * tau;
  EXPECT_NEAR((lone->link_state(0).angular_velocity - expected).norm() / expected.norm(), 0.0, 1e-6);
  (void)wl;

  // Free fall at lunar gravity: Bullet's semi-implicit Euler gives z0 - g dt^2 n (n + 1) / 2.
  RoverOptions moon;
  moon.gravity = Vec3(0, 0, -1.62);
  moon.max_internal_step = 1e-3;
  auto fall = BulletRover::from_string(robot(link("wheel", inertial(0.5) + kWheelCollision)), moon);
  fall->step(0.1);
  const double n = 100, dt = 1e-3;
  EXPECT_NEAR(fall->link_state(0).position.z(), -1.62 * dt * dt * n * (n + 1) / 2, 1e-12);
  EXPECT_NEAR(fall->link_state(0).velocity.z(), -1.62 * 0.1, 1e-12);
  EXPECT_EQ(fall->internal_steps(), 100u);
}

TEST(BulletRoverDynamics, RigMotorsAndForceReadOut) {
  // The rig in the air, gravity on: the ground is replaced by a wrench on the wheel that carries
  // the wheel's and mount's weight exactly, pushes forward 3 N and resists the spin with 0.4 N m.
  // The carriage motor then holds back 3 N (the drawbar pull) and the wheel motor supplies 0.4 N m.
  RigGeometry g;
  RoverOptions o;
  o.fixed_base = true;
  o.max_internal_step = 2e-4;
  auto r = BulletRover::from_string(single_wheel_rig_urdf(g), o);
  const int carriage = r->joint_index("carriage_joint"), wheel = r->joint_index("wheel_joint");
  const double weight = (g.mount_mass + g.wheel_mass) * kStandardGravity;
  r->set_wheel_wrench(0, Vec3(3.0, 0, weight), Vec3(0, -0.4, 0));
  r->set_joint_velocity(wheel, 2.0);
  r->set_joint_velocity(carriage, 0.08);
  for (int k = 0; k < 200; ++k) r->step(2e-4);
  EXPECT_NEAR(r->joint_velocity(carriage), 0.08, 1e-6);
  EXPECT_NEAR(r->joint_velocity(wheel), 2.0, 1e-6);
  EXPECT_NEAR(-r->joint_effort(carriage), 3.0, 0.03);
  EXPECT_NEAR(r->joint_effort(wheel), 0.4, 0.004);
  EXPECT_NEAR(r->link_state(r->link_index("carriage")).position.x(), 0.08 * 0.04, 2e-5);
  // The torque limit holds: a 10 N m resistance against a 5 N m motor slows the wheel down.
  g.max_wheel_torque = 5;
  auto weak = BulletRover::from_string(single_wheel_rig_urdf(g), o);
  weak->set_wheel_wrench(0, Vec3(0, 0, weight), Vec3(0, -10.0, 0));
  weak->set_joint_velocity(weak->joint_index("wheel_joint"), 2.0);
  weak->step(2e-4);
  for (int k = 0; k < 50; ++k) weak->step(2e-4);
  EXPECT_LT(weak->joint_velocity(weak->joint_index("wheel_joint")), 1.0);
  EXPECT_NEAR(weak->joint_effort(weak->joint_index("wheel_joint")), 5.0, 0.05);
  EXPECT_THROW(r->set_joint_velocity(carriage, std::nan("")), std::invalid_argument);
  EXPECT_THROW(r->set_wheel_wrench(0, Vec3(std::nan(""), 0, 0), Vec3::Zero()), std::invalid_argument);
}

namespace {

// Stand-in ground for the Bullet side only: a linear spring under a flat surface with a dashpot,
// force at the wheel centre. Not the delivered physics.
class SpringGround : public WheelGround {
 public:
  SpringGround(double surface, double k, double c) : surface_(surface), k_(k), c_(c) {}
  int add_wheel(const WheelShape& shape, const BodyState& initial) override {
    radius_.push_back(shape.radius);
    state_.push_back(initial);
    load_.emplace_back();
    return int(state_.size()) - 1;
  }
  void set_state(int w, const BodyState& s) override { state_.at(w) = s; }
  double advance(double period) override {
    for (std::size_t w = 0; w < state_.size(); ++w) {
      const double pen = surface_ - (state_[w].position.z() - radius_[w]);
      BodyLoad l;
      l.force = Vec3(0, 0, pen > 0 ? std::max(0.0, k_ * pen - c_ * state_[w].velocity.z()) : 0.0);
      l.duration = period;
      l.steps = 1;
      load_[w] = l;
    }
    return period;
  }
  BodyLoad load(int w) const override { return load_.at(w); }

 private:
  double surface_, k_, c_;
  std::vector<double> radius_;
  std::vector<BodyState> state_;
  std::vector<BodyLoad> load_;
};

}  // namespace

TEST(BulletCoSimStandIn, RigRestsOnASpringGroundAndRepeatsBitForBit) {
  // The rig's wheel lowered onto a spring ground (k = 2e4 N/m) under a 20 N load: at rest the
  // ground carries 20 N and the rim sinks 20 / 2e4 = 1 mm.
  auto run = [](double period) {
    HeightMap flat;
    flat.resolution = 0.01;
    flat.nx = 50;
    flat.ny = 10;
    flat.y0 = -0.05;
    flat.z.assign(500, 0.03f);
    SpringGround ground(0.03, 2e4, 60);
    RigSettings s;
    s.normal_load = 20;
    s.coupling_period = period;
    s.sample_interval = 1e-3;
    s.sink_time = 0.3;
    s.ramp_time = 0.0;
    s.drive_time = 0.1;
    s.slip = 0.2;
    SingleWheelRig rig(ground, s, flat);
    return std::make_pair(rig.run_to_steady_state(), rig.samples());
  };
  const auto [steady, samples] = run(2e-4);
  ASSERT_TRUE(steady.ok) << steady.failure;
  EXPECT_NEAR(steady.normal_load.mean, 20.0, 0.2);
  EXPECT_NEAR(steady.sinkage.mean, 1e-3, 2e-5);
  EXPECT_NEAR(steady.slip.mean, 0.2, 1e-4);  // the commanded slip, measured from the joints
  EXPECT_NEAR(steady.drawbar_pull.mean, 0.0, 0.02);  // the spring has no friction
  const auto [steady2, samples2] = run(2e-4);
  ASSERT_EQ(samples.size(), samples2.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    ASSERT_EQ(samples[k].z, samples2[k].z) << k;  // same bits
    ASSERT_EQ(samples[k].normal_load, samples2[k].normal_load) << k;
  }
}

TEST(BulletRoverDynamics, JointDampingGivesTheTerminalSpeed) {
  // The rig in the air: the vertical joint's damper (c = 20 N s/m) against the weight of mount
  // and wheel (1 kg): terminal speed m g / c = 0.4905 m/s, reached as 1 - exp(-t c / m).
  RigGeometry g;
  RoverOptions o;
  o.fixed_base = true;
  o.max_internal_step = 2e-4;
  o.gravity = Vec3(0, 0, -9.81);
  auto r = BulletRover::from_string(single_wheel_rig_urdf(g), o);
  const int sink = r->joint_index("sinkage_joint");
  EXPECT_DOUBLE_EQ(r->joint(sink).damping, g.vertical_damping);
  r->set_joint_velocity(r->joint_index("carriage_joint"), 0.0);
  r->set_joint_velocity(r->joint_index("wheel_joint"), 0.0);
  r->step(0.1);
  const double m = g.mount_mass + g.wheel_mass, c = g.vertical_damping, v = m * 9.81 / c;
  EXPECT_NEAR(r->joint_velocity(sink), -v * (1 - std::exp(-0.1 * c / m)), 0.01 * v);
}
