dhsim_add_study(common
  SOURCES
    avatar_choice.cpp
    body_flags.cpp
    command_flags.cpp
    equipment_spec.cpp
    floor_posture.cpp
    motion_measures.cpp
    plplot_page.cpp
    result_folder.cpp
    scenario_fields.cpp
    scenario_file.cpp
    scenario_posture.cpp
    solution_verification.cpp
    solve_record.cpp
    stick_figure_plot.cpp
    time_series_plot.cpp
  DEPENDS dhsim_engine dhsim_models dhsim_controllers dhsim_physiology
    nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE PkgConfig::PLPLOT)
# Built-in scenarios are found by name (builtinScenarioPath).
target_compile_definitions(dhsim_studies_common PRIVATE
  DHSIM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/studies/scenarios")
