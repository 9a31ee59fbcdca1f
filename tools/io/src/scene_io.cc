#include "foresight/io/scene_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <yaml-cpp/yaml.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "foresight/common/atomic_file.h"
#include "foresight/io/ply_reader.h"
#include "label_file.h"
#include "foresight/io/yaml_reader.h"

namespace foresight {
namespace fs = std::filesystem;
using io::LabelEntry;
using io::YamlReader;

namespace {

constexpr int kSceneFormatVersion = 1;

std::string fmt9(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

std::string toObj(const Scene& scene) {
  std::string s = "# Foresight scene '" + scene.name + "': one object per 'o' group\n";
  size_t base = 1;
  for (const auto& o : scene.objects) {
    s += "o " + o.name + "\n";
    for (const auto& v : o.mesh.vertices) {
      s += "v " + fmt9(v.x()) + " " + fmt9(v.y()) + " " + fmt9(v.z()) + "\n";
    }
    for (const auto& t : o.mesh.triangles) {
      s += "f " + std::to_string(base + t[0]) + " " + std::to_string(base + t[1]) + " " +
           std::to_string(base + t[2]) + "\n";
    }
    base += o.mesh.vertices.size();
  }
  return s;
}

std::string toPly(const Scene& scene) {
  size_t nv = 0, nf = 0;
  for (const auto& o : scene.objects) {
    nv += o.mesh.vertices.size();
    nf += o.mesh.triangles.size();
  }
  std::string s = "ply\nformat ascii 1.0\ncomment Foresight scene " + scene.name +
                  "\nelement vertex " + std::to_string(nv) +
                  "\nproperty float x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                  "element face " + std::to_string(nf) +
                  "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& o : scene.objects) {
    for (const auto& v : o.mesh.vertices) {
      s += fmt9(v.x()) + " " + fmt9(v.y()) + " " + fmt9(v.z()) + " " + std::to_string(o.color.r) +
           " " + std::to_string(o.color.g) + " " + std::to_string(o.color.b) + "\n";
    }
  }
  size_t base = 0;
  for (const auto& o : scene.objects) {
    for (const auto& t : o.mesh.triangles) {
      s += "3 " + std::to_string(base + t[0]) + " " + std::to_string(base + t[1]) + " " +
           std::to_string(base + t[2]) + "\n";
    }
    base += o.mesh.vertices.size();
  }
  return s;
}

std::string toLabels(const Scene& scene) {
  nlohmann::ordered_json j;
  j["format"] = "foresight-labels";
  j["version"] = kSceneFormatVersion;
  nlohmann::ordered_json objects = nlohmann::ordered_json::object();
  for (const auto& o : scene.objects) {
    objects[o.name] = {{"class", std::string(semanticClassName(o.semantic_class))},
                       {"color", {o.color.r, o.color.g, o.color.b}},
                       {"closed", o.closed}};
  }
  j["objects"] = objects;
  return j.dump(1) + "\n";
}

void emitVec(YAML::Emitter& out, const Vec3d& v) {
  out << YAML::Flow << std::vector<double>{v.x(), v.y(), v.z()};
}

std::string toSceneYaml(const Scene& scene) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "foresight-scene";
  out << YAML::Key << "version" << YAML::Value << kSceneFormatVersion;
  out << YAML::Key << "name" << YAML::Value << scene.name;
  out << YAML::Key << "mesh" << YAML::Value << "scene.obj";
  out << YAML::Key << "labels" << YAML::Value << "labels.json";
  out << YAML::Key << "bounds" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value;
  emitVec(out, scene.bounds.min);
  out << YAML::Key << "max" << YAML::Value;
  emitVec(out, scene.bounds.max);
  out << YAML::EndMap;
  const Vec3d p = scene.T_W_start.translation();
  const Mat3d R = scene.T_W_start.linear();
  out << YAML::Key << "start" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "position_m" << YAML::Value;
  emitVec(out, p);
  out << YAML::Key << "yaw_deg" << YAML::Value << std::atan2(R(1, 0), R(0, 0)) * 180.0 / M_PI;
  out << YAML::EndMap;
  out << YAML::Key << "rooms" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : scene.rooms) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << r.name;
    out << YAML::Key << "type" << YAML::Value << std::string(roomTypeName(r.type));
    out << YAML::Key << "min" << YAML::Value;
    emitVec(out, r.interior.min);
    out << YAML::Key << "max" << YAML::Value;
    emitVec(out, r.interior.max);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "doors" << YAML::Value << YAML::BeginSeq;
  for (const auto& d : scene.doors) {
    out << YAML::BeginMap << YAML::Key << "min" << YAML::Value;
    emitVec(out, d.opening.min);
    out << YAML::Key << "max" << YAML::Value;
    emitVec(out, d.opening.max);
    out << YAML::Key << "room_a" << YAML::Value << d.room_a;
    out << YAML::Key << "room_b" << YAML::Value << d.room_b;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::map<std::string, LabelEntry> readLabels(const fs::path& path) {
  return io::parseLabels(readInputFile(path), path.string());
}

// Meshes of the file grouped by the name of the node holding them, in file order.
std::vector<std::pair<std::string, TriangleMesh>> readMeshes(const fs::path& path) {
  const std::string where = path.string();
  const std::string ext = path.extension().string();
  if (ext != ".obj" && ext != ".ply" && ext != ".OBJ" && ext != ".PLY") {
    throw std::invalid_argument(where + ": unsupported mesh format '" + ext +
                                "', allowed: .obj, .ply");
  }
  if (!fs::exists(path)) throw std::invalid_argument(where + ": file does not exist");
  if (ext == ".ply" || ext == ".PLY") {
    // assimp's PLY reader trusts the header's counts (crashes and a hang on malformed files):
    // PLY goes through the project's strict, size-bounded reader. One file = one object.
    return {{path.stem().string(), io::readPly(path)}};
  }
  Assimp::Importer importer;
  const aiScene* ai = importer.ReadFile(path.string(), aiProcess_Triangulate |
                                                           aiProcess_JoinIdenticalVertices);
  if (!ai || !ai->mRootNode || (ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw std::invalid_argument(where + ": cannot read mesh: " + importer.GetErrorString());
  }
  std::vector<std::pair<std::string, TriangleMesh>> out;
  std::map<std::string, size_t> index;
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{ai->mRootNode, aiMatrix4x4()}};
  while (!stack.empty()) {
    auto [node, parent] = stack.back();
    stack.pop_back();
    const aiMatrix4x4 T = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* mesh = ai->mMeshes[node->mMeshes[m]];
      std::string name = node->mName.C_Str();
      if (node == ai->mRootNode || name.empty()) name = path.stem().string();
      auto it = index.find(name);
      if (it == index.end()) {
        it = index.emplace(name, out.size()).first;
        out.emplace_back(name, TriangleMesh{});
      }
      TriangleMesh tm;
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D p = T * mesh->mVertices[v];
        tm.vertices.emplace_back(p.x, p.y, p.z);
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no surface
        tm.triangles.emplace_back(int(face.mIndices[0]), int(face.mIndices[1]),
                                  int(face.mIndices[2]));
      }
      out[it->second].second.append(tm);
    }
    for (int c = int(node->mNumChildren) - 1; c >= 0; --c) stack.push_back({node->mChildren[c], T});
  }
  if (out.empty()) throw std::invalid_argument(where + ": contains no triangle mesh");
  return out;
}

Vec3d readVec(YamlReader& r, const std::string& key) {
  Vec3d v;
  if (!r.has(key)) r.fail(key, "is required");
  r.read(key, &v);
  return v;
}

std::vector<SceneObject> objectsWithLabels(
    const std::vector<std::pair<std::string, TriangleMesh>>& meshes,
    const std::map<std::string, LabelEntry>& labels, const fs::path& mesh_file,
    const fs::path& labels_file) {
  std::vector<SceneObject> objects;
  for (const auto& [name, mesh] : meshes) {
    const auto it = labels.find(name);
    if (it == labels.end()) {
      throw std::invalid_argument(mesh_file.string() + ": object '" + name + "' has no entry in " +
                                  labels_file.string());
    }
    SceneObject o;
    o.name = name;
    o.semantic_class = it->second.semantic_class;
    o.color = it->second.color.value_or(semanticClassColor(o.semantic_class));
    o.closed = it->second.closed;
    o.mesh = mesh;
    objects.push_back(std::move(o));
  }
  for (const auto& [name, entry] : labels) {
    bool found = false;
    for (const auto& m : meshes) found |= m.first == name;
    if (!found) {
      throw std::invalid_argument(labels_file.string() + ": objects." + name +
                                  ": no object of that name in " + mesh_file.string());
    }
  }
  return objects;
}

void validateNamed(const Scene& scene, const std::string& where) {
  try {
    scene.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
}

}  // namespace

void saveScene(const Scene& scene, const fs::path& dir) {
  ensureDirectory(dir);
  writeFileAtomic(dir / "scene.obj", toObj(scene));
  writeFileAtomic(dir / "labels.json", toLabels(scene));
  writeFileAtomic(dir / "scene.ply", toPly(scene));
  writeFileAtomic(dir / "scene.yaml", toSceneYaml(scene));
}

Scene loadScene(const fs::path& path_in) {
  const fs::path path = fs::is_directory(path_in) ? path_in / "scene.yaml" : path_in;
  const std::string where = path.string();
  YamlReader r(io::parseYaml(io::readConfigText(path), where), where, "");
  std::string format, mesh, labels;
  int version = 0;
  r.read("format", &format);
  r.read("version", &version);
  if (format != "foresight-scene") r.fail("format", "expected 'foresight-scene'");
  if (version != kSceneFormatVersion) {
    r.fail("version", "got " + std::to_string(version) + ", this build reads version " +
                          std::to_string(kSceneFormatVersion));
  }
  Scene scene;
  r.read("name", &scene.name);
  r.read("mesh", &mesh);
  r.read("labels", &labels);
  if (mesh.empty()) r.fail("mesh", "is required");
  if (labels.empty()) r.fail("labels", "is required");
  YamlReader b = r.child("bounds");
  scene.bounds.min = readVec(b, "min");
  scene.bounds.max = readVec(b, "max");
  b.finish();
  YamlReader s = r.child("start");
  const Vec3d p = readVec(s, "position_m");
  double yaw_deg = 0;
  s.read("yaw_deg", &yaw_deg);
  s.finish();
  scene.T_W_start = Transform::Identity();
  scene.T_W_start.translation() = p;
  scene.T_W_start.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Vec3d::UnitZ()).toRotationMatrix();
  const size_t num_rooms = r.listSize("rooms", false);
  for (size_t i = 0; i < num_rooms; ++i) {
    YamlReader rr = r.element("rooms", i);
    Room room;
    rr.read("name", &room.name);
    if (!rr.has("type")) rr.fail("type", "is required; allowed: " + enumNameList(kRoomTypeNames));
    rr.read("type", &room.type, kRoomTypeNames);
    room.interior.min = readVec(rr, "min");
    room.interior.max = readVec(rr, "max");
    rr.finish();
    scene.rooms.push_back(room);
  }
  const size_t num_doors = r.listSize("doors", false);
  for (size_t i = 0; i < num_doors; ++i) {
    YamlReader dr = r.element("doors", i);
    Door d;
    d.opening.min = readVec(dr, "min");
    d.opening.max = readVec(dr, "max");
    dr.read("room_a", &d.room_a);
    dr.read("room_b", &d.room_b);
    dr.finish();
    scene.doors.push_back(d);
  }
  r.finish();
  const fs::path mesh_path = path.parent_path() / mesh;
  const fs::path labels_path = path.parent_path() / labels;
  scene.objects = objectsWithLabels(readMeshes(mesh_path), readLabels(labels_path), mesh_path,
                                    labels_path);
  validateNamed(scene, where);
  return scene;
}

Scene importMesh(const fs::path& mesh_file, const MeshImportOptions& options) {
  if (options.labels.empty()) {
    throw std::invalid_argument(mesh_file.string() + ": a labels file (--labels) is required");
  }
  const auto labels = readLabels(options.labels);
  auto meshes = readMeshes(mesh_file);
  // A PLY holds one unnamed mesh: it takes the name of the single label entry.
  if (meshes.size() == 1 && labels.size() == 1 && !labels.count(meshes[0].first)) {
    meshes[0].first = labels.begin()->first;
  }
  Scene scene;
  scene.name = options.name.empty() ? mesh_file.stem().string() : options.name;
  scene.objects = objectsWithLabels(meshes, labels, mesh_file, options.labels);
  Aabb b = scene.meshBounds();
  if (b.empty() || !b.min.allFinite() || !b.max.allFinite()) {
    validateNamed(scene, mesh_file.string());  // names the offending vertex
    throw std::invalid_argument(mesh_file.string() + ": mesh bounds are not finite");
  }
  scene.bounds.min = b.min - Vec3d::Constant(0.1);
  scene.bounds.max = b.max + Vec3d::Constant(0.1);
  scene.T_W_start = Transform::Identity();
  scene.T_W_start.translation() = options.start_position_m.value_or(b.center());
  scene.T_W_start.linear() =
      Eigen::AngleAxisd(options.start_yaw_rad, Vec3d::UnitZ()).toRotationMatrix();
  validateNamed(scene, mesh_file.string());
  return scene;
}

}  // namespace foresight
