add_library(dhsim_engine
  avatar_system.cpp
  trajectory.cpp
  gltf_export.cpp
  trajectory_io.cpp
  passive_joint_force.cpp
  ground_contact.cpp
  joint_actuator_force.cpp
  external_load_force.cpp
  simulator.cpp
  ipopt_solver.cpp
  collocation.cpp
  trapezoidal_transcription.cpp
  hermite_simpson_transcription.cpp
  human_performance_measures.cpp
  posture_prediction.cpp
  multibody/multibody_twin.cpp
  multibody/dual_inverse_dynamics_derivatives.cpp
  multibody/inverse_dynamics_derivatives.cpp
)
target_include_directories(dhsim_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_engine
  PUBLIC dhsim_models SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen
  PRIVATE assimp::assimp PkgConfig::IPOPT Threads::Threads)
dhsim_warnings(dhsim_engine)
