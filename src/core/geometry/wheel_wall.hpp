#pragma once
// A rover wheel as a wall: a solid finite cylinder (rim of radius R, width W, axis along the body
// frame's y, centred at the origin, flat side discs) with optional grousers, straight bars across
// the rim (boxes of radial height h above the rim, thickness t along the rim, the wheel's width),
// evenly spaced in angle.
//
// The wheel is the union of convex parts (the cylinder and one box per grouser). A sphere gets
// one contact per part within reach, at that part's closest point; a point that lies inside
// another part is dropped (the rim under a grouser, the grouser's foot buried in the rim), so a
// grain in the corner between rim and grouser feels both surfaces and a grain on a grouser top
// feels only the top. A centre inside a part is pushed out through the nearest face (one-sided,
// as the other walls).
//
// Features: the cylinder's rim surface, side discs and edge circles, then for grouser g the 26
// faces, edges and corners of its box (kGrouser0 + 32 g + region). The contact history follows a
// grain from one feature to another of the same part and between the rim and a grouser
// (features_adjacent), so a grain rolling over a grouser's edge keeps its friction spring.
//
// The shape lives in the body frame; motion only changes the pose x_world = rotation * x_body +
// position (as MeshWall). origin starts at the wheel centre.
#include "geometry/wall.hpp"

namespace regolith {

// (Named WheelWallShape, not WheelShape: coupling/bullet_rover.hpp's WheelShape describes a URDF
// wheel, and two classes of one name in one program break the one-definition rule.)
struct WheelWallShape {
  double radius = 0;            // m, rim radius R (> 0)
  double width = 0;             // m, W (> 0)
  int grousers = 0;             // count, evenly spaced (0: a plain cylinder)
  double grouser_height = 0;    // m, above the rim (> 0 with grousers)
  double grouser_thickness = 0; // m, along the rim (> 0 and < R with grousers)
  double grouser_phase = 0;     // rad, angle of the first grouser about +y from +x
  void validate() const;        // throws std::invalid_argument naming the field
};

class WheelWall : public Wall {
 public:
  enum Feature { kRim = 0, kSideLow = 1, kSideHigh = 2, kEdgeLow = 3, kEdgeHigh = 4, kGrouser0 = 8 };
  static constexpr int kGrouserStride = 32;

  explicit WheelWall(const WheelWallShape& shape);

  void find_contacts(const Vec3& c, double r, double range,
                     std::vector<WallContactPoint>& out) const override;
  // Rim band, side discs and grouser boxes, about `resolution` apart along the rim.
  SurfaceMesh surface(double resolution) const override;
  std::string kind() const override { return "wheel"; }
  bool bounding_sphere(Vec3& centre, double& radius) const override;
  bool history_follows() const override { return true; }
  bool features_adjacent(int from, int to) const override;

  const WheelWallShape& shape() const { return shape_; }
  const Quat& pose_rotation() const { return rotation_; }
  const Vec3& pose_position() const { return position_; }
  // Closest point of the wheel's surface to q (body frame) as a contact (point, normal, signed
  // distance, feature), without the reach cut: for tests and tools.
  void closest_parts(const Vec3& q_body, std::vector<WallContactPoint>& out) const;

 protected:
  void apply_motion(const Vec3& translation, const Quat& rotation, const Vec3& pivot) override;
  bool record_body_shape() override;
  void place_body_shape() override;

 private:
  struct Box {
    Vec3 centre, u, v, w;  // axes: radial, along y, along the rim (body frame)
    double hu, hv, hw;     // half extents
  };
  WallContactPoint cylinder_point(const Vec3& q) const;
  WallContactPoint box_point(const Box& b, int index, const Vec3& q) const;
  bool inside_cylinder(const Vec3& p, double eps) const;
  bool inside_box(const Box& b, const Vec3& p, double eps) const;
  static int part_of(int feature) { return feature < kGrouser0 ? -1 : (feature - kGrouser0) / kGrouserStride; }

  WheelWallShape shape_;
  std::vector<Box> boxes_;
  double bound_ = 0;  // bounding sphere radius about the centre
  Quat rotation_ = Quat::Identity();
  Vec3 position_ = Vec3::Zero();
  Quat body_rotation_ = Quat::Identity();
  Vec3 body_position_ = Vec3::Zero();
};

}  // namespace regolith
