// The angle of a settled pile measured again from its final VTK frame (vtk/particles_000000.vtp of
// an angle-of-repose run) with other section and bin settings than the run used: the protocol's
// measurement (protocols/aor_measure.hpp) on the frame's sphere centres and radii. Seed 000's piles
// of 1,000 clumps of 1 mm are about ten grains in radius, so the run's 1 d50 radial bins leave
// most sides with fewer than five points in the fit band; half-grain bins fit them all.
//
//   g++ -O2 -std=gnu++17 -Isrc/core -isystem /usr/include/eigen3 bench/seed000/remeasure.cpp \
//     -o $BENCH_WORK/remeasure -Lbuild/devel/lib -lregolith_core -Wl,-rpath,$PWD/build/devel/lib
//   $BENCH_WORK/remeasure RUN_DIR/vtk/particles_000000.vtp D50_M [BIN_D50 [CROP_D50 [MIN_POINTS]]]
// prints: angle_deg std_deg sides_fitted pile_height_m profile_angle_deg
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "protocols/aor_measure.hpp"

namespace {
// The doubles of one appended raw array (UInt64 byte count, then the data).
std::vector<double> appended(const std::string& file, std::size_t base, std::size_t offset) {
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, file.data() + base + offset, sizeof bytes);
  std::vector<double> v(bytes / sizeof(double));
  std::memcpy(v.data(), file.data() + base + offset + sizeof bytes, v.size() * sizeof(double));
  return v;
}

std::size_t offset_of(const std::string& head, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(head, m, std::regex(pattern))) throw std::runtime_error("no array matching " + pattern);
  return std::stoull(m[1].str());
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: remeasure FRAME.vtp D50_M [BIN_D50 [CROP_D50 [MIN_POINTS]]]\n");
    return 1;
  }
  std::ifstream in(argv[1], std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string file = ss.str();
  const std::size_t tag = file.find("<AppendedData encoding=\"raw\">");
  if (tag == std::string::npos) {
    std::fprintf(stderr, "remeasure: %s has no raw appended data\n", argv[1]);
    return 1;
  }
  const std::size_t base = file.find('_', tag) + 1;
  const std::string head = file.substr(0, tag);
  const std::vector<double> r = appended(file, base, offset_of(head, "Name=\"radius\" format=\"appended\" offset=\"(\\d+)\""));
  const std::vector<double> xyz =
      appended(file, base, offset_of(head, "<Points>\\s*<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"(\\d+)\""));
  std::vector<Eigen::Vector3d> x(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) x[k] = Eigen::Vector3d(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]);
  regolith::AorMeasureOptions o;
  o.d50_m = std::atof(argv[2]);
  if (argc > 3) o.bin_width_d50 = std::atof(argv[3]);
  if (argc > 4) o.crop_top_d50 = o.crop_bottom_d50 = std::atof(argv[4]);
  if (argc > 5) o.min_points_per_side = std::atoi(argv[5]);
  // the pile: what rests on the plate (the catcher below it holds the clumps that fell off)
  std::vector<Eigen::Vector3d> pile;
  std::vector<double> pr;
  for (std::size_t k = 0; k < r.size(); ++k)
    if (x[k].z() > -r[k]) {
      pile.push_back(x[k]);
      pr.push_back(r[k]);
    }
  const regolith::AorMeasurement m = regolith::measure_angle_of_repose(pile, pr, o);
  std::printf("%.4f %.4f %d %.5f %.4f\n", m.mean_deg, m.std_deg, m.n_sides_fitted, m.pile_height_m, m.profile_angle_deg);
  return 0;
}
