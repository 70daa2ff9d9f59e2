// The angle-of-repose protocol: configuration (YAML, named parameters, errors), tiny runs of the
// DEM test (a pile forms, the run stops on the kinetic-energy criterion, the angle rises with
// friction), the process pool and the batch runner (same angles as in-process runs).
#include "protocols/angle_of_repose.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "protocols/process_batch.hpp"

namespace {

using namespace regolith;
namespace fs = std::filesystem;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "(no exception)";
}

AorConfig parse(const std::string& yaml) { return AorConfig::from_yaml(YAML::Load(yaml), "test.yaml"); }

// --------------------------------------------------------------------------- configuration
TEST(AorConfig, DefaultsAreSeed001) {
  const AorConfig c;
  EXPECT_EQ(c.method, "funnel");
  EXPECT_DOUBLE_EQ(c.d50, 1.5e-3);
  EXPECT_DOUBLE_EQ(c.material.density, 2900);
  EXPECT_DOUBLE_EQ(c.material.youngs_modulus, 45e6);
  EXPECT_DOUBLE_EQ(c.material.poisson_ratio, 0.5);
  EXPECT_DOUBLE_EQ(c.particle_particle.friction, 0.7);
  EXPECT_DOUBLE_EQ(c.particle_wall.friction, 0.7);
  EXPECT_DOUBLE_EQ(c.particle_particle.restitution, 0.2);
  EXPECT_DOUBLE_EQ(c.particle_wall.restitution, 0.3);
  EXPECT_DOUBLE_EQ(c.particle_particle.tangential_stiffness_ratio, 1.0);
  EXPECT_DOUBLE_EQ(c.particle_particle.adhesive_distance, 1e-4);
  EXPECT_DOUBLE_EQ(c.particle_particle.adhesive_force_fraction, 0.2);
  EXPECT_DOUBLE_EQ(c.particle_wall.adhesive_force_fraction, 0.0);
  EXPECT_EQ(c.contact.normal, "hertz");
  EXPECT_EQ(c.contact.tangential, "linear_coulomb");
  EXPECT_EQ(c.contact.rolling, "linear_spring_limit");
  EXPECT_GE(c.particles, 2000u);
  EXPECT_LE(c.particles, 4000u);
  EXPECT_DOUBLE_EQ(c.measure.crop_top_d50, 10);
  EXPECT_DOUBLE_EQ(c.measure.crop_bottom_d50, 10);
  EXPECT_NO_THROW(c.validate());
}

TEST(AorConfig, ShippedYamlIsTheDefaultsAndRoundTrips) {
  const AorConfig shipped = AorConfig::load(std::string(REGOLITH_SOURCE_DIR) + "/config/protocols/aor.yaml");
  EXPECT_EQ(shipped.to_yaml(), AorConfig().to_yaml());
  AorConfig c;
  c.method = "cylinder_lift";
  c.particle_particle.friction = 0.123456789012345678;
  c.d50 = 1.1e-3 / 3;
  c.size_distribution_yaml = "type: uniform\nunits: mm\nmin: 1.2\nmax: 1.8\n";
  c.seed = 987654321987ull;
  c.output_dir = "some dir/with space";
  const AorConfig back = parse(c.to_yaml());
  EXPECT_EQ(back.to_yaml(), c.to_yaml());
  EXPECT_EQ(back.particle_particle.friction, c.particle_particle.friction);  // exact
  EXPECT_EQ(back.d50, c.d50);
  EXPECT_EQ(back.seed, c.seed);
  EXPECT_EQ(back.output_dir, c.output_dir);
  // A partial file keeps the defaults for everything else.
  const AorConfig partial = parse("method: funnel_lifted\nrun: {max_time: 3}\n");
  EXPECT_EQ(partial.method, "funnel_lifted");
  EXPECT_DOUBLE_EQ(partial.max_time, 3);
  EXPECT_DOUBLE_EQ(partial.particle_particle.friction, 0.7);
}

TEST(AorConfig, YamlErrorsNameTheField) {
  EXPECT_NE(message_of([] { parse("run: {max_tme: 3}"); }).find("run.max_tme"), std::string::npos);
  EXPECT_NE(message_of([] { parse("run: {max_tme: 3}"); }).find("unknown key"), std::string::npos);
  EXPECT_NE(message_of([] { parse("run: {max_time: abc}"); }).find("run.max_time"), std::string::npos);
  EXPECT_NE(message_of([] { parse("run: {max_time: .nan}"); }).find("run.max_time: must be a finite"),
            std::string::npos);
  EXPECT_NE(message_of([] { parse("run: {max_time: -1}"); }).find("run.max_time"), std::string::npos);
  EXPECT_NE(message_of([] { parse("particle_particle: {friction: -0.1}"); }).find("particle_particle.friction"),
            std::string::npos);
  EXPECT_NE(message_of([] { parse("particles: {count: 12.5}"); }).find("particles.count"), std::string::npos);
  EXPECT_NE(message_of([] { parse("particles: {count: -5}"); }).find("particles.count"), std::string::npos);
  EXPECT_NE(message_of([] { parse("method: pour"); }).find("method"), std::string::npos);
  EXPECT_NE(message_of([] { parse("geometry: 3"); }).find("geometry: must be a map"), std::string::npos);
  EXPECT_NE(message_of([] { parse("contact: {normal: hooke}"); }).find("contact"), std::string::npos);
  EXPECT_NE(message_of([] { parse("geometry: {funnel_outlet_diameter: 0.002}"); })
                .find("geometry.funnel_outlet_diameter"),
            std::string::npos);
  EXPECT_NE(message_of([] { parse("particles: {shape: /no/such/clump.yaml}"); }).find("particles.shape"),
            std::string::npos);
  const std::string m = message_of([] { parse("material: {poisson_ratio: 0.7}"); });
  EXPECT_NE(m.find("test.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("material.poisson_ratio"), std::string::npos) << m;
}

TEST(AorConfig, SetParameterByName) {
  AorConfig c;
  c.set_parameter("friction", 0.3);
  c.set_parameter("wall_friction", 0.4);
  c.set_parameter("rolling_friction", 0.05);
  c.set_parameter("static_friction", 0.35);
  c.set_parameter("youngs_modulus", 1e7);
  c.set_parameter("particles", 1000);
  c.set_parameter("gravity", 1.62);
  EXPECT_DOUBLE_EQ(c.particle_particle.friction, 0.35);
  EXPECT_DOUBLE_EQ(c.particle_wall.friction, 0.4);
  EXPECT_DOUBLE_EQ(c.particle_particle.rolling_friction, 0.05);
  EXPECT_DOUBLE_EQ(c.material.youngs_modulus, 1e7);
  EXPECT_EQ(c.particles, 1000u);
  EXPECT_DOUBLE_EQ(c.gravity, 1.62);
  for (const auto& n : AorConfig::parameter_names()) EXPECT_NO_THROW(c.get_parameter(n)) << n;
  EXPECT_DOUBLE_EQ(c.get_parameter("wall_friction"), 0.4);

  const std::string unknown = message_of([&] { c.set_parameter("frction", 0.3); });
  EXPECT_NE(unknown.find("unknown parameter 'frction'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("rolling_friction"), std::string::npos) << unknown;  // lists the valid names
  EXPECT_NE(unknown.find("wall_restitution"), std::string::npos) << unknown;
  const std::string nan = message_of([&] { c.set_parameter("friction", std::nan("")); });
  EXPECT_NE(nan.find("friction: must be a finite number"), std::string::npos) << nan;
  const std::string neg = message_of([&] { c.set_parameter("restitution", 1.5); });
  EXPECT_NE(neg.find("particle_particle.restitution"), std::string::npos) << neg;
  EXPECT_DOUBLE_EQ(c.particle_particle.restitution, 0.2);  // a rejected value is not kept
  EXPECT_NE(message_of([&] { c.set_parameter("particles", 10.5); }).find("particles"), std::string::npos);
  EXPECT_NE(message_of([&] { c.set_parameter("d50", 0); }).find("d50"), std::string::npos);
}

TEST(AorConfig, ProgressLinesAndResultFilesRoundTrip) {
  AorProgress p;
  p.phase = "discharge";
  p.simulated_time = 0.125;
  p.kinetic_energy = 1.25e-5;
  p.particles = 2999;
  p.settled = 17;
  p.fraction_done = 0.5;
  const std::string line = format_aor_progress_line(p);
  AorProgress q;
  ASSERT_TRUE(parse_aor_progress_line(line, q)) << line;
  EXPECT_EQ(q.phase, "discharge");
  EXPECT_DOUBLE_EQ(q.simulated_time, 0.125);
  EXPECT_DOUBLE_EQ(q.kinetic_energy, 1.25e-5);
  EXPECT_EQ(q.particles, 2999u);
  EXPECT_EQ(q.settled, 17u);
  EXPECT_FALSE(parse_aor_progress_line("regolith_aor: method funnel", q));
  EXPECT_FALSE(parse_aor_progress_line("PROGRESS phase=x t=abc", q));

  AorResult r;
  r.ok = true;
  r.angle_deg = 1.0 / 3.0 * 100;
  r.angle_std_deg = 2.5;
  r.particles = 1234;
  r.warnings = {"a: b", "quote \" and newline\nhere"};
  r.metrics["angle_of_repose_deg"] = r.angle_deg;
  r.measurement.side_angles_deg = {30.1, 31.7};
  r.measurement.profile = {{0.001, 0.02}, {0.002, 0.019}};
  AorSideFit f;
  f.angle_deg = 30.1;
  f.slope = -0.58;
  r.measurement.sides = {f, f};
  const std::string path = ::testing::TempDir() + "/aor_result_roundtrip.yaml";
  write_aor_result_yaml(r, path);
  const AorResult b = read_aor_result_yaml(path);
  EXPECT_TRUE(b.ok);
  EXPECT_EQ(b.angle_deg, r.angle_deg);
  EXPECT_EQ(b.particles, 1234u);
  EXPECT_EQ(b.warnings, r.warnings);
  EXPECT_EQ(b.metrics.at("angle_of_repose_deg"), r.angle_deg);
  EXPECT_EQ(b.measurement.side_angles_deg, r.measurement.side_angles_deg);
  EXPECT_EQ(b.measurement.profile, r.measurement.profile);
  ASSERT_EQ(b.measurement.sides.size(), 2u);
  EXPECT_DOUBLE_EQ(b.measurement.sides[1].slope, -0.58);
  fs::remove(path);
}

// ---------------------------------------------------------------------------- process pool
TEST(ProcessBatch, StreamsLinesAndReportsExitCodesAndStartFailures) {
  std::vector<ProcessJob> jobs(3);
  jobs[0].argv = {"/bin/sh", "-c", "echo one; echo two >&2; printf 'no newline'; exit 4"};
  jobs[1].argv = {"/nonexistent/regolith_tool"};
  jobs[2].argv = {"/bin/sh", "-c", "echo $REGOLITH_TEST_VAR; kill -9 $$"};
  jobs[2].env = {"REGOLITH_TEST_VAR=from-env"};
  std::map<std::size_t, std::vector<std::string>> out;
  std::map<std::size_t, std::vector<std::string>> err;
  ProcessBatchOptions o;
  o.max_processes = 2;
  const auto res = run_process_batch(
      jobs, o, [&](std::size_t j, const std::string& l) { out[j].push_back(l); },
      [&](std::size_t j, const std::string& l) { err[j].push_back(l); });
  ASSERT_EQ(res.size(), 3u);
  EXPECT_TRUE(res[0].started);
  EXPECT_EQ(res[0].exit_code, 4);
  EXPECT_FALSE(res[0].success());
  EXPECT_EQ(out[0], (std::vector<std::string>{"one", "no newline"}));
  EXPECT_EQ(err[0], (std::vector<std::string>{"two"}));
  EXPECT_NE(res[0].stderr_tail.find("two"), std::string::npos);
  EXPECT_FALSE(res[1].started);
  EXPECT_NE(res[1].error.find("No such file"), std::string::npos) << res[1].error;
  EXPECT_EQ(res[2].signal, 9);
  EXPECT_EQ(out[2], (std::vector<std::string>{"from-env"}));
  EXPECT_NE(res[2].describe().find("signal 9"), std::string::npos);
}

// ---------------------------------------------------------------------------- tiny DEM runs
// 3 mm spheres of a soft (2 MPa) material: a time step of ~65 us, a few seconds per run.
AorConfig tiny_cylinder(double friction, double rolling) {
  AorConfig c;
  c.method = "cylinder_lift";
  c.d50 = 3e-3;
  c.particles = 700;
  c.material.youngs_modulus = 2e6;
  c.cylinder_diameter = 0.024;
  c.cylinder_height = 0.07;
  c.lift_speed = 0.1;
  c.plate_diameter = 0.14;
  for (Interaction* x : {&c.particle_particle, &c.particle_wall}) {
    x->friction = friction;
    x->rolling_friction = rolling;
  }
  c.max_time = 4;
  c.threads = 1;
  c.measure.num_sections = 18;
  c.measure.bin_width_d50 = 0.5;
  return c;
}

struct TinyRun {
  AorResult result;
  std::set<std::string> phases;
  double last_fraction = -1;
  bool fraction_monotonic = true;
  int callbacks = 0;
};

const TinyRun& tiny_run(double friction, double rolling) {
  static std::map<std::pair<double, double>, TinyRun> cache;
  const auto key = std::make_pair(friction, rolling);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  TinyRun r;
  r.result = run_angle_of_repose(tiny_cylinder(friction, rolling), [&](const AorProgress& p) {
    r.phases.insert(p.phase);
    if (p.fraction_done < r.last_fraction) r.fraction_monotonic = false;
    r.last_fraction = p.fraction_done;
    ++r.callbacks;
  });
  return cache.emplace(key, std::move(r)).first->second;
}

bool has_warning(const AorResult& r, const std::string& what) {
  for (const auto& w : r.warnings)
    if (w.find(what) != std::string::npos) return true;
  return false;
}

TEST(AorRun, TinyCylinderLiftFormsAPileAndStopsOnKineticEnergy) {
  const TinyRun& run = tiny_run(0.6, 0.3);
  const AorResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.error;
  std::printf("cylinder_lift mu=0.6 mu_r=0.3: %.2f +- %.2f deg, %zu particles, %.3f s simulated, %llu steps, "
              "%.1f s wall\n",
              r.angle_deg, r.angle_std_deg, r.particles, r.simulated_time, (unsigned long long)r.steps, r.wall_time);
  for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  EXPECT_TRUE(std::isfinite(r.angle_deg));
  EXPECT_GT(r.angle_deg, 15.0);
  EXPECT_LT(r.angle_deg, 60.0);
  EXPECT_EQ(r.metrics.at("terminated_on_ke"), 1.0);
  EXPECT_LT(r.simulated_time, 4.0);
  EXPECT_FALSE(has_warning(r, "max_time"));
  EXPECT_GT(r.particles, 600u);  // nearly all on the plate
  EXPECT_GT(r.measurement.n_sides_fitted, 10);
  // The angle against two quantities computed here from the measurement's own data: the mean of
  // the fitted half-sections (its definition), and a plain least-squares line through the averaged
  // surface profile inside the fit band (a different estimator: no Welsch weights, no per-section
  // fits), which a real heap's slope must agree with to a few degrees.
  double side_sum = 0;
  for (double a : r.measurement.side_angles_deg) side_sum += a;
  ASSERT_FALSE(r.measurement.side_angles_deg.empty());
  EXPECT_NEAR(r.angle_deg, side_sum / double(r.measurement.side_angles_deg.size()), 1e-9);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto& [radius, height] : r.measurement.profile) {
    if (height < r.measurement.fit_z_min_m || height > r.measurement.fit_z_max_m) continue;
    sx += radius;
    sy += height;
    sxx += radius * radius;
    sxy += radius * height;
    ++n;
  }
  ASSERT_GE(n, 3) << "too few profile bins in the fit band";
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double profile_ols_deg = std::atan(-slope) * 180.0 / M_PI;
  std::printf("  profile least squares: %.2f deg over %d bins\n", profile_ols_deg, n);
  EXPECT_NEAR(profile_ols_deg, r.angle_deg, 5.0);
  EXPECT_GT(r.metrics.at("pile_height_m"), 0.01);
  for (const char* ph : {"fill", "settle", "discharge", "rest", "measure"}) EXPECT_TRUE(run.phases.count(ph)) << ph;
  EXPECT_TRUE(run.fraction_monotonic);
  EXPECT_DOUBLE_EQ(run.last_fraction, 1.0);
  EXPECT_GT(run.callbacks, 20);
}

TEST(AorRun, TinyFunnelFormsAPileAndStopsOnKineticEnergy) {
  AorConfig c = tiny_cylinder(0.7, 0.5);
  c.method = "funnel";
  c.funnel_outlet_diameter = 0.021;  // 7 d
  c.funnel_top_diameter = 0.06;
  c.funnel_cone_height = 0.03;
  c.funnel_cylinder_height = 0.0;
  c.funnel_height = 0.035;
  const std::string out = ::testing::TempDir() + "/aor_tiny_funnel";
  fs::remove_all(out);
  c.output_dir = out;
  const AorResult r = run_angle_of_repose(c);
  ASSERT_TRUE(r.ok) << r.error;
  std::printf("funnel mu=0.7 mu_r=0.5: %.2f +- %.2f deg, %zu particles, %.3f s simulated, %.1f s wall\n",
              r.angle_deg, r.angle_std_deg, r.particles, r.simulated_time, r.wall_time);
  for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  EXPECT_GT(r.angle_deg, 15.0);
  EXPECT_LT(r.angle_deg, 60.0);
  EXPECT_EQ(r.metrics.at("terminated_on_ke"), 1.0);
  EXPECT_FALSE(has_warning(r, "max_time"));
  EXPECT_GT(r.metrics.at("discharge_end_time_s"), r.metrics.at("settle_end_time_s"));
  EXPECT_EQ(r.metrics.at("particles_in_funnel") + r.metrics.at("particles_lost") + r.metrics.at("particles_in_flight") +
                double(r.particles),
            700.0);
  EXPECT_TRUE(r.measurement.crop_reduced);  // a 700-sphere pile is lower than 20 d50
  EXPECT_TRUE(has_warning(r, "measurement:"));
  for (const char* f : {"result.yaml", "config.yaml", "profile.csv", "section.csv"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  EXPECT_TRUE(fs::exists(out + "/vtk/particles.pvd"));
  const AorResult back = read_aor_result_yaml(out + "/result.yaml");
  EXPECT_EQ(back.angle_deg, r.angle_deg);
  fs::remove_all(out);
}

// The same funnel cut by max_time while it discharges: the stream between the outlet and the pile
// is not the pile: the grains in flight are counted apart, every grain is accounted for, and the
// measured apex lies far below the outlet that the stream reaches up to.
TEST(AorRun, StreamOfADischargingFunnelIsNotThePile) {
  AorConfig c = tiny_cylinder(0.7, 0.5);
  c.method = "funnel";
  c.funnel_outlet_diameter = 0.021;
  c.funnel_top_diameter = 0.06;
  c.funnel_cone_height = 0.03;
  c.funnel_cylinder_height = 0.0;
  c.funnel_height = 0.08;  // a long fall: the stream thins out below the outlet
  c.max_time = 0.3;        // mid-discharge (measured 2026-12-25: 268 in flight, 251 in the funnel)
  const AorResult r = run_angle_of_repose(c);
  ASSERT_TRUE(r.ok) << r.error;
  std::printf("funnel cut at %.2f s: %.0f grains in flight, %.0f in the funnel, %zu in the pile, apex %.4f m\n",
              r.simulated_time, r.metrics.at("particles_in_flight"), r.metrics.at("particles_in_funnel"), r.particles,
              r.measurement.apex_z_m);
  EXPECT_TRUE(has_warning(r, "max_time"));
  EXPECT_GT(r.metrics.at("particles_in_funnel"), 0.0);  // still discharging
  EXPECT_GT(r.metrics.at("particles_in_flight"), 10.0);
  EXPECT_EQ(r.metrics.at("particles_in_funnel") + r.metrics.at("particles_lost") + r.metrics.at("particles_in_flight") +
                double(r.particles),
            700.0);
  // the stream reaches up to the outlet (80 mm); the pile under it is a low mound
  EXPECT_LT(r.measurement.apex_z_m, 0.5 * c.funnel_height);
}

namespace {
// 400 grains of 3 mm, friction 1.0 and rolling friction 0.8, in a funnel with a 7.5 mm outlet
// (2.5 d): they arch over it at once.
AorConfig clogging_funnel(const std::string& method) {
  AorConfig c = tiny_cylinder(1.0, 0.8);
  c.method = method;
  c.particles = 400;
  c.funnel_outlet_diameter = 0.0075;
  c.funnel_top_diameter = 0.05;
  c.funnel_cone_height = 0.03;
  c.funnel_cylinder_height = 0.0;
  c.funnel_height = 0.04;
  c.max_time = 1.5;
  return c;
}
}  // namespace

// Grains that arch over a narrow outlet leave a spill on the plate, not a pile: the run must fail
// with the reason instead of reporting the spill's angle (a calibration would fit it).
TEST(AorRun, CloggingFunnelIsAFailureNotAnAngle) {
  const AorResult r = run_angle_of_repose(clogging_funnel("funnel"));
  std::printf("clogging funnel: %s\n", r.error.c_str());
  EXPECT_FALSE(r.ok) << "angle " << r.angle_deg;
  EXPECT_GT(r.simulated_time, 0.0);
  EXPECT_NE(r.error.find("clogged"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("funnel_outlet_diameter"), std::string::npos) << r.error;
}

TEST(AorRun, TinyLiftedFunnelFollowsThePileTip) {
  AorConfig c = tiny_cylinder(0.4, 0.1);
  c.method = "funnel_lifted";  // seed 000: the outlet stays lift_gap_diameters d50 above the tip
  c.funnel_outlet_diameter = 0.021;
  c.funnel_top_diameter = 0.06;
  c.funnel_cone_height = 0.03;
  c.funnel_cylinder_height = 0.0;
  const AorResult r = run_angle_of_repose(c);
  ASSERT_TRUE(r.ok) << r.error;
  const double d = c.d50, outlet = r.metrics.at("funnel_outlet_height_m");
  std::printf("funnel_lifted mu=0.4 mu_r=0.1: %.2f deg, outlet rose from %.1f to %.1f mm, pile %.1f mm high\n",
              r.angle_deg, 1e3 * c.lift_gap_diameters * d, 1e3 * outlet, 1e3 * r.measurement.pile_height_m);
  EXPECT_TRUE(std::isfinite(r.angle_deg));
  EXPECT_EQ(r.metrics.at("particles_in_funnel"), 0.0);
  EXPECT_EQ(r.metrics.at("terminated_on_ke"), 1.0);
  EXPECT_GT(outlet, c.lift_gap_diameters * d + d);  // it rose
  const double gap = (outlet - r.measurement.apex_z_m) / d;
  EXPECT_GT(gap, 2.0);
  EXPECT_LT(gap, 7.0);
}

// A lifted funnel stays a few grains above its pile's tip, so a clog there leaves its spill right
// under the outlet: most grains held is the clog, wherever the tip is.
TEST(AorRun, CloggingLiftedFunnelIsAFailureNotAnAngle) {
  AorConfig c = clogging_funnel("funnel_lifted");
  c.lift_gap_diameters = 2.5;  // the outlet starts 2.5 d50 above the plate: any spill's tip is close to it
  const AorResult r = run_angle_of_repose(c);
  std::printf("clogging lifted funnel: %s\n", r.error.c_str());
  EXPECT_FALSE(r.ok) << "angle " << r.angle_deg;
  EXPECT_NE(r.error.find("clogged"), std::string::npos) << r.error;
}

TEST(AorRun, TinyClumpPile) {
  const std::string tmpl = ::testing::TempDir() + "/aor_dimer.yaml";
  {
    std::ofstream f(tmpl);
    f << "name: dimer\nunits: mm\nspheres:\n  - [0, 0, 0, 1.5]\n  - [1.8, 0, 0, 1.5]\n";
  }
  AorConfig c = tiny_cylinder(0.6, 0.3);
  c.shape = tmpl;
  c.particles = 200;  // clumps: 400 spheres
  const AorResult r = run_angle_of_repose(c);
  fs::remove(tmpl);
  ASSERT_TRUE(r.ok) << r.error;
  std::printf("cylinder_lift, 200 dimers: %.2f +- %.2f deg, %zu spheres on the plate\n", r.angle_deg,
              r.angle_std_deg, r.particles);
  EXPECT_GT(r.angle_deg, 10.0);
  EXPECT_LT(r.angle_deg, 60.0);
  EXPECT_EQ(r.particles, 400u);
  EXPECT_EQ(r.metrics.at("terminated_on_ke"), 1.0);
}

TEST(AorRun, ShapeClassMixFillsEachClassInItsShare) {
  // A mix of two classes by number (world/clumps.hpp ClumpMix): of 400 clumps, 3/4 dimers and 1/4
  // trimers, within four binomial standard deviations (8.7 clumps); the run is cut short after
  // the fill (its pile is not the point).
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream(dir + "/mix_dimer.yaml") << "name: dimer\nunits: mm\nspheres:\n  - [0, 0, 0, 1.5]\n  - [1.8, 0, 0, 1.5]\n";
    std::ofstream(dir + "/mix_trimer.yaml")
        << "name: trimer\nunits: mm\nspheres:\n  - [0, 0, 0, 1.2]\n  - [1.5, 0, 0, 1.2]\n  - [0.75, 1.3, 0, 1.2]\n";
    std::ofstream(dir + "/mix.yaml") << "classes:\n  - {template: mix_dimer.yaml, fraction: 0.75}\n"
                                     << "  - {template: mix_trimer.yaml, fraction: 0.25}\n";
  }
  AorConfig c = tiny_cylinder(0.6, 0.3);
  c.shape = dir + "/mix.yaml";
  c.particles = 400;
  c.max_time = 1e-4;
  const AorResult r = run_angle_of_repose(c);
  const double dimers = r.metrics.at("clumps_dimer"), trimers = r.metrics.at("clumps_trimer");
  std::printf("400 clumps of the 3:1 mix: %.0f dimers, %.0f trimers\n", dimers, trimers);
  EXPECT_EQ(dimers + trimers, 400.0);
  EXPECT_NEAR(trimers, 100.0, 4 * std::sqrt(400 * 0.25 * 0.75));
  // a mix whose fractions do not sum to 1 is refused, naming the key
  std::ofstream(dir + "/mix_bad.yaml") << "classes:\n  - {template: mix_dimer.yaml, fraction: 0.5}\n";
  c.shape = dir + "/mix_bad.yaml";
  const AorResult bad = run_angle_of_repose(c);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("particles.shape"), std::string::npos) << bad.error;
  EXPECT_NE(bad.error.find("sum to"), std::string::npos) << bad.error;
  for (const char* f : {"mix_dimer.yaml", "mix_trimer.yaml", "mix.yaml", "mix_bad.yaml"}) fs::remove(dir + "/" + f);
}

TEST(AorRun, AngleRisesWithFriction) {
  const AorResult& lo = tiny_run(0.2, 0.3).result;
  const AorResult& hi = tiny_run(0.6, 0.3).result;
  ASSERT_TRUE(lo.ok) << lo.error;
  ASSERT_TRUE(hi.ok) << hi.error;
  std::printf("friction 0.2: %.2f deg; friction 0.6: %.2f deg (rolling friction 0.3)\n", lo.angle_deg,
              hi.angle_deg);
  EXPECT_LT(lo.angle_deg + 3.0, hi.angle_deg);
}

// ---------------------------------------------------------------------------- batches
TEST(AorBatch, ProcessesReproduceInProcessRuns) {
  // The batch runs the regolith_aor tool, which the build puts beside this test: missing, it fails.
  ASSERT_FALSE(find_aor_tool().empty()) << "regolith_aor is not built next to this test";
  const std::vector<AorConfig> cfgs = {tiny_cylinder(0.2, 0.3), tiny_cylinder(0.6, 0.3)};
  std::map<std::size_t, int> lines;
  std::map<std::size_t, std::string> last_phase;
  const auto t0 = std::chrono::steady_clock::now();
  const auto res = run_angle_of_repose_batch(cfgs, 2, [&](std::size_t i, const AorProgress& p) {
    ++lines[i];
    last_phase[i] = p.phase;
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(res.size(), 2u);
  const AorResult* in_process[2] = {&tiny_run(0.2, 0.3).result, &tiny_run(0.6, 0.3).result};
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(res[i].ok) << res[i].error;
    EXPECT_NEAR(res[i].angle_deg, in_process[i]->angle_deg, 1e-9) << i;
    EXPECT_EQ(res[i].particles, in_process[i]->particles);
    EXPECT_EQ(res[i].steps, in_process[i]->steps);
    EXPECT_EQ(res[i].measurement.side_angles_deg, in_process[i]->measurement.side_angles_deg);
    EXPECT_GT(lines[i], 10) << i;
    EXPECT_EQ(last_phase[i], "measure");
  }
  std::printf("batch of 2 on 2 processes: %.1f s wall (in-process runs: %.1f + %.1f s)\n", wall,
              in_process[0]->wall_time, in_process[1]->wall_time);
}

TEST(AorBatch, FailedChildGivesItsStderrAndBadConfigNeedsNoProcess) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("aor_fake_bin_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "regolith_aor");
    f << "#!/bin/sh\necho 'PROGRESS phase=settle t=0 ke=0 particles=7 settled=0 fraction=0'\n"
         "echo 'fake failure: out of cheese' >&2\nexit 3\n";
  }
  ::chmod((dir / "regolith_aor").c_str(), 0755);
  const char* old = std::getenv("REGOLITH_BIN_DIR");
  const std::string saved = old ? old : "";
  ::setenv("REGOLITH_BIN_DIR", dir.c_str(), 1);
  AorConfig bad = tiny_cylinder(0.3, 0.1);
  bad.particle_particle.friction = -1;
  int progress = 0;
  const auto res = run_angle_of_repose_batch({tiny_cylinder(0.3, 0.1), bad}, 2,
                                             [&](std::size_t i, const AorProgress& p) {
                                               EXPECT_EQ(i, 0u);
                                               EXPECT_EQ(p.particles, 7u);
                                               ++progress;
                                             });
  if (old) ::setenv("REGOLITH_BIN_DIR", saved.c_str(), 1);
  else ::unsetenv("REGOLITH_BIN_DIR");
  fs::remove_all(dir);
  ASSERT_EQ(res.size(), 2u);
  EXPECT_FALSE(res[0].ok);
  EXPECT_NE(res[0].error.find("exit code 3"), std::string::npos) << res[0].error;
  EXPECT_NE(res[0].error.find("out of cheese"), std::string::npos) << res[0].error;
  EXPECT_EQ(progress, 1);
  EXPECT_FALSE(res[1].ok);
  EXPECT_NE(res[1].error.find("particle_particle.friction"), std::string::npos) << res[1].error;
}

}  // namespace
