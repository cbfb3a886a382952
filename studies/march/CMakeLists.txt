dhsim_add_study(march
  SOURCES
    march_command.cpp
    march_scenario.cpp
    march_study.cpp
  DEPENDS dhsim_studies_gait dhsim_studies_timeline)
