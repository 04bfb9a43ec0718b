# ctest's fuzz_replay_<target> in the `sanitize` tree: runs the libFuzzer program FUZZER once over every file of
# CORPUS and REGRESSIONS (given files, libFuzzer executes each one and exits; a crash or a sanitizer report
# makes it exit non-zero). The other builds replay the same files with replay_main.cpp.
file(GLOB_RECURSE inputs LIST_DIRECTORIES false "${CORPUS}/*" "${REGRESSIONS}/*")
list(SORT inputs)
list(LENGTH inputs n)
if(n EQUAL 0)
  message(FATAL_ERROR "replay_inputs.cmake: no inputs under ${CORPUS} or ${REGRESSIONS}")
endif()
execute_process(COMMAND "${FUZZER}" -rss_limit_mb=2048 -timeout=10 ${inputs} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "replay_inputs.cmake: ${FUZZER} failed (${rc}) on one of the ${n} inputs above")
endif()
message(STATUS "replayed ${n} inputs, no finding")
