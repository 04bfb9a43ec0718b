# Configuration: the scenario (YAML), the typed YAML section reader the areas parse their sections with, and the
# options' schemas (schema.h: one declaration per option; its YAML and JSON visitors).
vsing_add_library(config
  SOURCES yaml_section.cpp scenario.cpp schema.cpp
  DEPS vsing::io vsing::singular yaml-cpp nlohmann_json::nlohmann_json)
# Only data_dir() needs them (an installed program's data directory relative to bin/, VsingInstallLayout.cmake, and
# the source tree's data/): on scenario.cpp alone, so that no other object depends on where the checkout lies.
set_property(SOURCE scenario.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  VSING_INSTALL_DATA_REL="${VSING_INSTALL_DATA_REL}" VSING_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
install(TARGETS vsing_config EXPORT vsingTargets)
