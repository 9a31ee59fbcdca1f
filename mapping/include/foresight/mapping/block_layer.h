#pragma once
/// Voxel-hashed storage (Voxblox-style): blocks of 16^3 voxels allocated on demand, found by a
/// hash of their block index. Block pointers stay valid until the layer is destroyed.
#include <algorithm>
#include <array>
#include <memory>
#include <unordered_map>
#include <vector>

#include "foresight/common/types.h"

namespace foresight {

inline constexpr int kBlockSizeVoxels = 16;
inline constexpr int kVoxelsPerBlock = kBlockSizeVoxels * kBlockSizeVoxels * kBlockSizeVoxels;

/// Block index of a global voxel index (floor division by 16; arithmetic shift).
inline Vec3i blockIndexOf(const Vec3i& voxel) { return Vec3i(voxel.x() >> 4, voxel.y() >> 4, voxel.z() >> 4); }
/// Linear index of a voxel inside its block, x fastest.
inline int localLinearIndex(const Vec3i& voxel) {
  return ((voxel.z() & 15) * kBlockSizeVoxels + (voxel.y() & 15)) * kBlockSizeVoxels + (voxel.x() & 15);
}
inline Vec3i voxelOfLocal(const Vec3i& block, int local) {
  return block * kBlockSizeVoxels +
         Vec3i(local % kBlockSizeVoxels, (local / kBlockSizeVoxels) % kBlockSizeVoxels,
               local / (kBlockSizeVoxels * kBlockSizeVoxels));
}

struct BlockIndexHash {
  size_t operator()(const Vec3i& b) const {
    // Large primes of Teschner et al. 2003, mixed into 64 bits.
    uint64_t h = uint64_t(uint32_t(b.x())) * 73856093ull ^ uint64_t(uint32_t(b.y())) * 19349669ull ^
                 uint64_t(uint32_t(b.z())) * 83492791ull;
    h ^= h >> 29;
    return size_t(h * 0xBF58476D1CE4E5B9ull);
  }
};

template <typename VoxelT>
struct Block {
  Vec3i index = Vec3i::Zero();
  /// The layer's tick when the block was last allocated or marked modified (BlockLayer): lets
  /// a pass that follows the map's changes skip blocks nothing wrote since its last run.
  uint64_t modified_tick = 0;
  std::array<VoxelT, kVoxelsPerBlock> voxels{};
};

template <typename VoxelT>
class BlockLayer {
 public:
  using BlockT = Block<VoxelT>;

  explicit BlockLayer(double voxel_size_m) : voxel_size_m_(voxel_size_m) {}

  double voxelSizeM() const { return voxel_size_m_; }
  size_t numBlocks() const { return blocks_.size(); }

  /// The block, allocated if needed, and marked modified: what writers call.
  BlockT* allocateBlock(const Vec3i& block_index) {
    auto& slot = blocks_[block_index];
    if (!slot) {
      slot = std::make_unique<BlockT>();
      slot->index = block_index;
    }
    slot->modified_tick = tick_;
    return slot.get();
  }
  const BlockT* block(const Vec3i& block_index) const {
    const auto it = blocks_.find(block_index);
    return it == blocks_.end() ? nullptr : it->second.get();
  }
  /// A lookup that does not mark the block (safe from several threads at once): a writer
  /// that changes voxels through it calls markModified, from one thread per block.
  BlockT* block(const Vec3i& block_index) {
    const auto it = blocks_.find(block_index);
    return it == blocks_.end() ? nullptr : it->second.get();
  }
  void markModified(BlockT* block) const { block->modified_tick = tick_; }
  const VoxelT* voxel(const Vec3i& v) const {
    const BlockT* b = block(blockIndexOf(v));
    return b ? &b->voxels[size_t(localLinearIndex(v))] : nullptr;
  }
  /// The voxel, its block allocated if needed and marked modified.
  VoxelT& allocateVoxel(const Vec3i& v) {
    return allocateBlock(blockIndexOf(v))->voxels[size_t(localLinearIndex(v))];
  }
  /// The box the allocated blocks span, in metres (empty without blocks); independent of the
  /// hash map's order.
  Aabb boundsM() const {
    Aabb box;
    const double block_m = kBlockSizeVoxels * voxel_size_m_;
    for (const auto& kv : blocks_) {
      box.extend(kv.first.template cast<double>() * block_m);
      box.extend((kv.first + Vec3i::Ones()).template cast<double>() * block_m);
    }
    return box;
  }
  /// Calls f(const Block&) for every block in the hash map's order: only for work whose result
  /// does not depend on the order (no sort, no index vector: what per-second passes over a
  /// whole map use).
  template <typename F>
  void forEachBlock(const F& f) const {
    for (const auto& kv : blocks_) f(static_cast<const BlockT&>(*kv.second));
  }
  /// Change tracking for passes that follow the map (each keeps its own `next`, initially 0):
  ///   const uint64_t now = layer.advanceTick();
  ///   layer.forEachBlock(b: b.modified_tick >= next) ...;  next = now + 1;
  /// visits every block allocated or marked modified since the pass last ran. advanceTick
  /// returns the tick writes were stamped with until now; later writes get a higher one. The
  /// counter is bookkeeping, not map content, hence const.
  uint64_t advanceTick() const { return tick_++; }
  /// Block indices in lexicographic (z, y, x) order: deterministic iteration for output.
  std::vector<Vec3i> sortedBlockIndices() const {
    std::vector<Vec3i> out;
    out.reserve(blocks_.size());
    for (const auto& kv : blocks_) out.push_back(kv.first);
    std::sort(out.begin(), out.end(), [](const Vec3i& a, const Vec3i& b) {
      return std::tie(a.z(), a.y(), a.x()) < std::tie(b.z(), b.y(), b.x());
    });
    return out;
  }

 private:
  double voxel_size_m_;
  mutable uint64_t tick_ = 1;
  std::unordered_map<Vec3i, std::unique_ptr<BlockT>, BlockIndexHash> blocks_;
};

/// Remembers the last block looked up: voxel loops in x-fastest order hit it 15 times in 16.
/// A null layer (a map that does not exist) has no voxels.
template <typename VoxelT>
class CachedBlockAccess {
 public:
  explicit CachedBlockAccess(const BlockLayer<VoxelT>& layer) : layer_(&layer) {}
  explicit CachedBlockAccess(const BlockLayer<VoxelT>* layer) : layer_(layer) {}
  const VoxelT* voxel(const Vec3i& v) {
    if (!layer_) return nullptr;
    const Vec3i b = blockIndexOf(v);
    if (!valid_ || b != last_index_) {
      last_ = layer_->block(b);
      last_index_ = b;
      valid_ = true;
    }
    return last_ ? &last_->voxels[size_t(localLinearIndex(v))] : nullptr;
  }

 private:
  const BlockLayer<VoxelT>* layer_;
  const Block<VoxelT>* last_ = nullptr;
  Vec3i last_index_ = Vec3i::Zero();
  bool valid_ = false;
};

}  // namespace foresight
