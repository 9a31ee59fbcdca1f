#include "foresight/scenes/scene.h"

#include <cmath>
#include <set>

#include "foresight/common/check.h"

namespace foresight {

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = int(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

Aabb TriangleMesh::bounds() const {
  Aabb b;
  for (const auto& v : vertices) b.extend(v.cast<double>());
  return b;
}

std::string_view roomTypeName(RoomType t) { return enumName(kRoomTypeNames, t); }

size_t Scene::triangleCount() const {
  size_t n = 0;
  for (const auto& o : objects) n += o.mesh.triangleCount();
  return n;
}

Aabb Scene::meshBounds() const {
  Aabb b;
  for (const auto& o : objects) b.extend(o.mesh.bounds());
  return b;
}

void Scene::validate() const {
  if (objects.empty()) throwInvalid("scene '" + name + "'", "has no objects");
  std::set<std::string> names;
  for (const auto& o : objects) {
    const std::string field = "object '" + o.name + "'";
    if (o.name.empty()) throwInvalid("object", "has an empty name");
    if (!names.insert(o.name).second) throwInvalid(field, "name is used twice");
    if (o.mesh.vertices.empty() || o.mesh.triangles.empty()) throwInvalid(field, "has an empty mesh");
    for (size_t i = 0; i < o.mesh.vertices.size(); ++i) {
      if (!o.mesh.vertices[i].allFinite()) {
        throwInvalid(field, "vertex " + std::to_string(i) + " is not finite");
      }
      if ((o.mesh.vertices[i].array().abs() > float(kMaxSceneCoordinateM)).any()) {
        throwInvalid(field, "vertex " + std::to_string(i) + " lies farther than " +
                                std::to_string(int(kMaxSceneCoordinateM)) + " m from the origin on an axis (the limit)");
      }
    }
    const Aabb mesh_bounds = o.mesh.bounds();
    const Vec3d extent = mesh_bounds.max - mesh_bounds.min;
    if ((extent.array() > kMaxSceneExtentM).any()) {
      throwInvalid(field, "spans more than " + std::to_string(int(kMaxSceneExtentM)) +
                              " m on an axis (the limit of a scene)");
    }
    const int n = int(o.mesh.vertices.size());
    for (size_t i = 0; i < o.mesh.triangles.size(); ++i) {
      const auto& t = o.mesh.triangles[i];
      if ((t.array() < 0).any() || (t.array() >= n).any()) {
        throwInvalid(field, "triangle " + std::to_string(i) + " indexes a vertex outside [0, " +
                                std::to_string(n - 1) + "]");
      }
    }
    bool has_area = false;
    for (const auto& t : o.mesh.triangles) {
      const Vec3f e1 = o.mesh.vertices[t[1]] - o.mesh.vertices[t[0]];
      const Vec3f e2 = o.mesh.vertices[t[2]] - o.mesh.vertices[t[0]];
      has_area = has_area || e1.cross(e2).squaredNorm() > 0.0f;
    }
    if (!has_area) throwInvalid(field, "has no triangle with non-zero area");
    if (static_cast<int>(o.semantic_class) <= 0 ||
        static_cast<int>(o.semantic_class) >= kNumSemanticClasses) {
      throwInvalid(field, "class must be one of the 11 non-empty classes");
    }
  }
  if (bounds.empty()) throwInvalid("scene '" + name + "' bounds", "are empty");
  if (!bounds.min.allFinite() || !bounds.max.allFinite() ||
      ((bounds.max - bounds.min).array() > kMaxSceneExtentM).any()) {
    throwInvalid("scene '" + name + "' bounds", "span more than " + std::to_string(int(kMaxSceneExtentM)) +
                                                 " m on an axis (the limit) or are not finite");
  }
  if (triangleCount() > kMaxSceneTriangles) {
    throwInvalid("scene '" + name + "'", "has " + std::to_string(triangleCount()) +
                                         " triangles, more than the limit of " +
                                         std::to_string(kMaxSceneTriangles));
  }
  if (!T_W_start.matrix().allFinite()) throwInvalid("scene '" + name + "' start", "is not finite");
  for (size_t i = 0; i < doors.size(); ++i) {
    for (const int r : {doors[i].room_a, doors[i].room_b}) {
      if (r < -1 || r >= int(rooms.size())) {
        throwInvalid("scene '" + name + "' doors[" + std::to_string(i) + "]",
                     "joins room " + std::to_string(r) + ", allowed: -1 (outside) to " +
                         std::to_string(int(rooms.size()) - 1));
      }
    }
  }
  if (!bounds.contains(T_W_start.translation())) {
    throwInvalid("scene '" + name + "' start", "lies outside the scene bounds");
  }
}

}  // namespace foresight
