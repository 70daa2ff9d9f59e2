#pragma once
// What a single-wheel test bed measures, as pure functions of a wheel's state, its wrench and the
// grains touching it (no Bullet, no world state kept). Conventions (data/recordings/FORMAT.md):
// slip = 1 - v / (omega r) for a driven wheel; sinkage positive downward from the undisturbed
// surface; drawbar pull positive forward (the wheel pulls the carriage); SI units throughout.
//
// Directions: `forward` is the unit direction of travel (the carriage axis), `up` the unit
// vertical (against gravity); the wheel's spin axis for forward rolling is up x forward (a wheel
// rolling along +x with z up spins about +y).
#include <cstddef>
#include <vector>

#include "base/types.hpp"

namespace regolith {

class World;
class Wall;
struct HeightMap;

// slip = 1 - v / (omega r): v the wheel centre's speed along `forward`, omega its spin about
// up x forward. NaN when omega r is 0 (a locked or free wheel has no defined slip).
double wheel_slip(double forward_speed, double angular_velocity, double radius);
// The carriage speed that sets `slip` at a commanded angular velocity: (1 - slip) omega r.
double carriage_speed_for_slip(double slip, double angular_velocity, double radius);

// Sinkage of the rim's lowest point below the undisturbed surface height `surface_z`:
// surface_z - (centre_z - radius).
double wheel_sinkage(double centre_z, double radius, double surface_z);
// The undisturbed surface under the wheel: the mean of `initial` at `samples` points evenly
// across the tread (the wheel's width along `axis`, projected on the map) below the centre.
// NaN when no sample falls on the map.
double surface_under_wheel(const HeightMap& initial, const Vec3& centre, const Vec3& axis,
                           double width, int samples = 5);

// The wrench split into the test bed's quantities. force / torque: the ground's wrench on the
// wheel (world frame, torque about the centre).
struct WheelForces {
  double drawbar_pull = 0;    // N, force . forward (net traction: thrust minus resistance)
  double normal_load = 0;     // N, force . up (the ground carrying the wheel)
  double lateral_force = 0;   // N, along the spin axis
  double driving_torque = 0;  // N m, the torque the drive must supply against the ground:
                              // -(torque . spin axis)
};
WheelForces wheel_forces(const Vec3& force, const Vec3& torque, const Vec3& forward, const Vec3& up);

// The patch of grains touching the wheel. Angles are measured in the wheel's plane from the
// downward vertical through the centre, positive towards `forward`: entry_angle is the most
// forward contact's angle, exit_angle the most rearward contact's angle taken positive behind
// (Wong-Reece's theta_1 and theta_2; a contact ahead of the bottom gives a negative exit angle).
struct ContactPatch {
  std::size_t grains = 0;  // distinct grains touching
  double length = 0;       // m, extent of the contact points along forward
  double width = 0;        // m, extent along the spin axis
  double entry_angle = 0;  // rad
  double exit_angle = 0;   // rad
};
// points: contact points on the wheel surface; grain: the grain of each point (several points
// of one grain count once).
ContactPatch contact_patch(const std::vector<Vec3>& points, const std::vector<std::size_t>& grain,
                           const Vec3& centre, const Vec3& forward, const Vec3& up);

// The grains of `world` that overlap `wall` now (sphere surface inside the wall), with their
// contact points: the input of contact_patch. A linear scan of the particles: for output rates.
void wall_contacts(const World& world, const Wall& wall, std::vector<Vec3>& points,
                   std::vector<std::size_t>& grain);

// Mean and sample standard deviation of values[begin, end).
struct WindowStats {
  double mean = 0;
  double std = 0;
  std::size_t n = 0;
};
WindowStats window_stats(const std::vector<double>& values, std::size_t begin, std::size_t end);

}  // namespace regolith
