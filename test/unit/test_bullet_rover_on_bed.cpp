// The four-wheel rover of urdf/rover.urdf at rest on a DEM bed at lunar gravity, through the
// coupling API the wheel node uses (BulletRover, DrivenBodiesGround, CoSimulation): once the rover
// has settled, the vertical DEM forces on its four wheels add up to its weight, m g, within 5 %.
// The expected value is independent of the code: the URDF's masses (a 4 kg chassis and four
// 0.3 kg wheels, 5.2 kg) times the lunar 1.62 m/s^2, 8.424 N.
//
// The bed: calibrated FJS-1 grains coarsened to 7-9 mm (force: outside the calibration's scale
// tolerance; a 100 mm wheel still spans 12 grains) in a 0.34 x 0.34 m bin 37 mm deep (just over 4 largest
// grain diameters), about 4,500 grains: just wider than the rover's 0.30 x 0.30 m footprint over
// the rims, so that the test stays near a minute of CPU. config/beds/rover_moon.yaml is the finer
// bed of the driving run (scripts/rover_drive.sh).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "coupling/bullet_cosim.hpp"
#include "coupling/bullet_rover.hpp"
#include "coupling/wheel_metrics.hpp"
#include "terrain/bed.hpp"
#include "terrain/bed_description.hpp"
#include "world/world.hpp"

using namespace regolith;

namespace {

constexpr double kMoonGravity = 1.62;          // m/s^2, the bed's and Bullet's
constexpr double kRoverMass = 4.0 + 4 * 0.3;   // kg, urdf/rover.urdf's <mass> values

BedDescription rest_bed() {
  BedDescription d;
  d.material_file = "config/materials/fjs1_calibrated.yaml";
  d.force = true;
  d.length = 0.34;
  d.width = 0.34;
  d.depth = 0.037;
  d.size_distribution_yaml = "type: uniform\nunits: mm\nmin: 7.0\nmax: 9.0\n";
  d.gravity_text = "moon";
  d.gravity = Vec3(0, 0, -kMoonGravity);
  d.seed = 1;
  d.threads = 2;
  d.pluviation.deposition_rate = 400;
  // Settled at the mean speed the default criterion means for 3 mm grains (about 3 mm/s): 3e-9 J
  // for these 8 mm ones; the rover's own settling is what the test waits for.
  d.settling.kinetic_energy_per_grain = 3e-9;
  d.settling.max_time = 0.3;
  d.validate();
  return d;
}

// The rover with every rim at least `gap` above the grains under it, root link at (x, 0): each
// wheel's centre is raised until the circle of its rim clears the highest grain top at every point
// of its footprint (a fine height map: 1 mm cells see every grain's top). Placed on the mean surface
// instead, the rims would start inside the grains that stand above it and the rover would be thrown.
std::unique_ptr<BulletRover> rover_on(const Bed& bed, double x, double gap) {
  const HeightMap fine = bed.height_map(0.001);
  RoverOptions o;
  o.gravity = Vec3(0, 0, -kMoonGravity);
  o.base_position = Vec3(x, 0, 0);
  auto probe = BulletRover::from_file("urdf/rover.urdf", o);
  double lift = -1e300;
  for (std::size_t k = 0; k < probe->wheel_count(); ++k) {
    const BodyState w = probe->wheel_state(int(k));
    const WheelShape& sh = probe->wheel_shape(int(k));
    const Vec3 axle = w.orientation * Vec3::UnitY(), forward = axle.cross(Vec3::UnitZ()).normalized();
    double need = -1e300;
    for (double a = -sh.radius; a <= sh.radius; a += 0.001)
      for (double b = -0.5 * sh.width; b <= 0.5 * sh.width + 1e-9; b += 0.001) {
        const Vec3 p = w.position + a * forward + b * axle;
        const double h = fine.height(p.x(), p.y());
        if (std::isfinite(h)) need = std::max(need, h + gap + std::sqrt(sh.radius * sh.radius - a * a));
      }
    EXPECT_GT(need, -1e300) << sh.link << " is off the bed";
    lift = std::max(lift, need - w.position.z());
  }
  o.base_position.z() = lift;
  return BulletRover::from_file("urdf/rover.urdf", o);
}

}  // namespace

TEST(BulletRoverOnBed, AtRestTheWheelsCarryTheRoversWeight) {
  auto bed = Bed::prepare(rest_bed());
  const BedStats st = bed->stats();
  ASSERT_GT(st.particles, 2000u);
  DrivenBodies bodies(bed->world());
  DrivenBodiesGround ground(bodies, bed->wall_material());
  auto rover = rover_on(*bed, 0.17, 0.001);
  ASSERT_EQ(rover->wheel_count(), 4u);
  EXPECT_NEAR(rover->total_mass(), kRoverMass, 1e-12);
  for (std::size_t k = 0; k < rover->wheel_count(); ++k) rover->set_joint_velocity(rover->wheel_joint(int(k)), 0.0);
  CoSimulation cosim(*rover, ground, 2e-4);
  EXPECT_GT(2e-4 / bed->world().dt(), 3.0) << "the period should span several DEM substeps";

  // Settle (a 1 mm fall takes 35 ms at 1/6 g; the rest is the bounce on the grains dying out),
  // then the mean load over two consecutive windows.
  cosim.run(0.3);
  const double weight = kRoverMass * kMoonGravity;  // 8.424 N
  double window_sum[2] = {0, 0};
  double wheel_sum[4] = {0, 0, 0, 0};
  int n[2] = {0, 0};
  for (int w = 0; w < 2; ++w) {
    const double end = cosim.time() + 0.075;
    while (cosim.time() < end - 1e-12) {
      cosim.step();
      double fz = 0;
      for (int k = 0; k < 4; ++k) {
        fz += cosim.wheel_load(k).force.z();
        wheel_sum[k] += cosim.wheel_load(k).force.z();
      }
      window_sum[w] += fz;
      ++n[w];
    }
  }
  const double first = window_sum[0] / n[0], second = window_sum[1] / n[1];
  const double mean = (window_sum[0] + window_sum[1]) / (n[0] + n[1]);
  EXPECT_NEAR(mean / weight, 1.0, 0.05) << "the wheels carry " << mean << " N of the rover's " << weight << " N";
  // At rest: both windows give the same load (within 5 % of the weight) and the chassis has stopped.
  EXPECT_NEAR(first, second, 0.05 * weight) << first << " N then " << second << " N";
  EXPECT_LT(rover->link_state(0).velocity.norm(), 5e-3);
  // A rigid chassis on four wheels is statically indeterminate: how the weight splits between the
  // two diagonals depends on the ground under each wheel. Statics fixes the rest: with the mass
  // centred between wheels at (+-a, +-b), the moments about both axes balance only if the two
  // wheels of each diagonal carry the same load (F_fl = F_rr, F_fr = F_rl). Each wheel touches.
  std::map<std::string, double> load;
  for (int k = 0; k < 4; ++k) {
    load[rover->wheel_shape(k).link] = wheel_sum[k] / (n[0] + n[1]);
    EXPECT_GT(load[rover->wheel_shape(k).link], 0.01 * weight) << rover->wheel_shape(k).link << " hangs";
  }
  ASSERT_EQ(load.size(), 4u);
  EXPECT_NEAR(load["front_left_wheel"], load["rear_right_wheel"], 0.05 * weight);
  EXPECT_NEAR(load["front_right_wheel"], load["rear_left_wheel"], 0.05 * weight);
  std::printf("wheel loads: front left %.3f, rear right %.3f; front right %.3f, rear left %.3f N\n",
              load["front_left_wheel"], load["rear_right_wheel"], load["front_right_wheel"], load["rear_left_wheel"]);
  // The chassis is level within a few degrees (no wheel hangs in a hole).
  const Vec3 up = rover->link_state(0).orientation * Vec3::UnitZ();
  EXPECT_GT(up.z(), std::cos(5.0 * M_PI / 180));
  std::printf("rover at rest: %zu grains, load %.4f N (%.4f then %.4f) of %.4f N, simulated %.3f s\n",
              std::size_t(st.particles), mean, first, second, weight, cosim.time());
}
