#pragma once
/// The voxel ray walk shared by the reference TSDF integrator and the planner's gain.
#include <cmath>
#include <limits>

#include "foresight/common/voxel_grid.h"

namespace foresight {

/// Cells of size `cell_m` a segment from `start_W` to `end_W` passes through, in order
/// (Amanatides & Woo 1987). `visit` returns false to stop. A template, so that the visitor
/// inlines: the planner's gain walks ~27k cells per viewpoint.
template <typename Visit>
void traverseCells(const Vec3d& start, const Vec3d& end, double s, const Visit& visit) {
  Vec3i cell = voxelIndexOf(start, s);
  const Vec3i last = voxelIndexOf(end, s);
  const Vec3d d = end - start;
  Vec3i step;
  Vec3d t_max, t_delta;
  for (int k = 0; k < 3; ++k) {
    step[k] = d[k] > 0 ? 1 : (d[k] < 0 ? -1 : 0);
    if (step[k] == 0) {
      t_max[k] = t_delta[k] = std::numeric_limits<double>::infinity();
    } else {
      const double boundary = (cell[k] + (step[k] > 0 ? 1 : 0)) * s;
      t_max[k] = (boundary - start[k]) / d[k];
      t_delta[k] = s / std::abs(d[k]);
    }
  }
  // At most one step per crossed plane: the cell count bounds the loop even with rounding.
  const int max_steps = (last - cell).cwiseAbs().sum() + 1;
  for (int i = 0; i < max_steps; ++i) {
    if (!visit(cell)) return;
    if (cell == last) return;
    int k = 0;
    if (t_max[1] < t_max[k]) k = 1;
    if (t_max[2] < t_max[k]) k = 2;
    if (t_max[k] > 1.0) return;
    cell[k] += step[k];
    t_max[k] += t_delta[k];
  }
}

}  // namespace foresight
