#include "terrain_bed_service.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace regolith::ros_interface {
namespace fs = std::filesystem;
namespace {

bool is_file(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string stem_of(const std::string& path) { return fs::path(path).stem().string(); }

// Thrown by the progress callback to stop a preparation when the node shuts down.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled: the node is shutting down") {}
};

}  // namespace

TerrainBedService::TerrainBedService(TerrainContext& ctx) : ctx_(ctx) {
  create_srv_ = ctx_.pnh.advertiseService("create_bed", &TerrainBedService::on_create, this);
  load_srv_ = ctx_.pnh.advertiseService("load_bed", &TerrainBedService::on_load, this);
  save_srv_ = ctx_.pnh.advertiseService("save_bed", &TerrainBedService::on_save, this);
  reset_srv_ = ctx_.pnh.advertiseService("reset_bed", &TerrainBedService::on_reset, this);
}

regolith::BedStatistics TerrainBedService::stats_msg() {
  if (!ctx_.bed) return {};
  return to_msg(ctx_.bed->stats(), ctx_.identity(), ctx_.settings.frame_id, ros::Time::now());
}

BedProgressFn TerrainBedService::progress_fn(const std::string& task) {
  struct Last {
    std::string phase;
    std::chrono::steady_clock::time_point at;
  };
  auto last = std::make_shared<Last>();
  return [this, task, last](const BedProgress& p) {
    if (ctx_.stopping) throw Cancelled();
    const auto now = std::chrono::steady_clock::now();
    const bool due = p.phase != last->phase || p.phase == "done" ||
                     std::chrono::duration<double>(now - last->at).count() >= ctx_.settings.progress_period;
    if (!due) return;
    last->phase = p.phase;
    last->at = now;
    ctx_.progress_pub.publish(to_msg(p, task, 0));
  };
}

bool TerrainBedService::on_create(regolith::CreateBed::Request& req, regolith::CreateBed::Response& res) {
  res.success = false;
  const std::string file = req.description_file.empty() ? ctx_.settings.bed_description : req.description_file;
  const std::string field = req.description_file.empty() ? "~bed/description" : "description_file";
  // Everything that can be checked without preparing is checked before taking the lock, so a bad
  // request is answered at once even while another bed is being prepared.
  if (file.empty()) {
    res.message = "description_file: empty, and the node has no ~bed/description";
    return true;
  }
  if (!is_file(file)) {
    res.message = field + ": '" + file + "' not found";
    return true;
  }
  BedDescription d;
  try {
    d = Bed::read_description(file);
  } catch (const std::exception& e) {
    res.message = field + ": " + e.what();
    return true;
  }
  if (!req.material_file.empty()) {
    if (!is_file(req.material_file)) {
      res.message = "material_file: '" + req.material_file + "' not found";
      return true;
    }
    d.material_file = fs::absolute(req.material_file).string();
  } else if (!ctx_.settings.bed_material.empty() && req.description_file.empty()) {
    d.material_file = fs::absolute(ctx_.settings.bed_material).string();
  }
  if (!is_file(d.material_file)) {
    res.message = field + ": material: '" + d.material_file + "' not found";
    return true;
  }
  try {  // a malformed material file is named before the long preparation
    (void)read_calibrated_material(d.material_file);
  } catch (const std::exception& e) {
    res.message = (req.material_file.empty() ? field + ": material: " : std::string("material_file: ")) + e.what();
    return true;
  }
  if (req.seed > 0) d.seed = req.seed;
  else if (req.description_file.empty() && ctx_.settings.bed_seed > 0) d.seed = std::uint64_t(ctx_.settings.bed_seed);
  const std::string gravity = !req.gravity.empty() ? req.gravity
                              : req.description_file.empty() ? ctx_.settings.bed_gravity : std::string();
  if (!gravity.empty()) {
    const double g = gravity == "earth" ? 9.81 : gravity == "moon" ? 1.62 : gravity == "mars" ? 3.71 : 0.0;
    if (g == 0) {
      res.message = "gravity: '" + gravity + "' is not earth, moon or mars";
      return true;
    }
    d.gravity_text = gravity;
    d.gravity = Vec3(0, 0, -g);
  }
  d.force = d.force || req.force || (req.description_file.empty() && ctx_.settings.bed_force);
  try {
    d.validate();
  } catch (const std::exception& e) {
    res.message = field + ": " + e.what();
    return true;
  }

  std::unique_lock<std::timed_mutex> lock;
  if (!ctx_.acquire(lock, "create_bed", res.message)) return true;
  std::unique_ptr<Bed> bed;
  try {
    bed = Bed::prepare(d, progress_fn("create_bed"));
  } catch (const std::exception& e) {
    res.message = "prepare: " + std::string(e.what());
    ROS_WARN_STREAM("create_bed: " << res.message);
    return true;
  }
  ctx_.replace_bed(std::move(bed), stem_of(file));
  res.stats = stats_msg();
  res.success = true;
  res.message = "prepared " + std::to_string(res.stats.grains) + " grains, porosity " +
                std::to_string(res.stats.porosity) + ", in " + std::to_string(res.stats.preparation_wall_s) + " s";
  ROS_INFO_STREAM("create_bed: " << res.message);
  return true;
}

bool TerrainBedService::on_load(regolith::LoadBed::Request& req, regolith::LoadBed::Response& res) {
  res.success = false;
  if (req.path.empty()) {
    res.message = "path: empty";
    return true;
  }
  if (!is_file(req.path)) {
    res.message = "path: '" + req.path + "' not found";
    return true;
  }
  std::unique_lock<std::timed_mutex> lock;
  if (!ctx_.acquire(lock, "load_bed", res.message)) return true;
  std::unique_ptr<Bed> bed;
  try {
    bed = Bed::load(req.path);
  } catch (const std::exception& e) {
    res.message = "path: " + std::string(e.what());
    return true;
  }
  const std::string hash = hash_text(bed->material().hash);
  if (!req.expected_material_hash.empty() && req.expected_material_hash != hash) {
    res.message = "expected_material_hash: the bed '" + req.path + "' was built from material " + hash + " (" +
                  bed->material().path + "), not " + req.expected_material_hash;
    return true;
  }
  ctx_.replace_bed(std::move(bed), stem_of(req.path));
  res.stats = stats_msg();
  res.success = true;
  res.message = "loaded " + std::to_string(res.stats.grains) + " grains from " + req.path;
  ROS_INFO_STREAM("load_bed: " << res.message);
  return true;
}

bool TerrainBedService::on_save(regolith::SaveBed::Request& req, regolith::SaveBed::Response& res) {
  res.success = false;
  std::unique_lock<std::timed_mutex> lock;
  if (!ctx_.acquire(lock, "save_bed", res.message)) return true;
  if (!ctx_.bed) {
    res.message = "no bed: create or load one first";
    return true;
  }
  std::string path = req.path;
  if (path.empty()) path = terrain_output_root(ctx_.settings) + "/beds/" + ctx_.bed_id + ".yaml";
  if (fs::path(path).extension() != ".yaml") {
    res.message = "path: '" + path + "' must end in .yaml (the checkpoint is written beside it as .ckpt)";
    return true;
  }
  std::error_code ec;
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) {
    res.message = "path: cannot create the folder of '" + path + "': " + ec.message();
    return true;
  }
  try {
    ctx_.bed->save(path);
  } catch (const std::exception& e) {
    res.message = "save: " + std::string(e.what());
    return true;
  }
  res.path = path;
  res.stats = stats_msg();
  res.success = true;
  res.message = "saved to " + path;
  return true;
}

bool TerrainBedService::on_reset(regolith::ResetBed::Request&, regolith::ResetBed::Response& res) {
  res.success = false;
  std::unique_lock<std::timed_mutex> lock;
  if (!ctx_.acquire(lock, "reset_bed", res.message)) return true;
  if (!ctx_.bed) {
    res.message = "no bed: create or load one first";
    return true;
  }
  try {
    ctx_.bed->reset();
  } catch (const std::exception& e) {
    res.message = "reset: " + std::string(e.what());
    return true;
  }
  ctx_.changed();
  res.stats = stats_msg();
  res.success = true;
  res.message = "reset to the bed as prepared or loaded";
  return true;
}

bool TerrainBedService::startup() {
  if (ctx_.settings.startup == "create") {
    regolith::CreateBed::Request req;
    regolith::CreateBed::Response res;
    on_create(req, res);
    if (!res.success) ROS_ERROR_STREAM("terrain_node: start-up bed: " << res.message);
    return res.success;
  }
  if (ctx_.settings.startup == "load") {
    regolith::LoadBed::Request req;
    regolith::LoadBed::Response res;
    req.path = ctx_.settings.bed_file;
    on_load(req, res);
    if (!res.success) ROS_ERROR_STREAM("terrain_node: start-up bed: " << res.message);
    return res.success;
  }
  return true;
}

}  // namespace regolith::ros_interface
