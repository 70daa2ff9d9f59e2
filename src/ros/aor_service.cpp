#include "aor_service.hpp"

#include <sstream>
#include <stdexcept>

#include "aor_converters.hpp"

namespace regolith::ros_interface {

AorService::AorService(ServiceContext& context, AorFrameStreamer& frames, const CalibrationNodeSettings& settings)
    : ctx_(context), frames_(frames), settings_(settings) {
  result_pub_ = ctx_.nh().advertise<regolith::AngleOfReposeResult>("aor/result", 10, true);
  server_ = ctx_.nh().advertiseService("run_aor", &AorService::on_run_aor, this);
}

bool AorService::on_run_aor(regolith::RunAor::Request& req, regolith::RunAor::Response& res) {
  AorConfig config;
  try {
    config = aor_config_from_request(req, settings_.calibration.base);
  } catch (const std::exception& e) {
    return refuse(res, "run_aor: bad request", e.what());
  }
  std::string busy;
  WorkLock lock = ctx_.acquire("run_aor", busy);
  if (!lock.owns_lock()) return refuse(res, "run_aor", busy);
  run_locked(config, req.parameter_names, req.parameter_values, res);
  return true;
}

void AorService::run_locked(AorConfig c, const std::vector<std::string>& names, const std::vector<double>& values,
                            regolith::RunAor::Response& res) {
  const std::string id = ctx_.unique_id("aor");
  c.output_dir = ctx_.output_dir("aor", id).string();
  if (frames_.enabled()) c.vtk_interval = settings_.vtk_interval;
  ROS_INFO_STREAM("run_aor " << id << ": " << c.method << ", " << c.particles << " particles, g = " << c.gravity
                             << " m/s^2 -> " << c.output_dir);
  frames_.publish_apparatus(c);
  frames_.watch(c.output_dir);
  Throttle throttle(ctx_.progress_period());
  auto progress = [&](const AorProgress& p) {
    ctx_.check_cancel();
    if (throttle.pass(p.phase)) ctx_.publish_progress(to_msg(p, "run_aor", id, p.fraction_done, p.phase));
  };
  AorResult r;
  try {
    if (settings_.in_process) {
      r = run_angle_of_repose(c, progress);
    } else {
      const auto rs = run_angle_of_repose_batch({c}, 1, [&](std::size_t, const AorProgress& p) { progress(p); });
      if (rs.size() != 1) throw std::runtime_error("batch returned no result");
      r = rs.front();
    }
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
  }
  frames_.unwatch();
  res.result = to_msg(r, c, id, names, values, ctx_.frame_id());
  result_pub_.publish(res.result);
  res.success = r.ok;
  if (r.ok) {
    std::ostringstream m;
    m << "angle of repose " << short_number(r.angle_deg) << " +- " << short_number(r.angle_std_deg, 3) << " deg ("
      << c.method << ", " << res.result.particles << " particles, " << res.result.sections << " half-sections, "
      << short_number(r.simulated_time, 3) << " s simulated in " << short_number(r.wall_time, 3) << " s)";
    for (const auto& w : r.warnings) m << "; warning: " << w;
    res.message = m.str();
  } else {
    res.message = "simulation failed: " + (r.error.empty() ? std::string("no angle") : r.error);
  }
  ctx_.publish_progress(to_msg(AorProgress{"done", r.simulated_time, 0, r.particles, 0, 1.0}, "run_aor", id, 1.0,
                               res.message));
  if (r.ok && r.warnings.empty()) ROS_INFO_STREAM("run_aor " << id << ": " << res.message);
  else ROS_WARN_STREAM("run_aor " << id << ": " << res.message);
}

}  // namespace regolith::ros_interface
