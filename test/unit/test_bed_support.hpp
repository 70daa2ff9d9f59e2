#pragma once
// Small beds for the bed tests (test_bed*.cpp): config/beds/test_tiny.yaml shrunk further, so
// that one preparation takes a second or two.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "terrain/bed.hpp"

namespace regolith::bed_test {

// A 30 x 21 mm bin, 15 mm deep, of 2.5-3.5 mm FJS-1 grains (a few hundred), rained fast.
inline BedDescription micro_description() {
  BedDescription d = read_bed_description("config/beds/test_tiny.yaml");
  d.length = 0.03;
  d.width = 0.021;
  d.depth = 0.015;
  d.pluviation.deposition_rate = 800;
  d.settling.min_time = 0.01;
  d.settling.max_time = 0.15;
  d.threads = 2;
  return d;
}

// The whole text of a file ("" when it cannot be read).
inline std::string file_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// The message of the std::invalid_argument that f throws ("" when it throws none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The plate pressure a compaction progress report gives ("... pressure P Pa ..."), or -1.
inline double compaction_pressure(const BedProgress& p) {
  if (p.phase != "compaction") return -1;
  const auto at = p.message.find("pressure ");
  return at == std::string::npos ? -1 : std::stod(p.message.substr(at + 9));
}

// A fresh folder under the system's temporary folder (per process: suites may run side by side).
inline std::string temp_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("regolith_test_bed_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

// Removes this process's folders when the test binary ends.
struct RemoveTempDirs : ::testing::Environment {
  void TearDown() override {
    const std::string prefix = "regolith_test_bed_" + std::to_string(::getpid()) + "_";
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path(), ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0) std::filesystem::remove_all(e.path(), ec);
  }
};
inline const ::testing::Environment* const kRemoveTempDirs = ::testing::AddGlobalTestEnvironment(new RemoveTempDirs);

}  // namespace regolith::bed_test
