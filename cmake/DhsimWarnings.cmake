# Warnings for dhsim's own targets: dhsim_warnings(<target>).
function(dhsim_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor
                         $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)
endfunction()
