# The singular room: the exact solver and the SingularSet value (tests/singular/test_<concept>.cpp), and
# `vsing singular-set` end to end.
foreach(t singular_set near_singular visibility singular_set_json)
  vsing_add_test(test_sing_${t} SOURCES test_${t}.cpp LIBS vsing::singular vsing::reconstruct vsing::io TBB::tbb)
endforeach()
vsing_add_test(test_sing_cmd_singular_set SOURCES test_cmd_singular_set.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_sing_cmd_singular_set vsing)
