add_library(dhsim_studies
  avatar_summary.cpp
  avatar_command.cpp
  body_flags.cpp
  command_line.cpp
  deadlift_event.cpp
  endurance_command.cpp
  event_posture.cpp
  fitness_person.cpp
  fitness_scoring.cpp
  fitness_test_scenario.cpp
  fitness_test_command.cpp
  gait_analysis.cpp
  gait_command.cpp
  gait_problem.cpp
  gait_scenario.cpp
  gait_verification.cpp
  lever_command.cpp
  lever_results.cpp
  lever_scenario.cpp
  motion_measures.cpp
  ergonomics_scenario.cpp
  posture_command.cpp
  grasp_analysis.cpp
  grasp_command.cpp
  input_ranges.cpp
  lift_task.cpp
  reach_command.cpp
  zone_differentiation.cpp
  zone_writers.cpp
  march_command.cpp
  march_scenario.cpp
  march_study.cpp
  gait_library.cpp
  gait_plots.cpp
  physiology_command.cpp
  plank_event.cpp
  push_up_event.cpp
  power_throw_event.cpp
  two_mile_run_event.cpp
  physiology_results.cpp
  result_folder.cpp
  scenario_posture.cpp
  simulation_scenario.cpp
  simulate_command.cpp
  boundary_avatars.cpp
  sweep_file.cpp
  sweep_runner.cpp
  sweep_command.cpp
  sweep_mpi.cpp
  sweep_plots.cpp
  solution_verification.cpp
  plplot_page.cpp
  stick_figure_plot.cpp
  time_series_plot.cpp
  verify_command.cpp
)
target_include_directories(dhsim_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_studies PUBLIC dhsim_engine dhsim_models nlohmann_json::nlohmann_json
  dhsim_controllers dhsim_physiology)
target_link_libraries(dhsim_studies PRIVATE PkgConfig::PLPLOT CLI11::CLI11 MPI::MPI_CXX)
target_compile_definitions(dhsim_studies PRIVATE DHSIM_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  DHSIM_FITNESS_SCORING_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/fitness_scoring")
dhsim_warnings(dhsim_studies)

add_executable(dhsim main.cpp)
target_link_libraries(dhsim PRIVATE dhsim_studies CLI11::CLI11)
dhsim_warnings(dhsim)
