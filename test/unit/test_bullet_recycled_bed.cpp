// A single-wheel rig run (coupling/bullet_single_wheel_run.hpp) on a bed whose description turns
// recycling on: the wheel drives past the bin's end while the window (terrain/bed_window.hpp)
// follows it, with the grain count bounded and the sinkage measured against the laid-down surface.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "coupling/bullet_single_wheel_run.hpp"
#include "terrain/bed.hpp"
#include "test_bed_support.hpp"
#include "world/world.hpp"

using namespace regolith;
using regolith::bed_test::micro_description;

TEST(BulletRecycledBed, ASingleWheelRunDrivesPastTheBin) {
  // A 12 mm wheel driven 50 mm (past the 30 mm bin's end) on the micro bed with recycling on.
  BedDescription d = micro_description();
  d.recycling.enabled = true;
  d.recycling.slab = 0.008;
  d.recycling.behind = 0.006;
  const std::string dir = bed_test::temp_dir("recycled_wheel");
  const auto bed = Bed::prepare(d);
  const std::size_t n0 = bed->world().particles().size();
  bed->save(dir + "/bed.yaml");
  SingleWheelRunConfig c;
  c.bed = dir + "/bed.yaml";
  c.rig.geometry.wheel_radius = 0.006;
  c.rig.geometry.wheel_width = 0.012;
  c.rig.geometry.wheel_mass = 0.05;
  c.rig.geometry.mount_mass = 0.05;
  c.rig.angular_velocity = 20.0;  // 0.12 m/s at no slip
  c.rig.slip = 0.2;               // 0.096 m/s
  c.rig.sink_time = 0.02;
  c.rig.ramp_time = 0.01;
  c.rig.drive_time = 0.5;         // about 48 mm of travel
  c.rig.sample_interval = 0.005;
  const SingleWheelRunResult r = run_single_wheel(c);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.recycled);
  ASSERT_FALSE(r.samples.empty());
  const double x_end = r.samples.back().x;
  EXPECT_GT(x_end, bed->length() + 0.01) << "the wheel should have driven past the bin's end";
  EXPECT_GE(r.window_shifts, 4u);
  // bounded: never more than a slab's template above what the bed held
  EXPECT_LT(double(r.max_grains), 1.35 * double(n0));
  EXPECT_GT(r.window_removed, 0u);
  EXPECT_GT(r.window_inserted, 0u);
  // sinkage is measured against the laid-down surface all the way (finite, within a grain)
  for (const RigSample& s : r.samples) {
    ASSERT_TRUE(std::isfinite(s.sinkage)) << "at x = " << s.x;
    EXPECT_LT(std::abs(s.sinkage), 2 * bed->max_diameter()) << "at x = " << s.x;
  }
  EXPECT_NEAR(r.steady.slip.mean, 0.2, 0.02);
}
