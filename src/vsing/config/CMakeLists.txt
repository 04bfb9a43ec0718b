# Configuration: the scenario (YAML), the typed YAML section reader the areas parse their sections with, and the
# options' schemas (schema.h: one declaration per option; its YAML and JSON visitors).
vsing_add_library(config
  SOURCES yaml_section.cpp scenario.cpp schema.cpp
  DEPS vsing::io yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(vsing_config PRIVATE VSING_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Only data_dir() needs it (an installed program's data directory, relative to bin/: VsingInstallLayout.cmake).
set_source_files_properties(scenario.cpp PROPERTIES COMPILE_DEFINITIONS VSING_INSTALL_DATA_REL="${VSING_INSTALL_DATA_REL}")
install(TARGETS vsing_config EXPORT vsingTargets)
