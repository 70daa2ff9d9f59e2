// regolith_bed: prepare a soil bin of calibrated regolith (terrain/bed.hpp), save it, and write
// what it looks like; ROS-free.
//
//   regolith_bed [--config FILE] [--out DIR] [--set KEY=VALUE]... [--load BED] [--steps N] [--quiet]
//
// Prepares the bed of FILE (default config/beds/default.yaml), printing progress and its stats,
// and writes into DIR (default out/bed): bed.yaml + bed.ckpt (Bed::save; Bed::load reads them),
// particles.vtp and walls.vtp (ParaView), height_map.csv (x, y, z per cell; NaN where no grain)
// and height_map.pgm + height_map.yaml (a grey image of the surface, with its resolution, origin
// and the heights of black and white). --load BED starts from a saved bed instead. --steps N then
// steps the bed N times and prints the step speed (the benchmark, bench/bed_bench.sh).
// Exit status: 0 done, 1 bad description or input, 2 bad command line, 3 unstable, 4 output failed.
// OpenMP threads wait passively unless OMP_WAIT_POLICY is set (active suits dedicated cores).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "io/vtk.hpp"
#include "io/yaml_section.hpp"
#include "terrain/bed.hpp"
#include "world/world.hpp"

using namespace regolith;
namespace fs = std::filesystem;

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* kUsage =
    "usage: regolith_bed [--config FILE] [--out DIR] [--set KEY=VALUE]... [--load BED] [--steps N] [--quiet]\n"
    "  --config FILE    bed description (default config/beds/default.yaml)\n"
    "  --out DIR        output folder (default out/bed): bed.yaml, bed.ckpt, VTK, height map\n"
    "  --set KEY=VALUE  override a key of the description (dotted path, e.g. bin.depth=0.03)\n"
    "  --load BED       start from a saved bed file instead of preparing one\n"
    "  --steps N        afterwards step the bed N times and print the step speed\n"
    "  --quiet          no progress lines\n";

double peak_rss_bytes() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::atof(line.c_str() + 6);
  return 0;
}

void write_height_map(const HeightMap& m, const std::string& dir) {
  {
    std::ofstream f(dir + "/height_map.csv");
    f << "x_m,y_m,z_m\n";
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const float z = m.at(i, j);
        f << number_text(m.x0 + (i + 0.5) * m.resolution) << "," << number_text(m.y0 + (j + 0.5) * m.resolution) << ","
          << (std::isnan(z) ? std::string("nan") : number_text(double(z))) << "\n";
      }
    if (!f) throw std::runtime_error("cannot write " + dir + "/height_map.csv");
  }
  float lo = INFINITY, hi = -INFINITY;
  for (float z : m.z)
    if (!std::isnan(z)) lo = std::min(lo, z), hi = std::max(hi, z);
  if (!(hi > lo)) hi = lo + 1e-6f;
  {
    // Row 0 of the image is the largest y (an image is viewed from above with +x right, +y up).
    std::ofstream f(dir + "/height_map.pgm", std::ios::binary);
    f << "P5\n" << m.nx << " " << m.ny << "\n255\n";
    for (int j = m.ny - 1; j >= 0; --j)
      for (int i = 0; i < m.nx; ++i) {
        const float z = m.at(i, j);
        const int g = std::isnan(z) ? 0 : 1 + int(std::lround(254.0 * (z - lo) / (hi - lo)));
        f.put(char(std::clamp(g, 0, 255)));
      }
    if (!f) throw std::runtime_error("cannot write " + dir + "/height_map.pgm");
  }
  std::ofstream f(dir + "/height_map.yaml");
  f << "# Height map of the grain surface (frame bed, z up): height_map.pgm, grey 1..255 from z_black to\n"
       "# z_white, 0 where no grain covers the cell; the image's top row is the largest y.\n";
  f << "image: height_map.pgm\n";
  f << "resolution: " << number_text(m.resolution) << "   # m per cell\n";
  f << "origin: [" << number_text(m.x0) << ", " << number_text(m.y0) << "]   # m, lower corner of cell (0, 0)\n";
  f << "size: [" << m.nx << ", " << m.ny << "]   # cells along x, y\n";
  f << "z_black: " << number_text(double(lo)) << "   # m, grey 1\n";
  f << "z_white: " << number_text(double(hi)) << "   # m, grey 255\n";
  if (!f) throw std::runtime_error("cannot write " + dir + "/height_map.yaml");
}

void print_stats(const BedStats& s) {
  std::printf("particles %zu (inserted %zu)\n", s.particles, s.inserted);
  if (s.grains != s.particles) std::printf("grains %zu clumps of %zu spheres\n", s.grains, s.particles);
  std::printf("porosity %.4f  core_porosity %.4f  bulk_density %.1f kg/m^3\n", s.porosity, s.core_porosity, s.bulk_density);
  std::printf("surface mean %.5f m  std %.5f m  min %.5f m  max %.5f m\n", s.surface_mean, s.surface_std, s.surface_min,
              s.surface_max);
  std::printf("time_step %.4g s  simulated %.4f s  preparation %.2f s wall-clock\n", s.time_step, s.simulated_seconds,
              s.preparation_seconds);
  for (const auto& w : s.warnings) std::printf("warning: %s\n", w.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  // Spinning waits cost many times the work on a shared machine, and libgomp reads its wait
  // policy only at start-up: ask for sleeping waits and start again, unless the user chose one.
  if (!std::getenv("OMP_WAIT_POLICY") && setenv("OMP_WAIT_POLICY", "PASSIVE", 1) == 0) execv("/proc/self/exe", argv);
  std::string config = "config/beds/default.yaml", out = "out/bed", load;
  std::vector<std::string> sets;
  long long steps = 0;
  bool quiet = false;
  try {
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      auto value = [&]() -> std::string {
        if (k + 1 >= argc) throw UsageError(a + ": needs a value");
        return argv[++k];
      };
      if (a == "--config") config = value();
      else if (a == "--out") out = value();
      else if (a == "--set") sets.push_back(value());
      else if (a == "--load") load = value();
      else if (a == "--steps") {
        const std::string v = value();
        char* end = nullptr;
        steps = std::strtoll(v.c_str(), &end, 10);
        if (v.empty() || *end || steps < 0) throw UsageError("--steps: expected a whole number >= 0, got '" + v + "'");
      } else if (a == "--quiet") quiet = true;
      else if (a == "--help" || a == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
      } else throw UsageError("unknown option '" + a + "'");
    }
    if (!load.empty() && !sets.empty()) throw UsageError("--set applies to a description, not to --load");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "regolith_bed: %s\n%s", e.what(), kUsage);
    return 2;
  }

  std::unique_ptr<Bed> bed;
  try {
    if (!load.empty()) {
      bed = Bed::load(load);
      std::printf("loaded %s\n", load.c_str());
    } else {
      BedDescription d;
      if (sets.empty()) {
        d = Bed::read_description(config);
      } else {
        std::ifstream f(config);
        if (!f) throw std::invalid_argument(config + ": bed description cannot be opened");
        YAML::Node root = YAML::Load(f);
        for (const std::string& s : sets) {
          const auto eq = s.find('=');
          if (eq == std::string::npos) throw std::invalid_argument("--set " + s + ": expected KEY=VALUE");
          set_dotted_path(root, s.substr(0, eq), s.substr(eq + 1));
        }
        const fs::path dir = fs::path(config).parent_path();
        d = parse_bed_description(YAML::Dump(root), config + " (with --set)", dir.empty() ? "." : dir.string());
      }
      auto last = std::chrono::steady_clock::now() - std::chrono::seconds(10);
      std::string last_phase;
      BedProgressFn progress = [&](const BedProgress& p) {
        if (quiet) return;
        const auto now = std::chrono::steady_clock::now();
        if (p.phase == last_phase && now - last < std::chrono::seconds(1) && p.phase != "done") return;
        last = now;
        last_phase = p.phase;
        std::printf("[%-10s %3.0f%%] %s\n", p.phase.c_str(), 100 * p.fraction, p.message.c_str());
        std::fflush(stdout);
      };
      bed = Bed::prepare(d, progress);
    }
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "regolith_bed: unstable: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regolith_bed: %s\n", e.what());
    return 1;
  }
  print_stats(bed->stats());
  const World& w = bed->world();
  std::printf("memory %.1f MB world (%.0f bytes per grain), peak resident %.1f MB\n", w.memory_bytes() / 1e6,
              double(w.memory_bytes()) / double(std::max<std::size_t>(1, w.particles().size())), peak_rss_bytes() / 1e6);
  try {
    fs::create_directories(out);
    bed->save(out + "/bed.yaml");
    write_particles_vtp(w, out + "/particles.vtp");
    write_walls_vtp(w, out + "/walls.vtp", bed->max_diameter());
    write_height_map(bed->height_map(0), out);
    std::printf("wrote %s/bed.yaml, bed.ckpt, particles.vtp, walls.vtp, height_map.{csv,pgm,yaml}\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "regolith_bed: output: %s\n", e.what());
    return 4;
  }
  if (steps > 0) {
    try {
      const auto t0 = std::chrono::steady_clock::now();
      bed->world().run(std::uint64_t(steps));
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double n = double(w.particles().size());
      std::printf("stepped %lld steps of %.0f grains in %.3f s: %.1f ns per particle-step\n", steps, n, s,
                  1e9 * s / (n * double(steps)));
      std::printf("particle_steps_per_s %.4g\n", n * double(steps) / s);
      std::printf("peak_resident_bytes_per_grain %.0f\n", peak_rss_bytes() / n);
      // what a step's cost follows (regolith_bench prints the same for the reference problem)
      long wall_contacts = 0;
      for (const auto& hs : w.wall_history()) wall_contacts += long(hs.size());
      std::printf("contacts_per_particle %.3f (pair contacts x2 / N at the end) wall_contacts_per_particle %.3f\n",
                  2.0 * double(w.touching_pairs()) / n, double(wall_contacts) / n);
      std::printf("neighbor_pairs_per_particle %.3f\n", double(w.neighbors().pairs()) / n);
    } catch (const SimulationError& e) {
      std::fprintf(stderr, "regolith_bed: unstable: %s\n", e.what());
      return 3;
    }
  }
  return 0;
}
