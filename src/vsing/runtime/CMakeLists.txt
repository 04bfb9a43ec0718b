# Runtime helpers of a run: terminal progress, thread counts, the install directory, the output lock.
vsing_add_library(runtime
  SOURCES progress.cpp thread_count.cpp install_dir.cpp output_lock.cpp
  DEPS vsing::core)
install(TARGETS vsing_runtime EXPORT vsingTargets)
