dhsim_add_study(avatar
  SOURCES
    avatar_command.cpp
    avatar_summary.cpp
  DEPENDS dhsim_studies_common dhsim_studies_report)
