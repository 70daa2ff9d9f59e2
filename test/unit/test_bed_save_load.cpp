// Saving, loading and resetting a bed (terrain/bed.hpp): a loaded bed steps bit for bit like the
// saved one, reset() returns to the prepared state exactly, and load refuses a changed material,
// another bed's checkpoint and a missing one, naming what.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>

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

void put_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

void expect_same_state(const World& a, const World& b) {
  const Particles& pa = a.particles();
  const Particles& pb = b.particles();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) {
    ASSERT_EQ(pa.x[k], pb.x[k]) << "position of grain " << k;
    ASSERT_EQ(pa.v[k], pb.v[k]) << "velocity of grain " << k;
    ASSERT_EQ(pa.w[k], pb.w[k]) << "spin of grain " << k;
  }
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.steps(), b.steps());
}

// The shipped material: recorded relative to the package.
const std::unique_ptr<Bed>& shipped_bed() {
  static std::unique_ptr<Bed> bed = Bed::prepare(micro_description());
  return bed;
}

}  // namespace

TEST(BedSaveLoad, LoadedBedStepsBitIdentically) {
  const std::string dir = temp_dir("bit_identity");
  Bed& a = *shipped_bed();
  a.save(dir + "/bed.yaml");
  EXPECT_TRUE(fs::exists(dir + "/bed.ckpt"));
  const std::string text = file_text(dir + "/bed.yaml");
  EXPECT_NE(text.find("file: config/materials/fjs1_calibrated.yaml"), std::string::npos) << text;
  EXPECT_NE(text.find("relative_to: package"), std::string::npos) << text;
  EXPECT_NE(text.find("hash: " + hash_text(file_hash("config/materials/fjs1_calibrated.yaml"))), std::string::npos);
  std::unique_ptr<Bed> b = Bed::load(dir + "/bed.yaml");
  expect_same_state(a.world(), b->world());
  EXPECT_EQ(b->stats().porosity, a.stats().porosity);
  EXPECT_EQ(b->stats().inserted, a.stats().inserted);
  ASSERT_EQ(b->initial_height_map().z.size(), a.initial_height_map().z.size());
  for (std::size_t q = 0; q < a.initial_height_map().z.size(); ++q) {
    const float za = a.initial_height_map().z[q], zb = b->initial_height_map().z[q];
    EXPECT_TRUE(za == zb || (std::isnan(za) && std::isnan(zb)));
  }
  // Disturb both alike: a plate pushed into the bed, then step (a moving wall makes the lists
  // rebuild and the contact history matter).
  for (Bed* bed : {&a, b.get()}) {
    auto& plate = bed->world().emplace_wall<PlaneWall>(Vec3(0.015, 0, bed->stats().surface_max), Vec3(0, 0, -1), 0.008);
    plate.name = "probe";
    plate.material = bed->wall_material();
    plate.velocity = Vec3(0, 0, -0.05);
  }
  a.world().run(600);
  b->world().run(600);
  expect_same_state(a.world(), b->world());
  EXPECT_EQ(a.world().walls().back()->force, b->world().walls().back()->force);
  EXPECT_GT(a.world().walls().back()->force.z(), 0.0);  // the plate touched the grains
  // save is refused while the probe is in the world ...
  try {
    a.save(dir + "/again.yaml");
    ADD_FAILURE() << "saved with a foreign wall";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'probe'"), std::string::npos) << e.what();
  }
  // ... and reset returns both to the prepared state exactly, keeping the probe
  a.reset();
  b->reset();
  std::unique_ptr<Bed> c = Bed::load(dir + "/bed.yaml");
  expect_same_state(a.world(), c->world());
  expect_same_state(b->world(), c->world());
  EXPECT_EQ(a.world().walls().size(), a.bed_walls() + 1);
  a.world().walls().pop_back();  // leave the shared bed as prepared
}

TEST(BedSaveLoad, ResetRepeatsTheSameSteps) {
  Bed& bed = *shipped_bed();
  bed.reset();
  bed.world().run(300);
  std::vector<Vec3> first = bed.world().particles().x;
  bed.reset();
  bed.world().run(300);
  const Particles& p = bed.world().particles();
  ASSERT_EQ(first.size(), p.size());
  for (std::size_t k = 0; k < p.size(); ++k) ASSERT_EQ(first[k], p.x[k]) << k;
  bed.reset();
}

TEST(BedSaveLoad, RefusesAChangedMaterial) {
  const std::string dir = temp_dir("material_hash");
  const std::string mat = dir + "/fjs1_copy.yaml";
  put_text(mat, file_text("config/materials/fjs1_calibrated.yaml"));
  BedDescription d = micro_description();
  d.material_file = mat;
  std::unique_ptr<Bed> bed = Bed::prepare(d);
  EXPECT_EQ(bed->material_reference_kind(), "absolute");
  bed->save(dir + "/bed.yaml");
  EXPECT_NO_THROW(Bed::load(dir + "/bed.yaml"));
  put_text(mat, file_text(mat) + "# edited\n");  // same values, other bytes: another file
  std::string m = refusal([&] { Bed::load(dir + "/bed.yaml"); });
  EXPECT_NE(m.find("material.hash"), std::string::npos) << m;
  EXPECT_NE(m.find("fjs1_copy.yaml"), std::string::npos) << m;
  fs::remove(mat);
  m = refusal([&] { Bed::load(dir + "/bed.yaml"); });
  EXPECT_NE(m.find("material.file"), std::string::npos) << m;
}

TEST(BedSaveLoad, RefusesAnotherBedsCheckpoint) {
  const std::string dir_a = temp_dir("mismatch_a"), dir_b = temp_dir("mismatch_b");
  shipped_bed()->save(dir_a + "/bed.yaml");
  BedDescription d = micro_description();
  d.length = 0.033;  // another bin: its end wall elsewhere
  Bed::prepare(d)->save(dir_b + "/bed.yaml");
  // another bed's checkpoint under this bed file's name: the recorded hash differs
  fs::copy_file(dir_b + "/bed.ckpt", dir_a + "/bed.ckpt", fs::copy_options::overwrite_existing);
  std::string m = refusal([&] { Bed::load(dir_a + "/bed.yaml"); });
  EXPECT_NE(m.find("checkpoint.hash"), std::string::npos) << m;
  // ... and with the hash edited to match, the checkpoint itself does not fit the description
  const std::string hb = hash_text(file_hash(dir_a + "/bed.ckpt"));
  std::string text = file_text(dir_a + "/bed.yaml");
  const std::regex ckpt_hash("checkpoint:\\n  file: bed.ckpt\\n  hash: ([0-9a-f]{16})");
  std::smatch found;
  ASSERT_TRUE(std::regex_search(text, found, ckpt_hash)) << text;
  text.replace(std::size_t(found.position(1)), 16, hb);
  put_text(dir_a + "/bed.yaml", text);
  m = refusal([&] { Bed::load(dir_a + "/bed.yaml"); });
  EXPECT_NE(m.find("checkpoint: does not match the bed description"), std::string::npos) << m;
  EXPECT_NE(m.find("bin.length"), std::string::npos) << m;
  // a missing checkpoint
  fs::remove(dir_a + "/bed.ckpt");
  m = refusal([&] { Bed::load(dir_a + "/bed.yaml"); });
  EXPECT_NE(m.find("checkpoint.file"), std::string::npos) << m;
  // not a bed file at all
  put_text(dir_a + "/other.yaml", "format: something else\n");
  m = refusal([&] { Bed::load(dir_a + "/other.yaml"); });
  EXPECT_NE(m.find("format"), std::string::npos) << m;
  EXPECT_NE(m.find("not a bed file"), std::string::npos) << m;
}

// A bed saved outside the package (a cluster's shared folder, /tmp) and loaded from there, with
// the working folder outside the package too, still finds its package material: through the
// package this build was made from, checked by the material's hash.
TEST(BedSaveLoad, LoadsFromOutsideThePackage) {
  const std::string dir = temp_dir("outside");
  shipped_bed()->save(dir + "/bed.yaml");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  std::string error;
  std::unique_ptr<Bed> b;
  try {
    b = Bed::load("bed.yaml");
  } catch (const std::exception& e) {
    error = e.what();
  }
  fs::current_path(cwd);
  ASSERT_TRUE(b) << error;
  EXPECT_EQ(b->world().particles().size(), shipped_bed()->world().particles().size());
}
