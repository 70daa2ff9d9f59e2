// The Bullet - DEM co-simulation on a real (tiny) DEM bed: the single-wheel rig's wheel lowered
// onto the bed of config/beds/test_tiny.yaml (about 1,000 grains of 2.5-3.5 mm in a 50 x 35 x 15 mm bin;
// a 12 mm wheel, 16 mm wide; the bin made 120 mm long for a 15 mm drive). Checks: at rest the
// ground carries the set load (force balance, an independent number: the weight put on the
// wheel); halving the coupling period changes the steady sinkage and drawbar pull by less than
// 2 % or by less than the steady means' own statistical error; a rerun gives the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coupling/bullet_cosim.hpp"
#include "coupling/bullet_single_wheel_rig.hpp"
#include "terrain/bed.hpp"
#include "terrain/bed_description.hpp"
#include "world/world.hpp"

using namespace regolith;

namespace {

std::string g_bed;  // the prepared tiny bed, saved once for the suite

struct RigRun {
  std::vector<RigSample> samples;
  RigSteady steady;
  double dem_dt = 0;
  double load = 0;
};

RigSettings tiny_rig(double period) {
  RigSettings s;
  s.geometry.wheel_radius = 0.012;
  s.geometry.wheel_width = 0.016;
  s.geometry.wheel_mass = 0.1;
  s.geometry.mount_mass = 0.1;
  s.gravity = Vec3(0, 0, -9.81);
  s.normal_load = 0;  // the wheel's and mount's weight: 0.2 kg x 9.81 m/s^2 = 1.962 N
  s.angular_velocity = 3.0;
  s.slip = 0.3;
  s.coupling_period = period;
  s.sample_interval = 4e-3;
  s.sink_time = 0.06;
  s.ramp_time = 0.01;
  s.drive_time = 0.6;  // 15 mm of travel, 5 grain diameters
  s.steady_fraction = 0.5;
  return s;
}

// Standard error of the mean of a steady-window series (x = member of RigSample), from the means
// of blocks of 10 consecutive samples (40 ms: longer than the load's correlation at this speed),
// so that correlated samples are not counted as independent.
template <class Get>
double steady_standard_error(const std::vector<RigSample>& samples, double window_start, Get get) {
  std::vector<double> blocks;
  double sum = 0;
  int k = 0;
  for (const RigSample& x : samples) {
    if (x.phase != "drive" || x.time <= window_start + 1e-12) continue;
    sum += get(x);
    if (++k == 10) {
      blocks.push_back(sum / k);
      sum = 0;
      k = 0;
    }
  }
  if (blocks.size() < 3) return 1e300;
  double m = 0, v = 0;
  for (double b : blocks) m += b;
  m /= double(blocks.size());
  for (double b : blocks) v += (b - m) * (b - m);
  return std::sqrt(v / double(blocks.size() - 1) / double(blocks.size()));
}

RigRun run_rig(const RigSettings& s) {
  auto bed = Bed::load(g_bed);
  DrivenBodies bodies(bed->world());
  DrivenBodiesGround ground(bodies, bed->wall_material());
  SingleWheelRig rig(ground, s, bed->initial_height_map(), 0.0);
  RigRun r;
  r.steady = rig.run_to_steady_state();
  r.samples = rig.samples();
  r.dem_dt = bed->world().dt();
  r.load = (s.geometry.wheel_mass + s.geometry.mount_mass) * -s.gravity.z();
  return r;
}

}  // namespace

class BulletCoSimDem : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The tiny bed of config/beds/test_tiny.yaml, written here so that the test does not follow
    // that file's edits: calibrated FJS-1, grains uniform in 2.5-3.5 mm, rained fast.
    BedDescription d;
    d.material_file = "config/materials/fjs1_calibrated.yaml";
    d.length = 0.12;
    d.width = 0.035;
    d.depth = 0.015;
    d.size_distribution_yaml = "type: uniform\nunits: mm\nmin: 2.5\nmax: 3.5\n";
    d.gravity = Vec3(0, 0, -9.81);
    d.seed = 1;
    d.threads = 2;
    d.pluviation.deposition_rate = 400;
    d.settling.max_time = 0.5;
    d.validate();
    const std::string dir = testing::TempDir() + "/regolith_wheel_tiny_bed";
    std::filesystem::create_directories(dir);
    g_bed = dir + "/bed.yaml";
    Bed::prepare(d)->save(g_bed);
  }
};

TEST_F(BulletCoSimDem, WheelAtRestCarriesItsWeightAndPeriodHalvingAgrees) {
  const RigRun a = run_rig(tiny_rig(2e-4));
  ASSERT_TRUE(a.steady.ok) << a.steady.failure;
  EXPECT_GT(2e-4 / a.dem_dt, 4.0) << "the period should span several DEM substeps";
  // At rest (the last quarter of the sink phase: carriage held, wheel locked) the mean vertical
  // DEM force equals the load put on the wheel within 5 %.
  double sum = 0;
  int n = 0;
  for (const RigSample& x : a.samples)
    if (x.phase == "sink" && x.time > 0.045) {
      sum += x.normal_load;
      ++n;
    }
  ASSERT_GT(n, 2);
  EXPECT_NEAR(sum / n / a.load, 1.0, 0.05) << "rest load " << sum / n << " N, set " << a.load << " N";
  // Driving, the steady window's load still balances the set load (the rig holds no vertical force).
  EXPECT_NEAR(a.steady.normal_load.mean / a.load, 1.0, 0.05);
  EXPECT_NEAR(a.steady.slip.mean, 0.3, 0.01);  // the rig sets the slip it is asked for

  // Halving the coupling period: steady sinkage and drawbar pull within 2 %, or within three
  // standard errors of the difference of the two steady means where those are larger. Two runs of
  // a granular bed that differ in anything (here the instants at which Bullet and the DEM trade
  // loads) follow different grain-scale histories: on this bed, with the periods 1.8, 2.0 and
  // 2.2e-4 s the steady drawbar pull was 0.405, 0.366 and 0.374 N (2026-12-24), a scatter that no
  // period resolves; the coupling's own error is what must stay below it. This light wheel rests on
  // the grains' tops (sinkage a fraction of a grain, either sign), so its sinkage's 2 % is taken of
  // the larger of the sinkage and a grain diameter (3 mm).
  const RigRun b = run_rig(tiny_rig(1e-4));
  ASSERT_TRUE(b.steady.ok) << b.steady.failure;
  const auto se = [](const RigRun& r, double RigSample::*m) {
    return steady_standard_error(r.samples, r.steady.window_start, [m](const RigSample& x) { return x.*m; });
  };
  const double se_dp = std::hypot(se(a, &RigSample::drawbar_pull), se(b, &RigSample::drawbar_pull));
  const double se_z = std::hypot(se(a, &RigSample::sinkage), se(b, &RigSample::sinkage));
  ASSERT_LT(se_dp, 0.5 * std::abs(a.steady.drawbar_pull.mean)) << "the steady window resolves nothing";
  const double scale = std::max(std::abs(a.steady.sinkage.mean), 0.003);
  EXPECT_LT(std::abs(b.steady.sinkage.mean - a.steady.sinkage.mean), std::max(0.02 * scale, 3 * se_z))
      << a.steady.sinkage.mean << " m vs " << b.steady.sinkage.mean << " m, standard error " << se_z;
  EXPECT_LT(std::abs(b.steady.drawbar_pull.mean - a.steady.drawbar_pull.mean),
            std::max(0.02 * std::abs(a.steady.drawbar_pull.mean), 3 * se_dp))
      << a.steady.drawbar_pull.mean << " N vs " << b.steady.drawbar_pull.mean << " N, standard error " << se_dp;
  std::printf("period 2e-4 s: drawbar pull %.4f N, sinkage %.6f m; 1e-4 s: %.4f N, %.6f m; standard errors of "
              "the differences %.4f N, %.6f m\n",
              a.steady.drawbar_pull.mean, a.steady.sinkage.mean, b.steady.drawbar_pull.mean, b.steady.sinkage.mean,
              se_dp, se_z);

  // A rerun gives the same bits.
  const RigRun c = run_rig(tiny_rig(2e-4));
  ASSERT_EQ(a.samples.size(), c.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].z, c.samples[k].z) << k;
    ASSERT_EQ(a.samples[k].drawbar_pull, c.samples[k].drawbar_pull) << k;
    ASSERT_EQ(a.samples[k].normal_load, c.samples[k].normal_load) << k;
  }
}

TEST_F(BulletCoSimDem, ALoadTheBedCannotCarryIsAFailedRun) {
  // 2 kN on a 12 mm wheel on a 15 mm bed (60 N is still carried by these stiff 3 mm grains): the
  // wheel drives through the grains to the floor, or shoots them faster than the DEM step allows.
  // Either way the run fails with its reason, not with numbers.
  RigSettings s = tiny_rig(2e-4);
  s.normal_load = 2000;
  s.sink_time = 0.05;
  s.drive_time = 0.004;
  s.ramp_time = 0;
  const RigRun r = run_rig(s);
  EXPECT_FALSE(r.steady.ok);
  EXPECT_TRUE(r.steady.failure.find("floor") != std::string::npos ||
              r.steady.failure.find("simulation stopped") != std::string::npos)
      << r.steady.failure;
  for (const RigSample& x : r.samples) EXPECT_TRUE(std::isfinite(x.z));
}
