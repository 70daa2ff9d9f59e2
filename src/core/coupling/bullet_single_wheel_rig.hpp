#pragma once
// The single-wheel test bed (a soil-bin rig): a carriage on a prismatic joint along the bin (x),
// a vertical prismatic joint under it carrying the set normal load (the mount's and wheel's
// weight plus a dead-load force), and a driven wheel on a continuous joint about y. Slip is set as
// real rigs set it: the wheel's angular velocity is commanded, and the carriage is driven at
// v = (1 - slip) omega r; the drawbar pull is the force the carriage's motor must hold back.
//
// The rig is urdf/single_wheel_rig.urdf (single_wheel_rig_urdf() writes it for any geometry; the
// shipped file is its output for the default RigGeometry), built by BulletRover and coupled to the
// DEM ground by CoSimulation.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coupling/bullet_cosim.hpp"
#include "coupling/wheel_metrics.hpp"
#include "terrain/bed.hpp"

namespace regolith {

struct RigGeometry {
  double wheel_radius = 0.05;       // m, rim (a small planetary wheel scaled to a bed of mm grains)
  double wheel_width = 0.04;        // m
  double wheel_mass = 0.5;          // kg
  double mount_mass = 0.5;          // kg: what moves vertically with the wheel (hub, motor, frame)
  double carriage_mass = 2.0;       // kg
  double max_wheel_torque = 100;    // N m, the wheel motor's limit
  double max_carriage_force = 2000; // N, the carriage motor's limit
  double vertical_travel = 0.2;     // m, of the vertical joint below its start
  // N s/m, a viscous damper on the vertical joint (<dynamics damping>): it settles the wheel's
  // bounce on the grains; at a steady sinkage its mean force is nil, so the load is unchanged.
  double vertical_damping = 20;
  void validate() const;            // throws std::invalid_argument naming the field
};

// The rig's URDF text: links rig_base (fixed), carriage, mount, wheel; joints
// carriage_joint (prismatic x), sinkage_joint (prismatic z), wheel_joint (continuous y).
std::string single_wheel_rig_urdf(const RigGeometry& g);

struct RigSettings {
  RigGeometry geometry;
  GrouserParams grousers;
  Vec3 gravity{0, 0, -kStandardGravity};
  double normal_load = 0;          // N carried by the ground; 0 = the wheel's and mount's weight
  double slip = 0.2;               // set slip, 1 - v / (omega r)
  double angular_velocity = 1.0;   // rad/s, commanded wheel speed (> 0 drives along +x)
  double coupling_period = 2e-4;   // s
  double start_x = 0;              // m, wheel centre's start along the bin; 0 = 1.5 r + grousers
  double start_gap = 0.0;          // m, wheel above the highest grain under it at the start
  double sink_time = 0.1;          // s, the wheel settles under its load (held, not turning)
  double ramp_time = 0.05;         // s, omega and v ramp up together (slip held throughout)
  double drive_time = 1.0;         // s, at the commanded speeds after the ramp
  double steady_fraction = 0.5;    // the last fraction of the drive is the steady window
  double sample_interval = 2e-3;   // s, one sample = means over this interval
  double floor_margin = 0.002;     // m: the rim below floor + margin fails the run
  void validate() const;
  // m, the wheel's outer radius: its rim, or its grousers' tips
  double reach() const { return geometry.wheel_radius + (grousers.count > 0 ? grousers.height : 0.0); }
  // m, where the wheel centre starts along the bin: start_x, or 1.5 reach() when that is 0
  double start_position() const { return start_x > 0 ? start_x : 1.5 * reach(); }
};

struct RigSample {
  double time = 0;             // s
  std::string phase;           // "sink", "ramp", "drive"
  double x = 0, z = 0;         // m, wheel centre
  double sinkage = 0;          // m below the undisturbed surface (rim)
  double omega = 0;            // rad/s, wheel joint
  double carriage_speed = 0;   // m/s
  double slip = 0;             // measured, 1 - v / (omega r) (NaN while omega = 0)
  double drawbar_pull = 0;     // N, -(carriage motor force): what the wheel pulls
  double ground_fx = 0;        // N, the DEM's force on the wheel along x
  double normal_load = 0;      // N, the DEM's force on the wheel along z
  double driving_torque = 0;   // N m, wheel motor
  double ground_torque = 0;    // N m, -(the DEM's torque about the spin axis)
  double contacts = 0;         // grains touching (mean over the interval)
  ContactPatch patch;          // at the sample's end (when the rig has a world to look at)
};

struct RigSteady {
  bool ok = false;
  std::string failure;  // why not ok (wheel on the floor, NaN, ...)
  WindowStats sinkage, slip, drawbar_pull, ground_fx, normal_load, driving_torque, ground_torque,
      contacts, entry_angle, exit_angle, patch_length;
  double window_start = 0, window_end = 0;  // s
  double travel = 0;                        // m, carriage travel over the drive
};

using RigProgressFn = std::function<void(const RigSample&, double fraction)>;

class SingleWheelRig {
 public:
  // The ground must hold the bed whose undisturbed surface is `initial_surface` (floor at
  // floor_z). world / contacts: when given, contact patches are measured at each sample from
  // `wheel_wall`'s overlaps with the world's grains. `package_root` is unused for the generated
  // URDF (kept for meshes).
  SingleWheelRig(WheelGround& ground, const RigSettings& s, const HeightMap& initial_surface,
                 double floor_z = 0);
  ~SingleWheelRig();
  void set_contact_source(const World* world, const Wall* wheel_wall);

  // One sample interval of the current phase (sink, ramp, drive); false once the run is over.
  bool advance_sample();
  // Runs sink, ramp and drive to the end and returns the steady means over the window.
  RigSteady run_to_steady_state(const RigProgressFn& progress = {});
  RigSteady steady() const;  // of the samples so far

  // The undisturbed surface sinkage is measured against from the next sample on (a recycled
  // bed's window surveys the ground it lays down: BedWindow::survey).
  void set_surface(const HeightMap& m) { surface_ = m; }
  const HeightMap& surface() const { return surface_; }

  // Commands for interactive use (a node): they take effect at the next period.
  void set_slip(double slip);
  void set_angular_velocity(double omega);

  const std::vector<RigSample>& samples() const { return samples_; }
  const RigSettings& settings() const { return s_; }
  BulletRover& rover() { return *rover_; }
  CoSimulation& cosim() { return *cosim_; }
  double total_time() const;  // sink + ramp + drive
  bool failed() const { return !failure_.empty(); }
  const std::string& failure() const { return failure_; }
  // The dead-load force on the mount (N, +z up) that makes the ground carry normal_load.
  double dead_load_force() const { return dead_load_; }

 private:
  void command(double t);
  RigSettings s_;
  HeightMap surface_;
  double floor_z_;
  std::unique_ptr<BulletRover> rover_;
  std::unique_ptr<CoSimulation> cosim_;
  const World* world_ = nullptr;
  const Wall* wall_ = nullptr;
  int carriage_ = -1, sinkage_ = -1, wheel_ = -1;
  double dead_load_ = 0;
  std::vector<RigSample> samples_;
  std::string failure_;
};

}  // namespace regolith
