#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

namespace dhsim::engine {

/// A force and moment applied at a named point as functions of time (a lever's resistance, a sled's
/// drag). Empty functions mean zero.
struct ExternalLoad {
  std::string point;
  std::function<Eigen::Vector3d(double t_s)> force_G_N;    ///< ground frame, N
  std::function<Eigen::Vector3d(double t_s)> moment_G_Nm;  ///< ground frame, N m
};

}  // namespace dhsim::engine
