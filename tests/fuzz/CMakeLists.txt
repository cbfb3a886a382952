# The fuzzed inputs (fuzz_inputs.cpp) serve two builds: the regression test replays the seed
# corpora and former crashers in every build, and with DHSIM_FUZZ (clang) each input kind gets a
# libFuzzer executable, fuzz_<kind>, run by scripts/fuzz.sh.
add_library(dhsim_fuzz_inputs STATIC fuzz_inputs.cpp)
target_include_directories(dhsim_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_fuzz_inputs PUBLIC dhsim_studies)
dhsim_warnings(dhsim_fuzz_inputs)

dhsim_add_test(dhsim_fuzz_regression_tests SOURCES fuzz_regression_test.cpp LIBS dhsim_fuzz_inputs)

if(DHSIM_FUZZ)
  foreach(kind avatar_file simulation_scenario lever_scenario gait_scenario march_scenario
          fitness_test_scenario ergonomics_scenario
          physiology_scenario sto_file sweep_file command_line)
    # avatar_file -> avatarFile: the entry point's name
    string(REGEX MATCHALL "_[a-z]" parts "${kind}")
    set(entry "${kind}")
    foreach(p ${parts})
      string(SUBSTRING "${p}" 1 1 letter)
      string(TOUPPER "${letter}" upper)
      string(REPLACE "${p}" "${upper}" entry "${entry}")
    endforeach()
    add_executable(fuzz_${kind} fuzz_target.cpp)
    target_compile_definitions(fuzz_${kind} PRIVATE DHSIM_FUZZ_INPUT=${entry})
    target_link_libraries(fuzz_${kind} PRIVATE dhsim_fuzz_inputs)
    target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
