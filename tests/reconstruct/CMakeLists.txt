foreach(t signed_field singular_samples refine cylinder_fit reconstruct options reconstruct_json isolated compare
        singular_set)
  vsing_add_test(test_rec_${t} SOURCES test_${t}.cpp LIBS vsing::reconstruct vsing::io TBB::tbb)
endforeach()
vsing_add_test(test_rec_cmd_cylinder SOURCES test_cmd_cylinder.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_rec_cmd_cylinder vsing)
vsing_add_test(test_rec_cmd_singular_set SOURCES test_cmd_singular_set.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_rec_cmd_singular_set vsing)
