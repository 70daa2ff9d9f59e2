#include "coupling/bullet_wheel_wall.hpp"

#include "geometry/wheel_wall.hpp"

namespace regolith {

std::unique_ptr<Wall> make_cylinder_wheel_wall(double radius, double width, int grousers,
                                               double grouser_height, double grouser_thickness) {
  WheelWallShape s;
  s.radius = radius;
  s.width = width;
  s.grousers = grousers;
  s.grouser_height = grouser_height;
  s.grouser_thickness = grouser_thickness;
  s.validate();
  return std::make_unique<WheelWall>(s);
}

}  // namespace regolith
