dhsim_add_test(dhsim_studies_tests
  SOURCES
    dhsim_runner.cpp
    avatar/avatar_command_test.cpp
    timeline/physiology_command_test.cpp
    common/solution_verification_test.cpp
    lever/lever_command_test.cpp
    gait/gait_command_test.cpp
    gait/gait_hessian_test.cpp
    march/march_test.cpp
    fitness_test/plank_event_test.cpp
    fitness_test/two_mile_run_event_test.cpp
    fitness_test/lift_task_test.cpp
    fitness_test/deadlift_event_test.cpp
    fitness_test/push_up_event_test.cpp
    fitness_test/power_throw_event_test.cpp
    fitness_test/fitness_scoring_test.cpp
    fitness_test/fitness_test_command_test.cpp
    ../engine/optimal_control/collocation_fixtures.cpp
    common/stick_figure_plot_test.cpp
    ergonomics/posture_command_test.cpp
    ergonomics/zone_differentiation_test.cpp
    ergonomics/grasp_analysis_test.cpp
    common/result_folder_test.cpp
    cli/input_ranges_test.cpp
    sweep/sweep_test.cpp
    common/time_series_plot_test.cpp
    report/result_report_test.cpp
  LIBS dhsim_studies dhsim_test_support nlohmann_json::nlohmann_json assimp::assimp PNG::PNG)
add_dependencies(dhsim_studies_tests dhsim)

# The report viewer's JavaScript (studies/report/report_viewer/): its lint, its unit tests (Node.js's
# test runner) and the report pages in Debian's headless Chromium (playwright-core), on a small
# gait (sagittal, 15 intervals, seconds) and the built-in cab sweep, made by the fixtures below.
set(DHSIM_VIEWER_DIR ${PROJECT_SOURCE_DIR}/studies/report/report_viewer)
set(DHSIM_REPORT_RESULTS ${PROJECT_BINARY_DIR}/report_browser_results)
add_test(NAME report_viewer.lint COMMAND ${DHSIM_NPM} run --silent lint
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR})
add_test(NAME report_viewer.unit COMMAND ${DHSIM_NPM} run --silent test
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR})
add_test(NAME report_viewer.fixture_gait
  COMMAND $<TARGET_FILE:dhsim> gait --quiet --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/report-walk.yaml
          --out ${DHSIM_REPORT_RESULTS}/gait)
add_test(NAME report_viewer.fixture_sweep
  COMMAND $<TARGET_FILE:dhsim> sweep --quiet --jobs 1 --scenario cab-sweep
          --out ${DHSIM_REPORT_RESULTS}/sweep)
set_tests_properties(report_viewer.fixture_gait PROPERTIES FIXTURES_SETUP report_results
  TIMEOUT ${DHSIM_TEST_TIMEOUT_S})
set_tests_properties(report_viewer.fixture_sweep PROPERTIES FIXTURES_SETUP report_results
  TIMEOUT ${DHSIM_TEST_TIMEOUT_S})
add_test(NAME report_viewer.browser COMMAND ${DHSIM_NPM} run --silent test:browser
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR})
set_tests_properties(report_viewer.browser PROPERTIES FIXTURES_REQUIRED report_results
  TIMEOUT ${DHSIM_TEST_TIMEOUT_S}
  ENVIRONMENT "DHSIM_REPORT_GAIT=${DHSIM_REPORT_RESULTS}/gait;DHSIM_REPORT_SWEEP=${DHSIM_REPORT_RESULTS}/sweep")
