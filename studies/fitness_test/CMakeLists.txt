dhsim_add_study(fitness_test
  SOURCES
    event_motion.cpp
    fitness_person.cpp
    fitness_scoring.cpp
    fitness_test_command.cpp
    fitness_test_scenario.cpp
    plank_event.cpp
    two_mile_run_event.cpp
  DEPENDS dhsim_studies_march)
# The published point tables are read by name (fitness_scoring.h).
target_compile_definitions(dhsim_studies_fitness_test PRIVATE
  DHSIM_FITNESS_SCORING_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scoring")
