# dhsim_cvode: the only code that touches SUNDIALS. A shared library holding a private, hidden copy
# of CVODE (static archive, --exclude-libs), so that its N_V*/SUN* symbols never meet the
# same-named ones of the old SUNDIALS bundled in libSimTKmath (see DESIGN.md). It exports only
# dhsim's own symbols.
add_library(dhsim_cvode SHARED cvode_integrator.cpp)
target_include_directories(dhsim_cvode PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_cvode PRIVATE SUNDIALS::cvode_static)
set_target_properties(dhsim_cvode PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(dhsim_cvode PRIVATE "LINKER:--exclude-libs,ALL")
if(NOT DHSIM_SANITIZE)  # a sanitized shared library leaves the sanitizer runtime to the executable
  target_link_options(dhsim_cvode PRIVATE "LINKER:--no-undefined")
endif()
dhsim_warnings(dhsim_cvode)

# What moving costs: metabolic rate, VO2, heart rate, heat balance and hydration, and fatigue, as
# one ODE integrated through dhsim_cvode.
add_library(dhsim_physiology STATIC
  endurance.cpp
  race_pace.cpp
  environment.cpp
  heat_balance_equations.cpp
  joint_group.cpp
  metabolic_equations.cpp
  motion_demand.cpp
  muscle_pool_load.cpp
  person.cpp
  person_strength.cpp
  physiology_model.cpp
  physiology_run.cpp
  physiology_simulation.cpp
  scenario.cpp
  scenario_reader.cpp
  scenario_ranges.cpp
)
target_include_directories(dhsim_physiology PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_physiology PUBLIC dhsim_cvode dhsim_models)
dhsim_warnings(dhsim_physiology)
