#pragma once
// One run of the single-wheel rig on a saved DEM bed as a self-contained unit: a configuration in
// (a YAML file), a result out (a YAML file, written atomically). regolith_wheel runs each slip of
// a sweep this way, as one run of a campaign (protocols/single_wheel_batch.hpp,
// doc/campaigns.md): `regolith_wheel CONFIG --result-file FILE --progress-lines --quiet`.
//
//   SingleWheelRunConfig c;            // bed (saved), rig settings, VTK frames, tag
//   c.bed = "/abs/out/bed/bed.yaml"; c.rig.slip = 0.3; c.tag = single_wheel_tag(0.3);
//   SingleWheelRunResult r = run_single_wheel(c, progress);   // in this process
//   write_single_wheel_result_yaml(r, "run.yaml");             // what a campaign run returns
//
// The rig runs at the bed's gravity (the configuration holds none) and with the bed's thread
// count unless `threads` is set. The result holds the steady means of the window, the timings
// and every sample, each number as the shortest text that reads back as the same double, so a
// result read back is the run's answer bit for bit. Wall-clock values are on lines that name
// "wall" (wall_seconds, wall_shares), the only lines that differ between reruns.
//
// The header includes no Bullet header; the implementation drives SingleWheelRig.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "coupling/bullet_single_wheel_rig.hpp"

namespace regolith {

struct SingleWheelRunConfig {
  std::string bed;          // a saved bed's YAML (Bed::save); a relative path is taken from the working folder
  RigSettings rig;          // gravity is ignored: the bed's is used
  int threads = 0;          // OpenMP threads of the DEM; 0: the saved bed's count (the count changes the bits)
  double vtk_every = 0;     // s of simulated time between VTK frames; 0: none
  std::string output_dir;   // VTK frames go to <output_dir>/vtk_<tag>/; empty: none written
  std::string tag = "run";  // names the run's files: [A-Za-z0-9_.+-]+, e.g. slip_p0_20
  // The folder the run's program (`regolith_wheel CONFIG`) works in, so that what the bed file
  // finds from the working folder (its package material) it finds on any back end: a Slurm task
  // starts in the campaign folder. Empty: where it is started. run_single_wheel itself does not
  // change folder (it runs in its caller's).
  std::string working_dir;

  // std::invalid_argument naming the field (bed, threads, vtk_every, tag, rig.<field>).
  void validate() const;
  std::string to_yaml() const;
  // Strict: unknown keys and bad values are std::invalid_argument "<file>: <key>: <why>".
  static SingleWheelRunConfig from_yaml(const YAML::Node& root, const std::string& file = "");
  static SingleWheelRunConfig load(const std::string& path);
};

struct SingleWheelRunResult {
  bool ok = false;             // the run went to its end and its rig did not fail
  std::string error;           // why not: the rig's failure (wheel on the floor, ...) or an error
  std::string bed;             // the configuration's bed
  std::string tag;
  std::size_t grains = 0;
  double gravity = 0;          // m/s^2, the bed's (magnitude)
  double set_slip = 0;
  double normal_load_set = 0;  // N: the set load, or the wheel's and mount's weight when 0
  double wheel_radius = 0, wheel_width = 0;
  int grouser_count = 0;
  double grouser_height = 0;
  double angular_velocity = 0, coupling_period = 0;
  double dem_dt = 0;           // s
  RigSteady steady;            // steady.ok / steady.failure as the rig reported them
  double simulated_seconds = 0;
  double wall_seconds = 0;     // the run's wall-clock time
  double share_dem = 0, share_bullet = 0, share_exchange = 0;  // of wall_seconds
  // The bed's recycling window (terrain/bed_window.hpp), when its description enables it: slabs
  // moved, grains removed behind and inserted ahead, and the most grains the world held.
  bool recycled = false;
  std::size_t window_shifts = 0, window_removed = 0, window_inserted = 0, max_grains = 0;
  std::vector<RigSample> samples;
};

struct SingleWheelProgress {
  std::string phase;            // sink, ramp, drive
  double time = 0;              // s simulated
  double sinkage = 0;           // m
  double drawbar_pull = 0;      // N
  double normal_load = 0;       // N
  double driving_torque = 0;    // N m
  double contacts = 0;
  double fraction_done = 0;     // 0..1
};
using SingleWheelProgressFn = std::function<void(const SingleWheelProgress&)>;

// "slip_p0_20" for 0.2, "slip_m0_10" for -0.1: the tag regolith_wheel names a slip's files by.
std::string single_wheel_tag(double slip);
// The ground's load: the set normal load, or the wheel's and mount's weight at gravity g (m/s^2).
double single_wheel_load(const RigSettings& s, double g);

// Loads the bed, runs sink -> ramp -> drive and returns the steady values and samples. Never
// throws: a bad configuration or a bed that cannot be loaded is a result with ok false and error.
// progress is called with every sample.
SingleWheelRunResult run_single_wheel(const SingleWheelRunConfig& c, const SingleWheelProgressFn& progress = {});

// Written atomically (io/atomic_file); std::runtime_error naming the file.
void write_single_wheel_result_yaml(const SingleWheelRunResult& r, const std::string& path);
std::string single_wheel_result_yaml(const SingleWheelRunResult& r);
// The `recycling` key (slabs moved, grains removed, inserted, most held) into a map being
// emitted, when the run's bed was recycled; nothing otherwise.
void emit_recycling(YAML::Emitter& e, const SingleWheelRunResult& r);
// Throws std::runtime_error naming the file unless it is a complete single-wheel result.
SingleWheelRunResult read_single_wheel_result_yaml(const std::string& path);

std::string format_single_wheel_progress_line(const SingleWheelProgress& p);  // "PROGRESS ..."
bool parse_single_wheel_progress_line(const std::string& line, SingleWheelProgress& p);

}  // namespace regolith
