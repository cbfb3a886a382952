dhsim_add_test(dhsim_studies_tests
  SOURCES
    dhsim_runner.cpp
    avatar_command_test.cpp
    physiology_command_test.cpp
    solution_verification_test.cpp
    lever_command_test.cpp
    gait_command_test.cpp
    gait_hessian_test.cpp
    march_test.cpp
    plank_event_test.cpp
    two_mile_run_event_test.cpp
    lift_task_test.cpp
    deadlift_event_test.cpp
    push_up_event_test.cpp
    power_throw_event_test.cpp
    fitness_scoring_test.cpp
    fitness_test_command_test.cpp
    ../engine/optimal_control/collocation_fixtures.cpp
    stick_figure_plot_test.cpp
    posture_command_test.cpp
    zone_differentiation_test.cpp
    grasp_analysis_test.cpp
    result_folder_test.cpp
    input_ranges_test.cpp
    sweep_test.cpp
  LIBS dhsim_studies dhsim_test_support nlohmann_json::nlohmann_json assimp::assimp)
add_dependencies(dhsim_studies_tests dhsim)
