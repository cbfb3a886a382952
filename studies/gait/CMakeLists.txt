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

# The code that defines a gait's problem and its solve, digested by the build for the gait
# library's key: a change of it solves the gaits again instead of reusing those of the old code.
dhsim_source_digest(dhsim_gait_code_digest
  HEADER ${PROJECT_BINARY_DIR}/generated/studies/gait/gait_code_digest.h
  NAME kGaitCodeDigest
  DIRECTORIES engine/multibody engine/optimal_control models studies/gait)
add_dependencies(dhsim_studies_gait dhsim_gait_code_digest)
target_include_directories(dhsim_studies_gait PRIVATE ${PROJECT_BINARY_DIR}/generated)
