#pragma once
// The motions a report shows and the time series whose cursor follows each one, found from the
// result files alone:
//
//   - a gait (grf.sto beside motion.glb): the feet's vertical and fore-aft ground reaction forces
//     over the stride, the cursor going round it once per stride of the animation;
//   - the lever (hand_path.sto): the hand's path and the handle's, over the pull;
//   - a march (march.sto, and summary.json's "motion": which stretch of the route each part of
//     motion.glb walks): core temperature and heart rate over the distance, the cursor crossing
//     each stretch while its gait is shown;
//   - a forward simulation (forces.sto): the vertical ground reaction of each contact group.
//
// Any other motion.glb is shown without a plot; a folder with no motion but a posture.glb or
// avatar.glb shows that pose.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dhsim::studies {

struct ReportMotion {
  std::string glb_file;  ///< path relative to the result folder, '/'-separated
  std::string title;
  /// The cursor plot (studies/report/report_viewer/src/cursor_plot.js: title, x_label, x, panels),
  /// or null when the folder has no series for this motion.
  nlohmann::json plot;
  /// Animation time to the plot's x (animation_map.js: period_s, anim_s, x); null without a plot.
  nlohmann::json map;
  /// What each part of the animation shows: [{start_s, end_s, text}], shown under the viewer
  /// while it plays that part; empty when the whole motion is one thing.
  nlohmann::json captions = nlohmann::json::array();
};

/// The motions of the result folder `dir` and of its subfolders one level down (the fitness
/// test's events), in that order. Throws engine::TrajectoryFileError for a series file that
/// cannot be read.
std::vector<ReportMotion> findReportMotions(const std::string& dir);

/// The cursor-plot spec of columns of a series: x is `x`, the panels each list their series'
/// names and values. At most kMaxPlotPoints points are kept, evenly spread.
struct CursorPanel {
  std::string y_label;
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  double min_span = 0.0;  ///< the y axis spans at least this much (in the series' unit)
};
inline constexpr size_t kMaxPlotPoints = 1500;
nlohmann::json cursorPlotSpec(const std::string& title, const std::string& x_label,
                              const std::vector<double>& x, const std::vector<CursorPanel>& panels);

}  // namespace dhsim::studies
