# What the study tests share: the built dhsim run as a user would, fresh folders.
add_library(dhsim_study_test_support STATIC study_test_support.cpp)
target_include_directories(dhsim_study_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(dhsim_study_test_support PRIVATE
  DHSIM_BINARY_DIR="${PROJECT_BINARY_DIR}" DHSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
dhsim_warnings(dhsim_study_test_support)

# dhsim_add_study_test(<folder> LIBS ...): the tests of the study in studies/<folder>, one
# executable each, run with the dhsim binary built.
function(dhsim_add_study_test folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  dhsim_add_test(dhsim_studies_${folder}_tests
    SOURCES ${sources} ${ARG_SOURCES}
    LIBS dhsim_studies_${folder} dhsim_study_test_support dhsim_test_support ${ARG_LIBS})
  add_dependencies(dhsim_studies_${folder}_tests dhsim)
endfunction()

dhsim_add_study_test(common LIBS PNG::PNG)
dhsim_add_study_test(report)
dhsim_add_study_test(avatar)
dhsim_add_study_test(simulate)
dhsim_add_study_test(timeline)
dhsim_add_study_test(lever)
dhsim_add_study_test(ergonomics)
dhsim_add_study_test(gait SOURCES ../engine/optimal_control/collocation_fixtures.cpp)
dhsim_add_study_test(march)
dhsim_add_study_test(fitness_test)
dhsim_add_study_test(sweep)
dhsim_add_study_test(cli)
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
