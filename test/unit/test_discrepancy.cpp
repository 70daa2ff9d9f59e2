// The mismatch analysis' pieces against independent values: the chi-square tail (tabulated
// quantiles), the curve observables of an analytic curve, the candidate library's errors, the
// recording reader's errors as the analysis reports them, the concealed-set generator's pair.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "discrepancy/analysis.hpp"
#include "discrepancy/candidates.hpp"
#include "discrepancy/conceal.hpp"
#include "discrepancy/observables.hpp"

using namespace regolith;
using namespace regolith::discrepancy;
namespace fs = std::filesystem;

TEST(Discrepancy, ChiSquareTailMatchesTables) {
  // 95 % and 99 % quantiles of the chi-square distribution (any statistics table)
  EXPECT_NEAR(chi_square_p_value(3.841, 1), 0.05, 2e-4);
  EXPECT_NEAR(chi_square_p_value(18.307, 10), 0.05, 2e-4);
  EXPECT_NEAR(chi_square_p_value(23.209, 10), 0.01, 1e-4);
  EXPECT_NEAR(chi_square_p_value(2.0, 2), std::exp(-1.0), 1e-10);  // dof 2: exp(-x/2)
  EXPECT_NEAR(chi_square_p_value(67.505, 50), 0.05, 3e-4);
  EXPECT_DOUBLE_EQ(chi_square_p_value(0, 5), 1.0);
}

TEST(Discrepancy, CurveObservablesOfAnAnalyticCurve) {
  // q = 100 kPa tanh(eps / 0.01) up to eps 0.03, then linear softening to 80 kPa at 0.06;
  // ev = -0.5 eps.
  std::vector<double> e, q, v;
  for (int i = 0; i <= 600; ++i) {
    const double x = i * 1e-4;
    e.push_back(x);
    const double qp = 1e5 * std::tanh(0.03 / 0.01);
    q.push_back(x <= 0.03 ? 1e5 * std::tanh(x / 0.01) : qp - (qp - 8e4) * (x - 0.03) / 0.03);
    v.push_back(-0.5 * x);
  }
  const auto f = curve_observables(e, q, v, 0.02);
  const double qp = 1e5 * std::tanh(3.0);
  EXPECT_NEAR(f.at("peak_deviatoric_stress_pa"), qp, 1e-6 * qp);
  EXPECT_NEAR(f.at("axial_strain_at_peak"), 0.03, 1e-9);
  // E50: tanh(x/0.01) = qp / 2e5 -> x = 0.01 atanh(qp / 2e5)
  const double x50 = 0.01 * std::atanh(qp / 2e5);
  EXPECT_NEAR(f.at("secant_modulus_pa"), 0.5 * qp / x50, 1e-3 * qp / x50);
  // residual: mean of the line over [0.04, 0.06] = its value at 0.05
  const double q05 = qp - (qp - 8e4) * (0.02 / 0.03);
  EXPECT_NEAR(f.at("residual_deviatoric_stress_pa"), q05, 1e-3 * q05);
  // (the window holds 200 or 201 grid points, as the rounding of 0.06 - 0.02 falls: half a step)
  EXPECT_NEAR(f.at("volumetric_strain_end"), -0.025, 3e-5);
}

TEST(Discrepancy, CandidateLibraryIsOneTable) {
  const std::vector<std::string> expected = {"adhesion",          "rolling_resistance", "cementation",
                                             "clumps",            "size_distribution",  "boundary_friction",
                                             "stiffness_law",     "stiffness",          "damping"};
  ASSERT_EQ(candidate_library().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(candidate_library()[i].name, expected[i]);
  EXPECT_EQ(find_candidate("frobnication"), nullptr);
  // switching on changes the configuration the way the entry says
  TriaxialConfig c;
  find_candidate("rolling_resistance")->apply_triaxial(c, 0.3);
  EXPECT_EQ(c.contact.rolling, "epsd2");
  EXPECT_DOUBLE_EQ(c.particle_particle.rolling_friction, 0.3);
  TriaxialConfig a;
  find_candidate("adhesion")->apply_triaxial(a, 2.0);
  EXPECT_EQ(a.contact.adhesion, "jkr");  // the default normal law is Hertz
  EXPECT_DOUBLE_EQ(a.particle_particle.surface_energy, 2.0);
  TriaxialConfig b;
  find_candidate("cementation")->apply_triaxial(b, 5e3);
  EXPECT_TRUE(b.bonded());
  EXPECT_DOUBLE_EQ(b.bond.normal_strength, 5e3);
  EXPECT_FALSE(find_candidate("clumps")->unavailable(c).empty());  // spheres only in the triaxial cell
  EXPECT_FALSE(find_candidate("rolling_resistance")->unavailable(c).empty());  // already on in c
}

TEST(Discrepancy, UnknownMechanismIsNamed) {
  AnalysisOptions o;
  o.recording_set = "data/recordings/qhe-triaxial";
  o.candidates = {"rolling_resistance", "magic_glue"};
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("candidates[1]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("magic_glue"), std::string::npos) << e.what();
  }
}

namespace {
fs::path write_set(const std::string& name, const std::string& manifest) {
  const fs::path d = fs::temp_directory_path() / ("regolith_discrepancy_" + name);
  fs::create_directories(d);
  std::ofstream(d / "manifest.yaml") << manifest;
  return d;
}
}  // namespace

TEST(Discrepancy, UntestableRecordingNamesFileLineAndKey) {
  // a negative confining stress the reader refuses, and a sample the protocol cannot hold
  const fs::path d = write_set("untestable", "material: x\nrecordings:\n"
                                             "  - id: a\n    test: triaxial\n"
                                             "    conditions: {confining_stress_pa: 5000, gravity_m_s2: 9.81, sample_height_m: 0.01,"
                                             " sample_diameter_m: 0.004}\n"
                                             "    measured: {peak_deviatoric_stress_pa: 20000}\n");
  const RecordingSet set = load_recording_set(d.string());
  try {
    resolve_targets(set, TriaxialConfig(), TargetOptions());
    FAIL() << "no error";
  } catch (const RecordingError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "sample_height_m");
    EXPECT_NE(std::string(e.what()).find("manifest.yaml"), std::string::npos) << e.what();
  }
  // a set without a triaxial recording
  const fs::path d2 = write_set("no_triaxial", "material: x\nrecordings:\n"
                                               "  - id: a\n    test: angle_of_repose\n"
                                               "    conditions: {gravity_m_s2: 9.81}\n    measured: {angle_of_repose_deg: 35}\n");
  EXPECT_THROW(resolve_targets(load_recording_set(d2.string()), TriaxialConfig(), TargetOptions()), RecordingError);
}

TEST(Discrepancy, MeasuredNoiseFromStdSeriesOrAssumption) {
  const fs::path d = write_set("noise", "material: x\nrecordings:\n"
                                        "  - id: a\n    test: triaxial\n"
                                        "    conditions: {confining_stress_pa: 10000, gravity_m_s2: 0}\n"
                                        "    measured: {peak_deviatoric_stress_pa: 20000, peak_deviatoric_stress_pa_std: 800,"
                                        " residual_deviatoric_stress_pa: 15000}\n");
  const auto t = resolve_targets(load_recording_set(d.string()), TriaxialConfig(), TargetOptions());
  ASSERT_EQ(t.size(), 1u);
  EXPECT_DOUBLE_EQ(t[0].measured_std.at("peak_deviatoric_stress_pa"), 800);
  EXPECT_EQ(t[0].std_source.at("peak_deviatoric_stress_pa"), "recording");
  EXPECT_DOUBLE_EQ(t[0].measured_std.at("residual_deviatoric_stress_pa"), 0.05 * 15000);
  EXPECT_DOUBLE_EQ(t[0].config.confining_stress, 10000);
}

TEST(Discrepancy, BadBaselineMaterialIsNamed) {
  const fs::path d = write_set("material", "material: x\nrecordings:\n"
                                           "  - id: a\n    test: triaxial\n"
                                           "    conditions: {confining_stress_pa: 10000, gravity_m_s2: 0}\n"
                                           "    measured: {peak_deviatoric_stress_pa: 20000}\n");
  AnalysisOptions o;
  o.recording_set = d.string();
  o.baseline_material = (d / "no_such_material.yaml").string();
  try {
    analyse_triaxial(o);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_material.yaml"), std::string::npos) << e.what();
  }
  // a material file with a key missing: the file and the key are named
  const fs::path m = d / "broken.yaml";
  std::ofstream(m) << "material: {name: x, density: 2600, poisson_ratio: 0.3}\n";
  o.baseline_material = m.string();
  try {
    analyse_triaxial(o);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("youngs_modulus"), std::string::npos) << e.what();
  }
}

// A concealed set with two mechanisms at once ("a+b", as the analysis names a pair): both are
// switched on in every run at their own strengths, the label says so, and a pair naming one
// candidate twice or an unknown member is refused. The runner records the configurations instead
// of simulating them.
TEST(Discrepancy, ConcealedPairSwitchesBothOn) {
  ConcealOptions c;
  c.base.contact.normal = "hertz";
  c.mechanism = "adhesion+rolling_resistance";
  c.strength = 3.0;
  c.second_strength = 0.25;
  c.folder = (fs::temp_directory_path() / "regolith_concealed_pair_unit" / "set").string();
  fs::remove_all(fs::path(c.folder).parent_path());
  std::vector<TriaxialConfig> seen;
  c.runner = [&](const std::vector<TriaxialConfig>& configs, const TriaxialBatchProgressFn&) {
    seen = configs;
    std::vector<TriaxialResult> out(configs.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].ok = true;
      out[i].confining_stress = configs[i].confining_stress;
      out[i].peak_deviatoric_stress = 2 * configs[i].confining_stress;
      out[i].residual_deviatoric_stress = 1.5 * configs[i].confining_stress;
      out[i].axial_strain_at_peak = 0.02;
      out[i].curve = {{0.0, 0.0, 0.0}, {0.02, out[i].peak_deviatoric_stress, 0.001}};
      out[i].particles = 300;
    }
    return out;
  };
  const ConcealResult r = generate_concealed_triaxial(c);
  ASSERT_EQ(seen.size(), 4u);
  for (const TriaxialConfig& t : seen) {
    EXPECT_EQ(t.contact.adhesion, "jkr");
    EXPECT_DOUBLE_EQ(t.particle_particle.surface_energy, 3.0);
    EXPECT_EQ(t.contact.rolling, "epsd2");
    EXPECT_DOUBLE_EQ(t.particle_particle.rolling_friction, 0.25);
  }
  std::ifstream k(r.key_file);
  const std::string key((std::istreambuf_iterator<char>(k)), std::istreambuf_iterator<char>());
  EXPECT_NE(key.find("mechanism: adhesion+rolling_resistance"), std::string::npos) << key;
  EXPECT_NE(key.find("strengths: [3, 0.25]"), std::string::npos) << key;
  const YAML::Node label = YAML::LoadFile(r.key_file);  // a YAML file, the pair's lists included
  ASSERT_EQ(label["parameters"].size(), 2u) << key;
  EXPECT_DOUBLE_EQ(label["strengths"][1].as<double>(), 0.25);
  // the set itself does not name the mechanism
  std::ifstream m(r.manifest);
  const std::string manifest((std::istreambuf_iterator<char>(m)), std::istreambuf_iterator<char>());
  EXPECT_EQ(manifest.find("adhesion"), std::string::npos);
  EXPECT_EQ(manifest.find("rolling"), std::string::npos);
  for (const std::string bad : {"adhesion+adhesion", "adhesion+magic_glue", "adhesion+rolling_resistance+stiffness"}) {
    c.mechanism = bad;
    try {
      generate_concealed_triaxial(c);
      FAIL() << bad << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("mechanism"), std::string::npos) << e.what();
    }
  }
}
