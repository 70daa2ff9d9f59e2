#pragma once
// A cylinder wheel's DEM wall from plain numbers. geometry/wheel_wall.hpp names the wall's own
// parameters regolith::WheelShape too, so it is included by bullet_wheel_wall.cpp alone and the
// rest of the coupling (which means coupling/bullet_rover.hpp's WheelShape) calls through here.
#include <memory>

#include "geometry/wall.hpp"

namespace regolith {

// A finite solid cylinder of `radius` and `width`, axis along its body y, centred at the origin,
// with `grousers` bars (height above the rim, thickness along the rim) evenly spaced. Throws
// std::invalid_argument naming the field for a bad value.
std::unique_ptr<Wall> make_cylinder_wheel_wall(double radius, double width, int grousers,
                                               double grouser_height, double grouser_thickness);

}  // namespace regolith
