#include "mismatch_service.hpp"

#include <regolith/MismatchResult.h>
#include <regolith/Progress.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "calibration/aor_calibration.hpp"
#include "calibration/triaxial_calibration.hpp"
#include "discrepancy/report.hpp"
#include "io/recordings.hpp"

namespace regolith::ros_interface {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

// The progress of one analysis: a message per step line of the analysis (its phase is the text
// before the first ':'), and while a batch runs, at most one per progress period with the
// fraction of the expected simulations done.
class MismatchProgress {
 public:
  MismatchProgress(ServiceContext& ctx, std::string id, std::size_t expected_runs)
      : ctx_(ctx), id_(std::move(id)), expected_(std::max<std::size_t>(1, expected_runs)) {}

  void step(const std::string& line) {
    ctx_.check_cancel();
    std::lock_guard<std::mutex> l(m_);
    phase_ = line.substr(0, line.find(':'));
    ROS_INFO_STREAM("explain_mismatch " << id_ << ": " << line);
    publish(phase_, line);
  }

  // A batch of simulations (triaxial or angle of repose) through `inner`, reporting its runs'
  // progress.
  template <class Runner, class Config>
  auto batch(const Runner& inner, const std::vector<Config>& configs) {
    {
      std::lock_guard<std::mutex> l(m_);
      running_.assign(configs.size(), 0.0);
    }
    auto out = inner(configs, [&](std::size_t i, const auto& p) {
      ctx_.check_cancel();
      std::lock_guard<std::mutex> l(m_);
      if (i < running_.size()) running_[i] = p.fraction_done;
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - last_).count() < ctx_.progress_period()) return;
      last_ = now;
      publish(p.phase, phase_ + ": run " + std::to_string(i + 1) + " of " + std::to_string(configs.size()) + ", " +
                           p.phase);
    });
    std::lock_guard<std::mutex> l(m_);
    done_ += configs.size();
    running_.clear();
    return out;
  }

 private:
  // with m_ held
  void publish(const std::string& phase, const std::string& message) {
    double f = double(done_);
    for (double x : running_) f += x;
    regolith::Progress m;
    m.header.stamp = ros::Time::now();
    m.task = "explain_mismatch";
    m.run_id = id_;
    m.phase = phase;
    m.fraction_done = std::min(0.99, f / double(expected_));  // the expected count is an upper bound
    m.message = message;
    ctx_.publish_progress(m);
  }

  ServiceContext& ctx_;
  std::string id_;
  std::size_t expected_, done_ = 0;
  std::vector<double> running_;
  std::string phase_;
  Clock::time_point last_{};
  std::mutex m_;
};

}  // namespace

MismatchService::MismatchService(ServiceContext& context, const CalibrationNodeSettings& settings)
    : ctx_(context), settings_(settings) {
  if (settings_.run_at_start && settings_.startup_task == "explain_mismatch") {
    try {
      startup_plan_ = mismatch_plan_from_request(mismatch_request_from_settings(settings_.mismatch), settings_);
    } catch (const std::exception& e) {
      throw std::invalid_argument("~mismatch/" + std::string(e.what()));
    }
  }
  result_pub_ = ctx_.nh().advertise<regolith::MismatchResult>("mismatch/result", 1, true);
  server_ = ctx_.nh().advertiseService("explain_mismatch", &MismatchService::on_explain, this);
}

bool MismatchService::on_explain(regolith::ExplainMismatch::Request& req, regolith::ExplainMismatch::Response& res) {
  MismatchPlan plan;
  try {
    plan = mismatch_plan_from_request(req, settings_);
  } catch (const std::exception& e) {
    res.result.ok = false;
    res.result.message = e.what();
    return refuse(res, "explain_mismatch: bad request", e.what());
  }
  std::string busy;
  WorkLock lock = ctx_.acquire("explain_mismatch", busy);
  if (!lock.owns_lock()) return refuse(res, "explain_mismatch", busy);
  run_locked(plan, res);
  return true;
}

void MismatchService::run_locked(const MismatchPlan& plan, regolith::ExplainMismatch::Response& res) {
  const std::string id = ctx_.unique_id("mismatch");
  const std::string out = plan.out_dir.empty() ? ctx_.output_dir("mismatch", id).string() : plan.out_dir;
  discrepancy::AnalysisOptions o = plan.options;
  o.output_dir = out;
  MismatchProgress progress(ctx_, id, plan.expected_runs());
  // The runners of the node's other work (/run_triaxial and triaxial /calibrate; /calibrate of an
  // angle of repose).
  const calibration::TriaxialBatchRunner inner = settings_.in_process
                                                     ? calibration::triaxial_in_process_runner()
                                                     : calibration::triaxial_campaign_runner(settings_.campaign);
  const calibration::AorBatchRunner inner_aor = settings_.in_process ? calibration::in_process_runner()
                                                                     : calibration::campaign_batch_runner(settings_.campaign);
  o.runner = [&](const std::vector<TriaxialConfig>& configs, const TriaxialBatchProgressFn&) {
    return progress.batch(inner, configs);
  };
  o.aor_runner = [&](const std::vector<AorConfig>& configs, const AorBatchProgressFn&) {
    return progress.batch(inner_aor, configs);
  };
  o.progress = [&](const std::string& line) { progress.step(line); };
  ROS_INFO_STREAM("explain_mismatch " << id << ": " << plan.recordings << " " << plan.protocol << " recordings of " << o.recording_set
                                      << " against " << o.baseline_material << ", " << plan.screened
                                      << " candidates, up to " << plan.expected_runs() << " simulations ("
                                      << (settings_.in_process ? std::string("in process")
                                                               : settings_.campaign.backend + " back end, " +
                                                                     std::to_string(settings_.max_processes) +
                                                                     " processes")
                                      << ") -> " << out);
  try {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw std::runtime_error("out_dir: cannot create '" + out + "': " + ec.message());
    const discrepancy::AnalysisResult r = plan.protocol == "angle_of_repose" ? discrepancy::analyse_angle_of_repose(o)
                                                                             : discrepancy::analyse_triaxial(o);
    discrepancy::write_report(r, o, out);
    res.result = to_msg(r, id, out, ctx_.frame_id());
    result_pub_.publish(res.result);
    res.success = r.ok;
    res.message = r.ok ? r.conclusion : "mismatch analysis failed: " + r.message;
  } catch (const std::exception& e) {
    // Cancelled (shutdown), a set or material that changed since the check, a file not written
    res.success = false;
    res.message = std::string("mismatch analysis failed: ") + e.what();
    res.result.ok = false;
    res.result.message = res.message;
    res.result.run_id = id;
    res.result.report_dir = out;
  }
  ctx_.publish_final_progress("explain_mismatch", id, res.success, res.message);
  if (res.success) ROS_INFO_STREAM("explain_mismatch " << id << ": " << res.message << " (report in " << out << ")");
  else ROS_WARN_STREAM("explain_mismatch " << id << ": " << res.message);
}

}  // namespace regolith::ros_interface
