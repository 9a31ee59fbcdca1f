#pragma once
/// Exact squared Euclidean distance transform on a dense grid (Felzenszwalb & Huttenlocher 2012:
/// one pass of the lower envelope of parabolas per axis), in voxel units.
#include <array>
#include <cstdint>
#include <vector>

namespace foresight {

/// Returned for voxels with no seed within the truncation.
inline constexpr float kFarSquaredDistance = 1e20f;

/// `seed` has dims[0]·dims[1]·dims[2] entries in C order (index (x·dims[1] + y)·dims[2] + z,
/// z fastest), non-zero at seeds. Returns, per voxel, the squared distance in voxels to the
/// nearest seed when it is below `truncation_sq` (exact integers), kFarSquaredDistance
/// otherwise. Lines are split over `threads` workers; the result does not depend on them.
std::vector<float> squaredDistanceTransform(const std::vector<uint8_t>& seed,
                                            const std::array<int, 3>& dims, float truncation_sq,
                                            int threads);

}  // namespace foresight
