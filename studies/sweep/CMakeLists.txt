dhsim_add_study(sweep
  SOURCES
    boundary_avatars.cpp
    sweep_command.cpp
    sweep_file.cpp
    sweep_mpi.cpp
    sweep_plots.cpp
    sweep_runner.cpp
  DEPENDS dhsim_studies_common dhsim_studies_report
  PRIVATE MPI::MPI_CXX)
