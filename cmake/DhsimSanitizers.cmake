# DHSIM_SANITIZE: every dhsim target built with AddressSanitizer (LeakSanitizer included) and
# UndefinedBehaviorSanitizer, any report fatal (scripts/test-sanitized.sh runs the suite so).
# DHSIM_FUZZ: the same with clang's libFuzzer coverage instrumentation, and the fuzz targets.
if(DHSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DHSIM_FUZZ needs clang: configure with CXX=clang++")
  endif()
  set(DHSIM_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(DHSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
