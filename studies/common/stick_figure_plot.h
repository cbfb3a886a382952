#pragma once
// Side views of the avatar: each posture drawn as the segments' proximal-to-distal lines in the
// ground's x (forward) - z (up) plane, one over another, like a chronophotograph of the motion.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "models/avatar_model.h"

namespace dhsim::studies {

/// Writes a PNG at `path_png` (1000 pixels wide, the height from the drawing's extent at equal
/// scales on both axes): every posture (DH order, model.numDofs() values) as a stick figure, the
/// right side's segments red, the left side's blue (behind them), the midline's black, over the
/// ground line z = 0. Throws std::invalid_argument for no postures or a posture of the wrong size,
/// std::runtime_error when the file cannot be written.
void plotSagittalStickFigures(const std::string& path_png, const std::string& title,
                              const models::AvatarModel& model,
                              const std::vector<Eigen::VectorXd>& postures);

}  // namespace dhsim::studies
