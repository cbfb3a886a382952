dhsim_add_study(simulate
  SOURCES
    simulate_command.cpp
    simulation_scenario.cpp
  DEPENDS dhsim_studies_common dhsim_studies_report)
