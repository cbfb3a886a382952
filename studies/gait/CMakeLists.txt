dhsim_add_study(gait
  SOURCES
    gait_analysis.cpp
    gait_command.cpp
    gait_library.cpp
    gait_plots.cpp
    gait_problem.cpp
    gait_scenario.cpp
    gait_verification.cpp
  DEPENDS dhsim_studies_common dhsim_studies_report)
