dhsim_add_study(timeline
  SOURCES
    endurance_command.cpp
    physiology_command.cpp
    physiology_results.cpp
  DEPENDS dhsim_studies_common dhsim_studies_report)
