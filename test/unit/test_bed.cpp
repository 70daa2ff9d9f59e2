// The soil bed (terrain/bed.hpp): its description and material files and their refusals, the
// height map against synthetic spheres of known heights, and a prepared bed: reproducible bits,
// porosity against an independent sum over the grains, a levelled surface where it was cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>

#include "base/particles.hpp"
#include "geometry/wall.hpp"
#include "terrain/bed.hpp"
#include "test_bed_support.hpp"
#include "world/world.hpp"

using namespace regolith;
using regolith::bed_test::micro_description;
using regolith::bed_test::temp_dir;
using regolith::bed_test::file_text;
using regolith::bed_test::refusal;
namespace fs = std::filesystem;

namespace {

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

// A bed description file in dir whose material is the shipped one, with `extra` appended.
std::string description_file(const std::string& dir, const std::string& body) {
  const std::string mat = fs::absolute("config/materials/fjs1_calibrated.yaml").string();
  return write(dir, "bed.yaml", "material: " + mat + "\n" + body);
}

const std::unique_ptr<Bed>& micro_bed() {
  static std::unique_ptr<Bed> bed = Bed::prepare(micro_description());
  return bed;
}

// Solid volume of the grains below z = h by slicing every sphere into thin discs (midpoint
// rule): an independent sum, not the spherical-cap formula of the bed's stats.
double sliced_volume_below(const Particles& p, double h) {
  const int slices = 400;
  double v = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double r = p.radius[k], zc = p.x[k].z(), dz = 2 * r / slices;
    for (int s = 0; s < slices; ++s) {
      const double z = zc - r + (s + 0.5) * dz;
      if (z >= h) break;
      const double a2 = r * r - (z - zc) * (z - zc);
      v += kPi * a2 * dz;
    }
  }
  return v;
}

}  // namespace

TEST(BedDescription, ReadsTheTestBedAndRoundTrips) {
  const BedDescription d = read_bed_description("config/beds/test_tiny.yaml");
  EXPECT_DOUBLE_EQ(d.length, 0.05);
  EXPECT_DOUBLE_EQ(d.width, 0.035);
  EXPECT_DOUBLE_EQ(d.depth, 0.015);
  EXPECT_DOUBLE_EQ(d.gravity.z(), -9.81);
  EXPECT_TRUE(fs::exists(d.material_file)) << d.material_file;
  const BedDescription back = parse_bed_description(d.to_yaml(), "round trip", ".");
  EXPECT_EQ(back.to_yaml(), d.to_yaml());
  EXPECT_DOUBLE_EQ(back.pluviation.deposition_rate, d.pluviation.deposition_rate);
  EXPECT_EQ(back.size_distribution_yaml.empty(), d.size_distribution_yaml.empty());
}

TEST(BedDescription, DefaultBedAndGravityPresets) {
  const BedDescription d = read_bed_description("config/beds/default.yaml");
  EXPECT_DOUBLE_EQ(d.depth, 0.025);
  const std::string dir = temp_dir("gravity");
  const std::string moon = description_file(dir, "bin: {length: 0.1, width: 0.1, depth: 0.05}\ngravity: moon\n");
  EXPECT_DOUBLE_EQ(read_bed_description(moon).gravity.z(), -1.62);
  const std::string vec = description_file(dir, "bin: {length: 0.1, width: 0.1, depth: 0.05}\ngravity: [0.1, 0, -3.71]\n");
  EXPECT_DOUBLE_EQ(read_bed_description(vec).gravity.x(), 0.1);
}

// Every shipped bed description reads, and its material file is there.
TEST(BedDescription, EveryShippedBedReads) {
  int files = 0;
  for (const auto& e : fs::directory_iterator("config/beds")) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    BedDescription d;
    ASSERT_NO_THROW(d = read_bed_description(e.path().string())) << e.path();
    EXPECT_TRUE(fs::is_regular_file(d.material_file)) << e.path() << ": " << d.material_file;
    EXPECT_GT(d.depth, 0) << e.path();
  }
  EXPECT_GE(files, 6);
}

TEST(BedDescription, RefusalsNameFileKeyAndLine) {
  const std::string dir = temp_dir("refusals");
  // unknown key, on line 3
  const std::string unknown = description_file(dir, "bin: {length: 0.1, width: 0.1, depth: 0.05}\nsettling:\n  max_tme: 1\n");
  std::string m = refusal([&] { read_bed_description(unknown); });
  EXPECT_NE(m.find(unknown + ":4: settling.max_tme: unknown key"), std::string::npos) << m;
  // negative size
  const std::string negative = description_file(dir, "bin:\n  length: -0.1\n  width: 0.1\n  depth: 0.05\n");
  m = refusal([&] { read_bed_description(negative); });
  EXPECT_NE(m.find(":3: bin.length: must be a positive"), std::string::npos) << m;
  // a bad value
  const std::string text = description_file(dir, "bin: {length: 0.1, width: 0.1, depth: deep}\n");
  m = refusal([&] { read_bed_description(text); });
  EXPECT_NE(m.find("bin.depth: expected a number, got 'deep'"), std::string::npos) << m;
  // a negative grain size
  const std::string psd = description_file(
      dir, "bin: {length: 0.1, width: 0.1, depth: 0.05}\nparticles:\n  size_distribution: {type: uniform, min: -1.0e-3, max: 3.0e-3}\n");
  m = refusal([&] { read_bed_description(psd); });
  EXPECT_NE(m.find("particles.size_distribution"), std::string::npos) << m;
  EXPECT_NE(m.find("min"), std::string::npos) << m;
  // missing bin
  m = refusal([&] { read_bed_description(description_file(dir, "seed: 3\n")); });
  EXPECT_NE(m.find("bin: missing"), std::string::npos) << m;
  // gravity that does not point down
  m = refusal([&] { read_bed_description(description_file(dir, "bin: {length: 0.1, width: 0.1, depth: 0.05}\ngravity: [0, 0, 9.81]\n")); });
  EXPECT_NE(m.find("gravity: must point down"), std::string::npos) << m;
  // a missing description file
  m = refusal([&] { read_bed_description(dir + "/none.yaml"); });
  EXPECT_NE(m.find("none.yaml"), std::string::npos) << m;
}

TEST(BedDescription, RefusalsThatNeedTheMaterial) {
  const std::string dir = temp_dir("material_refusals");
  BedDescription d = micro_description();
  // missing material file
  d.material_file = dir + "/no_such_material.yaml";
  std::string m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("material: "), std::string::npos) << m;
  EXPECT_NE(m.find("no_such_material.yaml"), std::string::npos) << m;
  // malformed material: a bad number on line 4, an unknown key
  std::string good = file_text("config/materials/fjs1_calibrated.yaml");
  const std::string bad_number = std::regex_replace(good, std::regex("youngs_modulus: 45000000"), "youngs_modulus: stiff");
  d.material_file = write(dir, "bad_number.yaml", bad_number);
  m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("bad_number.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("material.youngs_modulus: expected a number, got 'stiff'"), std::string::npos) << m;
  std::smatch line;
  ASSERT_TRUE(std::regex_search(m, line, std::regex("bad_number\\.yaml:([0-9]+): material\\.youngs_modulus"))) << m;
  int expect_line = 1;  // the line of the grains' youngs_modulus in the shipped file, counted here
  for (std::size_t q = 0; q < good.find("youngs_modulus: 45000000"); ++q) expect_line += good[q] == '\n';
  EXPECT_EQ(std::stoi(line[1]), expect_line);
  d.material_file = write(dir, "unknown.yaml", good + "extra_block: 1\n");
  m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("extra_block: unknown key"), std::string::npos) << m;
  d.material_file = write(dir, "world_format.yaml", "name: x\ndensity: 2900\n");
  m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("material: missing or not a map"), std::string::npos) << m;
  // depth below four grain diameters (3.5 mm grains: 14 mm)
  d = micro_description();
  d.depth = 0.010;
  m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("bin.depth: "), std::string::npos) << m;
  EXPECT_NE(m.find("below 4 largest grain diameters"), std::string::npos) << m;
  // particle scale: 6 mm grains against the 1.5 mm calibration (factor 4 > 2)
  d = micro_description();
  d.size_distribution_yaml = "{type: monodisperse, diameter: 6.0e-3}";
  d.depth = 0.025;
  d.length = d.width = 0.03;
  m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("particles.scale_tolerance"), std::string::npos) << m;
  EXPECT_NE(m.find("factor 4"), std::string::npos) << m;
  EXPECT_NE(m.find("force: true"), std::string::npos) << m;
  // ... accepted with force: true (a bed of few grains, quick)
  d.force = true;
  std::unique_ptr<Bed> forced;
  EXPECT_NO_THROW(forced = Bed::prepare(d));
  ASSERT_TRUE(forced);
  EXPECT_GT(forced->stats().particles, 10u);
}

TEST(HeightMap, SyntheticSpheresOfKnownHeight) {
  Particles p;
  p.add(Vec3(0.015, 0.005, 0.010), 0.004, 2900, 0);   // top at 0.014
  p.add(Vec3(0.005, 0.005, 0.002), 0.002, 2900, 0);   // top at 0.004
  p.add(Vec3(0.015, 0.005, 0.005), 0.004, 2900, 0);   // under the first: hidden
  const double res = 0.001;
  const HeightMap m = surface_height_map(p, 0.0, 0.0, 20, 10, res);
  ASSERT_EQ(m.nx, 20);
  ASSERT_EQ(m.ny, 10);
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double x = (i + 0.5) * res, y = (j + 0.5) * res;
      double expect = NAN;
      auto cover = [&](double cx, double cy, double cz, double r) {
        const double h2 = r * r - (x - cx) * (x - cx) - (y - cy) * (y - cy);
        if (h2 >= 0) expect = std::isnan(expect) ? cz + std::sqrt(h2) : std::max(expect, cz + std::sqrt(h2));
      };
      cover(0.015, 0.005, 0.010, 0.004);
      cover(0.005, 0.005, 0.002, 0.002);
      if (std::isnan(expect)) EXPECT_TRUE(std::isnan(m.at(i, j))) << i << " " << j;
      else EXPECT_NEAR(m.at(i, j), expect, 1e-7) << i << " " << j;
    }
  // cell (15, 4)'s centre lies 0.5 mm from the first sphere's axis: 0.010 + sqrt(4^2 - 0.5^2 - 0.5^2) mm
  EXPECT_NEAR(m.at(15, 4), 0.010 + std::sqrt(16e-6 - 0.5e-6), 1e-7);
  EXPECT_TRUE(std::isnan(m.at(10, 9)));  // between the spheres, nothing covers it
}

TEST(HeightMap, BilinearBetweenCellsAndAroundEmptyOnes) {
  HeightMap m;
  m.resolution = 0.01;
  m.nx = 4;
  m.ny = 3;
  m.z.resize(12);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) m.z[j * 4 + i] = float(0.1 + 0.2 * (i + 0.5) * 0.01 - 0.3 * (j + 0.5) * 0.01);
  auto plane = [](double x, double y) { return 0.1 + 0.2 * x - 0.3 * y; };
  EXPECT_NEAR(m.height(0.017, 0.012), plane(0.017, 0.012), 1e-7);
  EXPECT_NEAR(m.height(0.031, 0.021), plane(0.031, 0.021), 1e-7);
  EXPECT_NEAR(m.height(0.002, 0.001), plane(0.005, 0.005), 1e-7);  // edge half-cell: the edge cell holds
  EXPECT_TRUE(std::isnan(m.height(-0.001, 0.01)));
  EXPECT_TRUE(std::isnan(m.height(0.01, 0.031)));
  // an empty cell drops out of the weights
  m.z[1 * 4 + 1] = NAN;
  EXPECT_TRUE(std::isnan(m.height(0.015, 0.015)));  // at the empty cell's centre only it has weight
  const double h = m.height(0.02, 0.015);  // halfway between cells (1,1) [empty] and (2,1)
  EXPECT_NEAR(h, m.at(2, 1), 1e-7);
  for (float& z : m.z) z = NAN;
  EXPECT_TRUE(std::isnan(m.height(0.02, 0.015)));
}

TEST(BedPreparation, PorosityAgainstAnIndependentSum) {
  const Bed& bed = *micro_bed();
  const BedStats s = bed.stats();
  const Particles& p = bed.world().particles();
  ASSERT_GT(p.size(), 100u);
  EXPECT_EQ(s.particles, p.size());
  const double A = bed.length() * bed.width();
  const double v = sliced_volume_below(p, s.surface_mean);
  const double porosity = 1 - v / (A * s.surface_mean);
  EXPECT_NEAR(s.porosity, porosity, 2e-4);
  EXPECT_NEAR(s.bulk_density, bed.material().material.density * (1 - porosity), 0.5);
  // a random packing of frictional spheres in a small box: between dense random (0.36) and the
  // loosest stable packings with walls (about 0.5)
  EXPECT_GT(s.porosity, 0.36);
  EXPECT_LT(s.porosity, 0.55);
  EXPECT_GT(s.core_porosity, 0.30);
  EXPECT_LT(s.core_porosity, 0.55);
}

TEST(BedPreparation, LevelledWhereTheDescriptionCuts) {
  const Bed& bed = *micro_bed();
  const BedStats s = bed.stats();
  const Particles& p = bed.world().particles();
  double top_centre = 0;
  for (const Vec3& x : p.x) top_centre = std::max(top_centre, x.z());
  EXPECT_LE(top_centre, bed.depth() + 0.1 * bed.d50());  // removed above, then settled (down)
  // surface heights are the tops of grains cut at their centres: within a grain radius of the cut
  EXPECT_GT(s.surface_mean, bed.depth() - bed.d50());
  EXPECT_LT(s.surface_mean, bed.depth() + 0.5 * bed.max_diameter());
  EXPECT_GT(s.inserted, s.particles);  // the overfill was cut off
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  // every grain inside the bin
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_GT(p.x[k].x(), 0.5 * p.radius[k]);
    EXPECT_LT(p.x[k].x(), bed.length() - 0.5 * p.radius[k]);
    EXPECT_GT(p.x[k].z(), 0.5 * p.radius[k]);
  }
  // the initial map is the map of the grains as prepared
  const HeightMap now = bed.height_map(0);
  const HeightMap& first = bed.initial_height_map();
  ASSERT_EQ(now.z.size(), first.z.size());
  for (std::size_t q = 0; q < now.z.size(); ++q)
    if (!std::isnan(now.z[q])) EXPECT_EQ(now.z[q], first.z[q]);
}

TEST(BedPreparation, ReproducibleBitsAtAFixedSeedAndThreads) {
  const Bed& a = *micro_bed();
  const std::unique_ptr<Bed> b = Bed::prepare(micro_description());
  const Particles& pa = a.world().particles();
  const Particles& pb = b->world().particles();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) {
    ASSERT_EQ(pa.x[k], pb.x[k]) << k;
    ASSERT_EQ(pa.v[k], pb.v[k]) << k;
  }
  EXPECT_EQ(a.stats().porosity, b->stats().porosity);
  EXPECT_EQ(a.stats().bulk_density, b->stats().bulk_density);
}

TEST(BedPreparation, AnotherSeedPacksAlikeAndProgressCoversEveryPhase) {
  // A different seed rains other grains: porosity and bulk density stay within a few per cent
  // (a few hundred grains; the 1 % of the bench-size beds needs thousands).
  BedDescription d = micro_description();
  d.seed = 7;
  std::vector<std::string> phases;
  const std::unique_ptr<Bed> b = Bed::prepare(d, [&](const BedProgress& p) {
    if (phases.empty() || phases.back() != p.phase) phases.push_back(p.phase);
    EXPECT_GE(p.fraction, 0.0);
    EXPECT_LE(p.fraction, 1.0);
  });
  ASSERT_FALSE(phases.empty());
  EXPECT_EQ(phases.front(), "pluviation");
  EXPECT_EQ(phases.back(), "done");
  EXPECT_NE(std::find(phases.begin(), phases.end(), "settling"), phases.end());
  EXPECT_NE(std::find(phases.begin(), phases.end(), "levelling"), phases.end());
  const BedStats sa = micro_bed()->stats(), sb = b->stats();
  EXPECT_NE(sa.particles, 0u);
  EXPECT_NEAR(sb.porosity / sa.porosity, 1.0, 0.05);
  EXPECT_NEAR(sb.bulk_density / sa.bulk_density, 1.0, 0.05);
}

TEST(BedPreparation, CompactionPressesToItsTargetAndParksThePlate) {
  BedDescription d = micro_description();
  d.compaction.enabled = true;
  d.compaction.target_pressure = 1500;  // Pa: about six times the weight of the deposit per area
  d.compaction.speed = 0.05;
  d.compaction.max_time = 0.3;
  std::vector<double> pressures;
  const std::unique_ptr<Bed> bed = Bed::prepare(d, [&](const BedProgress& p) {
    if (const double at = bed_test::compaction_pressure(p); at >= 0) pressures.push_back(at);
  });
  const BedStats s = bed->stats();
  for (const auto& w : s.warnings) ADD_FAILURE() << w;
  ASSERT_FALSE(pressures.empty());
  EXPECT_GE(*std::max_element(pressures.begin(), pressures.end()), 1500.0);
  const World& w = bed->world();
  ASSERT_EQ(bed->bed_walls(), 6u);
  const Wall& plate = *w.walls()[5];
  EXPECT_EQ(plate.name, "compaction_plate");
  EXPECT_FALSE(plate.enabled);
  EXPECT_EQ(plate.velocity, Vec3::Zero());
  // the compacted bed is at least as dense as the uncompacted one of the same seed
  EXPECT_LE(s.core_porosity, micro_bed()->stats().core_porosity + 0.01);
}
