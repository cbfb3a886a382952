dhsim_add_test(dhsim_physiology_tests
  SOURCES
    cvode_integrator_test.cpp
    physiology_equations_test.cpp
    physiology_inputs_test.cpp
    physiology_model_test.cpp
    physiology_run_test.cpp
    physiology_simulation_test.cpp
    race_pace_test.cpp
    motion_demand_test.cpp
    muscle_pool_load_test.cpp
    scenario_reader_test.cpp
    three_compartment_fatigue_test.cpp
  LIBS dhsim_physiology dhsim_cvode SimTKsimbody SimTKmath SimTKcommon ${CMAKE_DL_LIBS})
