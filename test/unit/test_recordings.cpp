// Recording-set reader (data/recordings/FORMAT.md).
#include "io/recordings.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using regolith::load_recording_set;
using regolith::Recording;
using regolith::RecordingError;
using regolith::RecordingSet;
using regolith::RecordingTest;

const std::string kSrc = REGOLITH_SOURCE_DIR;
// The recording sets shipped with the package, relative to the package root (the tests' working
// directory). A missing set is a failure, never a skip.
const std::string kShipped = "data/recordings";
const std::string kData = kSrc + "/test/data/recordings";

bool has_warning(const RecordingSet& s, const std::string& needle) {
  for (const auto& w : s.warnings)
    if (w.find(needle) != std::string::npos) return true;
  return false;
}

std::string all_warnings(const RecordingSet& s) {
  std::string out;
  for (const auto& w : s.warnings) out += "[" + w + "] ";
  return out;
}

TEST(Recordings, TestTypeNames) {
  RecordingTest t{};
  EXPECT_TRUE(regolith::parse_recording_test("triaxial", t));
  EXPECT_EQ(t, RecordingTest::Triaxial);
  EXPECT_TRUE(regolith::parse_recording_test("single_wheel", t));
  EXPECT_EQ(std::string(regolith::to_string(t)), "single_wheel");
  EXPECT_FALSE(regolith::parse_recording_test("Triaxial", t));
  EXPECT_EQ(regolith::series_columns(RecordingTest::AngleOfRepose),
            (std::vector<std::string>{"radius_m", "height_m"}));
}

TEST(Recordings, ShippedQheTriaxialSet) {
  ASSERT_TRUE(std::filesystem::exists(kShipped + "/qhe-triaxial/manifest.yaml"))
      << "missing " << kShipped << "/qhe-triaxial/manifest.yaml (run from the package root)";
  const RecordingSet s = load_recording_set(kShipped + "/qhe-triaxial");
  EXPECT_EQ(s.material, "QH-E lunar soil simulant");
  EXPECT_NE(s.source.find("Table 2"), std::string::npos);
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);
  ASSERT_EQ(s.recordings.size(), 3u);
  const double s3[] = {6250, 12500, 25000}, q[] = {40100, 101600, 188200}, eps[] = {0.0078, 0.0158, 0.0242},
               res[] = {7500, 43000, 88000};
  const char* ids[] = {"triax-6.25k", "triax-12.5k", "triax-25k"};
  for (std::size_t i = 0; i < 3; ++i) {
    const Recording& r = s.recordings[i];
    EXPECT_EQ(r.id, ids[i]);
    EXPECT_EQ(r.test, RecordingTest::Triaxial);
    EXPECT_EQ(r.line, static_cast<int>(4 + 4 * i));
    EXPECT_DOUBLE_EQ(r.condition("confining_stress_pa"), s3[i]);
    EXPECT_DOUBLE_EQ(r.condition("gravity_m_s2"), 9.81);
    EXPECT_DOUBLE_EQ(r.condition("sample_height_m"), 0.14);
    EXPECT_DOUBLE_EQ(r.condition("sample_diameter_m"), 0.07);
    EXPECT_DOUBLE_EQ(r.condition("porosity"), 0.38);
    EXPECT_DOUBLE_EQ(r.measured_value("peak_deviatoric_stress_pa"), q[i]);
    EXPECT_DOUBLE_EQ(r.measured_value("axial_strain_at_peak"), eps[i]);
    EXPECT_DOUBLE_EQ(r.measured_value("residual_deviatoric_stress_pa"), res[i]);
    EXPECT_TRUE(r.uncertainty.empty());
    EXPECT_FALSE(r.series.has_value());
    EXPECT_TRUE(r.bag.empty());
  }
  EXPECT_EQ(s.find("triax-12.5k"), &s.recordings[1]);
  EXPECT_EQ(s.find("nope"), nullptr);
  EXPECT_EQ(s.of_test(RecordingTest::Triaxial).size(), 3u);
  EXPECT_THROW(s.recordings[0].condition("axial_strain_rate_1_s"), std::out_of_range);
}

TEST(Recordings, ShippedFjs1AngleOfReposeSet) {
  ASSERT_TRUE(std::filesystem::exists(kShipped + "/fjs1-aor/manifest.yaml"))
      << "missing " << kShipped << "/fjs1-aor/manifest.yaml (run from the package root)";
  // By manifest path this time.
  const RecordingSet s = load_recording_set(kShipped + "/fjs1-aor/manifest.yaml");
  EXPECT_NE(s.material.find("FJS-1"), std::string::npos);
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);
  ASSERT_EQ(s.recordings.size(), 1u);
  const Recording& r = s.recordings[0];
  EXPECT_EQ(r.id, "aor-1g");
  EXPECT_EQ(r.test, RecordingTest::AngleOfRepose);
  EXPECT_DOUBLE_EQ(r.condition("gravity_m_s2"), 9.81);
  EXPECT_EQ(r.text_conditions.at("method"), "funnel");
  EXPECT_FALSE(r.has_condition("method"));
  EXPECT_DOUBLE_EQ(r.measured_value("angle_of_repose_deg"), 40.9);
  EXPECT_DOUBLE_EQ(r.uncertainty_of("angle_of_repose_deg"), 1.17);
  EXPECT_FALSE(r.has_measured("angle_of_repose_deg_std"));
}

TEST(Recordings, EveryShippedSetLoadsWithoutWarnings) {
  // The sets the angle-of-repose and triaxial calibrations use. apollo-lm (plate sinkage, direct
  // shear) is shipped too; its test types belong to the terramechanics reader and its tests.
  EXPECT_TRUE(std::filesystem::exists(kShipped + "/apollo-lm/manifest.yaml"));
  for (const char* name : {"fjs1-aor", "qhe-triaxial"}) {
    const std::string dir = kShipped + "/" + name;
    ASSERT_TRUE(std::filesystem::exists(dir + "/manifest.yaml")) << "missing " << dir << "/manifest.yaml";
    const RecordingSet s = load_recording_set(dir);
    EXPECT_FALSE(s.recordings.empty()) << dir;
    EXPECT_TRUE(s.warnings.empty()) << dir << ": " << all_warnings(s);
  }
  EXPECT_TRUE(std::filesystem::exists(kShipped + "/FORMAT.md"));
}

TEST(Recordings, ShippedWheelSetReadsLikeALaboratoryOne) {
  // data/recordings/fjs1-wheel-dem: the DEM slip sweep at 1 g and 1/6 g as single_wheel recordings.
  const RecordingSet s = load_recording_set(kShipped + "/fjs1-wheel-dem");
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);
  ASSERT_EQ(s.recordings.size(), 12u);  // six slips at each gravity
  int lunar = 0;
  for (const Recording& r : s.recordings) {
    EXPECT_EQ(r.test, RecordingTest::SingleWheel) << r.id;
    // the load is the weight of the rig's 1.0 kg (wheel 0.5 + mount 0.5) at the run's gravity
    EXPECT_NEAR(r.condition("normal_load_n"), 1.0 * r.condition("gravity_m_s2"), 1e-9) << r.id;
    lunar += std::abs(r.condition("gravity_m_s2") - 1.62) < 1e-9;
    // the steady sinkage is the mean of the series over the last half of the drive (the run's
    // steady window): the series and the scalar agree
    ASSERT_TRUE(r.series.has_value()) << r.id;
    const auto& t = r.series->column("time_s");
    const auto& z = r.series->column("sinkage_m");
    ASSERT_GT(t.size(), 20u) << r.id;
    const double t0 = t.front() - (t[1] - t[0]), mid = 0.5 * (t0 + t.back());
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] > mid + 1e-9) sum += z[k], ++n;
    EXPECT_NEAR(sum / n, r.measured_value("sinkage_m"), 0.05 * r.uncertainty_of("sinkage_m")) << r.id;
  }
  EXPECT_EQ(lunar, 6);
}

TEST(Recordings, ValidSetWithSeriesBagAndUnknownKeys) {
  const RecordingSet s = load_recording_set(kData + "/valid");
  EXPECT_EQ(s.material, "synthetic test regolith");
  ASSERT_EQ(s.recordings.size(), 3u);

  const Recording& aor = *s.find("aor-funnel");
  EXPECT_EQ(aor.test, RecordingTest::AngleOfRepose);
  EXPECT_EQ(aor.text_conditions.at("method"), "funnel");
  EXPECT_DOUBLE_EQ(aor.condition("particle_diameter_m"), 0.001);
  EXPECT_DOUBLE_EQ(aor.condition("mass_kg"), 0.25);
  EXPECT_DOUBLE_EQ(aor.uncertainty_of("angle_of_repose_deg"), 0.8);
  ASSERT_TRUE(aor.series.has_value());
  EXPECT_EQ(aor.series_file, "aor-profile.csv");
  EXPECT_EQ(aor.series->rows(), 5u);
  EXPECT_EQ(aor.series->columns, (std::vector<std::string>{"radius_m", "height_m"}));
  EXPECT_DOUBLE_EQ(aor.series->column("radius_m").front(), 0.010);
  EXPECT_DOUBLE_EQ(aor.series->column("height_m").back(), 0.0152);
  EXPECT_THROW(aor.series->column("sinkage_m"), std::out_of_range);

  const Recording& tx = *s.find("triax-10k");
  EXPECT_DOUBLE_EQ(tx.condition("confining_stress_pa"), 10000);
  EXPECT_DOUBLE_EQ(tx.condition("temperature_k"), 293);  // unknown, kept
  EXPECT_DOUBLE_EQ(tx.condition("particle_diameter_m"), 0.004);
  EXPECT_EQ(tx.text_conditions.at("sample_shape"), "cuboid");
  EXPECT_EQ(tx.text_conditions.at("lateral_boundary"), "rigid_platens");
  EXPECT_DOUBLE_EQ(tx.measured_value("peak_deviatoric_stress_pa"), 65000);
  EXPECT_DOUBLE_EQ(tx.uncertainty_of("peak_deviatoric_stress_pa"), 2500);
  EXPECT_FALSE(tx.has_measured("residual_deviatoric_stress_pa"));  // not recorded: left out
  EXPECT_EQ(tx.extra.at("operator"), "lab B");
  ASSERT_TRUE(tx.series.has_value());
  EXPECT_EQ(tx.series->rows(), 5u);  // CRLF line ends, a blank line skipped
  EXPECT_DOUBLE_EQ(tx.series->column("deviatoric_stress_pa")[3], 65000);
  EXPECT_DOUBLE_EQ(tx.series->column("volumetric_strain")[4], -0.006);

  const Recording& w = *s.find("wheel-slip-20");
  EXPECT_EQ(w.test, RecordingTest::SingleWheel);
  EXPECT_DOUBLE_EQ(w.condition("gravity_m_s2"), 1.62);
  EXPECT_DOUBLE_EQ(w.condition("grouser_count"), 12);
  EXPECT_TRUE(w.measured.empty());
  ASSERT_TRUE(w.series.has_value());
  EXPECT_EQ(w.series->rows(), 3u);  // header and cells with spaces
  EXPECT_DOUBLE_EQ(w.series->column("drawbar_pull_n")[2], 3.0);
  EXPECT_EQ(w.bag, "wheel-slip-20.bag");
  EXPECT_EQ(w.topics.at("sinkage_m"), "/wheel/sinkage");
  EXPECT_EQ(w.topics.at("drawbar_pull_n"), "/wheel/drawbar_pull");

  EXPECT_EQ(s.extra.at("notes"), "not a real material");
  EXPECT_EQ(s.warnings.size(), 4u) << all_warnings(s);
  EXPECT_TRUE(has_warning(s, "manifest.yaml:5: unknown top-level key 'notes'")) << all_warnings(s);
  EXPECT_TRUE(has_warning(s, "manifest.yaml:19: recording 'triax-10k': unknown condition 'temperature_k'"))
      << all_warnings(s);
  EXPECT_TRUE(has_warning(s, "manifest.yaml:28: recording 'triax-10k': unknown key 'operator'")) << all_warnings(s);
  EXPECT_TRUE(has_warning(s, "bag 'wheel-slip-20.bag' not found")) << all_warnings(s);
}

// A text condition outside its choices is kept and named in a warning with the choices.
TEST(Recordings, TextConditionOutsideItsChoicesIsWarned) {
  const auto dir = std::filesystem::temp_directory_path() / "regolith_test_recordings_choices";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "manifest.yaml")
      << "material: m\nrecordings:\n"
         "  - id: t\n    test: triaxial\n"
         "    conditions: {confining_stress_pa: 5000, gravity_m_s2: 9.81, sample_shape: sphere}\n"
         "    measured: {peak_deviatoric_stress_pa: 20000}\n";
  const RecordingSet s = load_recording_set(dir.string());
  EXPECT_EQ(s.recordings.at(0).text_conditions.at("sample_shape"), "sphere");
  EXPECT_TRUE(has_warning(s, "recording 't': sample_shape 'sphere' is not one of cylinder, cuboid (kept)"))
      << all_warnings(s);
  std::filesystem::remove_all(dir);
}

struct BadCase {
  const char* manifest;   // in test/data/recordings/bad/
  const char* file;       // the file the error must name (its last path component)
  int line;
  const char* key;
  const char* detail;     // a piece of the message
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.manifest; }

class BadManifest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadManifest, ErrorNamesFileLineAndKey) {
  const BadCase& c = GetParam();
  const std::string path = kData + "/bad/" + c.manifest;
  try {
    load_recording_set(path);
    FAIL() << c.manifest << " loaded without error";
  } catch (const RecordingError& e) {
    const std::string what = e.what();
    EXPECT_EQ(std::filesystem::path(e.file()).filename().string(), c.file) << what;
    EXPECT_EQ(e.line(), c.line) << what;
    EXPECT_EQ(e.key(), c.key) << what;
    EXPECT_NE(e.detail().find(c.detail), std::string::npos) << what;
    // what() carries all three, compiler style.
    EXPECT_NE(what.find(std::string(c.file) + ":" + std::to_string(c.line) + ": "), std::string::npos) << what;
    if (*c.key) {
      EXPECT_NE(what.find(std::string("key '") + c.key + "'"), std::string::npos) << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadManifest,
    ::testing::Values(
        BadCase{"missing_id.yaml", "missing_id.yaml", 4, "id", "missing required key 'id'"},
        BadCase{"missing_condition.yaml", "missing_condition.yaml", 10, "conditions.confining_stress_pa",
                "missing required condition 'confining_stress_pa' for a triaxial test in recording 'triax-b'"},
        BadCase{"missing_material.yaml", "missing_material.yaml", 1, "material", "missing required key"},
        BadCase{"missing_recordings.yaml", "missing_recordings.yaml", 1, "recordings", "missing required key"},
        BadCase{"nothing_measured.yaml", "nothing_measured.yaml", 4, "measured", "missing required key 'measured'"},
        BadCase{"non_numeric.yaml", "non_numeric.yaml", 7, "conditions.confining_stress_pa",
                "non-numeric value '6.25 kPa'"},
        BadCase{"non_numeric_measured.yaml", "non_numeric_measured.yaml", 8, "measured.angle_of_repose_deg",
                "non-numeric value 'about forty'"},
        BadCase{"negative_stress.yaml", "negative_stress.yaml", 9, "measured.residual_deviatoric_stress_pa",
                "negative stress"},
        BadCase{"negative_diameter.yaml", "negative_diameter.yaml", 9, "conditions.funnel_outlet_diameter_m",
                "negative diameter"},
        BadCase{"negative_std.yaml", "negative_std.yaml", 7, "measured.angle_of_repose_deg_std",
                "negative standard deviation"},
        BadCase{"unknown_test.yaml", "unknown_test.yaml", 5, "test", "unknown test type 'ring_shear'"},
        BadCase{"duplicate_id.yaml", "duplicate_id.yaml", 8, "id", "duplicate id 'triax-a' (first at line 4)"},
        BadCase{"duplicate_key.yaml", "duplicate_key.yaml", 9, "conditions.confining_stress_pa",
                "duplicate key (first at line 7)"},
        BadCase{"yaml_syntax.yaml", "yaml_syntax.yaml", 7, "", "YAML syntax error"},
        BadCase{"missing_series_file.yaml", "missing_series_file.yaml", 8, "series",
                "series file 'no-such-file.csv'"},
        BadCase{"csv_columns.yaml", "csv_columns.csv", 1, "deviatoric_stress_kpa", "missing deviatoric_stress_pa"},
        BadCase{"csv_cell.yaml", "csv_cell.csv", 4, "deviatoric_stress_pa", "non-numeric cell 'n/a'"},
        BadCase{"csv_row.yaml", "csv_row.csv", 3, "", "row has 3 cells but the header has 2"}));

TEST(Recordings, MissingSetNamesThePath) {
  try {
    load_recording_set(kData + "/no-such-set");
    FAIL() << "loaded a set that does not exist";
  } catch (const RecordingError& e) {
    EXPECT_NE(e.file().find("no-such-set/manifest.yaml"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(e.detail().find("not found"), std::string::npos) << e.what();
  }
}

TEST(Recordings, SeriesCsvDirectly) {
  const auto s = regolith::load_series_csv(kData + "/valid/aor-profile.csv", {"height_m", "radius_m"});
  EXPECT_EQ(s.rows(), 5u);  // column order is free
  EXPECT_TRUE(s.has_column("height_m"));
  EXPECT_THROW(regolith::load_series_csv(kData + "/valid/aor-profile.csv", {"radius_m", "height_m", "extra"}),
               RecordingError);
  // RecordingError is a std::runtime_error.
  EXPECT_THROW(regolith::load_series_csv(kData + "/valid/missing.csv", {"radius_m"}), std::runtime_error);
}

}  // namespace
