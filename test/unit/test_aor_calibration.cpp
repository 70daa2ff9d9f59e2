// The angle-of-repose calibration pipeline (calibration/aor_calibration) with a fake runner: the
// "simulation" is a known function of the parameters the pipeline set through
// AorConfig::set_parameter (seed 000 eq. 2 or seed 001 eq. 25, plus seeded noise), so the
// pipeline logic is tested in milliseconds: design sizes, the fit and its R^2, the inverse answer,
// the confirmation run at the answer, the material YAML round trip and the named errors.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "calibration/aor_calibration.hpp"
#include "calibration/random.hpp"

using namespace regolith;
using namespace regolith::calibration;
namespace fs = std::filesystem;

namespace {

double equation2(double mu1, double mu2) { return 103.0 * mu1 + 25.4762 * mu2 + 0.2619; }

// Seed 001 eq. 25 in [0,1] codes of Table 5's ranges.
double equation25(const AorConfig& c) {
  const double x1 = (c.particle_particle.friction - 0.2) / 0.3;
  const double x2 = (c.particle_particle.adhesive_distance - 0.0005) / 0.001;
  const double x3 = (c.particle_particle.adhesive_force_fraction - 0.1) / 0.3;
  const double x5 = (c.particle_particle.rolling_friction - 0.2) / 0.6;
  return 30.1 + 22.1 * x1 + 7.2 * x2 + 5.9 * x3 + 5.4 * x5 + 13 * x1 * x5 - 17.3 * x1 * x1;
}

// A runner that records every batch it was given and answers with f(config) + noise.
struct FakeRunner {
  std::function<double(const AorConfig&)> f;
  double noise = 0.0;
  std::set<std::size_t> fail;  // indices (over all calls) that fail
  std::vector<std::vector<AorConfig>> batches;
  std::size_t calls_total = 0;
  Rng rng{7};

  AorBatchRunner runner() {
    return [this](const std::vector<AorConfig>& configs, const AorBatchProgressFn& progress) {
      batches.push_back(configs);
      std::vector<AorResult> out;
      for (std::size_t i = 0; i < configs.size(); ++i) {
        AorProgress p;
        p.phase = "discharge";
        p.fraction_done = 0.5;
        if (progress) progress(i, p);
        AorResult r;
        if (fail.count(calls_total++)) {
          r.ok = false;
          r.error = "SimulationError: fake instability";
        } else {
          r.ok = true;
          r.angle_deg = f(configs[i]) + noise * rng.normal();
          r.angle_std_deg = 0.8;
          r.particles = configs[i].particles;
        }
        out.push_back(r);
      }
      return out;
    };
  }
};

AorConfig seed000_base() {
  AorConfig c;
  c.method = "cylinder_lift";
  c.particles = 200;
  c.contact.rolling = "linear_spring_limit";  // so rolling_friction is read
  return c;
}

AorCalibrationOptions seed000_options() {
  AorCalibrationOptions o;
  o.design = "factorial";
  o.parameters = {{"friction", 0.2, 0.5}, {"rolling_friction", 0.01, 0.15}};
  o.levels = 3;
  o.target_angle_deg = 40.9;
  o.target_std_deg = 1.17;
  o.base = seed000_base();
  return o;
}

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("regolith_test_aor_calibration_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string error_of(const AorCalibrationOptions& o, FakeRunner& fake) {
  AorCalibrationCallbacks cb;
  cb.runner = fake.runner();
  try {
    run_aor_calibration(o, cb);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(AorCalibration, Seed000FactorialLinearInverseConfirmAndMaterial) {
  FakeRunner fake;
  fake.f = [](const AorConfig& c) { return equation2(c.particle_particle.friction, c.particle_particle.rolling_friction); };
  fake.noise = 0.3;
  const fs::path dir = temp_dir("seed000");
  AorCalibrationOptions o = seed000_options();
  o.output_dir = (dir / "out").string();
  o.material_yaml = (dir / "materials" / "fjs1.yaml").string();
  o.material_name = "fjs1_calibrated";

  std::set<std::string> phases;
  int on_run_calls = 0;
  double last_fraction = -1;
  bool fractions_in_range = true;
  AorCalibrationCallbacks cb;
  cb.runner = fake.runner();
  cb.progress = [&](const CalibrationProgress& p) {
    phases.insert(p.phase);
    fractions_in_range = fractions_in_range && p.fraction_done >= 0 && p.fraction_done <= 1;
    last_fraction = p.fraction_done;
  };
  cb.on_run = [&](const std::string&, const std::vector<double>& values, const AorConfig&, const AorResult&) {
    EXPECT_EQ(values.size(), 2u);
    ++on_run_calls;
  };
  const AorCalibrationResult r = run_aor_calibration(o, cb);

  // Design: 3x3 = 9 runs in one batch, then the confirmation batch of one run.
  ASSERT_EQ(fake.batches.size(), 2u);
  EXPECT_EQ(fake.batches[0].size(), 9u);
  EXPECT_EQ(r.runs.size(), 9u);
  EXPECT_EQ(r.points.rows(), 9);
  EXPECT_EQ(r.run_ids.front(), "run_000");
  std::set<std::pair<double, double>> grid;
  std::set<long> mu1_levels;
  for (const AorConfig& c : fake.batches[0]) {
    grid.insert({c.particle_particle.friction, c.particle_particle.rolling_friction});
    mu1_levels.insert(std::lround(c.particle_particle.friction * 1000));
    EXPECT_EQ(c.method, "cylinder_lift");
    EXPECT_EQ(c.particles, 200u);
    EXPECT_NE(c.output_dir.find("runs"), std::string::npos);
  }
  EXPECT_EQ(grid.size(), 9u);
  EXPECT_EQ(mu1_levels, (std::set<long>{200, 350, 500}));

  // Response model: MLR in physical units like seed 000 eq. 2.
  EXPECT_EQ(r.model_kind, "linear");
  EXPECT_EQ(r.model.coding(), Coding::Physical);
  EXPECT_GT(r.r_squared, 0.98);
  EXPECT_NEAR(r.model.coefficient("x1"), 103.0, 8.0);
  EXPECT_NEAR(r.model.coefficient("x2"), 25.48, 15.0);
  EXPECT_EQ(r.predicted.size(), 9);

  // Inverse: predicted within the target std, uncertainty box around the answer.
  EXPECT_TRUE(r.inverse.reachable) << r.inverse.message;
  EXPECT_LE(std::abs(r.inverse.predicted[0] - 40.9), 1.17);
  ASSERT_EQ(r.answer().size(), 2u);
  EXPECT_GE(r.answer()[0], 0.2);
  EXPECT_LE(r.answer()[0], 0.5);
  EXPECT_LE(r.inverse.lower[0], r.answer()[0]);
  EXPECT_GE(r.inverse.upper[0], r.answer()[0]);
  EXPECT_LT(r.inverse.upper[0] - r.inverse.lower[0], 0.1);  // mu1 is well determined

  // Confirmation: one run at the answer, and the true function is within the std there.
  ASSERT_EQ(fake.batches[1].size(), 1u);
  const AorConfig& conf = fake.batches[1][0];
  EXPECT_DOUBLE_EQ(conf.particle_particle.friction, r.answer()[0]);
  EXPECT_DOUBLE_EQ(conf.particle_particle.rolling_friction, r.answer()[1]);
  EXPECT_TRUE(r.confirmed);
  EXPECT_NEAR(r.confirmed_angle_deg, equation2(r.answer()[0], r.answer()[1]), 1.5);
  EXPECT_TRUE(r.within_target_std) << r.summary();
  EXPECT_EQ(on_run_calls, 10);
  EXPECT_TRUE(phases.count("design") && phases.count("run") && phases.count("fit") && phases.count("inverse") &&
              phases.count("confirm") && phases.count("write") && phases.count("done"));
  EXPECT_TRUE(fractions_in_range);
  EXPECT_DOUBLE_EQ(last_fraction, 1.0);

  // Files: runs.csv (header + 9 rows), the material YAML and its copy in output_dir.
  ASSERT_TRUE(fs::exists(r.runs_csv));
  std::ifstream csv(r.runs_csv);
  std::string line;
  int lines = 0;
  std::getline(csv, line);
  EXPECT_EQ(line, "run,friction,rolling_friction,angle_deg,angle_std_deg,ok,predicted_deg");
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 9);
  EXPECT_EQ(r.material_yaml, o.material_yaml);
  ASSERT_TRUE(fs::exists(o.material_yaml));
  EXPECT_TRUE(fs::exists(dir / "out" / "material.yaml"));

  // Re-loadable, and it carries the calibrated values into another config.
  const MaterialFile m = read_material_yaml(o.material_yaml);
  EXPECT_EQ(m.material.name, "fjs1_calibrated");
  EXPECT_DOUBLE_EQ(m.particle_particle.friction, r.answer()[0]);
  EXPECT_DOUBLE_EQ(m.particle_particle.rolling_friction, r.answer()[1]);
  EXPECT_EQ(m.contact.rolling, "linear_spring_limit");
  ASSERT_EQ(m.calibrated.count("friction"), 1u);
  EXPECT_DOUBLE_EQ(m.calibrated.at("friction"), r.answer()[0]);
  EXPECT_NE(m.calibration_yaml.find("r_squared"), std::string::npos);
  EXPECT_NE(m.calibration_yaml.find("within_target_std: true"), std::string::npos);
  // The file names its companions relative to its own folder (dir/materials -> dir/out), never
  // with the machine's absolute path.
  const YAML::Node cal = YAML::LoadFile(o.material_yaml)["calibration"];
  EXPECT_EQ(cal["runs_csv"].as<std::string>(), "../out/runs.csv");
  EXPECT_TRUE(fs::equivalent(fs::path(o.material_yaml).parent_path() / cal["runs_csv"].as<std::string>(), r.runs_csv));
  EXPECT_EQ(cal["aor_config"].as<std::string>(), "../out/calibrated_aor.yaml");
  {
    std::ifstream in(o.material_yaml);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find(dir.string()), std::string::npos) << text;
  }
  AorConfig other;
  m.apply_to(other);
  EXPECT_DOUBLE_EQ(other.particle_particle.friction, r.answer()[0]);
  EXPECT_DOUBLE_EQ(other.d50, r.calibrated.d50);
  EXPECT_EQ(other.material.name, "fjs1_calibrated");
  EXPECT_NE(r.summary().find("within target std"), std::string::npos);
}

TEST(AorCalibration, Seed001MorrisStepwise) {
  FakeRunner fake;
  fake.f = equation25;
  fake.noise = 0.2;
  AorCalibrationOptions o;
  o.design = "morris";
  o.parameters = {{"friction", 0.2, 0.5},       {"adhesive_distance", 0.0005, 0.0015},
                  {"adhesive_force_fraction", 0.1, 0.4}, {"restitution", 0.1, 0.4},
                  {"rolling_friction", 0.2, 0.8}, {"tangential_stiffness_ratio", 0.2, 1.0}};
  o.target_angle_deg = 40.0;
  o.target_std_deg = 1.0;
  o.base = seed000_base();
  o.base.contact.tangential = "linear_coulomb";  // reads tangential_stiffness_ratio
  o.base.contact.adhesion = "distance_fraction";
  o.output_dir = temp_dir("morris").string();
  AorCalibrationCallbacks cb;
  cb.runner = fake.runner();
  const AorCalibrationResult r = run_aor_calibration(o, cb);

  ASSERT_EQ(fake.batches.size(), 2u);
  EXPECT_EQ(fake.batches[0].size(), 49u);  // 7 trajectories x (6 + 1)
  EXPECT_EQ(r.model_kind, "stepwise");
  EXPECT_EQ(r.model.coding(), Coding::Unit);
  EXPECT_GT(r.r_squared, 0.95);
  EXPECT_TRUE(r.model.has_term("x1"));
  EXPECT_TRUE(r.model.has_term("x5"));
  EXPECT_FALSE(r.model.has_term("x6"));
  ASSERT_TRUE(r.has_morris);
  ASSERT_EQ(r.morris.factors.size(), 6u);
  EXPECT_GT(r.morris.factor("friction").mu_star, 5.0);
  EXPECT_GT(r.morris.factor("rolling_friction").mu_star, 5.0);
  EXPECT_LT(r.morris.factor("tangential_stiffness_ratio").mu_star, 2.0);  // noise only
  EXPECT_TRUE(r.inverse.reachable) << r.inverse.message;
  EXPECT_TRUE(r.within_target_std) << r.summary();
  // The Morris measures travel in the material file (for scripts/plot_calibration.py).
  const MaterialFile m = read_material_yaml(r.material_yaml);
  EXPECT_NE(m.calibration_yaml.find("mu_star"), std::string::npos);
  EXPECT_EQ(m.contact.adhesion, "distance_fraction");
}

TEST(AorCalibration, LatinHypercubeSizeAndSkippedConfirmation) {
  FakeRunner fake;
  fake.f = [](const AorConfig& c) { return equation2(c.particle_particle.friction, c.particle_particle.rolling_friction); };
  AorCalibrationOptions o = seed000_options();
  o.design = "lhs";
  o.runs = 12;
  o.confirm = false;
  AorCalibrationCallbacks cb;
  cb.runner = fake.runner();
  const AorCalibrationResult r = run_aor_calibration(o, cb);
  ASSERT_EQ(fake.batches.size(), 1u);  // no confirmation batch
  EXPECT_EQ(fake.batches[0].size(), 12u);
  EXPECT_EQ(r.model_kind, "stepwise");
  EXPECT_GT(r.r_squared, 0.999);
  EXPECT_FALSE(r.confirmed);
  EXPECT_EQ(r.within_target_std, r.inverse.reachable);
  EXPECT_TRUE(r.material_yaml.empty());
}

TEST(AorCalibration, RecordingSetGivesTargetAndGravity) {
  const fs::path dir = temp_dir("recset");
  {
    std::ofstream m(dir / "manifest.yaml");
    m << "material: test simulant\nsource: unit test\nrecordings:\n"
      << "  - id: triax\n    test: triaxial\n    conditions: {confining_stress_pa: 6250, gravity_m_s2: 9.81}\n"
      << "    measured: {peak_deviatoric_stress_pa: 40100}\n"
      << "  - id: aor-moon\n    test: angle_of_repose\n"
      << "    conditions: {gravity_m_s2: 1.62, method: cylinder_lift}\n"
      << "    measured: {angle_of_repose_deg: 38.0, angle_of_repose_deg_std: 0.8}\n";
  }
  FakeRunner fake;
  fake.f = [](const AorConfig& c) { return equation2(c.particle_particle.friction, c.particle_particle.rolling_friction); };
  AorCalibrationOptions o = seed000_options();
  o.base.method = "funnel";
  o.target_angle_deg = std::nan("");  // the set gives it
  o.target_std_deg = std::nan("");
  o.recording_set = dir.string();
  AorCalibrationCallbacks cb;
  cb.runner = fake.runner();
  const AorCalibrationResult r = run_aor_calibration(o, cb);
  EXPECT_DOUBLE_EQ(r.target.value, 38.0);
  EXPECT_DOUBLE_EQ(r.target.std, 0.8);
  EXPECT_NE(r.target_source.find("#aor-moon"), std::string::npos) << r.target_source;
  EXPECT_DOUBLE_EQ(r.gravity, 1.62);
  for (const auto& batch : fake.batches)
    for (const AorConfig& c : batch) {
      EXPECT_DOUBLE_EQ(c.gravity, 1.62);
      EXPECT_EQ(c.method, "cylinder_lift");
    }
  EXPECT_LE(std::abs(r.inverse.predicted[0] - 38.0), 0.8);

  // keep_base_method: the request's method stays, with a warning.
  FakeRunner fake2;
  fake2.f = fake.f;
  o.keep_base_method = true;
  cb.runner = fake2.runner();
  const AorCalibrationResult k = run_aor_calibration(o, cb);
  EXPECT_EQ(fake2.batches[0][0].method, "funnel");
  bool warned = false;
  for (const auto& w : k.warnings) warned = warned || w.find("differs") != std::string::npos;
  EXPECT_TRUE(warned);

  // The shipped FJS-1 set (relative to the package root, the tests' working directory; a missing
  // set fails): 40.9 +- 1.17 deg at 1 g, funnel, the numbers of seed 000 section 2.2.
  const fs::path shipped = fs::path("data") / "recordings" / "fjs1-aor";
  ASSERT_TRUE(fs::exists(shipped / "manifest.yaml")) << "missing " << shipped.string() << "/manifest.yaml";
  AorCalibrationOptions f = seed000_options();
  f.recording_set = shipped.string();
  const AorTarget t = resolve_aor_target(f);
  EXPECT_DOUBLE_EQ(t.target.value, 40.9);
  EXPECT_DOUBLE_EQ(t.target.std, 1.17);
  EXPECT_DOUBLE_EQ(t.base.gravity, 9.81);
  EXPECT_EQ(t.base.method, "funnel");
}

TEST(AorCalibration, BadOptionsAreNamedAndNothingRuns) {
  FakeRunner fake;
  fake.f = [](const AorConfig&) { return 30.0; };
  auto expect_error = [&](AorCalibrationOptions o, const std::string& needle) {
    const std::string e = error_of(o, fake);
    EXPECT_NE(e.find(needle), std::string::npos) << "expected '" << needle << "' in: " << e;
  };
  AorCalibrationOptions o = seed000_options();
  o.parameters[0].name = "frction";
  expect_error(o, "parameters[0] 'frction': unknown parameter");
  o = seed000_options();
  o.parameters[0] = {"friction", 0.5, 0.2};
  expect_error(o, "parameters[0] 'friction': lo (0.5) > hi (0.2)");
  o = seed000_options();
  o.parameters[1].hi = std::nan("");
  expect_error(o, "parameters[1] 'rolling_friction'.hi: not finite");
  o = seed000_options();
  o.parameters.clear();
  expect_error(o, "parameters: empty");
  o = seed000_options();
  o.parameters[1].name = "";
  expect_error(o, "parameters[1].name: empty");
  o = seed000_options();
  o.parameters[1].name = "friction";
  expect_error(o, "given twice");
  o = seed000_options();
  o.target_angle_deg = std::nan("");
  expect_error(o, "target_angle_deg");
  o = seed000_options();
  o.target_std_deg = 0;
  expect_error(o, "target_std_deg");
  o = seed000_options();
  o.recording_set = "/nonexistent/recordings/set";
  expect_error(o, "recording_set: '/nonexistent/recordings/set' not found");
  o = seed000_options();
  o.base.contact.rolling = "none";
  expect_error(o, "parameters[1] 'rolling_friction': the contact model does not read it (rolling: none)");
  o = seed000_options();
  o.design = "sobol";
  expect_error(o, "design: 'sobol'");
  o = seed000_options();
  o.design = "morris";
  o.levels = 5;
  expect_error(o, "levels: 5");
  o = seed000_options();
  o.model = "cubic";
  expect_error(o, "model: 'cubic'");
  o = seed000_options();
  o.parameters[0] = {"friction", -0.5, 0.2};
  expect_error(o, "parameters[0] 'friction'.lo = -0.5 rejected");
  EXPECT_TRUE(fake.batches.empty()) << "a bad request must not start simulations";

  // A set with no angle_of_repose recording: named, still before any run.
  const fs::path dir = temp_dir("triax_only");
  {
    std::ofstream m(dir / "manifest.yaml");
    m << "material: x\nrecordings:\n  - id: t1\n    test: triaxial\n"
      << "    conditions: {confining_stress_pa: 6250, gravity_m_s2: 9.81}\n"
      << "    measured: {peak_deviatoric_stress_pa: 40100}\n";
  }
  o = seed000_options();
  o.recording_set = dir.string();
  expect_error(o, "has no angle_of_repose recording");
  o.recording_id = "nope";
  expect_error(o, "recording_id: 'nope'");
  EXPECT_TRUE(fake.batches.empty());
}

TEST(AorCalibration, FailedRunsAreDroppedOrReported) {
  FakeRunner fake;
  fake.f = [](const AorConfig& c) { return equation2(c.particle_particle.friction, c.particle_particle.rolling_friction); };
  fake.fail = {4};
  AorCalibrationCallbacks cb;
  cb.runner = fake.runner();
  const AorCalibrationResult r = run_aor_calibration(seed000_options(), cb);
  EXPECT_EQ(r.failed_runs, 1);
  EXPECT_TRUE(std::isnan(r.angles[4]));
  EXPECT_EQ(r.model.statistics.runs, 8);
  bool named = false;
  for (const auto& w : r.warnings) named = named || w.find("run_004") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_TRUE(r.within_target_std);

  FakeRunner all;
  all.f = fake.f;
  for (std::size_t i = 0; i < 9; ++i) all.fail.insert(i);
  const std::string e = error_of(seed000_options(), all);
  EXPECT_NE(e.find("only 0 of 9 runs gave an angle"), std::string::npos) << e;
  EXPECT_NE(e.find("fake instability"), std::string::npos) << e;
}

TEST(AorCalibration, UnreachableTargetIsFlagged) {
  FakeRunner fake;
  fake.f = [](const AorConfig& c) { return equation2(c.particle_particle.friction, c.particle_particle.rolling_friction); };
  AorCalibrationOptions o = seed000_options();
  o.target_angle_deg = 80;
  AorCalibrationCallbacks cb;
  cb.runner = fake.runner();
  const AorCalibrationResult r = run_aor_calibration(o, cb);
  EXPECT_FALSE(r.inverse.reachable);
  EXPECT_FALSE(r.within_target_std);
  EXPECT_NEAR(r.answer()[0], 0.5, 1e-6);  // the corner of largest angle
  EXPECT_NEAR(r.answer()[1], 0.15, 1e-6);
  EXPECT_NE(r.summary().find("NOT within"), std::string::npos);
}

TEST(AorCalibration, MaterialYamlErrorsNameFileAndKey) {
  const fs::path dir = temp_dir("yaml");
  EXPECT_THROW(read_material_yaml((dir / "missing.yaml").string()), std::runtime_error);
  const std::string bad = (dir / "bad.yaml").string();
  {
    std::ofstream f(bad);
    f << "material: {name: x, youngs_modulus: 1e7, poisson_ratio: 0.3}\nparticle_particle: {friction: 0.4}\n";
  }
  try {
    read_material_yaml(bad);
    FAIL() << "missing density accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("material.density"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(bad);
    f << "material: {name: x, density: 2500, youngs_modulus: 1e7, poisson_ratio: 0.3}\n"
      << "particle_particle: {friction: -1}\n";
  }
  try {
    read_material_yaml(bad);
    FAIL() << "negative friction accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("particle_particle.friction"), std::string::npos) << e.what();
  }
}

// A clump calibration's material file names its shape file relative to itself, so that the file
// can move with its folder and a bed (terrain/calibrated_material) and a calibration read the same
// shape from it.
TEST(AorCalibration, MaterialFileNamesItsClumpShapeRelativeToItself) {
  const fs::path dir = fs::temp_directory_path() / ("regolith_test_aor_shape_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "materials");
  AorCalibrationResult r;
  r.calibrated = AorConfig::load("config/protocols/aor_seed000.yaml");
  ASSERT_NE(r.calibrated.shape, "sphere");
  const std::string file = (dir / "materials" / "m.yaml").string();
  write_material_yaml(file, r, "fjs1_clumps");
  const std::string written = YAML::LoadFile(file)["particles"]["shape"].as<std::string>();
  EXPECT_FALSE(fs::path(written).is_absolute()) << written;
  EXPECT_TRUE(fs::equivalent(dir / "materials" / written, "config/clumps/fjs1_mix.yaml")) << written;
  const MaterialFile m = read_material_yaml(file);
  EXPECT_TRUE(fs::equivalent(m.shape, "config/clumps/fjs1_mix.yaml")) << m.shape;
  AorConfig again;
  m.apply_to(again);
  EXPECT_TRUE(fs::equivalent(again.shape_path(), "config/clumps/fjs1_mix.yaml")) << again.shape;
  fs::remove_all(dir);
}
