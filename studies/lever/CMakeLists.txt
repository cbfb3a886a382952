dhsim_add_study(lever
  SOURCES
    lever_command.cpp
    lever_results.cpp
    lever_scenario.cpp
    verify_command.cpp
  DEPENDS dhsim_studies_common dhsim_studies_report)
