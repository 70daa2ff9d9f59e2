#include "triaxial_service.hpp"

#include <regolith/Progress.h>
#include <regolith/TriaxialCompressionResult.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace regolith::ros_interface {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

// Folder-name label of a stress: 6250 -> "6250Pa".
std::string stress_label(double pa) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6gPa", pa);
  return b;
}

// Progress of several tests running at once: a message per test at most every `period` seconds
// (and at every phase change), fraction_done the mean over the tests.
class TriaxialProgressPublisher {
 public:
  TriaxialProgressPublisher(ros::Publisher& pub, std::string id, std::size_t tests, double period)
      : pub_(pub), id_(std::move(id)), fraction_(tests, 0.0), last_(tests), phase_(tests), period_(period) {}

  void report(std::size_t test, const TriaxialProgress& p) {
    std::lock_guard<std::mutex> l(m_);
    if (test >= fraction_.size()) return;
    fraction_[test] = p.fraction_done;
    const auto now = Clock::now();
    if (p.phase == phase_[test] && std::chrono::duration<double>(now - last_[test]).count() < period_) return;
    phase_[test] = p.phase;
    last_[test] = now;
    double total = 0;
    for (double f : fraction_) total += f;
    pub_.publish(to_msg(p, "run_triaxial", id_ + "/test_" + std::to_string(test), 0, total / fraction_.size()));
  }

 private:
  ros::Publisher& pub_;
  std::string id_;
  std::vector<double> fraction_;
  std::vector<Clock::time_point> last_;
  std::vector<std::string> phase_;
  double period_;
  std::mutex m_;
};

}  // namespace

TriaxialService::TriaxialService(ServiceContext& context, const CalibrationNodeSettings& settings)
    : ctx_(context), settings_(settings) {
  result_pub_ = ctx_.nh().advertise<regolith::TriaxialCompressionResult>("triaxial/result", 10, true);
  progress_pub_ = ctx_.nh().advertise<regolith::Progress>("triaxial/progress", 50);
  server_ = ctx_.nh().advertiseService("run_triaxial", &TriaxialService::on_run_triaxial, this);
}

bool TriaxialService::on_run_triaxial(regolith::RunTriaxial::Request& req, regolith::RunTriaxial::Response& res) {
  TriaxialPlan plan;
  try {
    plan = triaxial_plan_from_request(req, settings_.triaxial);
  } catch (const std::exception& e) {
    res.result.success = false;
    res.result.message = e.what();
    return refuse(res, "run_triaxial: bad request", e.what());
  }
  std::string busy;
  WorkLock lock = ctx_.acquire("run_triaxial", busy);
  if (!lock.owns_lock()) return refuse(res, "run_triaxial", busy);
  run_locked(plan, req.parameter_names, req.parameter_values, res);
  return true;
}

void TriaxialService::run_locked(const TriaxialPlan& plan, const std::vector<std::string>& names,
                                 const std::vector<double>& values, regolith::RunTriaxial::Response& res) {
  const std::string id = ctx_.unique_id("triaxial");
  const fs::path root = ctx_.output_dir("triaxial", id);
  std::vector<TriaxialConfig> configs = plan.configs;
  for (std::size_t i = 0; i < configs.size(); ++i)
    configs[i].output_dir = (root / ("test_" + std::to_string(i) + "_" + stress_label(configs[i].confining_stress))).string();
  std::vector<TriaxialResult> results;
  {
    std::ostringstream what;
    for (std::size_t i = 0; i < plan.stresses.size(); ++i) what << (i ? ", " : "") << plan.stresses[i];
    ROS_INFO_STREAM("run_triaxial " << id << ": " << configs.size() << " tests at " << what.str() << " Pa ("
                                    << plan.base.lateral << ", bond " << plan.base.contact.bond << ", "
                                    << (settings_.in_process ? std::string("in process")
                                                             : std::to_string(settings_.max_processes) + " processes")
                                    << ") -> " << root.string());
  }
  TriaxialProgressPublisher progress(progress_pub_, id, configs.size(), ctx_.progress_period());
  try {
    std::error_code ec;
    fs::create_directories(root, ec);
    if (settings_.in_process) {
      for (std::size_t i = 0; i < configs.size(); ++i)
        results.push_back(run_triaxial(configs[i], [&](const TriaxialProgress& p) {
          ctx_.check_cancel();
          progress.report(i, p);
        }));
    } else {
      // Separate processes of regolith_triaxial: a crash or a runaway test cannot take the node down.
      results = run_triaxial_batch(configs, settings_.campaign, [&](std::size_t i, const TriaxialProgress& p) {
        ctx_.check_cancel();
        progress.report(i, p);
      });
    }
  } catch (const std::exception& e) {
    // Cancelled (shutdown) or a failure of the batch itself: every test without a result fails.
    results.resize(configs.size());
    for (auto& r : results)
      if (!r.ok && r.error.empty()) r.error = e.what();
  }
  res.result = to_msg(results, configs, id, names, values, root.string(), ctx_.frame_id());
  result_pub_.publish(res.result);
  res.success = res.result.success;
  res.message = res.result.message;
  regolith::Progress done;
  done.header.stamp = ros::Time::now();
  done.task = "run_triaxial";
  done.run_id = id;
  done.phase = res.success ? "done" : "failed";
  done.fraction_done = 1.0;
  done.message = res.message;
  progress_pub_.publish(done);
  if (res.success) ROS_INFO_STREAM("run_triaxial " << id << ": " << res.message);
  else ROS_WARN_STREAM("run_triaxial " << id << ": " << res.message);
}

}  // namespace regolith::ros_interface
