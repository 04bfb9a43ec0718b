# End-to-end tests of the vsing binary.
foreach(t cli_eval cli_run cli_safety cli_surface cli_ownership cli_quick_map cli_p3p)
  vsing_add_test(test_${t} SOURCES test_${t}.cpp LIBS vsing::io nlohmann_json::nlohmann_json)
  add_dependencies(test_${t} vsing)
endforeach()
# vsing eval against an independent numpy implementation on random poses it generates (seeded).
add_test(NAME IndependentEval.RandomPosesAgreeWithNumpy
  COMMAND ${VSING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/independent_eval.py $<TARGET_FILE:vsing> 20261212)
# Issue 22's numbers and messages (hostile input, end to end).
vsing_add_test(test_cli_hostile_input SOURCES test_cli_hostile_input.cpp LIBS vsing::io nlohmann_json::nlohmann_json)
add_dependencies(test_cli_hostile_input vsing)
