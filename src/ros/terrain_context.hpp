#pragma once
// What terrain_node's per-service classes share: the bed, the work lock that serialises everything
// that reads or changes the bed's world, the progress publisher, and the hooks by which one class
// learns that another replaced the bed. Each class holds a reference; none reaches into another.
#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "terrain/bed.hpp"
#include "terrain_converters.hpp"
#include "terrain_params.hpp"
#include "world/world.hpp"

namespace regolith::ros_interface {

struct TerrainContext {
  TerrainContext(ros::NodeHandle node_nh, ros::NodeHandle private_nh, TerrainNodeSettings s)
      : nh(node_nh), pnh(private_nh), settings(std::move(s)) {}

  ros::NodeHandle nh, pnh;
  const TerrainNodeSettings settings;

  std::timed_mutex work;       // held by whatever touches the bed's world
  std::unique_ptr<Bed> bed;    // null until a bed is created or loaded; guarded by `work`
  std::string bed_id;          // guarded by `work`
  std::atomic<std::uint64_t> generation{0};  // bumped when the bed is replaced or reset
  std::atomic<bool> stopping{false};
  ros::Publisher progress_pub;  // regolith/Progress on ~progress
  // Boxes around the driven bodies (set by the coupling, work held): ~grains_near_bodies shows
  // every grain inside them.
  std::vector<CloudSelection> focus;

  // Called with `work` held: before the bed is replaced (drivers of its world let go of it), and
  // after it was replaced, reset or advanced in a way the displays should show at once.
  std::vector<std::function<void()>> before_replace, after_change;

  // Takes the work lock for `task`, waiting up to settings.queue_timeout; on failure `message`
  // says which task holds it.
  bool acquire(std::unique_lock<std::timed_mutex>& lock, const std::string& task, std::string& message) {
    lock = std::unique_lock<std::timed_mutex>(work, std::defer_lock);
    const auto wait = std::chrono::duration<double>(settings.queue_timeout);
    if (!lock.try_lock_for(std::chrono::duration_cast<std::chrono::milliseconds>(wait))) {
      std::lock_guard<std::mutex> g(task_mutex_);
      message = "busy: " + current_task_ + " is running (waited " + std::to_string(settings.queue_timeout) + " s)";
      return false;
    }
    std::lock_guard<std::mutex> g(task_mutex_);
    current_task_ = task;
    return true;
  }

  // Replaces the bed (work held): the hooks run around it and the generation moves on.
  void replace_bed(std::unique_ptr<Bed> b, const std::string& id) {
    for (auto& f : before_replace) f();
    bed = std::move(b);
    bed_id = id;
    ++generation;
    for (auto& f : after_change) f();
  }
  void changed() {
    ++generation;
    for (auto& f : after_change) f();
  }

  BedIdentity identity() const {  // work held
    BedIdentity id;
    if (!bed) return id;
    id.bed_id = bed_id;
    id.material_file = bed->material().path;
    id.material_hash = hash_text(bed->material().hash);
    id.length = bed->length();
    id.width = bed->width();
    id.depth = bed->depth();
    id.simulated_time = bed_time();
    return id;
  }
  double bed_time() const { return bed ? bed->world().time() : 0.0; }  // work held

 private:
  std::mutex task_mutex_;
  std::string current_task_;
};

}  // namespace regolith::ros_interface
