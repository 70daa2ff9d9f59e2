// Triaxial protocol: configuration, file formats, and small tests (about 900 spheres of 5-7.5 mm,
// 50 x 100 mm; the eight tests take about 30 s of CPU in two processes) that must show seed 002's
// trends: the servo holds the confining stress within 2 % during shearing, the inertial number is
// reported and quasi-static, peak q rises with the confining stress and with friction and falls
// with porosity (Table 3), Mohr-Coulomb of the peaks gives a positive friction angle, bonds are
// created, break, and make the sample stronger and brittle.
// Not asserted: the axial strain at peak versus confining stress. Friction-0.25 spheres have a
// flat plateau of q, so where along it the maximum falls is noise at this size.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "protocols/mohr_coulomb.hpp"
#include "protocols/triaxial.hpp"

using namespace regolith;

namespace {

TriaxialConfig tiny() {
  TriaxialConfig c;
  c.diameter = 0.05;
  c.height = 0.10;
  c.porosity = 0.40;  // the frictionless jamming of this narrow cell is near 0.42 (wall layers)
  c.max_axial_strain = 0.06;
  c.output_strain_interval = 0.002;
  c.residual_strain_window = 0.01;
  c.inertial_number = 1e-3;
  c.threads = 1;
  return c;
}

void print(const char* what, const TriaxialResult& r) {
  std::printf("  %-22s s3 = %6.0f Pa  peak q = %8.1f Pa at %.4f  residual %8.1f  n = %.4f (core %.4f)  "
              "I = %.1e  servo max %.2f %%  %.1f s%s%s\n",
              what, r.confining_stress, r.peak_deviatoric_stress, r.axial_strain_at_peak,
              r.residual_deviatoric_stress, r.porosity_consolidated, r.porosity_core, r.inertial_number,
              100 * r.servo_error_max, r.wall_time, r.ok ? "" : "  FAILED: ", r.error.c_str());
}

}  // namespace

TEST(TriaxialConfig, YamlRoundTripAndNamedErrors) {
  TriaxialConfig c = tiny();
  c.contact.rolling = "epsd2";
  c.particle_particle.rolling_friction = 0.3;
  c.bond.normal_strength = std::numeric_limits<double>::infinity();
  c.lateral = "pressure_membrane";
  c.size_distribution_yaml = "{type: uniform, units: mm, min: 5, max: 6}";
  const TriaxialConfig d = TriaxialConfig::from_yaml(YAML::Load(c.to_yaml()));
  EXPECT_EQ(d.to_yaml(), c.to_yaml());
  EXPECT_EQ(d.diameter, c.diameter);
  EXPECT_EQ(d.particle_particle.rolling_friction, 0.3);
  EXPECT_TRUE(std::isinf(d.bond.normal_strength));
  EXPECT_EQ(d.lateral, "pressure_membrane");
  auto message = [](const char* yaml) {
    try {
      TriaxialConfig::from_yaml(YAML::Load(yaml), "t.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{shear: {max_axial_strian: 0.1}}").find("t.yaml: shear.max_axial_strian: unknown key"),
            std::string::npos);
  EXPECT_NE(message("{confinement: {lateral: balloon}}").find("confinement.lateral"), std::string::npos);
  EXPECT_NE(message("{sample: {d_max: 0.02}}").find("sample.d_max"), std::string::npos);
  EXPECT_NE(message("{sample: {particles: 7}}").find("sample.particles: must be 0"), std::string::npos);
  EXPECT_NE(message("{sample: {height: 0.003, diameter: 0.02, d_min: 0.004, d_max: 0.004}}").find("sample.particles"),
            std::string::npos)
      << "a cell that holds fewer than 20 spheres at the porosity";
  EXPECT_EQ(message("{sample: {particles: 20}}"), "no error");
  EXPECT_NE(message("{contact: {bond: glue}}").find("contact.bond"), std::string::npos);
  EXPECT_NE(message("{bond: {normal_strength: -1}}").find("bond.normal_strength"), std::string::npos);
  TriaxialConfig e = tiny();
  e.set_parameter("bond_radius_multiplier", 0.5);
  EXPECT_EQ(e.bond.radius_multiplier, 0.5);
  e.set_parameter("d_scale", 1.1);
  EXPECT_DOUBLE_EQ(e.d_min, 5.5e-3);
  EXPECT_THROW(e.set_parameter("d_scale", 2), std::invalid_argument) << "d_max above D / 4";
  EXPECT_THROW(e.set_parameter("frition", 0.3), std::invalid_argument);
  EXPECT_THROW(e.set_parameter("porosity", 0.9), std::invalid_argument);
  EXPECT_EQ(e.get_parameter("friction"), 0.25);
  // the shipped file parses, and its defaults are the built-in ones
  const TriaxialConfig f = TriaxialConfig::load(std::string(REGOLITH_SOURCE_DIR) + "/config/protocols/triaxial.yaml");
  EXPECT_EQ(f.to_yaml(), TriaxialConfig().to_yaml());
}

TEST(TriaxialConfig, ProgressLineRoundTrip) {
  TriaxialProgress p;
  p.phase = "shear";
  p.simulated_time = 0.25;
  p.axial_strain = 0.0125;
  p.deviatoric_stress = 12345.5;
  p.volumetric_strain = -0.002;
  p.sigma_axial = 24845.5;
  p.sigma_lateral = 12500;
  p.porosity = 0.39;
  p.fraction_done = 0.5;
  TriaxialProgress q;
  ASSERT_TRUE(parse_triaxial_progress_line(format_triaxial_progress_line(p), q));
  EXPECT_EQ(q.phase, "shear");
  EXPECT_DOUBLE_EQ(q.deviatoric_stress, 12345.5);
  EXPECT_DOUBLE_EQ(q.volumetric_strain, -0.002);
  EXPECT_FALSE(parse_triaxial_progress_line("PROGRESS phase=shear t=x", q));
  EXPECT_FALSE(parse_triaxial_progress_line("hello", q));
}

// One batch of tiny tests through the regolith_triaxial tool (2 processes), then every trend.
TEST(Triaxial, SeedTwoTrendsOnATinySample) {
  std::vector<TriaxialConfig> cfgs;
  std::vector<std::string> names;
  auto add = [&](const std::string& n, TriaxialConfig c) {
    names.push_back(n);
    cfgs.push_back(c);
  };
  for (double s3 : {6250.0, 12500.0, 25000.0}) {
    TriaxialConfig c = tiny();
    c.confining_stress = s3;
    add("dense s3=" + std::to_string(int(s3)), c);
  }
  {
    TriaxialConfig c = tiny();
    c.particle_particle.friction = 0.6;
    add("friction 0.6", c);
  }
  {
    TriaxialConfig c = tiny();
    c.porosity = 0.47;  // frictionless expansion stops there (a gas), high friction jams it loose
    c.prep_friction = 1.0;
    add("loose (prep 1.0)", c);
  }
  {
    TriaxialConfig c = tiny();
    c.lateral = "pressure_membrane";
    add("pressure membrane", c);
  }
  {
    TriaxialConfig c = tiny();
    c.gravity = 9.81;  // the bottom plate becomes a fixed pedestal, the top load cell measures
    c.axial_measurement = "top";
    add("gravity, top plate", c);
  }
  {
    TriaxialConfig c = tiny();
    c.contact.bond = "parallel_bond";
    c.bond.normal_stiffness = 4e9;
    c.bond.shear_stiffness = 2e9;
    c.bond.radius_multiplier = 0.5;
    c.bond.normal_strength = 1e5;
    c.bond.shear_strength = 1e5;
    add("bonded", c);
  }
  const std::vector<TriaxialResult> r = run_triaxial_batch(cfgs, 2);
  ASSERT_EQ(r.size(), cfgs.size());
  std::map<std::string, TriaxialResult> by;
  for (std::size_t i = 0; i < r.size(); ++i) {
    print(names[i].c_str(), r[i]);
    ASSERT_TRUE(r[i].ok) << names[i] << ": " << r[i].error;
    by[names[i]] = r[i];
  }
  const TriaxialResult &lo = by["dense s3=6250"], &mid = by["dense s3=12500"], &hi = by["dense s3=25000"];
  // quasi-static and servo-controlled: the lateral stress within 2 % over the whole shear phase
  for (const auto& [n, x] : by) {
    // the inertial number is reported (result and metrics) and keeps the shear quasi-static
    EXPECT_GT(x.inertial_number, 0) << n;
    EXPECT_LE(x.inertial_number, 1.0001e-3) << n;
    EXPECT_EQ(x.metrics.count("inertial_number"), 1u) << n;
    EXPECT_LT(x.servo_error_max, 0.02) << n << ": the servo must hold the confining stress within 2 %";
    ASSERT_GE(x.curve.size(), 10u) << n;
    EXPECT_GT(x.peak_deviatoric_stress, 0) << n;
  }
  // Bookkeeping check only: the membrane's lateral stress is the pressure it applies, so its servo
  // error is zero by construction and says nothing about the physics.
  EXPECT_LT(by["pressure membrane"].servo_error_max, 1e-4) << "the membrane reports the pressure it applies";
  // Independent of that bookkeeping: the axial stress, read from the plate forces, must sit at the
  // confining stress at the start of shear (the sample was consolidated isotropically under the
  // membrane: q -> 0 as the axial strain -> 0), and the membrane sample must reach a peak of the
  // same order as the rigid servo cylinder's on the same packing (a flexible boundary lets a shear
  // band form and is not stronger than a rigid one; Cheung & O'Sullivan 2008).
  {
    const TriaxialResult& m = by["pressure membrane"];
    ASSERT_FALSE(m.curve.empty());
    const TriaxialPoint& first = m.curve.front();
    EXPECT_LT(first.axial_strain, 0.01);
    EXPECT_LT(first.sigma_axial, m.confining_stress + 0.5 * m.peak_deviatoric_stress)
        << "the plates read far above the confining stress before the peak";
    EXPECT_GT(first.sigma_axial, 0.8 * m.confining_stress) << "the plates do not feel the confinement";
    EXPECT_LT(m.peak_deviatoric_stress, 1.25 * mid.peak_deviatoric_stress);
    EXPECT_GT(m.peak_deviatoric_stress, 0.3 * mid.peak_deviatoric_stress);
  }
  for (const auto& [n, x] : by)
    for (const auto& w : x.warnings)
      EXPECT_EQ(w.find("not in equilibrium"), std::string::npos) << n << ": " << w;
  // seed 002 Table 2: peak q rises with the confining stress
  EXPECT_LT(lo.peak_deviatoric_stress, mid.peak_deviatoric_stress);
  EXPECT_LT(mid.peak_deviatoric_stress, hi.peak_deviatoric_stress);
  // Table 3: rises with friction, falls with porosity
  EXPECT_GT(by["friction 0.6"].peak_deviatoric_stress, 1.15 * mid.peak_deviatoric_stress);
  EXPECT_GT(by["loose (prep 1.0)"].porosity_consolidated, mid.porosity_consolidated + 0.01);
  EXPECT_LT(by["loose (prep 1.0)"].peak_deviatoric_stress, mid.peak_deviatoric_stress);
  // dense spheres dilate after a short contraction (volumetric strain < 0 at the end, FORMAT.md sign)
  EXPECT_LT(mid.curve.back().volumetric_strain, mid.curve.front().volumetric_strain);
  // bonds: created between touching pairs, some break, the sample is stronger
  const TriaxialResult& b = by["bonded"];
  EXPECT_GT(b.bonds_created, 500u);
  EXPECT_GT(b.bonds_broken, 0u);
  EXPECT_GT(b.peak_deviatoric_stress, 1.2 * mid.peak_deviatoric_stress);
  // cemented samples are brittle: the peak comes early and q softens after it as bonds break
  EXPECT_LT(b.axial_strain_at_peak, mid.axial_strain_at_peak);
  EXPECT_LT(b.residual_deviatoric_stress, 0.8 * b.peak_deviatoric_stress);
  // Mohr-Coulomb envelope of the three peaks: a positive friction angle
  const MohrCoulombFit f = fit_mohr_coulomb({lo.confining_stress, mid.confining_stress, hi.confining_stress},
                                            {lo.peak_deviatoric_stress, mid.peak_deviatoric_stress,
                                             hi.peak_deviatoric_stress});
  std::printf("  Mohr-Coulomb of the dense tiny samples: c = %.0f Pa, phi = %.1f deg\n", f.c_pa, f.phi_deg);
  EXPECT_GT(f.phi_deg, 5.0);
  EXPECT_LT(f.phi_deg, 45.0) << "friction 0.25 spheres without rolling resistance stay well below 52 deg";
}

TEST(Triaxial, ResultFileRoundTrip) {
  TriaxialResult r;
  r.ok = true;
  r.confining_stress = 6250;
  r.peak_deviatoric_stress = 40100;
  r.porosity_core = NAN;
  r.warnings = {"a warning"};
  r.metrics["inertial_number"] = 1e-3;
  TriaxialPoint p;
  p.axial_strain = 0.01;
  p.deviatoric_stress = 2e4;
  p.volumetric_strain = -1e-3;
  r.curve = {p, p};
  const std::string path = (std::filesystem::temp_directory_path() / "regolith_triaxial_result_test.yaml").string();
  write_triaxial_result_yaml(r, path);
  const TriaxialResult q = read_triaxial_result_yaml(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(q.ok);
  EXPECT_EQ(q.peak_deviatoric_stress, 40100);
  EXPECT_TRUE(std::isnan(q.porosity_core));
  ASSERT_EQ(q.curve.size(), 2u);
  EXPECT_EQ(q.curve[1].volumetric_strain, -1e-3);
  EXPECT_EQ(q.warnings.at(0), "a warning");
  EXPECT_EQ(q.metrics.at("inertial_number"), 1e-3);
}

// A fixed seed (and thread count) gives bit-identical results, in this process as in the tool's;
// another seed gives another packing.
TEST(Triaxial, FixedSeedIsBitIdentical) {
  TriaxialConfig c = tiny();
  c.diameter = 0.035;  // ~300 spheres, 1 % strain: about a second each
  c.height = 0.07;
  c.max_axial_strain = 0.01;
  c.residual_strain_window = 0.004;
  const TriaxialResult a = run_triaxial(c), b = run_triaxial(c);
  ASSERT_TRUE(a.ok) << a.error;
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_EQ(a.peak_deviatoric_stress, b.peak_deviatoric_stress);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.curve.size(), b.curve.size());
  EXPECT_EQ(a.curve.back().volumetric_strain, b.curve.back().volumetric_strain);
  c.seed = 2;
  const TriaxialResult d = run_triaxial(c);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_NE(d.peak_deviatoric_stress, a.peak_deviatoric_stress);
}
