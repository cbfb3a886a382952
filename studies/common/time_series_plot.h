#pragma once
// Line plots of time series written as PNG files (PLplot's cairo driver; no display needed).

#include <string>
#include <vector>

namespace dhsim::studies {

/// Writes a PNG at `path_png` (800 x 500 pixels): one line per entry of `ys` against `x`, with a
/// title, axis labels (put the units in them, e.g. "time (h)") and, when `legend` is not empty,
/// one legend entry per line. Every series has x.size() values; a non-finite value is left out
/// (a gap in its line; a finite value between two gaps is drawn as a circle). Throws
/// std::invalid_argument for empty or mismatched series, and std::runtime_error when the file
/// cannot be written. Prints nothing on stdout.
void plotTimeSeries(const std::string& path_png, const std::string& title,
                    const std::string& x_label, const std::string& y_label,
                    const std::vector<double>& x, const std::vector<std::vector<double>>& ys,
                    const std::vector<std::string>& legend = {});

}  // namespace dhsim::studies
