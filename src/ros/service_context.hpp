#pragma once
// What the services of one node share: the work lock (one long task at a time), the progress
// publisher, unique run ids and output folders, and the stop flag that a shutdown raises.
// Each service (AoR, triaxial, calibration; wheel, terrain, mismatch) is its own small class that
// holds a reference to the node's ServiceContext:
//
//   bool MyService::on_request(Req& req, Res& res) {
//     Plan plan;
//     try { plan = plan_from_request(req); }                       // check first, answer at once
//     catch (const std::exception& e) { return refuse(res, "my_service", e.what()); }
//     std::string busy;
//     WorkLock lock = ctx_.acquire("my_service", busy);           // waits up to queue_timeout
//     if (!lock.owns_lock()) return refuse(res, "my_service", busy);
//     ... long work; progress callbacks call ctx_.check_cancel() ...
//   }
#include <ros/ros.h>
#include <regolith/Progress.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>

namespace regolith::ros_interface {

// Held while a task runs; owns_lock() false when the node was busy or is shutting down.
using WorkLock = std::unique_lock<std::timed_mutex>;

// Thrown from progress callbacks to stop a run when the node shuts down (the process pools kill
// their children when a callback throws).
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled: the node is shutting down") {}
};

struct ServiceContextOptions {
  std::string node_name = "node";   // in log lines and busy messages
  std::string frame_id = "world";   // frame of every published result
  std::string output_root;          // folder under which every run writes its files
  double queue_timeout = 600;       // s a request waits for a running task, then is answered "busy"
  double progress_period = 0.2;     // s of wall time between progress messages of one run
};

class ServiceContext {
 public:
  // Advertises the shared progress topic (`progress_topic`, relative to nh's namespace).
  ServiceContext(ros::NodeHandle nh, const std::string& progress_topic, ServiceContextOptions options);
  ServiceContext(const ServiceContext&) = delete;
  ServiceContext& operator=(const ServiceContext&) = delete;

  // Takes the work lock for `task`, waiting up to queue_timeout for the task that holds it. On
  // failure the lock does not own the mutex and `busy_message` says why ("busy: run_aor is still
  // running after 600 s (~queue_timeout); try again later", or the node is shutting down).
  WorkLock acquire(const std::string& task, std::string& busy_message);
  std::string current_task() const;

  // Throws Cancelled once stop() was called or ROS is shutting down: call it from progress
  // callbacks of long work.
  void check_cancel() const;
  void stop() { stopping_ = true; }
  bool stopping() const { return stopping_; }

  // prefix_YYYYmmdd_HHMMSS_N, unique within the node.
  std::string unique_id(const std::string& prefix);
  // output_root / kind / id.
  std::filesystem::path output_dir(const std::string& kind, const std::string& id) const;

  void publish_progress(const regolith::Progress& m) { progress_pub_.publish(m); }
  // A closing progress message: phase done / failed, fraction_done 1.
  void publish_final_progress(const std::string& task, const std::string& run_id, bool ok,
                              const std::string& message);
  const std::string& progress_topic() const { return progress_topic_; }

  ros::NodeHandle& nh() { return nh_; }
  const ServiceContextOptions& options() const { return options_; }
  const std::string& frame_id() const { return options_.frame_id; }
  double progress_period() const { return options_.progress_period; }

 private:
  ros::NodeHandle nh_;
  ServiceContextOptions options_;
  ros::Publisher progress_pub_;
  std::string progress_topic_;
  std::timed_mutex work_;
  mutable std::mutex task_mutex_;
  std::string current_task_;
  std::atomic<bool> stopping_{false};
  std::atomic<unsigned> counter_{0};
};

// Answers a request that cannot run: success false, the message, a warning in the log. Returns
// true (the service call itself succeeded) so that a handler can `return refuse(...)`.
template <class Response>
bool refuse(Response& res, const std::string& service, const std::string& message) {
  res.success = false;
  res.message = message;
  ROS_WARN_STREAM(service << ": " << message);
  return true;
}

// Lets through the first report of every key (phase) and at most one report per period otherwise.
class Throttle {
 public:
  explicit Throttle(double period_s) : period_(period_s) {}
  bool pass(const std::string& key);

 private:
  double period_;
  std::mutex m_;
  std::string last_key_;
  std::chrono::steady_clock::time_point last_{};
};

// %g with `digits` significant digits, for log lines and messages.
std::string short_number(double x, int digits = 4);

}  // namespace regolith::ros_interface
