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
# One result folder of every study that writes one, made by the fixtures below into
# DHSIM_STUDY_RESULTS, small problems all: the gait sagittal on 15 intervals, the lever on 4, a
# 3 x 3 x 3 reach zone, a 4-minute sagittal march, the fitness test's cheapest complete run. The
# report viewer's browser tests open the gait's and the sweep's pages; summary_units_check reads
# every name they write.
set(DHSIM_STUDY_RESULTS ${PROJECT_BINARY_DIR}/study_results)
set(DHSIM_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
# dhsim_add_study_result(<name> <dhsim arguments>...): the fixture study_result.<name>.
function(dhsim_add_study_result name)
  add_test(NAME study_result.${name} COMMAND $<TARGET_FILE:dhsim> ${ARGN})
  set_tests_properties(study_result.${name} PROPERTIES FIXTURES_SETUP study_results
    TIMEOUT ${DHSIM_TEST_TIMEOUT_S})
endfunction()
dhsim_add_study_result(avatar avatar --out ${DHSIM_STUDY_RESULTS}/avatar)
dhsim_add_study_result(simulate simulate --quiet --scenario stand
  --out ${DHSIM_STUDY_RESULTS}/simulate)
dhsim_add_study_result(physiology physiology --quiet --scenario hot-march
  --out ${DHSIM_STUDY_RESULTS}/physiology)
dhsim_add_study_result(lever lever --quiet --intervals 4 --out ${DHSIM_STUDY_RESULTS}/lever)
dhsim_add_study_result(posture posture --scenario cab --out ${DHSIM_STUDY_RESULTS}/posture)
dhsim_add_study_result(reach reach --quiet --scenario ${DHSIM_TEST_DATA}/report-reach.yaml
  --out ${DHSIM_STUDY_RESULTS}/reach)
dhsim_add_study_result(grasp grasp --scenario lever-grasp --out ${DHSIM_STUDY_RESULTS}/grasp)
dhsim_add_study_result(gait gait --quiet --scenario ${DHSIM_TEST_DATA}/report-walk.yaml
  --out ${DHSIM_STUDY_RESULTS}/gait)
dhsim_add_study_result(march march --quiet --scenario ${DHSIM_TEST_DATA}/report-march.yaml
  --cache ${DHSIM_STUDY_RESULTS}/gaits --out ${DHSIM_STUDY_RESULTS}/march)
dhsim_add_study_result(fitness_test fitness-test --quiet
  --scenario ${DHSIM_TEST_DATA}/report-fitness-test.yaml --cache ${DHSIM_STUDY_RESULTS}/gaits_run
  --out ${DHSIM_STUDY_RESULTS}/fitness_test)
dhsim_add_study_result(sweep sweep --quiet --jobs 1 --scenario cab-sweep
  --out ${DHSIM_STUDY_RESULTS}/sweep)
# dhsim verify adds verification.json to the lever's folder.
add_test(NAME study_result.verify
  COMMAND $<TARGET_FILE:dhsim> verify --solution ${DHSIM_STUDY_RESULTS}/lever)
set_tests_properties(study_result.lever PROPERTIES FIXTURES_SETUP "study_results;lever_result")
set_tests_properties(study_result.verify PROPERTIES FIXTURES_REQUIRED lever_result
  FIXTURES_SETUP study_results TIMEOUT ${DHSIM_TEST_TIMEOUT_S})

add_executable(dhsim_summary_units_check report/summary_units_check.cpp)
target_link_libraries(dhsim_summary_units_check PRIVATE dhsim_studies_report dhsim_test_main)
dhsim_warnings(dhsim_summary_units_check)
add_test(NAME summary_units_check COMMAND dhsim_summary_units_check)
set_tests_properties(summary_units_check PROPERTIES FIXTURES_REQUIRED study_results
  ENVIRONMENT "DHSIM_STUDY_RESULTS=${DHSIM_STUDY_RESULTS}")

# The report viewer's JavaScript (studies/report/report_viewer/): its lint, its unit tests
# (Node.js's test runner) and the report pages in Debian's headless Chromium (playwright-core), on
# the gait and the sweep of the study results above.
set(DHSIM_VIEWER_DIR ${PROJECT_SOURCE_DIR}/studies/report/report_viewer)
add_test(NAME report_viewer.lint COMMAND ${DHSIM_NPM} run --silent lint
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR})
add_test(NAME report_viewer.unit COMMAND ${DHSIM_NPM} run --silent test
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR})
add_test(NAME report_viewer.browser COMMAND ${DHSIM_NPM} run --silent test:browser
  WORKING_DIRECTORY ${DHSIM_VIEWER_DIR})
set_tests_properties(report_viewer.browser PROPERTIES FIXTURES_REQUIRED study_results
  TIMEOUT ${DHSIM_TEST_TIMEOUT_S}
  ENVIRONMENT "DHSIM_REPORT_GAIT=${DHSIM_STUDY_RESULTS}/gait;DHSIM_REPORT_SWEEP=${DHSIM_STUDY_RESULTS}/sweep")
