#pragma once
/// A strict reader of PLY triangle meshes (ascii, binary little- and big-endian), written for
/// files nobody vouches for: every count is checked against the bytes the file has before
/// anything is allocated, every index against the vertex count and every coordinate for being
/// finite, so a malformed file ends in one error naming the file and what is wrong, never in a
/// crash, a hang or an allocation sized by a header. The work is bounded by the file's size.
///
/// Read: the `vertex` element's x, y, z (any scalar type; other properties skipped) and the
/// `face` element's `vertex_indices` (or `vertex_index`) list; polygons are split into triangle
/// fans, lists of fewer than 3 indices (points, lines) carry no surface and are skipped. Other
/// elements are read past. The format is Paul Bourke's PLY 1.0.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "foresight/scenes/scene.h"

namespace foresight::io {

/// Documented limits of a mesh file (a scene holds far fewer: large_flat ~60k triangles).
inline constexpr int64_t kMaxPlyVertices = 20'000'000;
inline constexpr int64_t kMaxPlyFaces = 20'000'000;
inline constexpr int kMaxPlyHeaderBytes = 64 * 1024;

/// Parses PLY bytes; `where` names the file in every error (std::invalid_argument).
TriangleMesh parsePly(std::string_view bytes, const std::string& where);

/// Reads and parses a PLY file.
TriangleMesh readPly(const std::filesystem::path& path);

}  // namespace foresight::io
