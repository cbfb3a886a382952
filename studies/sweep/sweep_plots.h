#pragma once
// The plots of a sweep (SweepFile::plots): each a table column against an axis, one line per value
// of the other axes, as PNG (time_series_plot.h).

#include <string>
#include <vector>

#include "studies/sweep/sweep_runner.h"

namespace dhsim::studies {

/// Writes DIR/plots/<metric>_vs_<against>.png for every plot of `sweep`. The x values are the
/// axis' numbers (an avatar's stature, m; a field's values), or the values' order (1, 2, ...,
/// named in the axis label) where they are not numbers. A case that failed, or whose column is
/// not a number, leaves a gap. Returns the files written (relative to DIR), and in `skipped` the
/// plots that had no number to draw, with the reason.
std::vector<std::string> writeSweepPlots(const SweepFile& sweep,
                                         const std::vector<SweepCaseResult>& results,
                                         const std::string& dir, std::vector<std::string>& skipped);

}  // namespace dhsim::studies
