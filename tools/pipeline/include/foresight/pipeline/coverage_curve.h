#pragma once
/// Exploration speed read from a coverage curve (DESIGN.md §7): the area under it, the times to
/// given coverages, and the longest stall. The curve is the evaluator's samples, taken as
/// piecewise linear between them.
#include <utility>
#include <vector>

namespace foresight {

/// (time_s, coverage) samples in increasing time.
using CoverageCurve = std::vector<std::pair<double, double>>;

/// The mean coverage over [0, window_s] (the area under the curve divided by the window; 1 = all
/// explorable space covered from the start), with the curve held at its first value before the
/// first sample. Over the whole curve when window_s <= 0 or past its end. NaN for no samples.
double coverageAuc(const CoverageCurve& curve, double window_s = 0.0);

/// The first time the curve reaches `coverage`, interpolated between the samples either side;
/// NaN if it never does.
double timeToCoverage(const CoverageCurve& curve, double coverage);

/// The longest time between two samples over which coverage grew by at most `min_gain`, while
/// it stayed below `below` (the planner stalling, not a finished house). 0 if none.
double longestStall(const CoverageCurve& curve, double below = 0.9, double min_gain = 0.001);

}  // namespace foresight
