add_library(dhsim_models
  body_dimensions.cpp
  de_leva_1996.cpp
  avatar_description.cpp
  avatar_model.cpp
  avatar_scaling.cpp
  avatar_writer.cpp
  joint_strength.cpp
  field_range.cpp
)
target_include_directories(dhsim_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dhsim_models PUBLIC Eigen3::Eigen yaml-cpp::yaml-cpp)
target_compile_definitions(dhsim_models PRIVATE DHSIM_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
dhsim_warnings(dhsim_models)
