# Warning flags for the project's own targets (third-party headers are included as SYSTEM).
add_library(vsing_warnings INTERFACE)
target_compile_options(vsing_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local -Wno-deprecated-declarations)
