#include "service_context.hpp"

#include <cstdio>
#include <ctime>

namespace regolith::ros_interface {

ServiceContext::ServiceContext(ros::NodeHandle nh, const std::string& progress_topic, ServiceContextOptions options)
    : nh_(nh), options_(std::move(options)) {
  progress_pub_ = nh_.advertise<regolith::Progress>(progress_topic, 50);
  progress_topic_ = progress_pub_.getTopic();
}

WorkLock ServiceContext::acquire(const std::string& task, std::string& busy_message) {
  WorkLock lock(work_, std::defer_lock);
  if (!lock.try_lock()) {
    ROS_INFO_STREAM(options_.node_name << ": " << task << " waits for " << current_task());
    const auto timeout = std::chrono::duration<double>(options_.queue_timeout);
    if (!lock.try_lock_for(std::chrono::duration_cast<std::chrono::milliseconds>(timeout))) {
      busy_message = "busy: " + current_task() + " is still running after " + short_number(options_.queue_timeout) +
                     " s (~queue_timeout); try again later";
      return lock;
    }
  }
  if (stopping_) {
    busy_message = "cancelled: the node is shutting down";
    lock.unlock();
    return lock;
  }
  std::lock_guard<std::mutex> l(task_mutex_);
  current_task_ = task;
  return lock;
}

std::string ServiceContext::current_task() const {
  std::lock_guard<std::mutex> l(task_mutex_);
  return current_task_;
}

void ServiceContext::check_cancel() const {
  if (stopping_ || !ros::ok()) throw Cancelled();
}

std::string ServiceContext::unique_id(const std::string& prefix) {
  char b[64];
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::strftime(b, sizeof b, "%Y%m%d_%H%M%S", &tm);
  return prefix + "_" + b + "_" + std::to_string(counter_++);
}

std::filesystem::path ServiceContext::output_dir(const std::string& kind, const std::string& id) const {
  return std::filesystem::path(options_.output_root) / kind / id;
}

void ServiceContext::publish_final_progress(const std::string& task, const std::string& run_id, bool ok,
                                            const std::string& message) {
  regolith::Progress m;
  m.header.stamp = ros::Time::now();
  m.task = task;
  m.run_id = run_id;
  m.phase = ok ? "done" : "failed";
  m.fraction_done = 1.0;
  m.message = message;
  progress_pub_.publish(m);
}

bool Throttle::pass(const std::string& key) {
  std::lock_guard<std::mutex> l(m_);
  const auto now = std::chrono::steady_clock::now();
  if (key != last_key_ || std::chrono::duration<double>(now - last_).count() >= period_) {
    last_key_ = key;
    last_ = now;
    return true;
  }
  return false;
}

std::string short_number(double x, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

}  // namespace regolith::ros_interface
