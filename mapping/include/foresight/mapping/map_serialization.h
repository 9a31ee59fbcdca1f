#pragma once
#include <cstdint>
/// The measured map as bytes: a versioned little-endian format with a checksum, so a corrupt or
/// truncated file is an error, not a crash. (The pipeline writes and reads the files.)
#include <string>

#include "foresight/mapping/tsdf_map.h"

namespace foresight {

/// 2 since session 24 (the voxels' hit counts); version 1 files are still read (hits 0).
inline constexpr uint32_t kTsdfFormatVersion = 2;

/// Header (magic "FSTSDF", version, voxel size, truncation, min weight, block count), the blocks
/// in sorted order, and an FNV-1a 64 checksum of everything before it.
std::string serializeTsdfMap(const TsdfMap& map);

/// The file's checksum: FNV-1a 64 of `n` bytes (tests and the fuzz harness re-sign edited files
/// with it, to reach the content checks behind it).
uint64_t fnv1a64(const char* data, size_t n);

/// Blocks of a map file lie within this distance of the origin on every axis.
inline constexpr double kMaxMapCoordinateM = 10000.0;

/// Throws std::invalid_argument("<what is wrong>") for a wrong magic, version, size or checksum,
/// and for content no integrator writes: a block twice, a block beyond kMaxMapCoordinateM, a
/// non-finite distance or weight, a negative weight.
TsdfMap deserializeTsdfMap(const std::string& bytes);

}  // namespace foresight
