find_package(GTest CONFIG REQUIRED)
include(GoogleTest)
# libpng reads the plots back in the plot tests (PNG::PNG).
find_package(PNG REQUIRED)

# Each test's time limit, s: a guard against hangs. Sanitized builds run the gait solves of the
# study tests 5-25 times slower (the instrumented callbacks, and Ipopt taking other paths), the
# 2-mile run's up to about 12 minutes.
if(DHSIM_SANITIZE)
  set(DHSIM_TEST_TIMEOUT_S 1500)
else()
  set(DHSIM_TEST_TIMEOUT_S 600)
endif()

# dhsim_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable registered with CTest.
function(dhsim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} dhsim_test_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    DHSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DHSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    DHSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  dhsim_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${DHSIM_TEST_TIMEOUT_S})
endfunction()

# The test programs' main: GoogleTest on the BLAS kernels dhsim runs with.
add_library(dhsim_test_main STATIC reproducible_test_main.cpp)
target_include_directories(dhsim_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_test_main PUBLIC dhsim_engine GTest::gtest)
dhsim_warnings(dhsim_test_main)

# Models and fixtures shared by the test binaries.
add_library(dhsim_test_support STATIC engine/builtin_avatars.cpp engine/test_models.cpp
  engine/multibody/twin_test_states.cpp)
target_include_directories(dhsim_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_test_support PUBLIC dhsim_engine GTest::gtest)
dhsim_warnings(dhsim_test_support)

add_subdirectory(models)
add_subdirectory(engine)
add_subdirectory(physiology)
add_subdirectory(studies)
add_subdirectory(fuzz)
