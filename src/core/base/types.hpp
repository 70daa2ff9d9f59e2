#pragma once
// Basic geometric types of the engine. Eigen fixed-size 3-vectors are unaligned and laid out as
// three contiguous doubles, so std::vector<Vec3> is an array-of-xyz like LIGGGHTS' double**x.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace regolith {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

constexpr double kPi = 3.14159265358979323846;
constexpr double kStandardGravity = 9.80665;  // m/s^2: the reference of weight-based sub-models

}  // namespace regolith
