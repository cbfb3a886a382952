dhsim_add_test(dhsim_models_tests
  SOURCES
    avatar_scaling_test.cpp
    avatar_file_test.cpp
    joint_strength_test.cpp
    field_range_test.cpp
  LIBS dhsim_models)
