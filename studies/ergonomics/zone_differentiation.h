#pragma once
// Workspace zone differentiation (methods.md): the posture for every point of a grid over a box,
// reachability, and each measure normalized by its maximum over the reachable points and mapped to
// gray levels 0-255 (255 the worst). Ground frame, m.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/posture/posture_problem.h"
#include "models/avatar_model.h"

namespace dhsim::studies {

struct ZoneGrid {
  std::string point;  ///< the end-effector
  Eigen::Vector3d lower_G_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_G_m = Eigen::Vector3d::Zero();
  int resolution[3] = {1, 1, 1};  ///< grid points per axis; 1: the lower corner's coordinate
  /// Reported and graded: discomfort, displacement, effort, potential.
  std::vector<std::string> measures{"discomfort", "displacement", "effort"};
  int threads = 1;  ///< parallel workers (processes)
};

/// Gray level of an unreachable voxel.
constexpr int kUnreachableGray = -1;

struct ZoneResult {
  int resolution[3] = {1, 1, 1};
  Eigen::Vector3d lower_G_m = Eigen::Vector3d::Zero(), spacing_m = Eigen::Vector3d::Zero();
  /// Per grid point, x fastest, then y, then z.
  std::vector<Eigen::Vector3d> points_G_m;
  std::vector<unsigned char> reachable;  ///< 1: reachable
  std::vector<double> residual_m;
  std::vector<std::string> measures;
  std::vector<std::vector<double>> values;  ///< [measure][point]; NaN when unreachable
  std::vector<double> max_value;            ///< per measure, over the reachable points
  std::vector<std::vector<int>> gray;       ///< [measure][point]: 0-255 or kUnreachableGray
  int reachable_count = 0;
  /// Bounding box of the reachable grid points (NaN if none).
  Eigen::Vector3d envelope_lower_G_m, envelope_upper_G_m;
  double time_s = 0.0;
  int failed = 0;  ///< points where the optimizer failed (counted unreachable)

  int index(int ix, int iy, int iz) const { return ix + resolution[0] * (iy + resolution[1] * iz); }
};

/// Predicts the posture of `base` plus a target for `grid.point` at every grid point. `threads`
/// workers (processes: Ipopt's MUMPS is not thread-safe) take contiguous blocks of rows, each with
/// its own AvatarSystem (built from `model`, gravity only), traverse them back and forth and
/// warm-start every point from the previous one. `progress(done, total)` is called in the calling
/// thread. Throws std::invalid_argument for an empty or inverted box, a bad resolution, an
/// unknown point or measure; std::runtime_error if a worker fails.
ZoneResult differentiateZone(std::shared_ptr<const models::AvatarModel> model,
                             const engine::PostureProblem& base, const ZoneGrid& grid,
                             const std::function<void(int, int)>& progress = {});

}  // namespace dhsim::studies
