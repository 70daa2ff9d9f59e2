// Checkpoint / restart: a run interrupted by a checkpoint continues bit for bit like the
// uninterrupted one at the same thread count, reruns are bit-identical, and broken files are
// refused with a clear reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "geometry/cylinder_wall.hpp"
#include "io/checkpoint.hpp"
#include "io/config.hpp"
#include "world/clumps.hpp"
#include "world/world.hpp"

using namespace regolith;
namespace fs = std::filesystem;

namespace {

// Per process, so builds that run the suite side by side do not share files.
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("regolith_test_checkpoint_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

struct RemoveScratch : ::testing::Environment {
  void TearDown() override { fs::remove_all(scratch("").parent_path()); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

// A bed pressed onto a floor inside a cylinder by a strong gravity (200 m/s^2), started from a
// jittered lattice with random velocities: within tens of steps it is full of particle and wall
// contacts with tangential and rolling history, and it keeps rearranging (neighbour rebuilds), so
// every part of the state matters. `moving` adds a lid that descends and spins.
std::unique_ptr<World> make_world(int threads, bool moving = false, bool sort = false) {
  auto w = std::make_unique<World>();
  w->settings().threads = threads;
  if (sort) w->settings().spatial_sort_min = 1;  // reorder particles at rebuilds even in this small bed
  w->settings().gravity = Vec3(0, 0, -200);
  Material grain;
  grain.name = "regolith";
  grain.density = 2900;
  grain.youngs_modulus = 45e6;
  grain.poisson_ratio = 0.3;
  w->materials().add(grain);
  Material steel;
  steel.name = "steel";
  steel.density = 7800;
  steel.youngs_modulus = 200e9;
  w->materials().add(steel);
  Interaction x;
  x.restitution = 0.3;
  x.friction = 0.6;
  x.rolling_friction = 0.1;
  w->materials().set_default_interaction(x);
  ContactModelSpec spec;
  spec.normal = "hertz";
  spec.tangential = "mindlin_history";
  spec.rolling = "epsd2";
  w->set_contact_model(spec);
  const double r = 1e-3, a = 2.02 * r;
  std::uint64_t s = 12345;
  auto jitter = [&s] {  // tiny LCG so the test does not depend on a library generator
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * 0x1.0p-53 - 0.5;
  };
  for (int k = 0; k < 6; ++k)
    for (int j = -4; j <= 4; ++j)
      for (int i = -4; i <= 4; ++i) {
        const double dx = 0.1 * r * jitter(), dy = 0.1 * r * jitter();
        const Vec3 c(i * a + dx, j * a + dy, r + k * a);
        if (std::hypot(c.x(), c.y()) > 8 * r) continue;
        const double ri = r * (1 + 0.004 * jitter());
        const double vx = jitter(), vy = jitter(), vz = jitter();
        const Vec3 v = 0.05 * Vec3(vx, vy, vz);
        w->add_sphere(c, ri, 0, v);
      }
  w->emplace_wall<PlaneWall>(Vec3(0, 0, 0), Vec3(0, 0, 1), 0.02).material = 1;
  auto& cyl = w->emplace_wall<CylinderWall>(Vec3(0, 0, 0), Vec3(0, 0, 1), 9 * r);
  cyl.material = 1;
  cyl.name = "column";
  if (moving) {
    auto& lid = w->emplace_wall<PlaneWall>(Vec3(0, 0, 6 * a + 0.5 * r), Vec3(0, 0, -1), 0.02);
    lid.material = 1;
    lid.name = "lid";
    lid.velocity = Vec3(0, 0, -0.05);
    lid.angular_velocity = Vec3(0, 0, 3.0);
  }
  w->initialise();
  return w;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_identical(const World& a, const World& b) {
  EXPECT_TRUE(same_bits(a.particles().x, b.particles().x)) << "positions differ";
  EXPECT_TRUE(same_bits(a.particles().v, b.particles().v)) << "velocities differ";
  EXPECT_TRUE(same_bits(a.particles().w, b.particles().w)) << "angular velocities differ";
  EXPECT_TRUE(same_bits(a.particles().f, b.particles().f)) << "forces differ";
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.steps(), b.steps());
  for (std::size_t k = 0; k < a.walls().size(); ++k) {
    EXPECT_EQ(a.walls()[k]->force, b.walls()[k]->force) << "wall " << k;
    EXPECT_EQ(a.walls()[k]->origin, b.walls()[k]->origin) << "wall " << k;
  }
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

void spit(const fs::path& p, const std::string& s) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << s;
}

std::string restore_error(const fs::path& file) {
  auto w = make_world(2);
  try {
    restore_checkpoint(*w, file.string());
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Checkpoint, RestartContinuesBitForBit) {
  for (int threads : {1, 2}) {
    auto a = make_world(threads);
    a->run(400);
    ASSERT_GT(a->touching_pairs(), 100u);  // the state under test really has contact history

    auto b = make_world(threads);
    b->run(200);
    const fs::path file = scratch("restart_" + std::to_string(threads) + ".ckpt");
    save_checkpoint(*b, file.string(), {{"note", "half way"}});
    b.reset();

    auto c = make_world(threads);  // a fresh world from the same set-up, then the file
    CheckpointExtras extras;
    const CheckpointInfo info = restore_checkpoint(*c, file.string(), &extras);
    EXPECT_EQ(info.steps, 200u);
    EXPECT_EQ(info.threads, threads);
    EXPECT_EQ(extras.at("note"), "half way");
    EXPECT_EQ(c->steps(), 200u);
    c->run(200);
    expect_identical(*a, *c);
  }
}

TEST(Checkpoint, RestartAcrossSpatialReorderingIsExact) {
  // The engine reorders particles at neighbour rebuilds; ids, not indices, identify them.
  auto a = make_world(2, false, true);
  a->run(400);
  ASSERT_GT(a->reorders(), 1u);
  auto b = make_world(2, false, true);
  b->run(200);
  ASSERT_GT(b->reorders(), 0u);
  const fs::path file = scratch("sorted.ckpt");
  save_checkpoint(*b, file.string());
  auto c = make_world(2, false, true);
  restore_checkpoint(*c, file.string());
  c->run(200);
  expect_identical(*a, *c);
  EXPECT_EQ(a->particles().id, c->particles().id);
}

TEST(Checkpoint, FixedSeedAndThreadsRerunIdentically) {
  auto a = make_world(2), b = make_world(2);
  a->run(300);
  b->run(300);
  expect_identical(*a, *b);
}

TEST(Checkpoint, RestartFromAConfigFileWorld) {
  // The way a user restarts: the same YAML builds the world, the file supplies the state.
  const std::string cfg = std::string(REGOLITH_SOURCE_DIR) + "/test/data/config/checkpoint_world.yaml";
  auto build = [&] {
    auto w = std::make_unique<World>();
    load_world(cfg, *w);
    w->initialise();
    return w;
  };
  auto a = build();
  a->run(300);
  auto b = build();
  b->run(150);
  const fs::path file = scratch("config.ckpt");
  save_checkpoint(*b, file.string());
  auto c = build();
  restore_checkpoint(*c, file.string());
  c->run(150);
  expect_identical(*a, *c);
}

TEST(Checkpoint, MovingWallsRestartToRoundOff) {
  // Wall geometry is re-posed rigidly from the set-up pose; Wall has no geometry-state interface,
  // so a moved wall is restored to round-off rather than bit for bit.
  auto a = make_world(2, true);
  a->run(300);
  auto b = make_world(2, true);
  b->run(150);
  const fs::path file = scratch("moving.ckpt");
  save_checkpoint(*b, file.string());
  auto c = make_world(2, true);
  restore_checkpoint(*c, file.string());
  EXPECT_EQ(c->walls()[2]->origin, b->walls()[2]->origin);
  EXPECT_EQ(c->walls()[2]->orientation.coeffs(), b->walls()[2]->orientation.coeffs());
  c->run(150);
  double dx = 0, scale = 0;
  for (std::size_t i = 0; i < a->particles().size(); ++i) {
    dx = std::max(dx, (a->particles().x[i] - c->particles().x[i]).norm());
    scale = std::max(scale, a->particles().radius[i]);
  }
  EXPECT_LT(dx, 1e-9 * scale);
  EXPECT_EQ(a->walls()[2]->origin, c->walls()[2]->origin);
}

TEST(Checkpoint, TruncatedFileIsRefused) {
  auto w = make_world(2);
  w->run(10);
  const fs::path file = scratch("trunc.ckpt");
  save_checkpoint(*w, file.string());
  const std::string good = slurp(file);
  spit(file, good.substr(0, good.size() / 2));
  const std::string e = restore_error(file);
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(e.find(file.string()), std::string::npos) << e;
  spit(file, good.substr(0, 10));
  EXPECT_NE(restore_error(file).find("truncated"), std::string::npos);
  EXPECT_THROW(read_checkpoint_info(file.string()), CheckpointError);
}

TEST(Checkpoint, CorruptedFileIsRefused) {
  auto w = make_world(2);
  w->run(10);
  const fs::path file = scratch("corrupt.ckpt");
  save_checkpoint(*w, file.string());
  std::string s = slurp(file);
  s[s.size() / 2] ^= 0x10;
  spit(file, s);
  const std::string e = restore_error(file);
  EXPECT_NE(e.find("checksum mismatch"), std::string::npos) << e;
  EXPECT_NE(e.find("corrupted"), std::string::npos) << e;

  spit(file, "not a checkpoint at all, just some text");
  EXPECT_NE(restore_error(file).find("not a regolith checkpoint"), std::string::npos);
  fs::remove(file);
  EXPECT_NE(restore_error(file).find("cannot open"), std::string::npos);
}

TEST(Checkpoint, MismatchedSetUpIsRefused) {
  auto w = make_world(2);
  w->run(10);
  const fs::path file = scratch("mismatch.ckpt");
  save_checkpoint(*w, file.string());
  const CheckpointInfo info = read_checkpoint_info(file.string());
  EXPECT_EQ(info.steps, 10u);
  EXPECT_EQ(info.particles, w->particles().size());
  EXPECT_EQ(info.version, kCheckpointVersion);

  auto other = make_world(2);
  other->materials().material(1).name = "glass";
  try {
    restore_checkpoint(*other, file.string());
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("materials[1] is 'glass' here but 'steel'"), std::string::npos)
        << e.what();
  }
  auto walls = make_world(2, true);  // one wall more
  EXPECT_THROW(restore_checkpoint(*walls, file.string()), CheckpointError);
  auto moved = make_world(2);  // a wider floor plate: another shape, not another pose
  moved->walls()[0] = std::make_unique<PlaneWall>(Vec3(0, 0, 0), Vec3(0, 0, 1), 0.03);
  moved->walls()[0]->material = 1;
  try {
    restore_checkpoint(*moved, file.string());
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another geometry"), std::string::npos) << e.what();
  }
}

namespace {
// Dimer and trimer clumps with free spheres between them, pressed onto a floor.
std::unique_ptr<World> make_clump_world(bool with_clumps = true) {
  auto w = std::make_unique<World>();
  w->settings().threads = 2;
  w->settings().gravity = Vec3(0, 0, -200);
  Material m;
  m.name = "grain";
  w->materials().add(m);
  Interaction x;
  x.restitution = 0.3;
  x.friction = 0.5;
  w->materials().set_default_interaction(x);
  const double r = 1e-3;
  ClumpSet& clumps = ClumpSet::of(*w);
  const int dimer = clumps.add_template(ClumpTemplate::from_spheres("dimer", {Vec3(-0.6 * r, 0, 0), Vec3(0.6 * r, 0, 0)}, {r, r}));
  const int trimer = clumps.add_template(
      ClumpTemplate::from_spheres("trimer", {Vec3(-0.7 * r, 0, 0), Vec3(0.7 * r, 0, 0), Vec3(0, 0.8 * r, 0)}, {r, r, 0.8 * r}));
  int k = 0;
  for (int layer = 0; layer < 4; ++layer)
    for (int j = -2; j <= 2; ++j)
      for (int i = -2; i <= 2; ++i, ++k) {
        const Vec3 c(i * 3.3 * r, j * 3.3 * r, 1.05 * r + layer * 3.1 * r);
        const Quat q(Eigen::AngleAxisd(0.7 * k, Vec3(0.3, 0.5, 1).normalized()));
        const Vec3 v(0.02 * ((k * 7) % 5 - 2), 0.02 * ((k * 3) % 5 - 2), -0.1 * (1 + layer));
        if (k % 3 == 2 || !with_clumps) w->add_sphere(c, r, 0, v);
        else clumps.add(*w, k % 3 == 0 ? dimer : trimer, 0, c, q, v, Vec3(0, 0, 20.0 * (k % 2) - 10.0));
      }
  w->emplace_wall<PlaneWall>(Vec3(0, 0, 0), Vec3(0, 0, 1));
  w->initialise();
  return w;
}
}  // namespace

TEST(Checkpoint, ClumpsRestartBitForBit) {
  auto a = make_clump_world();
  a->run(400);
  ASSERT_GT(a->touching_pairs(), 10u);
  auto b = make_clump_world();
  b->run(200);
  const fs::path file = scratch("clumps.ckpt");
  save_checkpoint(*b, file.string());
  auto c = make_clump_world();
  restore_checkpoint(*c, file.string());
  c->run(200);
  expect_identical(*a, *c);
  const auto& ca = dynamic_cast<const ClumpSet&>(*a->body_dynamics());
  const auto& cc = dynamic_cast<const ClumpSet&>(*c->body_dynamics());
  ASSERT_EQ(ca.bodies(), cc.bodies());
  for (std::size_t i = 0; i < ca.bodies(); ++i) {
    EXPECT_EQ(ca.state(i).x, cc.state(i).x);
    EXPECT_EQ(ca.state(i).L, cc.state(i).L);
    EXPECT_EQ(ca.state(i).q.coeffs(), cc.state(i).q.coeffs());
  }
  // A world configured without clumps (materials and walls, free spheres that the restore
  // replaces) takes them back from the file's composition and continues the same.
  auto spheres_only = make_clump_world(false);
  restore_checkpoint(*spheres_only, file.string());
  ASSERT_NE(dynamic_cast<const ClumpSet*>(spheres_only->body_dynamics()), nullptr);
  spheres_only->run(200);
  expect_identical(*a, *spheres_only);
  const auto& cs = dynamic_cast<const ClumpSet&>(*spheres_only->body_dynamics());
  ASSERT_EQ(ca.bodies(), cs.bodies());
  for (std::size_t i = 0; i < ca.bodies(); ++i) {
    EXPECT_EQ(ca.state(i).x, cs.state(i).x);
    EXPECT_EQ(ca.state(i).q.coeffs(), cs.state(i).q.coeffs());
    EXPECT_EQ(ca.template_of(i), cs.template_of(i));
    EXPECT_EQ(ca.mass(i), cs.mass(i));
  }
  // A world whose clumps are not the saved ones is refused.
  auto more = make_clump_world();
  ClumpSet& extra = ClumpSet::of(*more);
  extra.add(*more, 0, 0, Vec3(0, 0, 0.05));
  try {
    restore_checkpoint(*more, file.string());
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("clumps"), std::string::npos) << e.what();
  }
}

// Particle ids stay unique when grains are removed and others added (levelling, a recycled bed
// window): the neighbour list keys contact history by id. The counter survives a restart, so
// the restarted world hands out the same ids and continues bit for bit.
TEST(Checkpoint, IdsStayUniqueAfterRemovalsAndRestart) {
  auto a = make_world(1);
  a->run(50);
  const std::size_t n0 = a->particles().size();
  const std::uint64_t top = *std::max_element(a->particles().id.begin(), a->particles().id.end());
  // remove the grain with the largest id and every third one
  a->remove_particles_if_not([&](std::size_t k) {
    const std::uint64_t id = a->particles().id[k];
    return id != top && id % 3 != 0;
  });
  ASSERT_LT(a->particles().size(), n0);
  auto add_five = [](World& w) {
    for (int k = 0; k < 5; ++k) w.add_sphere(Vec3(-4e-3 + 2e-3 * k, 0, 0.02), 1e-3, 0);
  };
  add_five(*a);
  std::vector<std::uint64_t> ids = a->particles().id;
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end()) << "two particles share an id";
  for (std::size_t k = a->particles().size() - 5; k < a->particles().size(); ++k)
    EXPECT_GT(a->particles().id[k], top) << "a new grain took the id of a removed or live one";
  // the newest grain leaves again: the counter, not the largest live id, says what comes next
  const std::uint64_t newest = a->particles().id.back();
  a->remove_particles_if_not([&](std::size_t k) { return a->particles().id[k] != newest; });
  a->run(20);
  const fs::path file = scratch("ids.ckpt");
  save_checkpoint(*a, file.string());
  auto b = make_world(1);
  restore_checkpoint(*b, file.string());
  EXPECT_EQ(b->particles().next_id, newest + 1);
  EXPECT_EQ(b->particles().next_id, a->particles().next_id);
  add_five(*a);
  add_five(*b);
  EXPECT_EQ(a->particles().id, b->particles().id);
  a->run(100);
  b->run(100);
  expect_identical(*a, *b);
}
