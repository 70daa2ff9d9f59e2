// The terramechanics results of this folder on a poured soil bin (test/unit/test_terramechanics_bed.hpp:
// calibrated FJS-1 grains of 2.5-3.5 mm rained in as a loose random gas and settled), at the gravity
// given: plate sinkage (plates of 10 and 14 mm, 4 mm deep, fit z <= 3 mm) or direct shear (30 mm box,
// 5 / 10 / 20 kPa). Build and run from the package root (see README.md in this folder):
//   g++ -std=c++17 -O2 -march=native -I. -Isrc/core -I/usr/include/eigen3 -DREGOLITH_SOURCE_DIR="\"$PWD\"" \
//     bench/results/terramechanics/poured_bin_runs.cpp -Lbuild/devel/lib -lregolith_core -lyaml-cpp -fopenmp \
//     -Wl,-rpath,$PWD/build/devel/lib -o /tmp/poured_bin_runs
//   /tmp/poured_bin_runs plate|shear GRAVITY OUT_DIR
#include <cstdlib>
#include <iostream>
#include <string>

#include "protocols/shear_test.hpp"
#include "test/unit/test_terramechanics_bed.hpp"

using namespace regolith;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: poured_bin_runs plate|shear GRAVITY OUT_DIR\n";
    return 1;
  }
  const std::string mode = argv[1], out = argv[3];
  const double g = std::atof(argv[2]);
  if (mode == "plate") {
    test::PouredBin bed(0.040, 0.040, 0.024, 0.0025, 0.0035, g);
    std::cout << "bed 40 x 40 x 24 mm, " << bed.world.particles().size() << " grains, porosity " << bed.porosity << "\n";
    PlateSinkageConfig c;
    c.widths = {0.010, 0.014};
    c.speed = 0.04;
    c.max_sinkage = 0.004;
    c.max_inertial_number = 0.05;
    c.fit.z_max = 0.003;
    c.output_dir = out;
    const PlateSinkageResult r = run_plate_sinkage(bed.bin(), c);
    if (!r.ok) return std::cerr << r.error << "\n", 2;
    std::cout << "k_c " << r.bekker.k_c << " k_phi " << r.bekker.k_phi << " n " << r.bekker.n << " R2 " << r.bekker.r_squared << "\n";
  } else {
    test::PouredBin bed(0.036, 0.036, 0.021, 0.0025, 0.0035, g);
    std::cout << "bed 36 x 36 x 21 mm, " << bed.world.particles().size() << " grains, porosity " << bed.porosity << "\n";
    ShearTestConfig c;
    c.side = 0.030;
    c.normal_stresses = {5e3, 10e3, 20e3};
    c.speed = 0.05;
    c.max_displacement = 0.003;
    c.consolidation_time = 0.02;
    c.output_dir = out;
    const ShearTestResult r = run_shear_test(bed.bin(), c);
    if (!r.ok) return std::cerr << r.error << "\n", 2;
    std::cout << "c " << r.peak.envelope.c_pa << " phi " << r.peak.envelope.phi_deg << " K " << r.janosi_shared.k << "\n";
  }
  return 0;
}
