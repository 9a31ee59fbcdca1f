#include "foresight/io/scene_report.h"

#include <nlohmann/json.hpp>

namespace foresight {

std::string sceneStatsJson(const Scene& scene, const GroundTruth& gt) {
  nlohmann::ordered_json j;
  j["name"] = scene.name;
  j["objects"] = scene.objects.size();
  j["triangles"] = scene.triangleCount();
  nlohmann::ordered_json per_class = nlohmann::ordered_json::object();
  for (int c = 1; c < kNumSemanticClasses; ++c) {
    int n = 0;
    for (const auto& o : scene.objects) n += int(o.semantic_class) == c;
    per_class[std::string(semanticClassName(SemanticClass(c)))] = n;
  }
  j["objects_per_class"] = per_class;
  // The plan: the floor slab's extent (walls included), the rooms' floor, the corridors.
  double plan_area = 0, floor_area = 0;
  int corridors = 0;
  for (const auto& o : scene.objects) {
    if (o.semantic_class != SemanticClass::kFloor) continue;
    const Vec3d s = o.mesh.bounds().size();
    plan_area += s.x() * s.y();
  }
  for (const auto& r : scene.rooms) {
    floor_area += r.interior.size().x() * r.interior.size().y();
    corridors += r.type == RoomType::kHallway;
  }
  j["plan"] = {{"plan_area_m2", plan_area},
               {"room_floor_area_m2", floor_area},
               {"rooms", scene.rooms.size()},
               {"corridors", corridors},
               {"doors", scene.doors.size()},
               {"explorable_m3", gt.counts.explorable() * gt.voxelVolumeM3()}};
  nlohmann::ordered_json rooms = nlohmann::ordered_json::array();
  for (const auto& r : scene.rooms) {
    const Vec3d s = r.interior.size();
    rooms.push_back({{"name", r.name},
                     {"type", std::string(roomTypeName(r.type))},
                     {"floor_area_m2", s.x() * s.y()}});
  }
  j["rooms"] = rooms;
  j["doors"] = scene.doors.size();
  j["bounds_m"] = {{"min", {scene.bounds.min.x(), scene.bounds.min.y(), scene.bounds.min.z()}},
                   {"max", {scene.bounds.max.x(), scene.bounds.max.y(), scene.bounds.max.z()}}};
  const Vec3d p = scene.T_W_start.translation();
  j["start_position_m"] = {p.x(), p.y(), p.z()};
  const double vv = gt.voxelVolumeM3();
  j["ground_truth"] = {{"voxel_size_m", gt.occupancy.voxel_size_m},
                       {"grid_dims", {gt.occupancy.box.dims.x(), gt.occupancy.box.dims.y(),
                                      gt.occupancy.box.dims.z()}},
                       {"voxels", gt.counts.voxels},
                       {"occupied_voxels", gt.counts.occupied},
                       {"explorable_free_voxels", gt.counts.explorable_free},
                       {"explorable_occupied_voxels", gt.counts.explorable_occupied},
                       {"explorable_voxels", gt.counts.explorable()},
                       {"explorable_free_m3", gt.counts.explorable_free * vv},
                       {"explorable_occupied_m3", gt.counts.explorable_occupied * vv},
                       {"explorable_m3", gt.counts.explorable() * vv}};
  return j.dump(2) + "\n";
}

}  // namespace foresight
