// Seed 001's Table 7 (its 49 Morris runs: six parameters and the angle of repose of each) as the
// package loads it from test/data/calibration/seed001_table7.csv, compared value by value with the
// paper's printed numbers typed below from the paper's appendix, independently of that file. The
// simulations of these 49 configurations (bench/results/seed001/table7/, doc/seed001.md) and the
// Morris and regression analyses (test_calibration_seed001) read the same file, so a transcription
// error there would silently shift every comparison with the paper.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "calibration/csv_table.hpp"

using regolith::calibration::CsvTable;
using regolith::calibration::read_csv_table;

namespace {

// Columns as printed: friction coefficient, adhesive distance (m), force fraction, restitution
// coefficient, rolling resistance, tangential stiffness ratio, angle of repose (deg). Rows in the
// paper's order (ascending angle of repose, the table's two printed halves joined).
constexpr std::array<std::array<double, 7>, 49> kPaperTable7{{
    {0.2, 0.0011, 0.16, 0.34, 0.32, 0.52, 33.84},  {0.2, 0.0011, 0.16, 0.34, 0.32, 1, 34.45},
    {0.8, 0.0005, 0.16, 0.22, 0.2, 0.2, 35.88},    {0.2, 0.0005, 0.4, 0.16, 0.68, 0.68, 36.42},
    {0.2, 0.0009, 0.28, 0.28, 0.68, 0.36, 37.40},  {0.2, 0.0005, 0.22, 0.34, 0.68, 0.68, 37.40},
    {0.2, 0.0011, 0.16, 0.34, 0.68, 0.52, 37.87},  {0.2, 0.0005, 0.4, 0.34, 0.68, 0.68, 38.47},
    {0.2, 0.0015, 0.1, 0.1, 0.68, 0.84, 38.47},    {0.8, 0.0011, 0.16, 0.22, 0.2, 0.2, 38.69},
    {0.44, 0.0005, 0.22, 0.22, 0.32, 0.52, 39.97}, {0.8, 0.0011, 0.16, 0.22, 0.2, 0.68, 40.73},
    {0.44, 0.0005, 0.22, 0.22, 0.32, 1, 41.63},    {0.56, 0.0009, 0.28, 0.28, 0.32, 0.36, 41.63},
    {0.32, 0.0011, 0.4, 0.22, 0.2, 0.68, 41.86},   {0.2, 0.0011, 0.4, 0.16, 0.68, 0.68, 42.43},
    {0.32, 0.0011, 0.4, 0.22, 0.2, 0.2, 42.55},    {0.32, 0.0011, 0.4, 0.4, 0.2, 0.68, 42.99},
    {0.44, 0.0005, 0.4, 0.22, 0.32, 1, 43.69},     {0.8, 0.0005, 0.4, 0.22, 0.32, 1, 44.26},
    {0.44, 0.0011, 0.22, 0.22, 0.32, 0.52, 45.72}, {0.2, 0.0015, 0.28, 0.1, 0.68, 0.84, 46.94},
    {0.8, 0.0005, 0.34, 0.4, 0.56, 0.2, 47.00},    {0.2, 0.0015, 0.28, 0.28, 0.68, 0.84, 47.20},
    {0.2, 0.0015, 0.28, 0.28, 0.68, 0.36, 47.54},  {0.68, 0.0011, 0.4, 0.4, 0.56, 0.68, 47.95},
    {0.44, 0.0005, 0.34, 0.4, 0.56, 0.2, 48.32},   {0.32, 0.0011, 0.4, 0.4, 0.56, 0.68, 48.56},
    {0.56, 0.0011, 0.16, 0.34, 0.68, 0.52, 48.68}, {0.2, 0.0015, 0.4, 0.34, 0.44, 0.36, 49.37},
    {0.68, 0.0005, 0.22, 0.4, 0.56, 0.68, 49.69},  {0.8, 0.0005, 0.16, 0.22, 0.56, 0.2, 49.86},
    {0.56, 0.0011, 0.4, 0.16, 0.32, 0.2, 50.49},   {0.56, 0.0009, 0.4, 0.16, 0.44, 0.84, 51.93},
    {0.56, 0.0005, 0.34, 0.16, 0.68, 0.52, 52.16}, {0.56, 0.0015, 0.4, 0.34, 0.44, 0.84, 52.42},
    {0.56, 0.0009, 0.28, 0.28, 0.68, 0.36, 52.70}, {0.56, 0.0009, 0.22, 0.16, 0.8, 0.84, 53.48},
    {0.8, 0.0005, 0.34, 0.22, 0.56, 0.2, 53.65},   {0.56, 0.0009, 0.4, 0.34, 0.44, 0.84, 54.97},
    {0.8, 0.0005, 0.4, 0.22, 0.68, 1, 55.15},      {0.56, 0.0009, 0.4, 0.16, 0.8, 0.84, 57.67},
    {0.56, 0.0015, 0.4, 0.34, 0.44, 0.36, 58.06},  {0.56, 0.0011, 0.16, 0.16, 0.68, 0.52, 59.11},
    {0.68, 0.0011, 0.22, 0.4, 0.56, 0.68, 59.65},  {0.8, 0.0005, 0.4, 0.4, 0.68, 1, 61.26},
    {0.56, 0.0011, 0.4, 0.16, 0.68, 0.2, 61.70},   {0.56, 0.0011, 0.4, 0.16, 0.68, 0.68, 63.71},
    {0.56, 0.0011, 0.34, 0.16, 0.68, 0.52, 64.06},
}};

const std::vector<std::string> kColumns{"friction_coefficient",    "adhesive_distance_m", "force_fraction",
                                        "restitution_coefficient", "rolling_resistance",  "tangential_stiffness_ratio",
                                        "angle_of_repose_deg"};

CsvTable table7() {
  return read_csv_table(std::string(REGOLITH_SOURCE_DIR) + "/test/data/calibration/seed001_table7.csv");
}

}  // namespace

TEST(Seed001Table7, FileHoldsThePaperNumbersRowByRow) {
  const CsvTable t = table7();
  ASSERT_EQ(t.columns, kColumns);
  ASSERT_EQ(t.values.rows(), 49);  // 7 trajectories x (6 factors + 1)
  ASSERT_EQ(t.values.cols(), 7);
  for (int i = 0; i < 49; ++i)
    for (int j = 0; j < 7; ++j)
      // Both sides are the decimal text as printed, parsed to the nearest double: equal bits.
      EXPECT_EQ(t.values(i, j), kPaperTable7[std::size_t(i)][std::size_t(j)])
          << "row " << i + 1 << " (printed order), column " << kColumns[std::size_t(j)];
}

TEST(Seed001Table7, EveryValueIsALevelOfTheSixLevelGrid) {
  // The paper's Morris design: six levels on each range (Table 5; friction on 0.2-0.8, see
  // test_calibration_seed001). Levels lo + k (hi - lo) / 5, k = 0..5, computed here from the ranges.
  const std::array<std::array<double, 2>, 6> ranges{
      {{0.2, 0.8}, {0.0005, 0.0015}, {0.1, 0.4}, {0.1, 0.4}, {0.2, 0.8}, {0.2, 1.0}}};
  const CsvTable t = table7();
  for (int j = 0; j < 6; ++j) {
    const double lo = ranges[std::size_t(j)][0], hi = ranges[std::size_t(j)][1];
    std::set<int> used;
    for (int i = 0; i < 49; ++i) {
      const double k = (t.values(i, j) - lo) / (hi - lo) * 5.0;
      EXPECT_NEAR(k, std::round(k), 1e-9) << kColumns[std::size_t(j)] << " row " << i + 1 << " off the grid";
      used.insert(int(std::lround(k)));
      EXPECT_GE(k, -1e-9);
      EXPECT_LE(k, 5.0 + 1e-9);
    }
    // The adhesive distance visits levels 0, 2, 3, 5 only (0.5, 0.9, 1.1, 1.5 mm); the others all six.
    const std::set<int> expected = j == 1 ? std::set<int>{0, 2, 3, 5} : std::set<int>{0, 1, 2, 3, 4, 5};
    EXPECT_EQ(used, expected) << kColumns[std::size_t(j)];
  }
}

TEST(Seed001Table7, AnglesAsPrinted) {
  // Sorted ascending as printed; the extremes and the mean from the typed numbers.
  const CsvTable t = table7();
  double sum = 0;
  for (int i = 0; i < 49; ++i) {
    if (i > 0) EXPECT_LE(t.values(i - 1, 6), t.values(i, 6)) << "row " << i + 1;
    sum += kPaperTable7[std::size_t(i)][6];
  }
  EXPECT_EQ(t.values(0, 6), 33.84);
  EXPECT_EQ(t.values(48, 6), 64.06);
  EXPECT_NEAR(t.column("angle_of_repose_deg").mean(), sum / 49.0, 1e-12);
}
