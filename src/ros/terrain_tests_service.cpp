#include "terrain_tests_service.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "protocols/plate_sinkage.hpp"
#include "protocols/shear_test.hpp"

namespace regolith::ros_interface {
namespace {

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

double metric(const std::map<std::string, double>& m, const std::string& key) {
  const auto it = m.find(key);
  return it == m.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

std::string run_dir(const TerrainContext& ctx, const std::string& what) {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return terrain_output_root(ctx.settings) + "/" + what + "/" +
         std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(now).count());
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
  PlateSinkageConfig c;
  try {
    if (!req.config_file.empty()) c = PlateSinkageConfig::load(req.config_file);
    if (!req.plate_sizes_m.empty()) c.widths = req.plate_sizes_m;
    if (req.speed_m_s > 0) c.speed = req.speed_m_s;
    if (req.max_sinkage_m > 0) c.max_sinkage = req.max_sinkage_m;
    c.validate();
  } catch (const std::exception& e) {
    res.message = "config_file: " + std::string(e.what());
    return true;
  }
  std::unique_lock<std::timed_mutex> lock;
  if (!ctx_.acquire(lock, "run_plate_sinkage", res.message)) return true;
  if (!ctx_.bed) {
    res.message = "no bed: create or load one first";
    return true;
  }
  c.output_dir = run_dir(ctx_, "plate_sinkage");
  for (auto& f : ctx_.before_replace) f();  // driven bodies let go: the test adds and removes walls
  const PlateSinkageResult r = run_plate_sinkage(soil_bin_of(*ctx_.bed), c);
  ctx_.bed->reset();  // the bed as it was before the test
  ctx_.changed();
  regolith::PlateSinkageCurves& m = res.result;
  m.header.frame_id = ctx_.settings.frame_id;
  m.header.stamp = ros::Time::now();
  m.bed_id = ctx_.bed_id;
  for (const PlatePush& p : r.plates) {
    m.plate_sizes_m.push_back(p.b);
    m.curve_offsets.push_back(uint32_t(m.sinkage_m.size()));
    for (const PlateSinkagePoint& q : p.curve) {
      m.sinkage_m.push_back(q.sinkage);
      m.pressure_pa.push_back(q.pressure);
    }
  }
  m.curve_offsets.push_back(uint32_t(m.sinkage_m.size()));
  m.k_c = r.fitted ? r.bekker.k_c : std::numeric_limits<double>::quiet_NaN();
  m.k_phi = r.fitted ? r.bekker.k_phi : std::numeric_limits<double>::quiet_NaN();
  m.n = r.fitted ? r.bekker.n : std::numeric_limits<double>::quiet_NaN();
  m.r_squared = r.fitted ? r.bekker.r_squared : std::numeric_limits<double>::quiet_NaN();
  m.output_dir = c.output_dir;
  m.warnings = r.warnings;
  plate_pub_.publish(m);
  res.success = r.ok;
  res.message = r.ok ? "Bekker fit over " + std::to_string(r.plates.size()) + " plates" : r.error;
  return true;
}

bool TerrainTestsService::on_shear(regolith::RunShear::Request& req, regolith::RunShear::Response& res) {
  res.success = false;
  if (!config_exists(req.config_file, res.message) ||
      !positive_list(req.normal_pressures_pa, "normal_pressures_pa", res.message) ||
      !non_negative(req.max_displacement_m, "max_displacement_m", res.message))
    return true;
  ShearTestConfig c;
  try {
    if (!req.config_file.empty()) c = ShearTestConfig::load(req.config_file);
    if (!req.normal_pressures_pa.empty()) c.normal_stresses = req.normal_pressures_pa;
    if (req.max_displacement_m > 0) c.max_displacement = req.max_displacement_m;
    c.validate();
  } catch (const std::exception& e) {
    res.message = "config_file: " + std::string(e.what());
    return true;
  }
  std::unique_lock<std::timed_mutex> lock;
  if (!ctx_.acquire(lock, "run_shear", res.message)) return true;
  if (!ctx_.bed) {
    res.message = "no bed: create or load one first";
    return true;
  }
  c.output_dir = run_dir(ctx_, "shear");
  for (auto& f : ctx_.before_replace) f();
  const ShearTestResult r = run_shear_test(soil_bin_of(*ctx_.bed), c);
  ctx_.bed->reset();
  ctx_.changed();
  regolith::ShearStrengthResult& m = res.result;
  m.header.frame_id = ctx_.settings.frame_id;
  m.header.stamp = ros::Time::now();
  m.bed_id = ctx_.bed_id;
  for (const ShearRun& run : r.runs) {
    m.normal_pressures_pa.push_back(run.normal_stress);
    m.peak_shear_stress_pa.push_back(run.peak_shear_stress);
    m.curve_offsets.push_back(uint32_t(m.displacement_m.size()));
    for (const ShearPoint& q : run.curve) {
      m.displacement_m.push_back(q.displacement);
      m.shear_stress_pa.push_back(q.shear_stress);
    }
  }
  m.curve_offsets.push_back(uint32_t(m.displacement_m.size()));
  m.cohesion_pa = metric(r.metrics, "c_pa");
  m.friction_angle_deg = metric(r.metrics, "phi_deg");
  m.shear_modulus_k_m = metric(r.metrics, "K_m");
  m.r_squared = r.envelope_ok ? r.peak.envelope.r_squared : std::numeric_limits<double>::quiet_NaN();
  m.output_dir = c.output_dir;
  m.warnings = r.warnings;
  shear_pub_.publish(m);
  res.success = r.ok;
  res.message = r.ok ? "Mohr-Coulomb over " + std::to_string(r.runs.size()) + " normal stresses" : r.error;
  return true;
}

}  // namespace regolith::ros_interface
