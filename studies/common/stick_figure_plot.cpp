#include "studies/common/stick_figure_plot.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "studies/common/plplot_page.h"

namespace dhsim::studies {
namespace {

enum class Side { left, midline, right };

Side sideOf(const std::string& segment) {
  auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return segment.size() > s.size() &&
           segment.compare(segment.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("_r")) return Side::right;
  if (ends("_l")) return Side::left;
  return Side::midline;
}

struct Line {
  Eigen::Vector2d from, to;  ///< (x, z) in the ground frame, m
  Side side;
};

}  // namespace

void plotSagittalStickFigures(const std::string& path_png, const std::string& title,
                              const models::AvatarModel& model,
                              const std::vector<Eigen::VectorXd>& postures) {
  const std::string where = "plotSagittalStickFigures(" + path_png + "): ";
  if (postures.empty()) throw std::invalid_argument(where + "no postures");
  std::vector<Line> lines;
  for (size_t k = 0; k < postures.size(); ++k) {
    if (postures[k].size() != model.numDofs()) {
      throw std::invalid_argument(where + "posture " + std::to_string(k) + " has " +
                                  std::to_string(postures[k].size()) + " values, the avatar " +
                                  std::to_string(model.numDofs()) + " DOFs");
    }
    for (const models::Segment& s : model.segments()) {
      if (s.length_m() <= 0.0) continue;
      const Eigen::Isometry3d pose = model.framePose(postures[k], s.frame);
      const Eigen::Vector3d a = pose * s.proximal_m, b = pose * s.distal_m;
      lines.push_back({{a.x(), a.z()}, {b.x(), b.z()}, sideOf(s.name)});
    }
  }
  double x_lo = INFINITY, x_hi = -INFINITY, z_hi = 0.0;
  for (const Line& l : lines) {
    for (const Eigen::Vector2d& p : {l.from, l.to}) {
      x_lo = std::min(x_lo, p.x());
      x_hi = std::max(x_hi, p.x());
      z_hi = std::max(z_hi, p.y());
    }
  }
  const double pad = 0.1;
  x_lo -= pad;
  x_hi += pad;
  const double z_lo = -pad;
  z_hi += pad;
  const double aspect = (z_hi - z_lo) / (x_hi - x_lo);
  const int width_px = 1000;
  const int height_px =
      std::clamp(static_cast<int>(std::lround(width_px * aspect * 0.85 + 90.0)), 300, 1400);

  drawPngAndSvg(path_png, width_px, height_px, "plotSagittalStickFigures", [&] {
    plscol0(2, 200, 30, 30);
    plscol0(3, 60, 90, 200);
    plscol0(4, 150, 150, 150);
    plvasp(aspect);
    plwind(x_lo, x_hi, z_lo, z_hi);
    plcol0(4);
    plwidth(1.0);
    PLFLT ground_x[2] = {x_lo, x_hi}, ground_z[2] = {0.0, 0.0};
    plline(2, ground_x, ground_z);
    for (Side side : {Side::left, Side::midline, Side::right}) {
      plcol0(side == Side::right ? 2 : side == Side::left ? 3 : 1);
      plwidth(side == Side::midline ? 2.0 : 1.5);
      for (const Line& l : lines) {
        if (l.side != side) continue;
        PLFLT x[2] = {l.from.x(), l.to.x()}, z[2] = {l.from.y(), l.to.y()};
        plline(2, x, z);
      }
    }
    plwidth(1.0);
    plcol0(1);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pllab("x (m, forward)", "z (m, up)", plplotText(title).c_str());
  });
}

}  // namespace dhsim::studies
