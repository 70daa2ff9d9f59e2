#pragma once
// The co-simulation contract between the DEM world and an outside rigid-body solver (Bullet, a
// test rig, a script): per coupling step, each driven body's pose and twist go in, the world
// advances its substeps with the bodies as moving boundaries, and the wrench each body received,
// averaged over those substeps, comes out. Nothing else crosses the seam.
//
// Frames: everything is in the world (bed) frame, SI units. A body's shape is given in its own
// frame with the reference point at the origin; its pose places that frame in the world, and
// torques are about the reference point.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "base/types.hpp"

namespace regolith {

class World;
class Wall;

struct BodyState {
  Vec3 position = Vec3::Zero();          // reference point, m
  Quat orientation = Quat::Identity();   // body frame -> world frame
  Vec3 velocity = Vec3::Zero();          // of the reference point, m/s
  Vec3 angular_velocity = Vec3::Zero();  // rad/s, world frame
};

struct BodyLoad {
  Vec3 force = Vec3::Zero();   // N, mean over the last advance(), world frame
  Vec3 torque = Vec3::Zero();  // N m about the reference point, mean over the last advance()
  double duration = 0;         // s, the time the mean is over
  std::size_t steps = 0;       // DEM substeps it is over
  std::size_t contacts = 0;    // grains touching the body at the end of the advance
};

class DrivenBodies {
 public:
  explicit DrivenBodies(World& world);
  ~DrivenBodies();
  DrivenBodies(const DrivenBodies&) = delete;
  DrivenBodies& operator=(const DrivenBodies&) = delete;
  // Adds a body whose boundary is `shape` (built in the body frame, reference point at the
  // origin); the world takes the wall. Returns the body's index.
  int add(std::unique_ptr<Wall> shape, const std::string& name, const BodyState& initial = {});
  std::size_t size() const;
  // Sets the pose and twist the next advance() starts from. Within the advance the body moves
  // rigidly with that twist (explicit, staggered coupling).
  void set_state(int body, const BodyState& s);
  const BodyState& state(int body) const;  // the pose after the last advance()
  // Advances the world by whole substeps covering `period` seconds (at least one); returns the
  // number of substeps taken.
  std::size_t advance(double period);
  const BodyLoad& load(int body) const;
  Wall& wall(int body);
  const Wall& wall(int body) const;
  const std::string& name(int body) const;
  int find(const std::string& name) const;  // index of the body of that name, -1 if none
  // Substeps advance(period) takes at the world's time step: round(period / dt), at least 1.
  std::size_t substeps(double period) const;
  // Reads each body's pose and twist back from its wall, e.g. after a checkpoint restore has
  // re-posed the walls (io/checkpoint), so that the next advance() continues from there.
  void sync_from_walls();

 private:
  World& world_;
  struct Body;
  std::vector<std::unique_ptr<Body>> bodies_;
};

}  // namespace regolith
