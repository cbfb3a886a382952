dhsim_add_study(cli
  SOURCES
    command_line.cpp
    input_ranges.cpp
  DEPENDS dhsim_studies_avatar dhsim_studies_simulate dhsim_studies_timeline
    dhsim_studies_lever dhsim_studies_ergonomics dhsim_studies_gait dhsim_studies_march
    dhsim_studies_fitness_test dhsim_studies_sweep)

# Every study, for the tests and benchmarks that use several.
add_library(dhsim_studies INTERFACE)
target_link_libraries(dhsim_studies INTERFACE dhsim_studies_cli)

add_executable(dhsim main.cpp)
target_link_libraries(dhsim PRIVATE dhsim_studies_cli)
dhsim_warnings(dhsim)
