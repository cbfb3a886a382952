# dhsim_source_digest(<target> HEADER <path> NAME <constant> DIRECTORIES <dir>...): the custom
# target <target> keeps the header <path> (under the build tree) holding dhsim::<constant>, the
# SHA-256 of every .h, .cpp and .yaml file under the DIRECTORIES (relative to the source tree). It
# is made again whenever one of those files changes, is added or is removed.
function(dhsim_source_digest target)
  cmake_parse_arguments(ARG "" "HEADER;NAME" "DIRECTORIES" ${ARGN})
  set(files)
  foreach(dir IN LISTS ARG_DIRECTORIES)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS
      ${PROJECT_SOURCE_DIR}/${dir}/*.h ${PROJECT_SOURCE_DIR}/${dir}/*.cpp
      ${PROJECT_SOURCE_DIR}/${dir}/*.yaml)
    list(APPEND files ${found})
  endforeach()
  list(SORT files)
  list(JOIN files "\n" listed)
  set(list_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_files.txt)
  file(CONFIGURE OUTPUT ${list_file} CONTENT "${listed}\n")
  add_custom_command(OUTPUT ${ARG_HEADER}
    COMMAND ${CMAKE_COMMAND} -DLIST=${list_file} -DROOT=${PROJECT_SOURCE_DIR}
      -DHEADER=${ARG_HEADER} -DNAME=${ARG_NAME} -P ${PROJECT_SOURCE_DIR}/cmake/SourceDigest.cmake
    DEPENDS ${files} ${list_file} ${PROJECT_SOURCE_DIR}/cmake/SourceDigest.cmake
    COMMENT "Digest of the code under ${ARG_DIRECTORIES}"
    VERBATIM)
  add_custom_target(${target} DEPENDS ${ARG_HEADER})
endfunction()
