find_package(benchmark CONFIG REQUIRED)
add_executable(dhsim_bench avatar_bench.cpp simulation_bench.cpp physiology_bench.cpp posture_bench.cpp
  lever_bench.cpp gait_bench.cpp march_bench.cpp fitness_test_bench.cpp dynamics_derivatives_bench.cpp
  reproducible_bench_main.cpp)
target_link_libraries(dhsim_bench PRIVATE dhsim_engine dhsim_controllers dhsim_physiology dhsim_studies benchmark::benchmark)
target_include_directories(dhsim_bench PRIVATE ${PROJECT_SOURCE_DIR})
dhsim_warnings(dhsim_bench)
