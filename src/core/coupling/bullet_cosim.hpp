#pragma once
// The co-simulation of a BulletRover with the DEM ground: explicit, staggered, in lockstep.
// Every coupling period T:
//   1. each wheel's pose and twist are read from Bullet and handed to the ground;
//   2. the ground advances its DEM substeps over T with each wheel moving rigidly with that
//      twist (DrivenBodies::advance) and returns the mean wrench each wheel received;
//   3. that wrench is applied to the wheel's Bullet body (held constant over the period);
//   4. Bullet steps by T.
// The DEM thus sees the wheel's motion of the start of the period and Bullet the DEM's force of
// the period just simulated: a one-period lag, stable while T is well below the period of the
// wheel's oscillation on the bed's contact stiffness (doc/wheel.md gives the bound). Nothing
// else crosses the seam, so the same exchange runs in one process (DrivenBodiesGround) or as a
// message pair between two processes (a WheelGround over messages, src/ros). Deterministic: the
// same inputs give the same bits.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coupling/bullet_rover.hpp"
#include "coupling/driven_bodies.hpp"
#include "geometry/wall.hpp"

namespace regolith {

// What the co-simulation needs of the DEM side. One wheel = one driven body.
class WheelGround {
 public:
  virtual ~WheelGround() = default;
  // Adds a wheel with the given boundary at its initial state; returns its index (0, 1, ...).
  virtual int add_wheel(const WheelShape& shape, const BodyState& initial) = 0;
  virtual void set_state(int wheel, const BodyState& s) = 0;
  // Advances the ground by whole substeps covering `period`; returns the simulated time taken.
  virtual double advance(double period) = 0;
  // The mean wrench of the last advance (world frame, torque about the wheel frame's origin).
  virtual BodyLoad load(int wheel) const = 0;
};

// The DEM boundary of a wheel shape (a cylinder with optional grousers, or a mesh), built in the
// wheel frame with the reference point at its origin, as DrivenBodies::add takes it. `material`
// is the world's material index of the wheel surface.
std::unique_ptr<Wall> make_wheel_wall(const WheelShape& shape, int material);

// The ground in this process: the wheels become driven bodies of `bodies`.
class DrivenBodiesGround : public WheelGround {
 public:
  explicit DrivenBodiesGround(DrivenBodies& bodies, int wheel_material = 0);
  int add_wheel(const WheelShape& shape, const BodyState& initial) override;
  void set_state(int wheel, const BodyState& s) override;
  double advance(double period) override;
  BodyLoad load(int wheel) const override;
  int body_index(int wheel) const { return body_.at(wheel); }
  DrivenBodies& bodies() { return bodies_; }

 private:
  DrivenBodies& bodies_;
  int material_;
  std::vector<int> body_;
  double dem_dt_ = 0;
};

struct CoSimTiming {
  double bullet_s = 0;    // wall-clock seconds in BulletRover::step
  double ground_s = 0;    // in WheelGround::advance (the DEM, and a message round trip if remote)
  double exchange_s = 0;  // reading states, handing them over, applying the wrenches
  std::uint64_t periods = 0;
};

class CoSimulation {
 public:
  // Registers every wheel of `rover` with `ground` (in wheel order). Throws std::invalid_argument
  // for a period that is not finite and > 0.
  CoSimulation(BulletRover& rover, WheelGround& ground, double period);

  void step();                    // one coupling period
  void run(double duration);      // whole periods covering `duration`
  double period() const { return period_; }
  void set_period(double period);
  double time() const { return time_; }            // simulated time, s
  std::uint64_t periods() const { return periods_; }
  const BodyLoad& wheel_load(int k) const { return loads_.at(k); }  // of the last period
  int ground_index(int k) const { return ground_ids_.at(k); }
  BulletRover& rover() { return rover_; }
  const CoSimTiming& timing() const { return timing_; }

 private:
  BulletRover& rover_;
  WheelGround& ground_;
  double period_;
  double time_ = 0;
  std::uint64_t periods_ = 0;
  std::vector<int> ground_ids_;
  std::vector<BodyLoad> loads_;
  CoSimTiming timing_;
};

}  // namespace regolith
