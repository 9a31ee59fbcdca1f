#pragma once
/// Scene files: a folder with scene.yaml (bounds, start, rooms, doors), the mesh as OBJ (one
/// `o` group per object), labels.json (object name -> class, colour, closed) and a coloured PLY
/// for viewers. OBJ is read through assimp, PLY by the project's strict reader (io/ply_reader.h).
#include <filesystem>
#include <optional>

#include "foresight/scenes/scene.h"

namespace foresight {

/// Writes scene.yaml, scene.obj, labels.json and scene.ply into `dir` (created if needed), each
/// atomically.
void saveScene(const Scene& scene, const std::filesystem::path& dir);

/// Reads a scene.yaml (or a folder holding one). Throws std::invalid_argument naming the file
/// and the problem.
Scene loadScene(const std::filesystem::path& path);

struct MeshImportOptions {
  /// Side-car JSON mapping object names to classes: {"objects": {"name": "sofa", ...}} or
  /// {"objects": {"name": {"class": "sofa", "color": [r, g, b], "closed": true}}}.
  std::filesystem::path labels;
  /// Start position of the vehicle; default: centre of the mesh bounds.
  std::optional<Vec3d> start_position_m;
  double start_yaw_rad = 0.0;
  std::string name;
};

/// Imports a user mesh (OBJ with named objects, or PLY = one object) with its labels. Every
/// object must have a label entry and every entry an object. Bounds = mesh bounds + 0.1 m.
Scene importMesh(const std::filesystem::path& mesh_file, const MeshImportOptions& options);

}  // namespace foresight
