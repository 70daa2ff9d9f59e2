#include "calibration_service.hpp"

#include <regolith/AngleOfReposeResult.h>
#include <regolith/Progress.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "aor_converters.hpp"
#include "triaxial_converters.hpp"

namespace regolith::ros_interface {
namespace fs = std::filesystem;

CalibrationService::CalibrationService(ServiceContext& context, AorService& aor, AorFrameStreamer& frames,
                                       const CalibrationNodeSettings& settings)
    : ctx_(context), aor_(aor), frames_(frames), settings_(settings) {
  result_pub_ = ctx_.nh().advertise<regolith::CalibrationResult>("calibration/result", 1, true);
  server_ = ctx_.nh().advertiseService("calibrate", &CalibrationService::on_calibrate, this);
}

bool CalibrationService::on_calibrate(regolith::Calibrate::Request& req, regolith::Calibrate::Response& res) {
  // A recording set with triaxial recordings goes to the triaxial campaign (with the AoR one
  // before it when the set has AoR recordings too); everything else is the AoR calibration.
  RecordingKinds kinds;
  try {
    kinds = recording_kinds(req.recording_set);
  } catch (const std::exception& e) {
    return refuse(res, "calibrate: bad request", e.what());
  }
  if (kinds.triaxial > 0) return on_calibrate_triaxial(req, res, kinds.angle_of_repose > 0);
  calibration::AorCalibrationOptions o;
  try {
    o = calibration_from_request(req, settings_);
  } catch (const std::exception& e) {
    return refuse(res, "calibrate: bad request", e.what());
  }
  std::string busy;
  WorkLock lock = ctx_.acquire("calibrate", busy);
  if (!lock.owns_lock()) return refuse(res, "calibrate", busy);
  calibrate_aor_locked(o, res);
  return true;
}

void CalibrationService::calibrate_aor_locked(calibration::AorCalibrationOptions o,
                                              regolith::Calibrate::Response& res, bool publish) {
  const std::string id = ctx_.unique_id("calibration");
  o.output_dir = ctx_.output_dir("calibration", id).string();
  if (o.material_yaml.empty()) {
    const std::string name = o.material_name.empty() ? "calibrated" : o.material_name;
    o.material_yaml = (fs::path(settings_.output_root) / "materials" /
                       (name + "_" + id.substr(std::string("calibration_").size()) + ".yaml"))
                          .string();
  }
  o.base.vtk_interval = frames_.enabled() ? settings_.vtk_interval : 0;
  ROS_INFO_STREAM("calibrate " << id << ": " << o.design << " design over " << o.parameters.size()
                               << " parameters -> " << o.output_dir);
  frames_.publish_apparatus(o.base);
  frames_.watch(o.output_dir);
  Throttle throttle(ctx_.progress_period());
  calibration::AorCalibrationCallbacks cb;
  cb.runner = settings_.in_process ? calibration::in_process_runner()
                                   : calibration::campaign_batch_runner(settings_.campaign);
  cb.progress = [&](const calibration::CalibrationProgress& p) {
    ctx_.check_cancel();
    const bool milestone = p.phase != "run" && p.phase != "confirm";
    if (milestone) ROS_INFO_STREAM("calibrate " << id << " [" << p.phase << "] " << p.message);
    if (milestone || throttle.pass(p.phase + p.run_id + p.aor.phase)) {
      regolith::Progress m = to_msg(p);
      m.task = "calibrate";
      m.run_id = m.run_id.empty() ? id : id + "/" + m.run_id;
      ctx_.publish_progress(m);
    }
  };
  cb.on_run = [&](const std::string& run, const std::vector<double>& values, const AorConfig& c, const AorResult& r) {
    std::vector<std::string> names;
    for (const auto& p : o.parameters) names.push_back(p.name);
    aor_.publish_result(to_msg(r, c, id + "/" + run, names, values, ctx_.frame_id()));
    if (r.ok) ROS_INFO_STREAM("calibrate " << id << " " << run << ": " << short_number(r.angle_deg) << " deg");
    else ROS_WARN_STREAM("calibrate " << id << " " << run << " failed: " << r.error);
  };
  try {
    const calibration::AorCalibrationResult r = calibration::run_aor_calibration(o, cb);
    frames_.unwatch();
    res.result = to_msg(r, o, ctx_.frame_id());
    res.result.calibrated_tests = {"angle_of_repose"};
    if (publish) result_pub_.publish(res.result);
    res.success = true;
    res.message = r.summary();
    ROS_INFO_STREAM("calibrate " << id << ": " << res.message);
  } catch (const std::exception& e) {
    frames_.unwatch();
    res.success = false;
    res.message = std::string("calibration failed: ") + e.what();
    regolith::Progress m;
    m.header.stamp = ros::Time::now();
    m.task = "calibrate";
    m.run_id = id;
    m.phase = "failed";
    m.message = res.message;
    ctx_.publish_progress(m);
    ROS_WARN_STREAM("calibrate " << id << ": " << res.message);
  }
}

bool CalibrationService::on_calibrate_triaxial(const regolith::Calibrate::Request& req,
                                               regolith::Calibrate::Response& res, bool with_aor) {
#if !REGOLITH_HAVE_TRIAXIAL_CALIBRATION
  (void)with_aor;
  return refuse(res, "calibrate",
                "recording_set: '" + req.recording_set +
                    "' holds triaxial recordings, but this build has no triaxial calibration "
                    "(src/core/calibration/triaxial_calibration.hpp)");
#else
  calibration::AorCalibrationOptions aor;
  calibration::TriaxialCalibrationOptions tri;
  try {
    // A set with both test types calibrates the request's parameters against each separately:
    // every name must then be a parameter of both protocols (the AoR check names it otherwise).
    if (with_aor) {
      try {
        aor = calibration_from_request(req, settings_);
      } catch (const std::exception& e) {
        throw std::invalid_argument(std::string(e.what()) +
                                    " (the recording set has angle_of_repose recordings too: a set with both test "
                                    "types calibrates the same parameters against each, so each must be a "
                                    "parameter of both tests)");
      }
    }
    tri = triaxial_calibration_from_request(req, settings_);
  } catch (const std::exception& e) {
    return refuse(res, "calibrate: bad request", e.what());
  }
  std::string busy;
  WorkLock lock = ctx_.acquire("calibrate", busy);
  if (!lock.owns_lock()) return refuse(res, "calibrate", busy);
  bool aor_ok = true;
  std::string aor_message;
  if (with_aor) {
    calibrate_aor_locked(aor, res, false);
    aor_ok = res.success;
    aor_message = res.message;
  }
  const std::string id = ctx_.unique_id("calibration_triaxial");
  tri.output_dir = ctx_.output_dir("calibration", id).string();
  if (tri.material_yaml.empty()) {
    tri.material_yaml = (fs::path(settings_.output_root) / "materials" /
                         ("triaxial_" + id.substr(std::string("calibration_triaxial_").size()) + ".yaml"))
                            .string();
  } else if (with_aor) {
    // The AoR calibration writes output_material itself; the triaxial answer goes beside it.
    fs::path p(tri.material_yaml);
    tri.material_yaml = (p.parent_path() / (p.stem().string() + "_triaxial" + p.extension().string())).string();
  }
  ROS_INFO_STREAM("calibrate " << id << ": triaxial targets of " << tri.recording_set << ", " << tri.design
                               << " design over " << tri.parameters.size() << " parameters -> " << tri.output_dir);
  const auto period = std::chrono::duration<double>(ctx_.progress_period());
  auto last = std::chrono::steady_clock::now() - std::chrono::hours(1);
  std::string last_phase;
  auto progress = [&](const calibration::TriaxialCalibrationProgress& p) {
    ctx_.check_cancel();
    const auto now = std::chrono::steady_clock::now();
    if (p.phase == last_phase && now - last < period) return;
    last_phase = p.phase;
    last = now;
    ctx_.publish_progress(to_msg(p, id));
  };
  if (!with_aor) res.result = regolith::CalibrationResult();
  if (res.result.header.stamp.isZero()) {  // triaxial only, or the AoR calibration failed
    res.result.header.stamp = ros::Time::now();
    res.result.header.frame_id = ctx_.frame_id();
  }
  std::string tri_message;
  bool tri_ok = false;
  try {
    const calibration::TriaxialCalibrationResult r = calibration::calibrate_triaxial(tri, progress);
    fill_triaxial(res.result, r, tri);
    tri_ok = r.ok;
    tri_message = r.message.empty() ? r.summary() : r.message;
    ROS_INFO_STREAM("calibrate " << id << " (triaxial):\n" << r.summary());
  } catch (const std::exception& e) {
    tri_message = std::string("calibration failed: ") + e.what();
    res.result.triaxial_ok = false;
    res.result.triaxial_message = tri_message;
  }
  if (!with_aor && res.result.output_dir.empty()) res.result.output_dir = tri.output_dir;
  res.success = aor_ok && tri_ok;
  res.message = with_aor ? "angle of repose: " + aor_message + "; triaxial: " + tri_message : tri_message;
  result_pub_.publish(res.result);
  ctx_.publish_final_progress("calibrate", id, res.success, res.message);
  if (res.success) ROS_INFO_STREAM("calibrate " << id << ": " << res.message);
  else ROS_WARN_STREAM("calibrate " << id << ": " << res.message);
  return true;
#endif
}

}  // namespace regolith::ros_interface
