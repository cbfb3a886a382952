dhsim_add_test(dhsim_engine_tests
  SOURCES
    dh_reference.cpp
    avatar_kinematics_test.cpp
    avatar_dynamics_test.cpp
    gltf_export_test.cpp
    avatar_system_test.cpp
    trajectory_io_test.cpp
    forward_simulation_test.cpp
    ipopt_solver_test.cpp
    collocation_fixtures.cpp
    collocation_test.cpp
    collocation_problem_test.cpp
    human_performance_measures_test.cpp
    posture_prediction_test.cpp
    multibody/multibody_twin_test.cpp
  LIBS dhsim_engine dhsim_controllers dhsim_test_support assimp::assimp)
