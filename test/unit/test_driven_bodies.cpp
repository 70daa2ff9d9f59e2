// Rigid bodies driven from outside (coupling/driven_bodies): kinematics of set_state/advance, the
// averaged load against hand-computed loads, a cylinder pushed into a settled bed against
// hydrostatic and bearing-capacity bounds, a floor that carries the bed's weight, a grain rolling
// across a mesh edge against the same grain on one plane, and checkpoint restarts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <unistd.h>

#include "coupling/driven_bodies.hpp"
#include "geometry/mesh_wall.hpp"
#include "geometry/wheel_wall.hpp"
#include "io/checkpoint.hpp"
#include "world/insertion.hpp"
#include "world/world.hpp"

using namespace regolith;
namespace fs = std::filesystem;

namespace {

constexpr double kG = 9.81;
constexpr double kGrainRadius = 0.0025;
constexpr double kDensity = 2500;
// The bin: [0, kLx] x [0, kLy], frictionless side walls, floor at z = 0.
constexpr double kLx = 0.10, kLy = 0.06;

enum Mat { kGrain = 0, kBody = 1, kSide = 2 };

void configure(World& w, int threads = 1, double friction = 0.5) {
  w.settings().threads = threads;
  w.settings().gravity = Vec3(0, 0, -kG);
  for (int k = 0; k < 3; ++k) {
    Material m;
    m.name = k == kGrain ? "grain" : k == kBody ? "body" : "side";
    m.density = kDensity;
    m.youngs_modulus = 2e6;  // soft grains: a long time step, a short test
    m.poisson_ratio = 0.3;
    w.materials().add(m);
  }
  Interaction x;
  x.restitution = 0.3;
  x.friction = friction;
  x.rolling_friction = 0.1;
  w.materials().set_default_interaction(x);
  Interaction slick = x;
  slick.friction = 0;
  w.materials().set_interaction(kGrain, kSide, slick);
  ContactModelSpec spec;  // Hertz, restitution damping, Mindlin with history, EPSD2 rolling
  spec.rolling = "epsd2";
  w.set_contact_model(spec);
}

void add_side_walls(World& w) {
  const Vec3 walls[4][2] = {{{0, 0, 0}, {1, 0, 0}}, {{kLx, 0, 0}, {-1, 0, 0}},
                            {{0, 0, 0}, {0, 1, 0}}, {{0, kLy, 0}, {0, -1, 0}}};
  for (const auto& pw : walls) w.emplace_wall<PlaneWall>(pw[0], pw[1]).material = kSide;
}

// A few thousand 5 mm spheres poured into the bin and settled, made once per test binary.
struct Bed {
  std::vector<Vec3> x;
  std::vector<double> r;
  double surface = 0;  // mean height of the highest grain tops on a 1 cm grid
  double mass = 0;
};

double surface_height(const std::vector<Vec3>& x, const std::vector<double>& r, double x0, double x1,
                      double y0, double y1) {
  const double cell = 0.01;
  const int nx = int(std::round((x1 - x0) / cell)), ny = int(std::round((y1 - y0) / cell));
  std::vector<double> top(std::size_t(nx * ny), 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int ix = int((x[i].x() - x0) / cell), iy = int((x[i].y() - y0) / cell);
    if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) continue;
    double& t = top[std::size_t(iy * nx + ix)];
    t = std::max(t, x[i].z() + r[i]);
  }
  double s = 0;
  for (double t : top) s += t;
  return s / double(top.size());
}

const Bed& settled_bed() {
  static const Bed bed = [] {
    World w;
    configure(w);
    w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
    add_side_walls(w);
    InsertionOptions o;
    o.count = 1500;
    o.seed = 7;
    const InsertionResult ins =
        fill_region(Region::box(Vec3(0, 0, 0), Vec3(kLx, kLy, 0.045)), SizeDistribution::monodisperse(2 * kGrainRadius), o);
    add_to_world(w, ins, kGrain);
    w.initialise();
    const double n = double(w.particles().size());
    int quiet = 0;
    for (int k = 0; k < 8000 && quiet < 100; ++k) {
      w.step();
      quiet = w.kinetic_energy() / n < 1e-9 ? quiet + 1 : 0;
    }
    Bed b;
    const Particles& p = w.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      b.x.push_back(p.x[i]);
      b.r.push_back(p.radius[i]);
      b.mass += p.mass[i];
    }
    b.surface = surface_height(b.x, b.r, 0.0, kLx, 0.0, kLy);
    std::printf("[bed] %zu grains settled in %llu steps, surface %.4f m, KE/N %.2e J\n", p.size(),
                (unsigned long long)w.steps(), b.surface, w.kinetic_energy() / n);
    return b;
  }();
  return bed;
}

void add_bed(World& w, const Bed& b) {
  for (std::size_t i = 0; i < b.x.size(); ++i) w.add_sphere(b.x[i], b.r[i], kGrain);
}

// ---- kinematics and hand-computable loads

TEST(DrivenBodies, ConstantTwistEndsAtPosePlusVelocityTimesTime) {
  World w;
  configure(w, 1);
  w.add_sphere(Vec3(10, 10, 10), kGrainRadius, kGrain);  // far away: empty space for the body
  w.initialise();
  DrivenBodies bodies(w);
  WheelWallShape ws;
  ws.radius = 0.05;
  ws.width = 0.04;
  ws.grousers = 6;
  ws.grouser_height = 0.005;
  ws.grouser_thickness = 0.004;
  BodyState s0;
  s0.position = Vec3(0.1, -0.2, 0.3);
  s0.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  s0.velocity = Vec3(0.2, -0.1, 0.05);
  s0.angular_velocity = Vec3(0.5, 1.0, -2.0);
  const int wheel = bodies.add(std::make_unique<WheelWall>(ws), "wheel", s0);
  BodyState p0;
  p0.position = Vec3(0, 0, 1);
  p0.velocity = Vec3(0, 0, -0.3);
  const int plate = bodies.add(std::make_unique<PlaneWall>(Vec3(0.01, 0, 0), Vec3(0, 0, 1)), "plate", p0);
  const double period = 17.3 * w.dt();
  std::size_t steps = 0;
  for (int k = 0; k < 25; ++k) steps += bodies.advance(period);
  EXPECT_EQ(steps, 25u * 17u);
  const double T = double(steps) * w.dt();
  const BodyState& s = bodies.state(wheel);
  EXPECT_LT((s.position - (s0.position + s0.velocity * T)).norm(), 1e-12);
  const Quat q = Quat(Eigen::AngleAxisd(s0.angular_velocity.norm() * T, s0.angular_velocity.normalized())) * s0.orientation;
  EXPECT_LT(s.orientation.angularDistance(q), 1e-12);
  // the wall's geometry went with it: a grouser's outer face centre rotates with the body
  const auto& wall = static_cast<const WheelWall&>(bodies.wall(wheel));
  EXPECT_LT((wall.pose_position() - s.position).norm(), 1e-12);
  EXPECT_LT(wall.pose_rotation().angularDistance(q), 1e-12);
  const auto& pw = static_cast<const PlaneWall&>(bodies.wall(plate));
  EXPECT_LT((pw.point() - Vec3(0.01, 0, 1 - 0.3 * T)).norm(), 1e-12);
  EXPECT_EQ(bodies.load(wheel).contacts, 0u);
  EXPECT_EQ(bodies.load(wheel).force.norm(), 0.0);
  EXPECT_NEAR(bodies.load(wheel).duration, 17 * w.dt(), 1e-18);
  EXPECT_EQ(bodies.substeps(0.0), 1u);  // at least one substep
  EXPECT_THROW(bodies.set_state(wheel, BodyState{Vec3(NAN, 0, 0)}), std::invalid_argument);
  EXPECT_THROW(bodies.add(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ()), "plate"), std::invalid_argument);
}

TEST(DrivenBodies, GrainRestingOnADrivenPlateLoadsItWithItsWeight) {
  // One grain on a plate rising at constant speed: once settled, the mean force over a period is
  // m g exactly (Newton: no acceleration), and the torque about the plate's reference point is
  // the lever arm x (0, 0, -m g).
  for (const double rise : {0.0, 0.01}) {
    World w;
    configure(w, 1);
    const Vec3 grain(0.004, -0.003, kGrainRadius);
    w.add_sphere(grain, kGrainRadius, kGrain);
    w.initialise();
    DrivenBodies bodies(w);
    BodyState s;
    s.velocity = Vec3(0, 0, rise);
    const int plate = bodies.add(std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ()), "plate", s);
    bodies.wall(plate).material = kBody;
    for (int k = 0; k < 40; ++k) bodies.advance(100 * w.dt());
    const double mg = w.particles().mass[0] * kG;
    bodies.advance(100 * w.dt());
    const BodyLoad& L = bodies.load(plate);
    EXPECT_EQ(L.steps, 100u);
    EXPECT_NEAR(L.force.z(), -mg, 1e-6 * mg) << "rise " << rise;
    EXPECT_NEAR(L.force.head<2>().norm(), 0.0, 1e-6 * mg);
    const Vec3 arm = w.particles().x[0] - bodies.state(plate).position;
    const Vec3 expected = arm.cross(Vec3(0, 0, -mg));
    EXPECT_LT((L.torque.head<2>() - expected.head<2>()).norm(), 1e-6 * mg * arm.norm()) << L.torque.transpose();
    EXPECT_EQ(L.contacts, 1u);
    EXPECT_NEAR(bodies.state(plate).position.z(), rise * 41 * 100 * w.dt(), 1e-12);
  }
}

// ---- in a settled bed

TEST(DrivenBodies, FloorHeldStillCarriesTheBedsWeight) {
  // The bin's floor as a driven body held still, side walls frictionless: the floor is the only
  // support, so its mean vertical load is the weight of all grains (counted independently).
  const Bed& bed = settled_bed();
  for (const bool mesh : {false, true}) {
    World w;
    configure(w);
    add_side_walls(w);
    add_bed(w, bed);
    w.initialise();
    DrivenBodies bodies(w);
    std::unique_ptr<Wall> floor;
    if (mesh) {
      SurfaceMesh m;  // two triangles over the bin, diagonal across it
      m.vertices = {{-0.01, -0.01, 0}, {kLx + 0.01, -0.01, 0}, {kLx + 0.01, kLy + 0.01, 0}, {-0.01, kLy + 0.01, 0}};
      m.triangles = {{0, 1, 2}, {0, 2, 3}};
      floor = std::make_unique<MeshWall>(m);
    } else {
      floor = std::make_unique<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
    }
    const int body = bodies.add(std::move(floor), "floor");
    for (int k = 0; k < 10; ++k) bodies.advance(100 * w.dt());  // the springs the restart lost
    bodies.advance(400 * w.dt());
    const double weight = bed.mass * kG;
    const BodyLoad& L = bodies.load(body);
    std::printf("[floor %s] load %.5f N, weight of %zu grains %.5f N, %zu grains touching\n", mesh ? "mesh" : "plane",
                -L.force.z(), bed.x.size(), weight, L.contacts);
    EXPECT_NEAR(-L.force.z(), weight, 0.02 * weight);
    EXPECT_GT(L.contacts, 100u);
  }
}

TEST(DrivenBodies, CylinderPushedIntoTheBedFeelsAForceRisingWithDepth) {
  const Bed& bed = settled_bed();
  World w;
  configure(w);
  w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
  add_side_walls(w);
  add_bed(w, bed);
  w.initialise();
  DrivenBodies bodies(w);
  WheelWallShape ws;
  ws.radius = 0.015;
  ws.width = 0.03;
  const double speed = 0.1, z_max = 0.012;  // m/s down; deepest sinkage of the lowest point, m
  const double x0 = 0.5 * kLx, y0 = 0.5 * kLy, z_start = bed.surface + ws.radius + 0.002;
  BodyState s;
  s.position = Vec3(x0, y0, z_start);
  s.velocity = Vec3(0, 0, -speed);
  const int cyl = bodies.add(std::make_unique<WheelWall>(ws), "cylinder", s);
  bodies.wall(cyl).material = kBody;
  const double period = 20 * w.dt();
  std::vector<double> depth, force;
  for (;;) {
    const double z = s.position.z() - ws.radius;
    const double sinkage = bed.surface - z;
    if (sinkage > z_max) break;
    bodies.set_state(cyl, s);
    bodies.advance(period);
    s = bodies.state(cyl);
    depth.push_back(bed.surface - (s.position.z() - ws.radius));
    force.push_back(bodies.load(cyl).force.z());
  }
  // force in depth bins of 3 mm from the surface (a bed only six grains across the cylinder's
  // width is noisy on finer bins)
  const int nb = 4;
  std::vector<double> sum(nb, 0), cnt(nb, 0);
  for (std::size_t k = 0; k < depth.size(); ++k) {
    const int b = int(std::floor(depth[k] / (z_max / nb)));
    if (b < 0 || b >= nb) continue;
    sum[b] += force[k];
    ++cnt[b];
  }
  std::vector<double> mean(nb);
  for (int b = 0; b < nb; ++b) {
    ASSERT_GT(cnt[b], 0);
    mean[b] = sum[b] / cnt[b];
    std::printf("[sinkage] %.1f-%.1f mm: Fz %.4f N\n", 1e3 * b * z_max / nb, 1e3 * (b + 1) * z_max / nb, mean[b]);
  }
  for (int b = 1; b < nb; ++b) EXPECT_GT(mean[b], 0.9 * mean[b - 1]) << "bin " << b;  // monotone within noise
  EXPECT_GT(mean[nb - 1], 3 * mean[0]);
  // Independent bounds at the deepest bin's mid depth z: the bed as a fluid of its bulk density
  // (buoyancy of the immersed segment) is a lower bound; Terzaghi's bearing capacity of a strip
  // footing as wide as the chord, q = gamma z N_q + 0.5 gamma b N_gamma (Vesic's N_gamma), at a
  // generous phi = 40 deg is an upper one.
  const double z = (nb - 0.5) * z_max / nb, R = ws.radius, W = ws.width;
  const double gamma = bed.mass * kG / (kLx * kLy * bed.surface);  // bulk unit weight, N/m^3
  const double segment = R * R * std::acos((R - z) / R) - (R - z) * std::sqrt(2 * R * z - z * z);
  const double buoyancy = gamma * segment * W;
  auto bearing = [&](double phi_deg) {
    const double t = std::tan(phi_deg * kPi / 180);
    const double nq = std::exp(kPi * t) * std::pow(std::tan(kPi / 4 + phi_deg * kPi / 360), 2);
    const double ng = 2 * (nq + 1) * t;
    const double b = 2 * std::sqrt(2 * R * z - z * z);
    return (gamma * z * nq + 0.5 * gamma * b * ng) * b * W;
  };
  std::printf("[sinkage] at %.1f mm: DEM %.4f N, buoyancy %.4f N, bearing phi 25: %.4f N, phi 40: %.4f N\n",
              1e3 * z, mean[nb - 1], buoyancy, bearing(25), bearing(40));
  EXPECT_GT(mean[nb - 1], buoyancy);
  EXPECT_LT(mean[nb - 1], bearing(40));
  EXPECT_GT(w.fused_steps(), w.steps() / 2);  // the driven body kept the fast pass on
}

// The coupling loop as an outside solver runs it: a free cylinder of mass M dropped onto the bed,
// integrated by the caller (semi-implicit Euler, vertical only) from the mean load of each
// period of k substeps. It must end carrying its weight, creeping at most (this loose bed of
// soft spheres lets it sink slowly: about 8 mm/s at 0.4-0.6 s at k = 10, doc/driven_bodies.md)
// instead of bouncing at its impact speed.
TEST(DrivenBodies, FreeCylinderIntegratedOutsideEndsCarryingItsWeight) {
  const Bed& bed = settled_bed();
  World w;
  configure(w);
  w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
  add_side_walls(w);
  add_bed(w, bed);
  w.initialise();
  DrivenBodies bodies(w);
  WheelWallShape ws;
  ws.radius = 0.012;
  ws.width = 0.03;
  const double M = 0.05;  // kg: its weight, 0.49 N, sinks it a few mm (the sinkage test above)
  BodyState s;
  s.position = Vec3(0.5 * kLx, 0.5 * kLy, bed.surface + ws.radius + 0.001);
  const int cyl = bodies.add(std::make_unique<WheelWall>(ws), "cylinder", s);
  bodies.wall(cyl).material = kBody;
  const std::size_t k = 20;
  const double T = double(k) * w.dt();
  double impulse = 0, time = 0, speed = 0;
  for (double t = 0; t < 0.4; t += T) {
    bodies.set_state(cyl, s);
    bodies.advance(T);
    const BodyState& e = bodies.state(cyl);
    const double fz = bodies.load(cyl).force.z();
    s.position = e.position;
    s.velocity.z() += (fz / M - kG) * T;  // then the position moves with it in the next period
    if (t > 0.3) {
      impulse += fz * T;
      time += T;
      speed = std::max(speed, std::fabs(s.velocity.z()));
    }
  }
  const double sinkage = bed.surface - (s.position.z() - ws.radius);
  std::printf("[free body] k = %zu substeps: mean load %.4f N (M g %.4f N), sinkage %.2f mm, |v| < %.2e m/s\n", k,
              impulse / time, M * kG, 1e3 * sinkage, speed);
  EXPECT_NEAR(impulse / time, M * kG, 0.03 * M * kG);
  EXPECT_LT(speed, 0.03);  // impact from 1 mm: 0.14 m/s
  EXPECT_GT(sinkage, 0.0);
  EXPECT_LT(sinkage, bed.surface - 4 * kGrainRadius);  // held by the grains, two diameters above the floor
}

// ---- history across mesh edges

// A MeshWall that keeps history per triangle, as before history followed grains across edges:
// the control that shows the test below can fail.
class MeshWallPerTriangle : public MeshWall {
 public:
  using MeshWall::MeshWall;
  bool history_follows() const override { return false; }
};

// A sphere rolling down a 10 deg incline (gravity tilted, the plate level) across the diagonal
// of a two-triangle plate; returns the tangential (x) force on the wall at every step.
std::vector<double> rolling_force(int kind, double& mass) {
  World w;
  configure(w, 1);
  w.set_contact_model(ContactModelSpec{});  // no rolling resistance: the force is 2/7 m g sin th
  const double th = 10 * kPi / 180;
  w.settings().gravity = Vec3(kG * std::sin(th), 0, -kG * std::cos(th));
  const double L = 0.02;
  w.add_sphere(Vec3(-0.5 * L, 0.3 * L, kGrainRadius - 1e-6), kGrainRadius, kGrain);
  SurfaceMesh m;  // the diagonal from (-L,-L) to (L,L): the grain crosses it at x = 0.3 L
  m.vertices = {{-L, -L, 0}, {L, -L, 0}, {L, L, 0}, {-L, L, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  if (kind == 0) w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
  if (kind == 1) w.add_wall(std::make_unique<MeshWall>(m));
  if (kind == 2) w.add_wall(std::make_unique<MeshWallPerTriangle>(m));
  w.walls()[0]->material = kBody;
  w.initialise();
  mass = w.particles().mass[0];
  std::vector<double> fx;
  const World& cw = w;
  while (cw.particles().x[0].x() < 0.6 * L) {
    w.step();
    fx.push_back(cw.walls()[0]->force.x());
  }
  return fx;
}

TEST(DrivenBodies, GrainRollingAcrossAMeshEdgeKeepsItsFrictionSpring) {
  double m = 0;
  const std::vector<double> plane = rolling_force(0, m), mesh = rolling_force(1, m), cut = rolling_force(2, m);
  // Rolling without slip (friction 0.5 > 2/7 tan 10 deg): the friction force is 2/7 m g sin th.
  const double f_roll = 2.0 / 7.0 * m * kG * std::sin(10 * kPi / 180);
  ASSERT_GT(plane.size(), 1000u);
  double mean = 0;
  for (std::size_t k = plane.size() / 2; k < plane.size(); ++k) mean += plane[k];
  mean /= double(plane.size() - plane.size() / 2);
  EXPECT_NEAR(mean, f_roll, 0.02 * f_roll);
  // across the edge the mesh's force is the plane's (one surface), step by step
  ASSERT_EQ(mesh.size(), plane.size());
  double worst = 0;
  for (std::size_t k = 0; k < plane.size(); ++k) worst = std::max(worst, std::fabs(mesh[k] - plane[k]));
  EXPECT_LT(worst, 1e-6 * f_roll);
  // keyed by triangle the spring restarts at the edge: the force drops there
  double worst_cut = 0;
  for (std::size_t k = 0; k < std::min(cut.size(), plane.size()); ++k)
    worst_cut = std::max(worst_cut, std::fabs(cut[k] - plane[k]));
  std::printf("[edge] friction force %.4e N (2/7 m g sin th %.4e N); mesh vs plane %.2e N, per-triangle history %.2e N\n",
              mean, f_roll, worst, worst_cut);
  EXPECT_GT(worst_cut, 0.1 * f_roll);
}

// ---- checkpoint restart

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("regolith_test_driven_bodies_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

struct RemoveScratch : ::testing::Environment {
  void TearDown() override { fs::remove_all(scratch("").parent_path()); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

// A grousered wheel driven through falling grains, turning and moving: a world whose wall state
// (pose, contact history on rim and grousers) changes every step.
struct Rig {
  World w;
  DrivenBodies bodies{w};
  int wheel = -1;
  Rig() {
    configure(w, 2);  // two threads: the restart must also restore the thread partition
    w.emplace_wall<PlaneWall>(Vec3::Zero(), Vec3::UnitZ());
    InsertionOptions o;
    o.count = 400;
    o.seed = 11;
    add_to_world(w, fill_region(Region::box(Vec3(0, 0, 0.032), Vec3(0.06, 0.03, 0.06)),
                                SizeDistribution::uniform(0.003, 0.005), o), kGrain, Vec3(0, 0, -0.3));
    WheelWallShape ws;
    ws.radius = 0.012;
    ws.width = 0.02;
    ws.grousers = 8;
    ws.grouser_height = 0.002;
    ws.grouser_thickness = 0.0015;
    BodyState s;
    s.position = Vec3(0.015, 0.015, 0.016);
    s.velocity = Vec3(0.05, 0, -0.02);
    s.angular_velocity = Vec3(0, 3, 0);
    wheel = bodies.add(std::make_unique<WheelWall>(ws), "wheel", s);
    bodies.wall(wheel).material = kBody;
  }
  void drive(int periods) {
    for (int k = 0; k < periods; ++k) {
      BodyState s = bodies.state(wheel);
      s.velocity.z() = -0.02 * std::cos(0.1 * double(w.steps()) * w.dt() / 0.01);
      bodies.set_state(wheel, s);
      bodies.advance(7 * w.dt());
    }
  }
};

void expect_same_bits(const Rig& a, const Rig& b) {
  const Particles &p = a.w.particles(), &q = b.w.particles();
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.x[i], q.x[i]) << "particle " << i;
    ASSERT_EQ(p.v[i], q.v[i]) << "particle " << i;
    ASSERT_EQ(p.w[i], q.w[i]) << "particle " << i;
  }
  const BodyLoad &la = a.bodies.load(a.wheel), &lb = b.bodies.load(b.wheel);
  EXPECT_EQ(la.force, lb.force);
  EXPECT_EQ(la.torque, lb.torque);
  EXPECT_EQ(la.contacts, lb.contacts);
  EXPECT_EQ(a.bodies.state(a.wheel).position, b.bodies.state(b.wheel).position);
  EXPECT_EQ(a.bodies.state(a.wheel).orientation.coeffs(), b.bodies.state(b.wheel).orientation.coeffs());
}

TEST(DrivenBodies, CheckpointRestartWithADrivenWheelIsExact) {
  Rig a;
  a.w.initialise();
  a.drive(80);
  const fs::path file = scratch("wheel.ckpt");
  save_checkpoint(a.w, file.string());
  a.drive(80);
  ASSERT_GT(a.bodies.load(a.wheel).contacts, 0u);
  Rig b;
  restore_checkpoint(b.w, file.string());
  b.bodies.sync_from_walls();
  b.drive(80);
  expect_same_bits(a, b);
  // and a plain rerun gives the same bits too
  Rig c;
  c.w.initialise();
  c.drive(160);
  expect_same_bits(a, c);
}

}  // namespace
