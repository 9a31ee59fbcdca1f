#pragma once
/// Snapshots of a scene: class-coloured top-down views without the ceiling, and camera views.
#include "foresight/render/offscreen_renderer.h"

namespace foresight {

/// Meshes of `scene` in their object colours (or class colours), optionally without ceiling.
std::vector<ColoredMesh> sceneMeshes(const Scene& scene, bool class_colors, bool skip_ceiling);

/// Top-down view of the whole scene, ceiling removed, coloured by class.
RenderedImage renderSceneTopDown(OffscreenRenderer& renderer, const Scene& scene, int width_px);

/// Draws a filled disc and a heading line for a pose into a top-down image (start markers).
void drawPoseMarker(const RenderView& view, const Transform& T_W_B, Rgb color, ColorImage* image);

}  // namespace foresight
