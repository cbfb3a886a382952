# cmake -DLIST=<file of paths> -DROOT=<source dir> -DHEADER=<out> -DNAME=<constant> -P SourceDigest.cmake
# Writes HEADER with the SHA-256 of the files listed in LIST (each file's path relative to ROOT and
# its own SHA-256, in the list's order) as the string constant dhsim::NAME. The header is rewritten
# only when the digest changes, so that unchanged code is not compiled again.
file(STRINGS "${LIST}" files)
set(text "")
foreach(path IN LISTS files)
  file(SHA256 "${path}" file_digest)
  file(RELATIVE_PATH relative "${ROOT}" "${path}")
  string(APPEND text "${relative} ${file_digest}\n")
endforeach()
string(SHA256 digest "${text}")
set(content "#pragma once\n// Made by the build (cmake/SourceDigest.cmake): the SHA-256 of the files of ${LIST}.\n\nnamespace dhsim {\ninline constexpr char ${NAME}[] = \"${digest}\";\n}  // namespace dhsim\n")
set(old "")
if(EXISTS "${HEADER}")
  file(READ "${HEADER}" old)
endif()
if(NOT old STREQUAL content)
  file(WRITE "${HEADER}" "${content}")
endif()
