// A soil bed of clumps (terrain/bed.hpp, BedDescription::shape): seed 000's four shape classes
// rained, settled and levelled whole; porosity against an independent count of points inside the
// spheres' union; compaction; save, load and reset to the bit; and the refusals: a shape the material was not
// calibrated with, a spread of sizes, and the protocols that need single spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "geometry/wall.hpp"
#include "protocols/plate_sinkage.hpp"
#include "protocols/shear_test.hpp"
#include "terrain/bed.hpp"
#include "terrain/bed_window.hpp"
#include "test_bed_support.hpp"
#include "world/clumps.hpp"
#include "world/world.hpp"

using namespace regolith;
using regolith::bed_test::temp_dir;
using regolith::bed_test::file_text;
using regolith::bed_test::refusal;
namespace fs = std::filesystem;

namespace {

// The shipped clump material at a 3 mm equivalent diameter (few grains: a quick bed), its shape
// file named absolutely since the copy lives in a temporary folder.
std::string clump_material(const std::string& dir) {
  std::string text = file_text("config/materials/fjs1_seed000_clumps.yaml");
  text = std::regex_replace(text, std::regex("d50: 1\\.0e-3"), "d50: 3.0e-3");
  text = std::regex_replace(text, std::regex("shape: \\.\\./clumps/fjs1_mix\\.yaml"),
                            "shape: " + fs::absolute("config/clumps/fjs1_mix.yaml").string());
  const std::string path = dir + "/clump_material.yaml";
  std::ofstream(path) << text;
  return path;
}

// A 26 x 21 mm bin, 20 mm deep (4 diameters of the sphere that holds the longest class), of 3 mm
// clumps, rained fast.
BedDescription clump_description() {
  BedDescription d = bed_test::micro_description();
  d.material_file = clump_material(temp_dir("clump_material"));
  d.size_distribution_yaml = "";  // the material's d50
  d.length = 0.026;
  d.width = 0.021;
  d.depth = 0.020;
  d.time_step_safety = 0.3;
  d.pluviation.deposition_rate = 3000;
  d.pluviation.drop_height = 0;
  d.pluviation.overfill = 1.1;
  d.settling.kinetic_energy_per_grain = 1e-8;  // J per clump of 19 mg: about 3 cm/s
  d.settling.max_time = 0.4;
  return d;
}

const std::unique_ptr<Bed>& clump_bed() {
  static std::unique_ptr<Bed> bed = Bed::prepare(clump_description());
  return bed;
}

// Solid fraction below z = h by counting the points of a regular grid of spacing `step` inside any
// sphere (the union of every clump's members, overlaps once): independent of the bed's stats,
// which take each member's spherical caps times its clump's union-to-spheres volume ratio.
double counted_solid_below(const Particles& p, double L, double W, double h, double step) {
  // the spheres binned in x-y columns of the grid's points
  const int nx = int(L / step), ny = int(W / step), nz = int(h / step);
  double rmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  const double cell = 2 * rmax;
  const int cx = int(std::ceil(L / cell)) + 1, cy = int(std::ceil(W / cell)) + 1;
  std::vector<std::vector<std::size_t>> bins(std::size_t(cx * cy));
  for (std::size_t k = 0; k < p.size(); ++k) {
    const int i = std::clamp(int(p.x[k].x() / cell), 0, cx - 1), j = std::clamp(int((p.x[k].y() + 0.5 * W) / cell), 0, cy - 1);
    bins[std::size_t(j * cx + i)].push_back(k);
  }
  std::size_t inside = 0, total = 0;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b) {
      const double x = (a + 0.5) * step, y = -0.5 * W + (b + 0.5) * step;
      std::vector<std::size_t> near;
      const int i = int(x / cell), j = int((y + 0.5 * W) / cell);
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          const int ii = i + di, jj = j + dj;
          if (ii < 0 || jj < 0 || ii >= cx || jj >= cy) continue;
          for (std::size_t k : bins[std::size_t(jj * cx + ii)]) near.push_back(k);
        }
      for (int c = 0; c < nz; ++c) {
        const double z = (c + 0.5) * step;
        ++total;
        for (std::size_t k : near) {
          const Vec3 d = p.x[k] - Vec3(x, y, z);
          if (d.squaredNorm() <= p.radius[k] * p.radius[k]) {
            ++inside;
            break;
          }
        }
      }
    }
  return double(inside) / double(total);
}

}  // namespace

TEST(ClumpBed, RainsTheShapeClassesAndLevelsWholeGrains) {
  const Bed& bed = *clump_bed();
  const World& w = bed.world();
  const auto* cs = dynamic_cast<const ClumpSet*>(w.body_dynamics());
  ASSERT_NE(cs, nullptr) << "the material's shape is clumps: the bed must be of clumps";
  const BedStats s = bed.stats();
  const Particles& p = w.particles();
  EXPECT_EQ(s.grains, cs->bodies());
  EXPECT_EQ(s.particles, p.size());
  EXPECT_GT(s.grains, 150u);
  EXPECT_EQ(std::count(p.body.begin(), p.body.end(), -1), 0) << "a clump lost a member to the levelling";
  // the four classes of the mix, each near its quarter, every clump whole and rigid
  std::vector<int> per_class(std::size_t(cs->templates()), 0);
  std::size_t members = 0;
  for (std::size_t c = 0; c < cs->bodies(); ++c) {
    const ClumpTemplate& t = cs->clump_template(cs->template_of(c));
    ++per_class[std::size_t(cs->template_of(c))];
    const auto m = cs->members(c);
    ASSERT_EQ(m.size(), t.offsets.size());
    members += m.size();
    for (std::size_t k : m) EXPECT_EQ(p.body[k], int(c));
    EXPECT_NEAR((p.x[m[0]] - p.x[m.back()]).norm(), (t.offsets[0] - t.offsets.back()).norm(), 1e-12);
    // levelled by the centre of mass, then settled (down)
    EXPECT_LE(cs->state(c).x.z(), bed.depth() + 0.1 * bed.d50());
    // at the material's equivalent diameter
    EXPECT_NEAR(t.equivalent_diameter(), 3.0e-3, 1e-9);
  }
  EXPECT_EQ(members, p.size());
  ASSERT_EQ(per_class.size(), 4u);
  for (int n : per_class) EXPECT_GT(n, int(s.grains) / 8) << "a shape class is missing from the rain";
  EXPECT_GT(s.inserted, s.grains);  // the overfill was cut off
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  // porosity against the grid count (0.1 mm points; spheres of 0.5-1.5 mm radius)
  const double solid = counted_solid_below(p, bed.length(), bed.width(), s.surface_mean, 1e-4);
  EXPECT_NEAR(s.porosity, 1 - solid, 0.01);
  EXPECT_NEAR(s.bulk_density, bed.material().material.density * solid, 0.01 * bed.material().material.density);
  // angular grains with adhesion rained into a small box pack looser than dense random spheres
  EXPECT_GT(s.porosity, 0.36);
  EXPECT_LT(s.porosity, 0.65);
}

TEST(ClumpBed, SavedLoadedAndResetToTheBit) {
  const std::string dir = temp_dir("clump_save");
  Bed& a = *clump_bed();
  a.save(dir + "/bed.yaml");
  std::unique_ptr<Bed> b = Bed::load(dir + "/bed.yaml");
  const auto& ca = dynamic_cast<const ClumpSet&>(*std::as_const(a.world()).body_dynamics());
  const auto& cb = dynamic_cast<const ClumpSet&>(*std::as_const(b->world()).body_dynamics());
  ASSERT_EQ(ca.bodies(), cb.bodies());
  EXPECT_EQ(b->stats().porosity, a.stats().porosity);
  // both disturbed alike: a plate pressed in, then stepped
  for (Bed* bed : {&a, b.get()}) {
    auto& plate = bed->world().emplace_wall<PlaneWall>(Vec3(0.013, 0, a.stats().surface_max), Vec3(0, 0, -1), 0.006);
    plate.velocity = Vec3(0, 0, -0.05);
    bed->world().run(300);
  }
  const Particles& pa = std::as_const(a.world()).particles();
  const Particles& pb = std::as_const(b->world()).particles();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) {
    ASSERT_EQ(pa.x[k], pb.x[k]) << "sphere " << k;
    ASSERT_EQ(pa.w[k], pb.w[k]) << "sphere " << k;
  }
  for (std::size_t c = 0; c < ca.bodies(); ++c) {
    ASSERT_EQ(ca.state(c).q.coeffs(), cb.state(c).q.coeffs()) << "clump " << c;
    ASSERT_EQ(ca.state(c).L, cb.state(c).L) << "clump " << c;
  }
  // reset: back to the bed as prepared, every clump where it was
  const std::unique_ptr<Bed> fresh = Bed::load(dir + "/bed.yaml");
  a.reset();
  const auto& cf = dynamic_cast<const ClumpSet&>(*std::as_const(fresh->world()).body_dynamics());
  for (std::size_t c = 0; c < ca.bodies(); ++c) ASSERT_EQ(ca.state(c).x, cf.state(c).x) << "clump " << c;
  remove_walls_from(a.world(), a.bed_walls());
}

TEST(ClumpBed, RefusesWhatItCannotDo) {
  const std::string dir = temp_dir("clump_refusals");
  // spheres of a material calibrated with clumps, and clumps of one calibrated with spheres
  BedDescription d = clump_description();
  d.shape = "sphere";
  std::string m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("particles.shape"), std::string::npos) << m;
  EXPECT_NE(m.find("force: true"), std::string::npos) << m;
  d = bed_test::micro_description();
  d.shape = fs::absolute("config/clumps/fjs1_mix.yaml").string();
  m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("particles.shape"), std::string::npos) << m;
  EXPECT_NE(m.find("'sphere' grains"), std::string::npos) << m;
  // a missing shape file
  d = clump_description();
  d.shape = dir + "/no_such_shape.yaml";
  d.force = true;
  m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("particles.shape"), std::string::npos) << m;
  EXPECT_NE(m.find("no_such_shape.yaml"), std::string::npos) << m;
  // a spread of sizes: clumps take one equivalent diameter
  d = clump_description();
  d.size_distribution_yaml = "{type: uniform, units: mm, min: 2.5, max: 3.5}";
  m = refusal([&] { Bed::prepare(d); });
  EXPECT_NE(m.find("particles.size_distribution"), std::string::npos) << m;
  EXPECT_NE(m.find("monodisperse"), std::string::npos) << m;
  // the protocols that need single spheres say so
  Bed& bed = *clump_bed();
  m = refusal([&] { BedWindow window(bed, 0.006, 0.006); });
  EXPECT_NE(m.find("clumps"), std::string::npos) << m;
  ShearTestConfig sc;
  const ShearTestResult r = run_shear_test(soil_bin_of(bed), sc);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("clumps"), std::string::npos) << r.error;
}

// A bed that names its clump shape itself (a sphere-calibrated material of the package, forced)
// saves that shape as it saves the material, package-relative, and loads it back.
TEST(ClumpBed, ExplicitShapeIsSavedPackageRelative) {
  BedDescription d = clump_description();
  d.material_file = fs::absolute("config/materials/fjs1_calibrated.yaml").string();
  d.size_distribution_yaml = "{type: monodisperse, units: mm, diameter: 3}";
  d.shape = fs::absolute("config/clumps/fjs1_mix.yaml").string();
  d.force = true;
  d.settling.max_time = 0.05;
  const std::unique_ptr<Bed> a = Bed::prepare(d);
  const std::string dir = temp_dir("clump_explicit_shape");
  a->save(dir + "/bed.yaml");
  const YAML::Node saved = YAML::LoadFile(dir + "/bed.yaml");
  EXPECT_EQ(saved["description"]["particles"]["shape"].as<std::string>(), "config/clumps/fjs1_mix.yaml")
      << "the shape must be named within the package, not by this machine's path";
  const std::unique_ptr<Bed> b = Bed::load(dir + "/bed.yaml");
  const auto& ca = dynamic_cast<const ClumpSet&>(*std::as_const(a->world()).body_dynamics());
  const auto& cb = dynamic_cast<const ClumpSet&>(*std::as_const(b->world()).body_dynamics());
  EXPECT_EQ(ca.bodies(), cb.bodies());
}

// The compaction plate presses a bed of clumps to its target pressure, is parked, and leaves the
// bed at least as dense as the same rain uncompacted.
TEST(ClumpBed, CompactionPressesToItsTarget) {
  BedDescription d = clump_description();
  d.compaction.enabled = true;
  d.compaction.target_pressure = 2000;  // Pa: about five times the deposit's weight per area
  d.compaction.speed = 0.05;
  d.compaction.max_time = 0.4;
  double most = 0;
  const std::unique_ptr<Bed> bed =
      Bed::prepare(d, [&](const BedProgress& p) { most = std::max(most, bed_test::compaction_pressure(p)); });
  const BedStats s = bed->stats();
  for (const auto& w : s.warnings) ADD_FAILURE() << w;
  EXPECT_GE(most, 2000.0);
  const Wall& plate = *std::as_const(bed->world()).walls()[5];
  EXPECT_EQ(plate.name, "compaction_plate");
  EXPECT_FALSE(plate.enabled);
  EXPECT_LE(s.core_porosity, clump_bed()->stats().core_porosity + 0.01);
  EXPECT_GT(s.grains, 0u);
}
