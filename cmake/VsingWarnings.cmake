# Warning flags for the project's own targets (third-party headers are included as SYSTEM).
add_library(vsing_warnings INTERFACE)
# -Wshadow=local is GCC's (clang, the fuzz and sanitize trees' compiler, has no such level).
target_compile_options(vsing_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
                                               -Wno-deprecated-declarations)
