dhsim_add_study(ergonomics
  SOURCES
    ergonomics_scenario.cpp
    grasp_analysis.cpp
    grasp_command.cpp
    posture_command.cpp
    reach_command.cpp
    zone_differentiation.cpp
    zone_writers.cpp
  DEPENDS dhsim_studies_common dhsim_studies_report
  PRIVATE PkgConfig::PLPLOT)
