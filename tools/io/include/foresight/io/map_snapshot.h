#pragma once
/// Top-down OSMesa snapshots of voxel maps (thesis Figs. 5.5, 5.12–5.14).
#include <vector>

#include "foresight/mapping/voxel_state.h"
#include "foresight/render/offscreen_renderer.h"
#include "foresight/scenes/ground_truth.h"

namespace foresight {

enum class VoxelColoring {
  kClass,   ///< semantic class colours (maps with labels)
  kHeight,  ///< a colour ramp over the voxel's height
};

/// The occupied voxels of `map` inside `box` seen from above — ceiling-class voxels and voxels
/// whose bottom is at or above `max_height_m` left out, so the rooms are visible — drawn as the
/// top faces of their cubes over `region`, `width_px` wide.
RenderedImage renderVoxelMapTopDown(OffscreenRenderer& renderer, const VoxelStateQuery& map,
                                    const VoxelBox& box, double voxel_size_m, const Aabb& region,
                                    int width_px, double max_height_m, VoxelColoring coloring);

/// Tints the pixels of a top-down image of `view` over floor columns that hold explorable free
/// space of `gt` (thesis Fig. 4.3–4.5: the scene with its explorable space), blending `color`
/// with weight `alpha`.
void tintExplorableTopDown(const RenderView& view, const GroundTruth& gt, Rgb color, double alpha,
                           ColorImage* image);

/// Draws a polyline of world points (e.g. a trajectory) into a top-down image of `view`.
void drawPathTopDown(const RenderView& view, const std::vector<Vec3d>& points_W, Rgb color,
                     ColorImage* image);

}  // namespace foresight
