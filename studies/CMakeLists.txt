# What users run, one folder a study, each its own library dhsim_studies_<folder>. A study may
# use the studies below it (DEPENDS), never those above: common and report under every study,
# gait under march, march under the fitness test, and the command line (cli) over them all.

# dhsim_add_study(<folder> SOURCES ... DEPENDS ... [PRIVATE ...]): the library
# dhsim_studies_<folder> of the study in <folder>, linking DEPENDS publicly and PRIVATE privately.
function(dhsim_add_study folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE" ${ARGN})
  set(target dhsim_studies_${folder})
  add_library(${target} ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  if(ARG_PRIVATE)
    target_link_libraries(${target} PRIVATE ${ARG_PRIVATE})
  endif()
  dhsim_warnings(${target})
endfunction()

add_subdirectory(common)
add_subdirectory(report)
add_subdirectory(avatar)
add_subdirectory(simulate)
add_subdirectory(timeline)
add_subdirectory(lever)
add_subdirectory(ergonomics)
add_subdirectory(gait)
add_subdirectory(march)
add_subdirectory(fitness_test)
add_subdirectory(sweep)
add_subdirectory(cli)
