# Every third-party library dhsim uses, found once for the whole tree.
find_package(Simbody 3.7 CONFIG REQUIRED)          # SimTKsimbody SimTKmath SimTKcommon
# Debian's Simbody is built without NDEBUG, and SimTKcommon's class layouts depend on it
# (StateImpl.h adds debug members): every translation unit must agree with the library, so NDEBUG
# is never defined here. Eigen's own range checks stay off in optimized builds.
foreach(_cfg RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${_cfg} "${CMAKE_CXX_FLAGS_${_cfg}}")
endforeach()
add_compile_definitions($<$<NOT:$<CONFIG:Debug>>:EIGEN_NO_DEBUG>)
find_package(Eigen3 3.4 NO_MODULE REQUIRED)         # Eigen3::Eigen
find_package(SUNDIALS 6.4 CONFIG REQUIRED COMPONENTS cvode)  # SUNDIALS::cvode_static
find_package(assimp 5.2 CONFIG REQUIRED)            # assimp::assimp
find_package(yaml-cpp CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)   # headers under coin/
# PLplot 5.15 (libplplot-dev; PNG output needs plplot-driver-cairo at run time). Its CMake package
# exports every binding Debian builds and fails when one is not installed, so pkg-config it is.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)  # C API, plplot.h
find_package(Threads REQUIRED)

# yaml-cpp 0.7 exports the plain target name.
if(TARGET yaml-cpp AND NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()

# Open MPI (libopenmpi-dev, openmpi-bin): `mpirun -np N dhsim sweep` spreads a sweep's cases
# over ranks. Only its C API is used (from C++, without the deprecated C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)           # MPI::MPI_CXX, MPIEXEC_EXECUTABLE

# Node.js and npm (Debian's nodejs; npm from the npm registry): the report page's script is built
# from studies/report/report_viewer/ with three.js and esbuild at the versions its package-lock.json pins,
# and compiled into dhsim (studies/report/report_viewer_assets.h).
find_program(DHSIM_NPM npm REQUIRED)
find_program(DHSIM_NODE node REQUIRED)
execute_process(COMMAND ${DHSIM_NODE} --version OUTPUT_VARIABLE DHSIM_NODE_VERSION
  OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX REPLACE "^v" "" DHSIM_NODE_VERSION "${DHSIM_NODE_VERSION}")
# eslint 10 and playwright-core 1.66 (studies/report/report_viewer/package.json) need Node.js 20.19.
if(DHSIM_NODE_VERSION VERSION_LESS 20.19)
  message(FATAL_ERROR "Node.js ${DHSIM_NODE_VERSION} at ${DHSIM_NODE}: the report viewer needs "
    "20.19 or newer (Debian 12's own nodejs is 18; NodeSource's nodejs 20 is what dhsim is "
    "tested with)")
endif()
