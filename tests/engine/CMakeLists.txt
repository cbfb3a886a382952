dhsim_add_test(dhsim_engine_tests
  SOURCES
    multibody/avatar_dynamics_test.cpp
    multibody/avatar_kinematics_test.cpp
    multibody/avatar_system_test.cpp
    multibody/dh_reference.cpp
    multibody/multibody_twin_test.cpp
    simulation/forward_simulation_test.cpp
    simulation/gltf_export_test.cpp
    simulation/trajectory_io_test.cpp
    optimal_control/collocation_fixtures.cpp
    optimal_control/goals/collocation_goals_test.cpp
    optimal_control/collocation_problem_test.cpp
    optimal_control/collocation_test.cpp
    optimal_control/ipopt_solver_test.cpp
    posture/human_performance_measures_test.cpp
    posture/posture_prediction_test.cpp
  LIBS dhsim_engine dhsim_controllers dhsim_test_support assimp::assimp)
