# Input and output: CSV, the scenario (YAML), JSON manifests, atomic files, terminal progress.
vsing_add_library(io
  SOURCES input_error.cpp atomic_file.cpp csv.cpp pose_csv.cpp pose_io.cpp yaml_section.cpp scenario.cpp manifest.cpp progress.cpp eval_csv.cpp input_file.cpp thread_count.cpp output_lock.cpp memory_budget.cpp install_dir.cpp checksum.cpp
  DEPS vsing::core yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(vsing_io PRIVATE VSING_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Only data_dir() needs it (an installed program's data directory, relative to bin/: VsingInstallLayout.cmake).
set_source_files_properties(scenario.cpp PROPERTIES COMPILE_DEFINITIONS VSING_INSTALL_DATA_REL="${VSING_INSTALL_DATA_REL}")
install(TARGETS vsing_io EXPORT vsingTargets)
