#include "terrain_tests_service.hpp"

#include <cmath>
#include <filesystem>

namespace regolith::ros_interface {
namespace {

const char* kNotAvailable =
    "not available in this build: the plate-sinkage and shear protocols (protocols/plate_sinkage.hpp, "
    "protocols/shear_test.hpp) are not compiled in";

bool positive_list(const std::vector<double>& v, const std::string& field, std::string& message) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]) || v[i] <= 0) {
      message = field + "[" + std::to_string(i) + "]: " + std::to_string(v[i]) + " (needs a finite value > 0)";
      return false;
    }
  return true;
}

bool non_negative(double v, const std::string& field, std::string& message) {
  if (std::isfinite(v) && v >= 0) return true;
  message = field + ": " + std::to_string(v) + " (needs a finite value >= 0, 0 = the config's)";
  return false;
}

bool config_exists(const std::string& path, std::string& message) {
  std::error_code ec;
  if (path.empty() || std::filesystem::is_regular_file(path, ec)) return true;
  message = "config_file: '" + path + "' not found";
  return false;
}

}  // namespace

TerrainTestsService::TerrainTestsService(TerrainContext& ctx) : ctx_(ctx) {
  plate_srv_ = ctx_.pnh.advertiseService("run_plate_sinkage", &TerrainTestsService::on_plate_sinkage, this);
  shear_srv_ = ctx_.pnh.advertiseService("run_shear", &TerrainTestsService::on_shear, this);
  plate_pub_ = ctx_.pnh.advertise<regolith::PlateSinkageCurves>("plate_sinkage/result", 1, true);
  shear_pub_ = ctx_.pnh.advertise<regolith::ShearStrengthResult>("shear/result", 1, true);
}

bool TerrainTestsService::on_plate_sinkage(regolith::RunPlateSinkage::Request& req,
                                           regolith::RunPlateSinkage::Response& res) {
  res.success = false;
  if (!config_exists(req.config_file, res.message) || !positive_list(req.plate_sizes_m, "plate_sizes_m", res.message) ||
      !non_negative(req.speed_m_s, "speed_m_s", res.message) ||
      !non_negative(req.max_sinkage_m, "max_sinkage_m", res.message))
    return true;
  res.message = kNotAvailable;
  return true;
}

bool TerrainTestsService::on_shear(regolith::RunShear::Request& req, regolith::RunShear::Response& res) {
  res.success = false;
  if (!config_exists(req.config_file, res.message) ||
      !positive_list(req.normal_pressures_pa, "normal_pressures_pa", res.message) ||
      !non_negative(req.max_displacement_m, "max_displacement_m", res.message))
    return true;
  res.message = kNotAvailable;
  return true;
}

}  // namespace regolith::ros_interface
