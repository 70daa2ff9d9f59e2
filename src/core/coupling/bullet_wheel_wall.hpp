#pragma once
// A cylinder wheel's DEM wall (geometry/wheel_wall) from plain numbers, so that the coupling,
// which describes a URDF wheel with coupling/bullet_rover.hpp's WheelShape, needs no wall header.
#include <memory>

#include "geometry/wall.hpp"

namespace regolith {

// A finite solid cylinder of `radius` and `width`, axis along its body y, centred at the origin,
// with `grousers` bars (height above the rim, thickness along the rim) evenly spaced. Throws
// std::invalid_argument naming the field for a bad value.
std::unique_ptr<Wall> make_cylinder_wheel_wall(double radius, double width, int grousers,
                                               double grouser_height, double grouser_thickness);

}  // namespace regolith
