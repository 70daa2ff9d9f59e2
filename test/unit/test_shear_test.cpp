// The direct shear protocol: configuration (shipped file = built-in defaults, errors named), the
// recordings' shear curves, and a shear box cut out of a small poured bed of the calibrated
// FJS-1 material at three normal stresses, whose friction angle is compared with the triaxial
// protocol's on the same material and grains (test/data/terramechanics/triaxial_reference.yaml,
// computed once by the command written in it).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "io/recordings.hpp"
#include "protocols/shear_test.hpp"
#include "test_terramechanics_bed.hpp"

using namespace regolith;

namespace {
const std::string kSource = REGOLITH_SOURCE_DIR;

std::string error_of(const std::string& yaml) {
  try {
    ShearTestConfig::from_yaml(YAML::Load(yaml), "cfg.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST(ShearTestConfig, ShippedFileHoldsTheDefaults) {
  const ShearTestConfig d;
  const ShearTestConfig f = ShearTestConfig::load(kSource + "/config/protocols/shear.yaml");
  EXPECT_EQ(f.side, d.side);
  EXPECT_EQ(f.shear_depth, d.shear_depth);
  EXPECT_EQ(f.flange, d.flange);
  EXPECT_EQ(f.ring_height, d.ring_height);
  EXPECT_EQ(f.normal_stresses, d.normal_stresses);
  EXPECT_EQ(f.servo_gain, d.servo_gain);
  EXPECT_EQ(f.servo_integral_time, d.servo_integral_time);
  EXPECT_EQ(f.servo_max_speed, d.servo_max_speed);
  EXPECT_EQ(f.servo_filter_time, d.servo_filter_time);
  EXPECT_EQ(f.tolerance, d.tolerance);
  EXPECT_EQ(f.consolidation_time, d.consolidation_time);
  EXPECT_EQ(f.max_consolidation_time, d.max_consolidation_time);
  EXPECT_EQ(f.speed, d.speed);
  EXPECT_EQ(f.max_displacement, d.max_displacement);
  EXPECT_EQ(f.output_interval, d.output_interval);
  EXPECT_EQ(f.residual_window, d.residual_window);
  EXPECT_EQ(f.area_correction, d.area_correction);
  EXPECT_EQ(f.max_inertial_number, d.max_inertial_number);
  EXPECT_EQ(f.janosi_up_to_peak, d.janosi_up_to_peak);
}

TEST(ShearTestConfig, ErrorsNameTheKey) {
  EXPECT_NE(error_of("box: {sides: 0.1}").find("box.sides"), std::string::npos);
  EXPECT_NE(error_of("normal: {stresses: [1000, -5]}").find("normal.stresses[1]"), std::string::npos);
  EXPECT_NE(error_of("normal: {stresses: []}").find("normal.stresses"), std::string::npos);
  EXPECT_NE(error_of("shear: {area_correction: maybe}").find("shear.area_correction"), std::string::npos);
  EXPECT_NE(error_of("shear: {residual_window: 2}").find("shear.residual_window"), std::string::npos);
  EXPECT_NE(error_of("normal: {consolidation_time: 1, max_consolidation_time: 0.5}").find("max_consolidation_time"),
            std::string::npos);
  EXPECT_NE(error_of("extra: 1").find("extra"), std::string::npos);
}

TEST(ShearTestRecordings, ApolloCurvesAndTheirEnvelope) {
  // The direct-shear recordings of data/recordings/apollo-lm read through the recordings reader;
  // the Mohr-Coulomb line of the three full curves' peaks compared with the set README's own
  // least-squares check of them (c = 18.9 kPa, phi = 45.9 deg, rms misfit 4.2 kPa). (Its
  // all-seven figure uses the envelope plot's symbols for those three, not the curve peaks the
  // manifest holds.)
  const RecordingSet set = load_recording_set(kSource + "/data/recordings/apollo-lm");
  EXPECT_TRUE(set.warnings.empty()) << set.warnings.front();
  std::vector<double> sigma, tau;
  std::size_t all = 0;
  for (const Recording* r : set.of_test(RecordingTest::DirectShear)) {
    ++all;
    if (!r->series) continue;
    sigma.push_back(r->condition("normal_stress_pa"));
    tau.push_back(r->measured_value("peak_shear_stress_pa"));
    const ShearCurve c = shear_curve_of(*r);
    ASSERT_GT(c.displacement.size(), 40u) << r->id;
    for (double t : c.shear_stress) EXPECT_TRUE(std::isfinite(t));
    // the curve's largest stress is the manifest's peak (within the reading's rounding)
    EXPECT_NEAR(*std::max_element(c.shear_stress.begin(), c.shear_stress.end()), tau.back(), 0.01 * tau.back());
    const JanosiFit j = fit_janosi(c, JanosiFitOptions{1e-7, 1.0, true, 0});
    EXPECT_GT(j.k, 0) << r->id;
    EXPECT_LT(j.k, 6.4e-3) << r->id;  // inside the recorded displacement
  }
  EXPECT_EQ(all, 7u);
  ASSERT_EQ(sigma.size(), 3u);
  const ShearEnvelopeFit f = fit_shear_envelope(sigma, tau);
  EXPECT_NEAR(f.envelope.c_pa, 18.9e3, 0.1e3);
  EXPECT_NEAR(f.envelope.phi_deg, 45.9, 0.1);
  EXPECT_NEAR(f.envelope.rms_residual_pa, 4.2e3, 0.1e3);
}

TEST(ShearTestDem, ShearBoxInPouredBedsAgainstTheTriaxialFrictionAngle) {
  // 36 x 36 x 21 mm of 2.5-3.5 mm grains; a 30 mm box (10 grains across), shear plane at
  // mid-height, 3 mm of shear. One such box scatters: its envelope slope over packing seeds 1-8
  // was 33.3-46.7 deg (mean 38.7; 2026-12-24, this test's set-up one seed at a time). So the
  // envelope is fitted to the peaks of three beds poured with different seeds (nine tests).
  std::vector<double> sigma, tau;
  for (std::uint64_t seed : {1, 2, 3}) {
    test::PouredBin bed(0.036, 0.036, 0.021, 0.0025, 0.0035, 9.81, seed);
    const std::size_t walls = bed.world.walls().size();
    ShearTestConfig c;
    c.side = 0.030;
    c.normal_stresses = {5e3, 10e3, 20e3};
    c.speed = 0.05;
    c.max_displacement = 0.003;
    c.output_interval = 1e-4;
    c.consolidation_time = 0.02;
    const ShearTestResult r = run_shear_test(bed.bin(), c);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(bed.world.walls().size(), walls);
    ASSERT_EQ(r.runs.size(), 3u);
    for (const ShearRun& s : r.runs) {
      // The servo holds the normal stress (plate load and the upper half's weight over the area)
      // to within 45 % on average over the curve: the sample dilates faster than it follows at
      // this speed, most at the lowest stress (up to 42 % above 5 kPa in the results of
      // doc/terramechanics.md); the envelope is fitted to the stress measured, not the target.
      EXPECT_NEAR(s.normal_stress, s.target_normal_stress, 0.45 * s.target_normal_stress) << "seed " << seed;
      EXPECT_GT(s.peak_shear_stress, 0.2 * s.normal_stress) << "seed " << seed;
      EXPECT_LT(s.peak_shear_stress, 3.0 * s.normal_stress) << "seed " << seed;
      EXPECT_LT(s.inertial_number, c.max_inertial_number) << "seed " << seed;
      ASSERT_GT(s.curve.size(), 20u);
      sigma.push_back(s.normal_stress);
      tau.push_back(s.peak_shear_stress);
      std::cout << "[ info ] seed " << seed << " sigma " << s.normal_stress << " peak " << s.peak_shear_stress
                << " residual " << s.residual_shear_stress << " K " << (s.janosi_ok ? s.janosi.k : -1) << " grains "
                << s.grains << "\n";
    }
    ASSERT_TRUE(r.envelope_ok) << "seed " << seed;
    ASSERT_TRUE(r.janosi_ok) << "seed " << seed;
    EXPECT_GT(r.janosi_shared.k, 0) << "seed " << seed;
    // The peaks rise from the lowest to the highest normal stress.
    EXPECT_LT(r.runs[0].peak_shear_stress, r.runs[2].peak_shear_stress) << "seed " << seed;
  }
  const ShearEnvelopeFit f = fit_shear_envelope(sigma, tau);
  const YAML::Node ref = YAML::LoadFile(kSource + "/test/data/terramechanics/triaxial_reference.yaml");
  const double phi_triaxial = ref["phi_deg"].as<double>();
  std::cout << "[ info ] shear phi " << f.envelope.phi_deg << " c " << f.envelope.c_pa << " (3 seeds, 9 tests), "
            << "triaxial phi " << phi_triaxial << "\n";
  // The slope of the envelope against the triaxial angle. A direct shear box shears its sample
  // close to plane strain, where granular soils are stronger than in axisymmetric compression
  // (plane-strain angles exceed triaxial ones by up to about 5 deg in sands; Bolton 1986), and
  // the box's walls and flanges (the bin's wall friction, 0.7) add resistance: the shear angle
  // may exceed the triaxial one by those amounts but not fall well below it. The walls' share
  // that does not grow with the normal stress shows as an apparent cohesion c > 0.
  EXPECT_GT(f.envelope.phi_deg, phi_triaxial - 3.0);
  EXPECT_LT(f.envelope.phi_deg, phi_triaxial + 8.0);
  EXPECT_GT(f.envelope.c_pa, 0);
}
