#pragma once
/// A static indoor scene: triangle meshes grouped in objects, one semantic class per object.
#include <string>
#include <vector>

#include "foresight/common/enum_names.h"
#include "foresight/common/semantic_class.h"
#include "foresight/common/types.h"

namespace foresight {

/// Indexed triangle mesh in world coordinates (metres). Triangles are counter-clockwise seen
/// from outside for closed meshes.
struct TriangleMesh {
  std::vector<Vec3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  void append(const TriangleMesh& other);
  Aabb bounds() const;
  size_t triangleCount() const { return triangles.size(); }
};

struct SceneObject {
  std::string name;
  SemanticClass semantic_class = SemanticClass::kObjects;
  Rgb color;
  /// The mesh bounds a solid (every component watertight): ground truth fills its interior.
  bool closed = true;
  TriangleMesh mesh;
};

enum class RoomType { kLivingRoom, kKitchen, kBedroom, kBathroom, kHallway, kOffice };
inline constexpr EnumNameTable<RoomType, 6> kRoomTypeNames = {{{RoomType::kLivingRoom, "living_room"},
                                                               {RoomType::kKitchen, "kitchen"},
                                                               {RoomType::kBedroom, "bedroom"},
                                                               {RoomType::kBathroom, "bathroom"},
                                                               {RoomType::kHallway, "hallway"},
                                                               {RoomType::kOffice, "office"}}};
std::string_view roomTypeName(RoomType t);

/// Free interior of a room, between wall faces, floor to ceiling. Known for generated scenes;
/// empty for imported ones.
struct Room {
  std::string name;
  RoomType type = RoomType::kLivingRoom;
  Aabb interior;
};

/// A doorway: the box of the opening through the wall, and the rooms it joins.
struct Door {
  Aabb opening;
  int room_a = -1;
  int room_b = -1;
};

/// Documented limits of a scene (generated homes stay far inside them: large_flat is ~32 x 22 x
/// 3 m with ~60k triangles). They bound the ground truth's dense voxel boxes and keep float
/// coordinates at millimetre precision.
inline constexpr double kMaxSceneExtentM = 200.0;      ///< per axis, of the bounds and each mesh
inline constexpr double kMaxSceneCoordinateM = 10000.0;  ///< |x|, |y|, |z| of every vertex
inline constexpr size_t kMaxSceneTriangles = 20'000'000;

struct Scene {
  std::string name;
  std::vector<SceneObject> objects;
  std::vector<Room> rooms;
  std::vector<Door> doors;
  /// Start pose of the vehicle body (z up, x forward).
  Transform T_W_start = Transform::Identity();
  /// Region the scene occupies; ground-truth flood fills stay inside it.
  Aabb bounds;

  size_t triangleCount() const;
  /// Bounds of all object meshes.
  Aabb meshBounds() const;
  /// Throws std::invalid_argument naming the object and the problem: no objects, an empty mesh,
  /// a non-finite vertex, a triangle index out of range, only zero-area triangles, a
  /// start outside the bounds, or a limit above exceeded.
  void validate() const;
};

}  // namespace foresight
