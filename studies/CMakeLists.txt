# The report page's script and style: npm installs the pinned packages into report_viewer/,
# esbuild bundles the viewer with three.js, and the bundle is compiled in as a string.
set(DHSIM_VIEWER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/report_viewer)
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
  report_command.cpp
  report_html.cpp
  report_motions.cpp
  result_report.cpp
  summary_tables.cpp
  stick_figure_plot.cpp
  time_series_plot.cpp
  verify_command.cpp
)
target_include_directories(dhsim_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_studies PUBLIC dhsim_engine dhsim_models nlohmann_json::nlohmann_json
  dhsim_controllers dhsim_physiology)
target_link_libraries(dhsim_studies PRIVATE PkgConfig::PLPLOT CLI11::CLI11 MPI::MPI_CXX
  dhsim_report_assets)
target_compile_definitions(dhsim_studies PRIVATE DHSIM_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
  DHSIM_FITNESS_SCORING_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/fitness_scoring")
dhsim_warnings(dhsim_studies)

add_executable(dhsim main.cpp)
target_link_libraries(dhsim PRIVATE dhsim_studies CLI11::CLI11)
dhsim_warnings(dhsim)
