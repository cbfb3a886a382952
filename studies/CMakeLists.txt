# The report page's script and style: npm installs the pinned packages into report_viewer/,
# esbuild bundles the viewer with three.js, and the bundle is compiled in as a string.
set(DHSIM_VIEWER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/report/report_viewer)
file(GLOB DHSIM_VIEWER_SOURCES CONFIGURE_DEPENDS ${DHSIM_VIEWER_DIR}/src/*.js)
add_custom_command(
  OUTPUT ${DHSIM_VIEWER_DIR}/node_modules/.package-lock.json
  COMMAND ${DHSIM_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR}
  DEPENDS ${DHSIM_VIEWER_DIR}/package.json ${DHSIM_VIEWER_DIR}/package-lock.json
  COMMENT "npm ci: the report viewer's pinned packages")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_viewer.js
  COMMAND ${DHSIM_NPM} run --silent build -- --log-level=warning
          --outfile=${CMAKE_CURRENT_BINARY_DIR}/report_viewer.js
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR}
  DEPENDS ${DHSIM_VIEWER_DIR}/node_modules/.package-lock.json ${DHSIM_VIEWER_SOURCES}
  COMMENT "esbuild: the report viewer")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_BINARY_DIR}/report_viewer.js
          -DSTYLE=${DHSIM_VIEWER_DIR}/src/report.css
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_viewer_assets.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedReportViewer.cmake
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/report_viewer.js ${DHSIM_VIEWER_DIR}/src/report.css
          ${PROJECT_SOURCE_DIR}/cmake/EmbedReportViewer.cmake
  COMMENT "Embedding the report viewer")
# Its own library: the literal is longer than -Wpedantic's 64 KiB.
add_library(dhsim_report_assets STATIC ${CMAKE_CURRENT_BINARY_DIR}/report_viewer_assets.cpp)
target_include_directories(dhsim_report_assets PUBLIC ${PROJECT_SOURCE_DIR})

add_library(dhsim_studies
  avatar/avatar_summary.cpp
  avatar/avatar_command.cpp
  common/body_flags.cpp
  cli/command_line.cpp
  fitness_test/deadlift_event.cpp
  timeline/endurance_command.cpp
  fitness_test/event_posture.cpp
  fitness_test/fitness_person.cpp
  fitness_test/fitness_scoring.cpp
  fitness_test/fitness_test_scenario.cpp
  fitness_test/fitness_test_command.cpp
  gait/gait_analysis.cpp
  gait/gait_command.cpp
  gait/gait_problem.cpp
  gait/gait_scenario.cpp
  gait/gait_verification.cpp
  lever/lever_command.cpp
  lever/lever_results.cpp
  lever/lever_scenario.cpp
  common/motion_measures.cpp
  ergonomics/ergonomics_scenario.cpp
  ergonomics/posture_command.cpp
  ergonomics/grasp_analysis.cpp
  ergonomics/grasp_command.cpp
  common/input_ranges.cpp
  fitness_test/lift_task.cpp
  ergonomics/reach_command.cpp
  ergonomics/zone_differentiation.cpp
  ergonomics/zone_writers.cpp
  march/march_command.cpp
  march/march_scenario.cpp
  march/march_study.cpp
  gait/gait_library.cpp
  gait/gait_plots.cpp
  timeline/physiology_command.cpp
  fitness_test/plank_event.cpp
  fitness_test/push_up_event.cpp
  fitness_test/power_throw_event.cpp
  fitness_test/two_mile_run_event.cpp
  timeline/physiology_results.cpp
  common/result_folder.cpp
  common/scenario_posture.cpp
  simulate/simulation_scenario.cpp
  simulate/simulate_command.cpp
  sweep/boundary_avatars.cpp
  sweep/sweep_file.cpp
  sweep/sweep_runner.cpp
  sweep/sweep_command.cpp
  sweep/sweep_mpi.cpp
  sweep/sweep_plots.cpp
  common/solution_verification.cpp
  common/plplot_page.cpp
  report/report_command.cpp
  report/report_html.cpp
  report/report_motions.cpp
  report/result_report.cpp
  report/summary_tables.cpp
  common/stick_figure_plot.cpp
  common/time_series_plot.cpp
  lever/verify_command.cpp
)
target_include_directories(dhsim_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_studies PUBLIC dhsim_engine dhsim_models nlohmann_json::nlohmann_json
  dhsim_controllers dhsim_physiology)
target_link_libraries(dhsim_studies PRIVATE PkgConfig::PLPLOT CLI11::CLI11 MPI::MPI_CXX
  dhsim_report_assets)
target_compile_definitions(dhsim_studies PRIVATE DHSIM_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  DHSIM_FITNESS_SCORING_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fitness_test/scoring")
dhsim_warnings(dhsim_studies)

add_executable(dhsim cli/main.cpp)
target_link_libraries(dhsim PRIVATE dhsim_studies CLI11::CLI11)
dhsim_warnings(dhsim)
