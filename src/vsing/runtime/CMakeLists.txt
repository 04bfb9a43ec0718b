# Runtime helpers of a run: terminal progress, thread counts, the install directory, the output lock, and
# the MPI world of sweeps and campaigns run under mpirun (mpi_world.cpp alone sees MPI).
vsing_add_library(runtime
  SOURCES progress.cpp thread_count.cpp install_dir.cpp output_lock.cpp mpi_world.cpp
  DEPS vsing::core)
if(VSING_WITH_MPI)
  target_link_libraries(vsing_runtime PRIVATE MPI::MPI_CXX)
  set_source_files_properties(mpi_world.cpp PROPERTIES COMPILE_DEFINITIONS VSING_RUNTIME_WITH_MPI=1)
endif()
install(TARGETS vsing_runtime EXPORT vsingTargets)
