add_library(dhsim_engine
  multibody/avatar_system.cpp
  multibody/dual_inverse_dynamics_derivatives.cpp
  multibody/external_load_force.cpp
  multibody/ground_contact.cpp
  multibody/inverse_dynamics_derivatives.cpp
  multibody/joint_actuator_force.cpp
  multibody/multibody_twin.cpp
  multibody/passive_joint_force.cpp
  simulation/gltf_export.cpp
  simulation/simulator.cpp
  simulation/trajectory.cpp
  simulation/trajectory_io.cpp
  optimal_control/collocation.cpp
  optimal_control/collocation_hessian.cpp
  optimal_control/collocation_jacobian.cpp
  optimal_control/collocation_nlp.cpp
  optimal_control/goals/collocation_goal.cpp
  optimal_control/goals/discomfort_goal.cpp
  optimal_control/goals/effort_goal.cpp
  optimal_control/goals/integral_goal.cpp
  optimal_control/goals/joint_displacement_goal.cpp
  optimal_control/goals/joint_tracking_goal.cpp
  optimal_control/goals/metabolic_goal.cpp
  optimal_control/goals/point_tracking_goal.cpp
  optimal_control/goals/residual_goal.cpp
  optimal_control/goals/torque_rate_goal.cpp
  optimal_control/hermite_simpson_transcription.cpp
  optimal_control/ipopt_solver.cpp
  optimal_control/trapezoidal_transcription.cpp
  posture/human_performance_measures.cpp
  posture/posture_prediction.cpp
)
target_include_directories(dhsim_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_engine
  PUBLIC dhsim_models SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen
  PRIVATE assimp::assimp PkgConfig::IPOPT Threads::Threads)
dhsim_warnings(dhsim_engine)
